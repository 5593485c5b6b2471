#!/usr/bin/env bash
# Installs missing packages, builds robosmc (Release) and runs the default job: `robosmc reproduce
# all` (the three papers' tables beside ours, with verdicts), the basics scenarios and `robosmc
# compare`, then writes the HTML reports (one per paper, one for the comparison, one for all) and
# prints where they are.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
robosmc_install_packages

build=build/release
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DROBOSMC_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)"

robosmc="$build/app/robosmc"
status=0
"$robosmc" reproduce all --out out/reproduce --jobs "$(nproc)" || status=1
for scenario in scenarios/basics/*.yaml; do
  echo
  "$robosmc" run "$scenario" || status=1
done
echo
"$robosmc" compare --out out/compare --no-report || status=1

# one page per paper and for the comparison, and one for everything (figures drawn once: a report
# keeps the figures that are newer than their data)
reports=()
for dir in out/reproduce/wang2020 out/reproduce/galicki2015 out/reproduce/ferrara2015 out/compare out; do
  if page=$("$robosmc" report "$dir"); then reports+=("$(pwd)/$page"); else status=1; fi
done
echo
echo "robosmc: reproductions in $(pwd)/out/reproduce/, basics in $(pwd)/out/<scenario>/,"
echo "         the controller x plant matrix in $(pwd)/out/compare/ (summary.json, CSVs, figures)"
echo "reports:"
for page in "${reports[@]}"; do echo "  $page"; done
exit $status
