#!/usr/bin/env bash
# Run every SPH-FAILURE test: the GoogleTest unit tests of the physics models
# (ctest), the Open MPI build of the plugin (compile only) and the LAMMPS-level
# tests (pytest, 1 and 2 MPI ranks).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/setup.sh"
BUILD="$ROOT/build/unittest"
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DSPHFAILURE_BUILD_TESTS=ON \
  -DPython3_EXECUTABLE="$VENV/bin/python" >/dev/null
cmake --build "$BUILD" --target test_sphmodels
(cd "$BUILD" && ctest --output-on-failure)
# the plugin compiled a second time with Debian's Open MPI against the wheel's
# headers (compile only; test_mpi_check.py checks that the wheel's MPICH LAMMPS
# refuses it).  SPHFAILURE_SKIP_OPENMPI=1 skips it (no libopenmpi-dev wanted).
if [ "${SPHFAILURE_SKIP_OPENMPI:-0}" != 1 ]; then
  bash "$ROOT/scripts/check-openmpi-build.sh"
  export SPHFAILURE_OPENMPI_PLUGIN="$ROOT/build/openmpi/sphfailureplugin.so"
fi
cd "$ROOT"
"$VENV/bin/python" -m pytest -q unittest/python "$@"
