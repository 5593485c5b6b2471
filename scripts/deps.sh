# Sourced by run.sh and test.sh: installs the Debian packages robosmc needs when any is missing.
# One line each on why is in the README's dependency list.
ROBOSMC_PACKAGES=(
  g++ cmake make ninja-build pkgconf git
  libeigen3-dev        # linear algebra
  libmujoco-dev        # MJCF/URDF models and physics
  libqhull-dev         # named by libmujoco-dev's CMake config (its headers must exist)
  libyaml-cpp-dev      # scenario files
  libcli11-dev         # command line
  nlohmann-json3-dev   # summary.json
  libssl-dev           # SHA-256 of scenario files in the manifest
  libsqlite3-dev       # campaign records (robosmc campaign)
  libzstd-dev          # the time series, written as .csv.zst
  libnlopt-cxx-dev     # robosmc tune: NLopt's derivative-free optimizers (CRS2, BOBYQA)
  libopenmpi-dev openmpi-bin  # campaigns across machines: mpirun robosmc campaign (ROBOSMC_MPI)
  libgtest-dev         # tests
  clang-14 libclang-rt-14-dev  # the sanitizer passes and the libFuzzer targets (scripts/test.sh, fuzz.sh)
  lld-14               # their linker: an instrumented test links in 0.7 s, not 2.3 s
  libbenchmark-dev     # benchmarks
  libboost-dev         # bench/odeint_bench: Boost.Odeint's Dormand–Prince beside ours (headers)
  gnuplot-nox          # figures (robosmc plot, robosmc report)
  chromium             # the report's browser test (headless)
  valgrind             # robosmc bench --instructions (callgrind and its client-request header)
  pybind11-dev         # the Python package's bindings (ROBOSMC_PYTHON, python/)
  python3-dev          # Python.h and the interpreter's CMake config, for the extension module
  python3-numpy        # the package's arrays (time series, matrices, inputs)
  python3-pytest       # the Python test suite (tests/python/, ctest -L python)
  python3-matplotlib   # examples/python/galicki_plot.py (Agg backend, a PNG)
)

robosmc_missing_packages() {
  local missing=()
  for p in "${ROBOSMC_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  echo "${missing[@]}"
}

robosmc_install_packages() {
  local missing
  missing=$(robosmc_missing_packages)
  [ -z "$missing" ] && return 0
  echo "robosmc: installing Debian packages: $missing"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -q
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends $missing
}
