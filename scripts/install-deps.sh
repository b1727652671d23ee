#!/usr/bin/env bash
# Installs every Debian 12 package ssmc needs to build, test, run sweeps and draw figures.
# Idempotent: packages already present are left alone; apt-get update runs only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git clang-format
  libeigen3-dev
  libnlopt-cxx-dev
  coinor-libipopt-dev libmumps-dev
  libboost-dev libboost-math-dev libboost-mpi-dev libboost-serialization-dev
  libopenmpi-dev openmpi-bin
  catch2
  libtorch-dev libopenblas0-openmp libblas-dev
  libpagmo-dev
  libbenchmark-dev
  libsqlite3-dev sqlite3
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev libspdlog-dev
  python3 python3-matplotlib python3-pandas python3-numpy jupyter-nbconvert python3-ipykernel python3-nbformat
  pybind11-dev python3-pybind11 python3-scipy python3-torch
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# Debian's LibTorch calls whichever libblas.so.3 the alternatives system selects; the reference BLAS
# makes a SAC update ~15x slower than OpenBLAS-OpenMP (docs/drl.md). Select it explicitly, only when
# it is not already selected (tests/drl/test_threads.cpp fails on any other BLAS).
select_openblas() {
  local arch=x86_64-linux-gnu name target
  for name in libblas.so.3 liblapack.so.3; do
    target=/usr/lib/$arch/openblas-openmp/$name
    [ -e "$target" ] || continue
    if [ "$(readlink -f /etc/alternatives/$name-$arch)" != "$(readlink -f "$target")" ] ||
       update-alternatives --query "$name-$arch" | grep -q '^Status: auto'; then
      $SUDO update-alternatives --set "$name-$arch" "$target"
    fi
  done
}

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  select_openblas
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
select_openblas
