#!/usr/bin/env bash
# scripts/coverage.sh: line and branch coverage of the library and the app by the whole test
# suite (GCC --coverage at -O1 in build/coverage; gcovr from Debian). Prints a table per layer
# (src/<layer> with include/robosmc/<layer>) and per app room, then the lines no test reaches in
# the controllers and estimators. Writes build/coverage/coverage.json (gcovr's) and
# build/coverage/coverage.html. Branches exclude those only an exception takes
# (--exclude-throw-branches) and those the compiler proves unreachable. Takes about 25 min on
# 2 cores (a full build, then ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
ROBOSMC_PACKAGES+=(gcovr)
robosmc_install_packages

build=${ROBOSMC_COVERAGE_BUILD:-build/coverage}
jobs=$(nproc)
mkdir -p "$build"
# one object per source file (no unity build): gcov's data then sits beside each file's object
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DROBOSMC_UNITY_BUILD=OFF \
  "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g --coverage -fprofile-update=atomic" \
  -DCMAKE_EXE_LINKER_FLAGS=--coverage -DROBOSMC_BUILD_TESTS=ON -DROBOSMC_BUILD_BENCHMARKS=OFF \
  > "$build/configure.log"
cmake --build "$build" -j"$jobs"
find "$build" -name '*.gcda' -delete
# the packaging tests build outside projects (their objects are not ours)
ctest --test-dir "$build" -j"$jobs" -E '^packaging\.' --output-on-failure || {
  echo "coverage.sh: tests failed (coverage below is of a failing suite)" >&2
}

json=$build/coverage.json
gcovr -r . --object-directory "$build" --filter 'src/' --filter 'include/' --filter 'app/' \
  --exclude-throw-branches --exclude-unreachable-branches -j"$jobs" --json "$json" \
  --html-details "$build/coverage.html"

summary_py='
import json, sys
s = json.load(sys.stdin)
def pct(k): return s[k] if s[k] is not None else 0.0
print("%-24s %6d/%-6d %5.1f %%   %6d/%-6d %5.1f %%" % (sys.argv[1], s["line_covered"],
      s["line_total"], pct("line_percent"), s["branch_covered"], s["branch_total"],
      pct("branch_percent")))
'
summary() {  # summary LABEL FILTER... : one table row
  local label=$1
  shift
  local filters=()
  for f in "$@"; do filters+=(--filter "$f"); done
  gcovr -r . --add-tracefile "$json" "${filters[@]}" --json-summary - | /usr/bin/python3 -c "$summary_py" "$label"
}

echo
printf '%-24s %-23s %-23s\n' "layer / room" "lines" "branches"
for layer in core stats fractional model estimation control sim; do
  summary "src/$layer" "src/$layer/" "include/robosmc/$layer/"
done
for room in scenario output campaign report papers bench cli; do
  summary "app/$room" "app/$room/"
done
summary "all" 'src/' 'include/' 'app/'

echo
echo "Lines no test reaches in the controllers and estimators:"
gcovr -r . --add-tracefile "$json" --filter 'src/control/' --filter 'include/robosmc/control/' \
  --filter 'src/estimation/' --filter 'include/robosmc/estimation/' --txt - |
  awk 'NR > 5 && !/^-+$/ && !/^TOTAL/ {
         if (NF == 1) { name = $1; next }  # a long file name has its numbers on the next line
         if (name != "") { $0 = name " " $0; name = "" }
         if ($NF !~ /%$/) print }'
echo "coverage.sh: details in $build/coverage.html"
