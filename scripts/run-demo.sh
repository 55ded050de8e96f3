#!/usr/bin/env bash
# The main job: a fragmenting steel rod (examples/tensile_rod) on 2 MPI ranks,
# then the figures (density, fragments, strain, cumulative fragment-mass
# distribution with the Grady-Kipp size) and the fragment table.
# Options are passed to LAMMPS as variables, e.g. NX=200 V0=100 bash scripts/run-demo.sh
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/setup.sh"
# progress lines (step, simulated time, wall time, time left) from the log every
# PROGRESS_EVERY seconds: LAMMPS itself prints nothing with -screen none
PROGRESS=("$VENV/bin/python" -m sphfailure.progress --every "${PROGRESS_EVERY:-30}")
NX="${NX:-100}"
V0="${V0:-10.0}"
NP="${NP:-2}"
OUT="$ROOT/out/tensile_rod"
mkdir -p "$OUT"
cd "$ROOT/examples/tensile_rod"
echo "demo: tensile rod ${NX}x$((NX / 4)) nodes, v0 = ${V0} m/s, to 500 us on ${NP} MPI ranks"
"${PROGRESS[@]}" --log "$OUT/log.lammps" -- \
  "$VENV/bin/mpirun" -np "$NP" "$VENV/bin/lmp" -in in.tensile_rod -var nx "$NX" -var v0 "$V0" \
  -var out "$OUT/rod" -log "$OUT/log.lammps" -screen none
grep -E "^TENSILE_ROD" "$OUT/log.lammps" || true
"$VENV/bin/python" analyze.py "$OUT/rod" --v0 "$V0" --figures "$OUT"
echo "demo: outputs in $OUT:"
ls -1 "$OUT" | sed 's/^/  /'
