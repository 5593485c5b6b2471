#!/usr/bin/env python3
"""The float build against the double build, metric by metric (docs/float.md).

    /usr/bin/python3 scripts/float_table.py DOUBLE_ROBOSMC FLOAT_ROBOSMC OUT_DIR

runs each reproduction's main scenario with both binaries (`robosmc run FILE --out DIR`), reads
every controller's metrics from the two summary.json files and writes OUT_DIR/float_table.md:
per scenario, per controller, per metric (per joint where the metric is), the double value, the
float value and the relative difference |f - d| / |d| (the absolute one where d = 0).

Some runs are chaotic (the Panda's, docs/wang2020.md, section (e): a 1e-12 rad change moves an
MAE by up to 22 %; the switching laws under noise), so a float-vs-double difference says nothing
about float arithmetic by itself. So the double binary also runs every scenario from
q(0) + k·1e-9 rad (k = 1, 2, 3, every joint; the Table 2 ensemble's perturbation size), and each
row shows the largest relative change of those runs: the scenario's own sensitivity, against
which the float difference is read. The condensed table (first in the file) gives per controller
the largest relative difference over the joints of each metric, float (and perturbed double).
"""
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent

# each reproduction's main scenario: Wang 2020 (both plants), Galicki 2015 experiment 3 (the
# noisy one its ensemble runs), Ferrara 2015 Table II gains with held noise (Table III's)
SCENARIOS = [
    "wang2020/siso_axis",
    "wang2020/panda_7dof",
    "galicki2015/experiment3",
    "ferrara2015/comau_table2_held_noise",
]
PERTURBATIONS = [1e-9, 2e-9, 3e-9]  # rad, added to every joint of q(0)
# the metrics of the condensed table
CONDENSED = ["rms_norm", "mae", "max_abs", "final_abs", "chattering", "control_energy",
             "saturated_samples"]
# run fields beside the metrics worth comparing
COUNTS = ["saturated_samples", "held_commands"]


def run(binary, scenario, out, sets=()):
    cmd = [str(binary), "run", str(ROOT / "scenarios" / (scenario + ".yaml")), "--out", str(out)]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(out / "summary.json") as f:
        return json.load(f)


def initial_q(scenario, dof):
    """q(0) of the scenario file's initial_state (a flow list or a number on one line); without
    one, zeros (the main scenarios without it start their trajectory at 0)."""
    lines = (ROOT / "scenarios" / (scenario + ".yaml")).read_text().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("initial_state:"):
            for inner in lines[i + 1:]:
                s = inner.split("#", 1)[0].strip()
                if s.startswith("q:"):
                    value = s[2:].strip()
                    if value.startswith("["):
                        return [float(v) for v in value.strip("[]").split(",")]
                    return [float(value)]
                if inner and not inner.startswith(" "):
                    break
    return [0.0] * dof


def flatten(run_entry):
    """(metric label, value) pairs of one run: scalars, per-joint lists as metric[j]."""
    rows = []
    metrics = dict(run_entry.get("metrics", {}))
    for name in COUNTS:
        if name in run_entry:
            metrics[name] = run_entry[name]
    for name in sorted(metrics):
        value = metrics[name]
        if isinstance(value, list):
            for j, v in enumerate(value):
                if isinstance(v, (int, float)):
                    rows.append((f"{name}[{j + 1}]", float(v)))
        elif isinstance(value, (int, float)):
            rows.append((name, float(value)))
    return rows


def by_controller(summary):
    return {r["controller"]: (r["status"], dict(flatten(r))) for r in summary["runs"]}


def rel(a, b):
    if a == b:
        return 0.0
    if a == 0.0:
        return abs(b)  # absolute where the double value is 0
    return abs(b - a) / abs(a)


def fmt(x):
    return f"{x:.4g}"


def main():
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    dbl, flt, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    out.mkdir(parents=True, exist_ok=True)
    condensed = {}
    lines = ["# float vs double, metric by metric", "",
             f"double: `{dbl}`, float: `{flt}`; relative difference |f - d| / |d| "
             "(absolute where d = 0).", ""]
    for scenario in SCENARIOS:
        name = scenario.replace("/", "_")
        d = by_controller(run(dbl, scenario, out / "double" / name))
        f = by_controller(run(flt, scenario, out / "float" / name))
        spread = {}
        with open(out / "double" / name / "summary.json") as fh:
            dof = json.load(fh)["dof"]
        q0 = initial_q(scenario, dof)
        for k, delta in enumerate(PERTURBATIONS):
            q = ", ".join(repr(v + delta) for v in q0)
            p = by_controller(run(dbl, scenario, out / "perturbed" / f"{name}_{k + 1}",
                                  [f"initial_state.q=[{q}]"]))
            for c, (_, m) in p.items():
                for label, v in m.items():
                    if label not in d[c][1]:
                        continue  # e.g. a settling time that exists in one run only
                    key = (c, label)
                    spread[key] = max(spread.get(key, 0.0), rel(d[c][1][label], v))
        lines += [f"## {scenario}", ""]
        header = ("| controller | metric | double | float | rel. diff | double, q(0) + 1..3e-9 rad: "
                  "max rel. change |")
        lines += [header, "|" + "---|" * (header.count("|") - 1)]
        worst = []
        for c, (status, m) in d.items():
            fstatus, fm = f[c]
            if status != fstatus:
                lines.append(f"| {c} | status | {status} | {fstatus} | differs | |")
            for label, v in m.items():
                fv = fm.get(label, float("nan"))  # NaN: not in the float run (never settled)
                r = rel(v, fv)
                sp = spread.get((c, label), float("nan"))
                lines.append(f"| {c} | {label} | {fmt(v)} | {fmt(fv)} | {r:.2e} | {sp:.2e} |")
                if r == r:  # not NaN
                    worst.append((r, c, label))
                base = label.split("[", 1)[0]
                if base in CONDENSED:
                    cell = condensed.setdefault(scenario, {}).setdefault(c, {})
                    fr, pr = cell.get(base, (0.0, 0.0))
                    cell[base] = (max(fr, r) if r == r else fr, max(pr, sp) if sp == sp else pr)
        worst.sort(reverse=True)
        lines.append("")
        lines.append("Largest relative differences: " + "; ".join(
            f"{c} {label} {r:.2e}" for r, c, label in worst[:5]) + ".")
        lines.append("")
    summary = ["## condensed: largest relative difference over the joints, float (perturbed double)",
               ""]
    for scenario, controllers in condensed.items():
        summary += [f"### {scenario}", "", "| controller | " + " | ".join(CONDENSED) + " |",
                    "|---|" + "---|" * len(CONDENSED)]
        for c, cells in controllers.items():
            summary.append(f"| {c} | " + " | ".join(
                f"{cells[m][0]:.1e} ({cells[m][1]:.1e})" if m in cells else "-"
                for m in CONDENSED) + " |")
        summary.append("")
    text = "\n".join(lines[:4] + summary + lines[4:]) + "\n"
    (out / "float_table.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
