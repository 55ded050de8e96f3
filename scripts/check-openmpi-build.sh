#!/usr/bin/env bash
# Compile the plugin a second time with Debian's Open MPI compiler wrapper
# (mpicxx.openmpi, package libopenmpi-dev) against the LAMMPS wheel's headers,
# into build/openmpi.  Clusters mostly run Open MPI; this keeps that build
# compilable.  Compile only: the wheel's LAMMPS uses MPICH and cannot run it
# (the plugin refuses to load there, which unittest/python/test_mpi_check.py
# checks with this build when SPHFAILURE_OPENMPI_PLUGIN names it).
# Needs the virtualenv of setup.sh (the wheel's headers); run-tests.sh calls it.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="${SPHFAILURE_VENV:-$ROOT/.venv}"
BUILD="$ROOT/build/openmpi"

if ! command -v mpicxx.openmpi >/dev/null; then
  echo "openmpi build: installing Debian package libopenmpi-dev"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  # env: sudo would drop DEBIAN_FRONTEND from the environment
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    libopenmpi-dev >/dev/null
fi
MPICXX="$(command -v mpicxx.openmpi)"
INC="$("$VENV/bin/python" -c "import lammps, os; \
  print(os.path.join(os.path.dirname(lammps.__file__), 'include', 'lammps'))")"

echo "openmpi build: $("$MPICXX" --showme:version 2>&1 | head -1), headers $INC"
# a cache from another compiler would be kept by CMake: start clean when it differs
if [ -f "$BUILD/CMakeCache.txt" ] && ! grep -q "CMAKE_CXX_COMPILER:.*=$MPICXX\$" "$BUILD/CMakeCache.txt"; then
  rm -rf "$BUILD"
fi
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER="$MPICXX" \
  -DLAMMPS_HEADER_DIR="$INC" -DSPHFAILURE_BUILD_TESTS=OFF \
  -DPython3_EXECUTABLE="$VENV/bin/python" >/dev/null
cmake --build "$BUILD" --target sphfailureplugin
# it must be an Open MPI build: linked to Open MPI's libmpi (libmpi.so.40; MPICH's
# is libmpi.so.12)
# (ldd's output in a variable: with pipefail, grep -q closing the pipe early
# would fail the pipeline)
libs="$(ldd "$BUILD/sphfailureplugin.so")"
grep -q 'libmpi\.so\.40' <<<"$libs" ||
  { echo "openmpi build: $BUILD/sphfailureplugin.so is not linked to Open MPI" >&2; exit 1; }
echo "openmpi build: OK, $BUILD/sphfailureplugin.so"
