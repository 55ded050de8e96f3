#!/usr/bin/env bash
# Taylor-rod resolution study: tantalum with Johnson-Cook strength (no thermal
# softening, as MACHDYN evaluates it) against the harmonic wall, at 10, 15 and
# 20 particles across the rod, with pair sph/solid (formulation crk and
# standard) and the peer pair smd/tlsph, to 150 us; then the table in
# examples/taylor_rod/results/validation.md (does the gap close, which code moves).
#
#   bash examples/taylor_rod/run_validation.sh
#   NDS="10 15" CODES="crk tlsph" NP=2 bash examples/taylor_rod/run_validation.sh
#
# CODES: any of crk, standard, tlsph. Runs whose final line is in their log
# are kept. nd = 20 costs about 16x nd = 10 (8x the particles, 2x the steps).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$ROOT/scripts/setup.sh"
# progress lines (step, simulated time, wall time, time left) from the log every
# PROGRESS_EVERY seconds: LAMMPS itself prints nothing with -screen none
PROGRESS=("$VENV/bin/python" -m sphfailure.progress --every "${PROGRESS_EVERY:-30}")
NDS="${NDS:-10 15 20}"
CODES="${CODES:-crk standard tlsph}"
NP="${NP:-2}"
OUT="${OUT:-$ROOT/out/taylor_rod_validation}"
mkdir -p "$OUT"
cd "$OUT"
for f in tantalum_jc.sphmat in.taylor_rod in.taylor_tlsph; do cp "$ROOT/examples/taylor_rod/$f" .; done
for nd in $NDS; do
  for code in $CODES; do
    name="taylor_${code}_nd${nd}"
    if grep -q "final (t =" "$name.log" 2>/dev/null; then
      echo "validation: $name done before, kept"
      continue
    fi
    echo "validation: $name on $NP ranks ($(date +%H:%M:%S))"
    start=$(date +%s)
    if [ "$code" = tlsph ]; then
      "${PROGRESS[@]}" --log "$name.log" -- \
        "$VENV/bin/mpirun" -np "$NP" "$VENV/bin/lmp" -in in.taylor_tlsph -var nd "$nd" \
        -var wall harmonic -var tag "_$name" -log "$name.log" -screen none
    else
      "${PROGRESS[@]}" --log "$name.log" -- \
        "$VENV/bin/mpirun" -np "$NP" "$VENV/bin/lmp" -in in.taylor_rod -var nd "$nd" \
        -var matfile tantalum_jc.sphmat -var mat tantalum_jc_nothermal -var wall harmonic \
        -var formulation "$code" -var tag "_$name" -log "$name.log" -screen none
    fi
    echo "$(( $(date +%s) - start )) $NP" > "$name.wall_s"
  done
done
"$VENV/bin/python" "$ROOT/examples/taylor_rod/validate.py" "$OUT" \
  --results "$ROOT/examples/taylor_rod/results"
