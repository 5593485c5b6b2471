#!/usr/bin/env bash
# scripts/fuzz.sh TARGET [EXECUTIONS]   (TARGET: scenario, set_override, csv, campaign, or all)
# Builds the libFuzzer targets (build/fuzz: Clang, ASan + UBSan, ROBOSMC_FUZZ) and fuzzes TARGET
# for EXECUTIONS inputs (default 1000000) from its seed corpus (the bundled scenarios and
# campaigns, fuzz/seeds/) with a dictionary of every scenario key and word robosmc knows. An
# input taking over 5 s is a hang: instrumented, loading the bundled 16-controller Panda
# scenario (scenarios/compare/panda.yaml: 32 MuJoCo parses) takes 1.9 s, about 0.3 s without
# ASan and coverage. New inputs collect in build/fuzz/corpus/TARGET; a crash, a
# hang or a sanitizer report stops the run, is saved as build/fuzz/crashes/TARGET-*, and the
# script exits 1 (turn it into a regression test: tests/app/scenario/fuzz_regression_test.cpp).
# Prints "fuzz TARGET: N executions, 0 crashes" for each target.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
robosmc_install_packages

all_targets=(scenario set_override csv campaign)
target=${1:?usage: scripts/fuzz.sh TARGET|all [EXECUTIONS]}
executions=${2:-1000000}
if [ "$target" = all ]; then targets=("${all_targets[@]}"); else targets=("$target"); fi
for t in "${targets[@]}"; do
  [[ " ${all_targets[*]} " == *" $t "* ]] || { echo "fuzz.sh: no target '$t' (one of ${all_targets[*]}, all)" >&2; exit 2; }
done
build=${ROBOSMC_FUZZ_BUILD:-build/fuzz}

if [ -z "${ROBOSMC_FUZZ_NO_BUILD:-}" ]; then
  cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DROBOSMC_FUZZ=ON \
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1" -DROBOSMC_BUILD_TESTS=OFF \
    -DROBOSMC_BUILD_BENCHMARKS=OFF > "$build.configure.log"
  cmake --build "$build" -j"$(nproc)" --target robosmc_cli "${all_targets[@]/%/_fuzz}"
fi

# the dictionary: every key of the bundled files, every type, every key of each type and the
# words of its enumerations, as `robosmc list` shows them
dictionary=$build/scenario.dict
{
  grep -rhoE '^[[:space:]-]*[a-z_][a-z0-9_]*:' scenarios | tr -d ' :-'
  "$build/app/robosmc" list | awk '/^  [a-z_0-9]+ /{print $1}'
  for type in $("$build/app/robosmc" list | awk '/^(controllers|plants):$/{on=1; next} /^[a-z]/{on=0} on && /^  [a-z_0-9]+ /{print $1}'); do
    "$build/app/robosmc" list "$type" | awk '/^  [a-z_0-9]+ /{print $1}'
    "$build/app/robosmc" list "$type" | { grep -oE 'one of [a-zA-Z_0-9, ]+' || true; } |
      sed 's/one of //' | tr ', ' '\n\n'
  done
} | grep -E '^[A-Za-z_][A-Za-z0-9_]*$' | sort -u | sed 's/.*/"&"/' > "$dictionary"

status=0
for t in "${targets[@]}"; do
  case $t in
    scenario) seeds=(scenarios/basics scenarios/compare scenarios/wang2020 scenarios/galicki2015 scenarios/ferrara2015) ;;
    campaign) seeds=(scenarios/campaigns) ;;
    *) seeds=("fuzz/seeds/$t") ;;
  esac
  corpus=$build/corpus/$t
  mkdir -p "$corpus" "$build/crashes"
  log=$build/fuzz-$t.log
  if ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     "$build/fuzz/${t}_fuzz" -runs="$executions" -timeout=5 -rss_limit_mb=2048 \
       -dict="$dictionary" -artifact_prefix="$build/crashes/$t-" -print_final_stats=1 \
       "$corpus" "${seeds[@]}" > "$log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "fuzz $t: ${runs:-?} executions, 0 crashes (log: $log)"
  else
    status=1
    echo "fuzz $t: FAILED, see $log and $build/crashes/$t-*" >&2
    grep -E "ERROR|SUMMARY|==[0-9]+==|Test unit written" "$log" | head -20 >&2 || true
  fi
done
exit $status
