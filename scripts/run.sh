#!/usr/bin/env bash
# Installs missing packages, builds robosmc (Release) and runs the default job: `robosmc reproduce
# all` (the three papers' tables beside ours, with verdicts), the basics scenarios and `robosmc
# compare`, then writes the HTML reports (one per paper, one for the comparison, one for all) and
# prints where they are, and how long each stage took.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
robosmc_install_packages

stages=()
stage_start=$SECONDS
stage_done() {  # stage_done NAME: records how long the stage since the last one took
  stages+=("$1 $((SECONDS - stage_start)) s")
  stage_start=$SECONDS
}

build=build/release
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DROBOSMC_BUILD_TESTS=OFF -DROBOSMC_PYTHON=ON \
  >/dev/null  # the Python package too: PYTHONPATH=build/release/python (docs/python.md)
cmake --build "$build" -j"$(nproc)"
stage_done build

robosmc="$build/app/robosmc"
status=0
"$robosmc" reproduce all --out out/reproduce --jobs "$(nproc)" || status=1
stage_done reproduce
for scenario in scenarios/basics/*.yaml; do
  echo
  "$robosmc" run "$scenario" || status=1
done
stage_done basics
echo
"$robosmc" compare --out out/compare --no-report || status=1
stage_done compare

# one page per paper and for the comparison, and one for everything (figures drawn once: a report
# keeps the figures that are newer than their data)
reports=()
for dir in out/reproduce/wang2020 out/reproduce/galicki2015 out/reproduce/ferrara2015 out/compare out; do
  if page=$("$robosmc" report "$dir"); then reports+=("$(pwd)/$page"); else status=1; fi
done
stage_done reports
echo
echo "robosmc: reproductions in $(pwd)/out/reproduce/, basics in $(pwd)/out/<scenario>/,"
echo "         the controller x plant matrix in $(pwd)/out/compare/ (summary.json, time series, figures)"
echo "reports:"
for page in "${reports[@]}"; do echo "  $page"; done
echo "robosmc: stages: $(IFS=,; echo "${stages[*]}" | sed 's/,/, /g'); outputs $(du -sh out | cut -f1)"
exit $status
