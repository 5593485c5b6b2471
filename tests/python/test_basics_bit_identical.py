"""The bindings run the C++ code: on every bundled basics scenario, robosmc.run gives the metrics
`robosmc run` writes into summary.json, to the last bit (summary.json's numbers are shortest
round-trip decimals; a non-finite metric is null there)."""

import json
import math
import subprocess

import numpy as np
import pytest

import robosmc

from conftest import SOURCE_DIR

BASICS = sorted((SOURCE_DIR / "scenarios" / "basics").glob("*.yaml"))


def same_bits(ours, theirs, where):
    if isinstance(theirs, list):
        ours = np.asarray(ours)
        assert ours.shape == (len(theirs),), where
        for i, (a, b) in enumerate(zip(ours, theirs)):
            same_bits(float(a), b, f"{where}[{i}]")
        return
    if theirs is None:  # summary.json's null: not finite
        assert not math.isfinite(ours), f"{where}: {ours} where summary.json has null"
        return
    assert float(ours).hex() == float(theirs).hex(), f"{where}: {ours!r} != {theirs!r}"


def test_there_are_basics():
    assert len(BASICS) >= 5


@pytest.mark.parametrize("scenario", BASICS, ids=lambda p: p.stem)
def test_metrics_equal_the_cli_summary(scenario, cli, tmp_path):
    out = tmp_path / "out"
    subprocess.run([cli, "run", str(scenario), "--out", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    summary = json.loads((out / "summary.json").read_text())

    runs = robosmc.run(robosmc.Scenario(scenario))
    assert list(runs) == [r["controller"] for r in summary["runs"]]
    for entry in summary["runs"]:
        result = runs[entry["controller"]]
        where = f"{scenario.stem}/{entry['controller']}"
        assert result.status == entry["status"], where
        assert result.samples == entry["samples"], where
        assert result.saturated_samples == entry["saturated_samples"], where
        assert result.input_not_finite == entry["held_commands"]["input_not_finite"], where
        assert result.output_not_finite == entry["held_commands"]["output_not_finite"], where
        assert set(entry["metrics"]) <= set(result.metrics), where
        for key, value in entry["metrics"].items():
            same_bits(result.metrics[key], value, f"{where}.metrics.{key}")
