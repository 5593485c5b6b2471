#!/usr/bin/env bash
# Installs missing packages, then three passes, each in its own build folder (Ninja):
#   1. build/test: GCC Release, every test and benchmark (so they keep compiling), the whole ctest;
#   2. build/asan: Clang, AddressSanitizer + UndefinedBehaviorSanitizer + libFuzzer's coverage
#      (ROBOSMC_FUZZ): the library's tests (ctest -L library; any report fails the test), then
#      each fuzz target of fuzz/ for 10^4 inputs (scripts/fuzz.sh; a crash fails the pass);
#   3. build/tsan: Clang, the library's threaded test under ThreadSanitizer (ctest -L library-threads).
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
    -DROBOSMC_BUILD_BENCHMARKS=ON -DROBOSMC_MPI=ON
  cmake --build "$build" -j"$jobs"
  ctest --test-dir "$build" --output-on-failure -j"$jobs"
}

# Clang for the sanitizer passes: it compiles an instrumented file in half GCC's time. -O1 -g1:
# reports with file and line at a fraction of a debug build's cost; asserts on (no NDEBUG),
# Eigen's bounds checks included
sanitizer_flags=(-G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Release
                 "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1" -DROBOSMC_BUILD_TESTS=ON
                 -DROBOSMC_BUILD_BENCHMARKS=OFF)

# The app is built (the fuzz targets read its inputs) but only the library's tests: the app's
# under ASan would take about 5 more minutes, over the 20-minute budget of this script
asan_pass() {
  local build=build/asan
  fresh_unless "$build" '(/usr/bin/)?clang\+\+-14'
  cmake -S . -B "$build" "${sanitizer_flags[@]}" -DROBOSMC_FUZZ=ON
  # the dictionary's `robosmc list` from the release pass's robosmc when there is one
  local robosmc=build/test/app/robosmc targets=(robosmc_library_tests robosmc_fuzz_targets)
  [ -x "$robosmc" ] || { robosmc=$build/app/robosmc; targets+=(robosmc_cli); }
  cmake --build "$build" -j"$jobs" --target "${targets[@]}"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$build" --output-on-failure -j"$jobs" -L library
  ROBOSMC_FUZZ_BUILD=$build ROBOSMC_FUZZ_NO_BUILD=1 ROBOSMC_FUZZ_ROBOSMC=$robosmc \
    scripts/fuzz.sh all "${ROBOSMC_FUZZ_EXECUTIONS:-10000}"
}

# The library's threaded test only: the app's (campaign workers, parallel runs) would need the app
# built under TSan too, about 5 more minutes, over the 20-minute budget of this script
tsan_pass() {
  local build=build/tsan
  fresh_unless "$build" '(/usr/bin/)?clang\+\+-14'
  cmake -S . -B "$build" "${sanitizer_flags[@]}" -DROBOSMC_TSAN=ON -DROBOSMC_BUILD_APP=OFF
  cmake --build "$build" -j"$jobs" --target thread_safety_test
  TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
    ctest --test-dir "$build" --output-on-failure -j"$jobs" -L library-threads
}

for pass in $passes; do
  timed "$pass" "${pass}_pass"
done
echo "robosmc: test passes: ${timings[*]}"
