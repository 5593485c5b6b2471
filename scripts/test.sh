#!/usr/bin/env bash
# Installs missing packages, builds with tests (and benchmarks, so they keep compiling), runs ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
robosmc_install_packages

build=build/test
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DROBOSMC_BUILD_TESTS=ON \
  -DROBOSMC_BUILD_BENCHMARKS=ON -DROBOSMC_MPI=ON
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
