#!/usr/bin/env bash
# Installs missing packages, builds robosmc (Release) and runs the default job: every bundled
# scenario under scenarios/basics (the paper reproductions join here as they land), printing the
# tables and where the outputs went.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
robosmc_install_packages

build=build/release
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DROBOSMC_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)"

robosmc="$build/app/robosmc"
status=0
for scenario in scenarios/basics/*.yaml; do
  echo
  "$robosmc" run "$scenario" || status=1
done
echo
echo "robosmc: outputs are in $(pwd)/out/ (summary.json and one CSV per controller and scenario)"
exit $status
