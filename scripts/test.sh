#!/usr/bin/env bash
# Installs missing packages, then three passes, each in its own build folder (Ninja):
#   1. build/test: GCC Release, every test and benchmark (so they keep compiling) and the Python
#      package (ROBOSMC_PYTHON), the whole ctest (its pytest suite: label python);
#   2. build/asan: Clang, AddressSanitizer + UndefinedBehaviorSanitizer + libFuzzer's coverage
#      (ROBOSMC_FUZZ): the core tests (the library's and the app's on the scenario, registry,
#      output and campaign rooms; any report fails the test), then each fuzz target of fuzz/ for
#      10^4 inputs (scripts/fuzz.sh; a crash fails the pass);
#   3. build/tsan: Clang, the threaded tests (the library's, parallel runs, campaigns, tune, the
#      realtime loop's mailbox and threads, live gain changes) under ThreadSanitizer (ctest -L threads).
# Each pass prints how long it took. ROBOSMC_TEST_PASSES="release" (or "release asan", …) runs
# fewer; ROBOSMC_FUZZ_EXECUTIONS sets the fuzz inputs per target (default 10000).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
robosmc_install_packages

jobs=$(nproc)
passes=${ROBOSMC_TEST_PASSES:-release asan tsan}
timings=()

timed() {  # timed NAME COMMAND...: runs, then records NAME's wall time
  local name=$1 start=$SECONDS
  shift
  "$@"
  timings+=("$name $((SECONDS - start)) s")
}

# A folder an earlier version of this script configured with another generator or compiler
# (make, GCC for the sanitizer passes) is started afresh: CMake refuses to switch in place.
fresh_unless() {  # fresh_unless DIR COMPILER_PATH_REGEX
  local cache=$1/CMakeCache.txt
  [ -f "$cache" ] || return 0
  if ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$cache" ||
     ! grep -qE "^CMAKE_CXX_COMPILER:[A-Z]+=$2\$" "$cache"; then
    echo "robosmc: $1 was configured differently; building it afresh"
    rm -rf "$1"
  fi
}

release_pass() {
  local build=build/test
  fresh_unless "$build" '(/usr/bin/)?(c\+\+|g\+\+)'
  cmake -G Ninja -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DROBOSMC_BUILD_TESTS=ON \
    -DROBOSMC_BUILD_BENCHMARKS=ON -DROBOSMC_MPI=ON -DROBOSMC_PYTHON=ON
  cmake --build "$build" -j"$jobs"
  ctest --test-dir "$build" --output-on-failure -j"$jobs"
}

# Clang for the sanitizer passes: it compiles an instrumented file in half GCC's time, and lld
# links it in a third of ld's. -O1 -g1: reports with file and line at a fraction of a debug
# build's cost; asserts on (no NDEBUG), Eigen's bounds checks included
sanitizer_flags=(-G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Release
                 "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1"
                 -DCMAKE_EXE_LINKER_FLAGS=--ld-path=/usr/bin/ld.lld-14
                 -DROBOSMC_BUILD_TESTS=ON -DROBOSMC_BUILD_BENCHMARKS=OFF)

# The sanitizer passes build the core tests only (tests/CMakeLists.txt: robosmc_core_tests): the
# rest of the app (reports, reproductions, the command line) under a sanitizer would take about 5
# more minutes, over the 20-minute budget of this script. Campaigns.KilledTwice… is left out there:
# it runs the robosmc executable, which they do not build (the release pass runs it).
not_built_here='^Campaigns\.KilledTwiceAndResumedEqualsUninterrupted$'
# and the four longest numerical tests (a million steps, full-memory sums: 60 s under ASan),
# whose code the shorter tests of the same suites run under ASan too
long_numerics='^(SoeOperator\.(WithinItsToleranceOfFullMemoryGlOverAMillionSteps|CostPerUpdateIsIndependentOfHistory)|GrunwaldLetnikov\.PaperWindowVersusFullMemoryOnPowerLaws|SoeReference\.RecursionsEqualFullMemoryGl)$'

asan_pass() {
  local build=build/asan
  fresh_unless "$build" '(/usr/bin/)?clang\+\+-14'
  cmake -S . -B "$build" "${sanitizer_flags[@]}" -DROBOSMC_FUZZ=ON
  # the dictionary's `robosmc list` from the release pass's robosmc when there is one
  local robosmc=build/test/app/robosmc targets=(robosmc_core_tests robosmc_fuzz_targets)
  [ -x "$robosmc" ] || { robosmc=$build/app/robosmc; targets+=(robosmc_cli); }
  cmake --build "$build" -j"$jobs" --target "${targets[@]}"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$build" --output-on-failure -j"$jobs" -L 'library|app' \
    -E "$not_built_here|$long_numerics"
  ROBOSMC_FUZZ_BUILD=$build ROBOSMC_FUZZ_NO_BUILD=1 ROBOSMC_FUZZ_ROBOSMC=$robosmc \
    scripts/fuzz.sh all "${ROBOSMC_FUZZ_EXECUTIONS:-10000}"
}

# Without the unity build: the one build that checks each file of the library and of the rooms it
# builds includes what it uses (in a batch, a header an earlier file included is seen by the rest)
tsan_pass() {
  local build=build/tsan
  fresh_unless "$build" '(/usr/bin/)?clang\+\+-14'
  cmake -S . -B "$build" "${sanitizer_flags[@]}" -DROBOSMC_TSAN=ON -DROBOSMC_UNITY_BUILD=OFF
  cmake --build "$build" -j"$jobs" --target thread_safety_test parallel_runs_test run_campaign_test \
    tune_threads_test triple_buffer_test realtime_loop_test live_gains_threads_test
  TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
    ctest --test-dir "$build" --output-on-failure -j"$jobs" -L threads -E "$not_built_here"
}

for pass in $passes; do
  timed "$pass" "${pass}_pass"
done
echo "robosmc: test passes: ${timings[*]}"
