#!/usr/bin/env bash
# Installs every Debian package stride builds, tests and benchmarks with. Idempotent.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git clang-format
  libeigen3-dev libtbb-dev libsuitesparse-dev  # SuiteSparse: AMD orders linalg's factorization
  coinor-libipopt-dev libnlopt-cxx-dev libceres-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libtinyxml2-dev  # tinyxml2: MJCF models
  python3 python3-matplotlib  # the pictures of `stride solve`
  pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest python3-joblib  # import stride
  libopenblas0-serial  # BLAS for MUMPS: serial (deterministic), faster than the ATLAS Ceres pulls in
  libadolc-dev libboost-system-dev  # ADOL-C: the AD competitor in bench/ (its .pc needs boost)
  clang libclang-rt-14-dev  # libFuzzer and the sanitizer runtimes for the fuzzers (fuzz/)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${packages[@]}"
