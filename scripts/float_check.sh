#!/usr/bin/env bash
# The float build (docs/float.md), by hand: NOT part of scripts/test.sh, whose three passes use the
# whole 20-minute CI budget. Run it after touching the controller layer (control/, estimation/,
# fractional/), where a double literal or a double-only call breaks the float build.
#   1. configures and builds build/float: ROBOSMC_SCALAR=float, the library, app and tests;
#   2. runs its test suite (ctest);
#   3. the table: each reproduction's main scenario with the double and the float robosmc, metric
#      by metric (scripts/float_table.py), into out/float/float_table.md;
#   4. update() times of both builds (scripts/float_bench.py), into out/float/float_bench.md.
# The double binary is $DOUBLE, default build/release/app/robosmc (scripts/run.sh's; built here
# when missing). JOBS (default 2) sets the parallel jobs.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-2}

cmake -G Ninja -S . -B build/float -DCMAKE_BUILD_TYPE=Release -DROBOSMC_SCALAR=float \
  -DROBOSMC_BUILD_TESTS=ON >/dev/null
ninja -C build/float -j "$jobs"
ctest --test-dir build/float -j "$jobs" --output-on-failure

double=${DOUBLE:-build/release/app/robosmc}
if [ ! -x "$double" ]; then
  cmake -G Ninja -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DROBOSMC_BUILD_TESTS=OFF >/dev/null
  ninja -C build/release -j "$jobs" app/robosmc
  double=build/release/app/robosmc
fi
/usr/bin/python3 scripts/float_table.py "$double" build/float/app/robosmc out/float
/usr/bin/python3 scripts/float_bench.py "$double" build/float/app/robosmc out/float
echo "float check: the tests pass; out/float/float_table.md, out/float/float_bench.md"
