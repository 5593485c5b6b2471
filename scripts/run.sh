#!/usr/bin/env bash
# Installs missing packages, builds robosmc (Release) and runs the default job: `robosmc reproduce
# all` (the three papers' tables beside ours, with verdicts), then the basics scenarios, then draws
# the figures and writes the HTML reports. Prints the tables and where the outputs went.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
robosmc_install_packages

build=build/release
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DROBOSMC_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)"

robosmc="$build/app/robosmc"
status=0
"$robosmc" reproduce all --out out/reproduce || status=1
for scenario in scenarios/basics/*.yaml; do
  echo
  "$robosmc" run "$scenario" || status=1
done
echo
"$robosmc" report out || status=1
echo "robosmc: reproductions in $(pwd)/out/reproduce/, basics in $(pwd)/out/<scenario>/"
echo "         (summary.json, one CSV per controller, figures and the report.html above)"
exit $status
