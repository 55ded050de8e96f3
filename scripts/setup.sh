#!/usr/bin/env bash
# Set up everything SPH-FAILURE needs on a fresh Debian 12 machine, idempotently:
# Debian build dependencies, a virtualenv in .venv with the LAMMPS wheel, and the
# plugin package itself (pip install .).  Sourced by run-demo.sh and run-tests.sh.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="${SPHFAILURE_VENV:-$ROOT/.venv}"
LAMMPS_WHEEL='lammps[mpi]==2025.7.22.4.0'

need_apt=()
command -v cmake >/dev/null || need_apt+=(cmake)
command -v ninja >/dev/null || need_apt+=(ninja-build)
command -v g++ >/dev/null || need_apt+=(g++)
[ -f /usr/include/eigen3/Eigen/Dense ] || need_apt+=(libeigen3-dev)
[ -f /usr/include/gtest/gtest.h ] || need_apt+=(libgtest-dev)
python3 -c 'import venv, ensurepip' 2>/dev/null || need_apt+=(python3-venv)
if [ ${#need_apt[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${need_apt[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${need_apt[@]}" >/dev/null
fi

if [ ! -x "$VENV/bin/python" ]; then
  echo "setup: creating virtualenv $VENV"
  python3 -m venv "$VENV"
fi
PY="$VENV/bin/python"
# mpi4py: a Session on several MPI ranks (runs with the wheel's MPICH)
# pyh5md: an H5MD reader independent of the package's writer, for the tests
DEPS=("$LAMMPS_WHEEL" numpy scipy matplotlib pytest MDAnalysis h5py "mpi4py==4.1.2"
      "scikit-build-core>=0.8" pyh5md)
stamp="$VENV/.sphfailure-deps"
# the stamp holds the list installed: a venv made with an older list gets the new packages
if [ "$(cat "$stamp" 2>/dev/null)" != "${DEPS[*]}" ]; then
  echo "setup: installing the LAMMPS wheel and Python dependencies"
  "$PY" -m pip install -q --upgrade pip
  "$PY" -m pip install -q "${DEPS[@]}"
  echo "${DEPS[*]}" > "$stamp"
fi
echo "setup: building and installing the sphfailure plugin package"
"$PY" -m pip install -q --no-build-isolation --no-deps "$ROOT"
export PATH="$VENV/bin:$PATH"
export OMP_NUM_THREADS=1
