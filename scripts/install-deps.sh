#!/usr/bin/env bash
# Installs every build, test and bench dependency of dynreg from Debian 12's packages.
# Used by README's set-up command and by .ci/run, so the two cannot drift apart.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libginac-dev libcln-dev          # symbolic derivation (generator only)
  libeigen3-dev libfmt-dev         # runtime linear algebra, formatting
  libyaml-cpp-dev                  # robot description files
  libtinyxml2-dev                  # URDF robot files (with line numbers for messages)
  nettle-dev                       # SHA-256 of the robot file in generated headers
  libkdl-parser-dev                # tests: KDL chains built from the URDF robots (oracle)
  catch2                           # tests (v2.13)
  libbenchmark-dev                 # bench/
  liborocos-kdl-dev                # external oracle in tests and bench
  gnuplot-nox                      # figures of the case study and of dynreg identify
  libnlopt-cxx-dev                 # excitation design (dynreg excite)
  valgrind                         # bench/callgrind.sh instruction counts
  clang libclang-rt-14-dev llvm-14 # the fuzz targets (libFuzzer) and the sanitized smoke of .ci/run
                                   # (llvm-14: llvm-symbolizer, for the reports' stack traces)
  pybind11-dev python3-dev         # the Python package (python/)
  python3-numpy python3-pytest     # its arrays and its tests (tests/python/)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
