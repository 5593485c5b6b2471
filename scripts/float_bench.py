#!/usr/bin/env python3
"""update() time of the double and the float build (docs/float.md).

    /usr/bin/python3 scripts/float_bench.py DOUBLE_ROBOSMC FLOAT_ROBOSMC OUT_DIR [ROUNDS]

runs `robosmc bench --quick --json` of the two binaries in turn, ROUNDS times each (default 10,
alternated so that both see the same load of a shared machine; the quick bench times 2,000 calls
of each controller's update() after 200 warm-up calls, about a second a round), and writes
OUT_DIR/float_bench.md: per controller and variant of the bench's update() table, the smallest
median over the rounds of each build [ns] and their ratio float / double.
"""
import json
import pathlib
import subprocess
import sys


def bench(binary, json_file):
    subprocess.run([str(binary), "bench", "--quick", "--json", str(json_file)], check=True,
                   stdout=subprocess.DEVNULL)
    with open(json_file) as f:
        return json.load(f)["update"]


def main():
    if len(sys.argv) not in (4, 5):
        raise SystemExit(__doc__)
    binaries = {"double": pathlib.Path(sys.argv[1]), "float": pathlib.Path(sys.argv[2])}
    out = pathlib.Path(sys.argv[3])
    rounds = int(sys.argv[4]) if len(sys.argv) == 5 else 10
    out.mkdir(parents=True, exist_ok=True)
    best = {}  # (controller, variant, plant) -> {build: median us}
    order = []
    for k in range(rounds):
        for build, binary in binaries.items():
            for row in bench(binary, out / f"bench_{build}_{k + 1}.json"):
                key = (row["controller"], row["variant"], row["plant"])
                if key not in best:
                    best[key] = {}
                    order.append(key)
                best[key][build] = min(best[key].get(build, float("inf")), row["median_us"])
    lines = ["| controller | variant | plant | double ns | float ns | float / double |",
             "|---|---|---|---|---|---|"]
    for key in order:
        d, f = best[key].get("double"), best[key].get("float")
        ratio = f"{f / d:.2f}" if d and f else "-"
        lines.append(f"| {key[0]} | {key[1]} | {key[2]} | {d * 1e3:.0f} | {f * 1e3:.0f} | {ratio} |")
    text = (f"update() median per call, the smallest of {rounds} alternated `robosmc bench --quick` "
            "rounds per build (each call timed alone, one clock read included)\n\n" +
            "\n".join(lines) + "\n")
    (out / "float_bench.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
