#!/usr/bin/env bash
# Installs, idempotently, every Debian package shockfrac needs (design.md section 4).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev libspdlog-dev
  libgmsh-dev libhdf5-dev
  libopenmpi-dev openmpi-bin  # distributed runs (src/par, mpirun in the tests)
  libmetis-dev  # the solid's element partition (src/solid/partition.cpp)
  python3 python3-numpy python3-matplotlib python3-yaml python3-pandas python3-pytest python3-vtk9
  chromium  # the report test loads report.html in headless Chromium (skipped without it)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
