#!/usr/bin/env bash
# scripts/fuzz.sh TARGET [EXECUTIONS]   (TARGET: scenario, set_override, csv, campaign, replay, or all)
# Builds the libFuzzer targets (build/fuzz: Clang, ASan + UBSan, ROBOSMC_FUZZ) and fuzzes TARGET
# for EXECUTIONS inputs (default 1000000) from its seed corpus (the bundled scenarios and
# campaigns, fuzz/seeds/) with a dictionary of every scenario key and word robosmc knows. An
# input taking over 5 s is a hang: instrumented, loading the bundled 16-controller Panda
# scenario (scenarios/compare/panda.yaml: 32 MuJoCo parses) takes 1.9 s, about 0.3 s without
# ASan and coverage. New inputs collect in build/fuzz/corpus/TARGET; a crash, a
# hang or a sanitizer report stops the run, is saved as build/fuzz/crashes/TARGET-*, and the
# script exits 1 (make it a regression test beside the code it broke: docs/testing.md).
# Prints "fuzz TARGET: N executions (R/s), 0 crashes, 0 hangs" for each target; runs two targets
# at a time. ROBOSMC_FUZZ_SECONDS=S also stops each target after S seconds.
# ROBOSMC_FUZZ_TIMEOUT=S (default 5) sets the hang limit: it is wall time, so a run that shares
# the machine with a build needs more; each input of 1 s or more that is the slowest yet is saved
# as build/fuzz/crashes/TARGET-slow-unit-* to be timed again on an idle machine (libFuzzer counts
# whole seconds: -report_slow_units=0 saves those over 0, i.e. of 1 s or more).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
robosmc_install_packages

all_targets=(campaign scenario set_override csv replay)  # the slowest first: they run two at a time
target=${1:?usage: scripts/fuzz.sh TARGET|all [EXECUTIONS]}
executions=${2:-1000000}
if [ "$target" = all ]; then targets=("${all_targets[@]}"); else targets=("$target"); fi
for t in "${targets[@]}"; do
  [[ " ${all_targets[*]} " == *" $t "* ]] || { echo "fuzz.sh: no target '$t' (one of ${all_targets[*]}, all)" >&2; exit 2; }
done
build=${ROBOSMC_FUZZ_BUILD:-build/fuzz}
# the robosmc whose `list` makes the dictionary (any build of the same sources)
robosmc=${ROBOSMC_FUZZ_ROBOSMC:-$build/app/robosmc}

if [ -z "${ROBOSMC_FUZZ_NO_BUILD:-}" ]; then
  mkdir -p "$build"
  cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DROBOSMC_FUZZ=ON \
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1" -DROBOSMC_BUILD_TESTS=OFF \
    -DROBOSMC_BUILD_BENCHMARKS=OFF > "$build/configure.log"
  cmake --build "$build" -j"$(nproc)" --target robosmc_cli robosmc_fuzz_targets
fi

# the dictionary: every key of the bundled files, every type, every key of each type and the
# words of its enumerations, as `robosmc list` shows them
dictionary=$build/scenario.dict
{
  grep -rhoE '^[[:space:]-]*[a-z_][a-z0-9_]*:' scenarios | tr -d ' :-'
  "$robosmc" list | awk '/^  [a-z_0-9]+ /{print $1}'
  for type in $("$robosmc" list | awk '/^(controllers|plants):$/{on=1; next} /^[a-z]/{on=0} on && /^  [a-z_0-9]+ /{print $1}'); do
    "$robosmc" list "$type" | awk '/^  [a-z_0-9]+ /{print $1}'
    "$robosmc" list "$type" | { grep -oE 'one of [a-zA-Z_0-9, ]+' || true; } |
      sed 's/one of //' | tr ', ' '\n\n'
  done
} | grep -E '^[A-Za-z_][A-Za-z0-9_]*$' | sort -u | sed 's/.*/"&"/' > "$dictionary"

# The seeds: the bundled files, but not the three MuJoCo scenarios that take 0.6 to 1.9 s each to
# load instrumented (wang2020/panda_7dof, panda_identification, compare/panda: 7 to 16 controllers,
# each parsing the Panda model) nor the campaigns on them; basics/panda_computed_torque_via_points
# keeps the MuJoCo plant in and the other compare scenarios every controller type.
seeds_of() {
  local t=$1 dir=$build/seeds/$1
  rm -rf "$dir"
  mkdir -p "$dir"
  case $t in
    scenario)
      find scenarios -name '*.yaml' -not -path 'scenarios/campaigns/*' \
        -not -path scenarios/wang2020/panda_7dof.yaml -not -path scenarios/wang2020/panda_identification.yaml \
        -not -path scenarios/compare/panda.yaml | while read -r f; do cp "$f" "$dir/$(echo "$f" | tr / _)"; done ;;
    campaign)
      grep -L -E '^scenario: .*(panda_7dof|compare/panda)\.yaml' scenarios/campaigns/*.yaml |
        while read -r f; do cp "$f" "$dir"; done ;;
    *) cp fuzz/seeds/"$t"/* "$dir" ;;
  esac
  echo "$dir"
}

fuzz_one() {  # fuzz_one TARGET: runs it, prints one line, returns 1 on a finding
  local t=$1 corpus=$build/corpus/$1 log=$build/fuzz-$1.log seeds
  seeds=$(seeds_of "$t")
  mkdir -p "$corpus" "$build/crashes"
  if ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     "$build/fuzz/${t}_fuzz" -runs="$executions" -max_total_time="${ROBOSMC_FUZZ_SECONDS:-0}" \
       -timeout="${ROBOSMC_FUZZ_TIMEOUT:-5}" -report_slow_units=0 -rss_limit_mb=2048 \
       -dict="$dictionary" -artifact_prefix="$build/crashes/$t-" -print_final_stats=1 \
       "$corpus" "$seeds" > "$log" 2>&1; then
    local runs rate slowest
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
    slowest=$(sed -n 's/^stat::slowest_unit_time_sec: *//p' "$log")
    echo "fuzz $t: ${runs:-?} executions (${rate:-?}/s), 0 crashes, 0 hangs, slowest input ${slowest:-?} s in whole seconds (log: $log)"
  else
    echo "fuzz $t: FAILED, see $log and $build/crashes/$t-*" >&2
    grep -E "ERROR|SUMMARY|what\(\)|Test unit written" "$log" | head -20 >&2 || true
    return 1
  fi
}

# two targets at a time (one per core on the 2-core machine; ROBOSMC_FUZZ_JOBS to change)
status=0
running=0
for t in "${targets[@]}"; do
  if [ "$running" -ge "${ROBOSMC_FUZZ_JOBS:-2}" ]; then
    wait -n || status=1
    running=$((running - 1))
  fi
  fuzz_one "$t" &
  running=$((running + 1))
done
while [ "$running" -gt 0 ]; do
  wait -n || status=1
  running=$((running - 1))
done
exit $status
