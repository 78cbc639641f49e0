#!/usr/bin/env bash
# Installs meshfree's build and test dependencies from Debian 12's archive (run as root).
# Everything the project links against comes from here: no downloads from anywhere else.
# petsc-dev brings PETSc 3.18 with MUMPS, SuperLU_dist, hypre and OpenMPI (core/parallel,
# core/solvers); python3-vtk9 gives the tests VTK's own readers; clang-format checks the code style (scripts/check_format.sh, a test).
# pybind11-dev and python3-dev build the Python module (python/); python3-scipy and python3-pytest
# run its tests (tests/python). procps gives the distributed tests pgrep (a process's children).
# libopenblas0-openmp replaces the reference BLAS those libraries are linked against (Debian's
# alternatives pick it up): MUMPS's dense frontal kernels are BLAS, and the cavity's 129^2
# Newton factorisation took 13.2 s on the reference BLAS, 4.4 s on OpenBLAS (2 threads).
set -euo pipefail
packages=(
  build-essential cmake
  libeigen3-dev libnanoflann-dev libcgal-dev libtoml11-dev libvtk9-dev
  catch2 libcli11-dev nlohmann-json3-dev
  petsc-dev libopenmpi-dev openmpi-bin pkg-config libopenblas0-openmp liblapack-dev
  python3-numpy python3-matplotlib python3-vtk9
  pybind11-dev python3-dev python3-scipy python3-pytest
  clang-format procps
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: installed ${missing[*]}"
