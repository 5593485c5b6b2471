"""Each example of examples/python/ runs, and prints what it says it does."""

import re
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples" / "python"
NUMBER = r"[0-9.]+e[+-][0-9]+"


def run_example(name, *args):
    p = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)],
                       capture_output=True, text=True, timeout=240)
    assert p.returncode == 0, p.stderr
    return p.stdout


@pytest.fixture(scope="module")
def ferrara():
    return run_example("ferrara_table.py")


def rows(text):
    return {m[0]: m for m in re.findall(rf"^(\S+) +(ok|diverged) +({NUMBER}) +({NUMBER}) +({NUMBER})$",
                                       text, re.M)}


def test_ferrara_table(ferrara):
    table = rows(ferrara)
    assert set(table) == {"pd", "ssosm", "issosm", "issosm_zero", "issosm_fd"}
    assert all(r[1] == "ok" for r in table.values())
    assert re.search(r"^lowest rms\|e\|: \S+$", ferrara, re.M)
    assert len((EXAMPLES / "ferrara_table.py").read_text().splitlines()) <= 25


def test_python_controller_vs_ssosm(ferrara):
    out = run_example("python_controller_vs_ssosm.py")
    table = rows(out)
    assert set(table) == {"ssosm", "bl_ctc_python"}
    assert all(r[1] == "ok" for r in table.values())
    # SSOSM alone sees the same noise as in the full table: the same run, the same numbers
    assert table["ssosm"][2] == rows(ferrara)["ssosm"][2]  # rms|e|
    assert table["ssosm"][4] == rows(ferrara)["ssosm"][4]  # chattering


def test_galicki_plot(tmp_path):
    out = run_example("galicki_plot.py", tmp_path)
    png = tmp_path / "galicki_experiment1.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    assert re.search(rf"^tsm_implicit_exact: rms\|e\| = {NUMBER} rad", out, re.M)
    assert re.search(rf"^first_order_smc: rms\|e\| = {NUMBER} rad", out, re.M)


def test_update_overhead_quick():
    out = run_example("update_overhead.py", "--quick")
    for label in (r"\(c\) C\+\+ update\(\) in a C\+\+ loop:", r"\(b\) C\+\+ update\(\) called from Python:",
                  r"\(a\) Python update\(\) called from the C\+\+ loop:",
                  r"simulator, C\+\+ pd:", r"simulator, Python pd:"):
        assert re.search(rf"{label} +[0-9.]+ ns per", out), label
