#!/usr/bin/env bash
# Convergence study of the oscillating plate: formulation crk and standard at
# 6, 10, 14 and 20 particles across the plate, to 2 periods (5 at 10 across, the
# check that the plate stays stable that long), then the table and the plot in
# examples/cantilever_plate/results/.
#
#   bash examples/cantilever_plate/run_validation.sh
#   NS="6 10" FORMS=crk PERIODS=2 NP=2 bash examples/cantilever_plate/run_validation.sh
#
# NS: resolutions, FORMS: formulations separated by ";" (a formulation may carry
# pair options after a colon, e.g. "standard:tensile 0.3 4"), PERIODS: periods
# (default 5 at n = 10, 2 otherwise), NP: MPI ranks per run. Runs whose log says
# they finished are kept. The measured wall times are in results/validation.md.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$ROOT/scripts/setup.sh"
# progress lines (step, simulated time, wall time, time left) from the log every
# PROGRESS_EVERY seconds: LAMMPS itself prints nothing with -screen none
PROGRESS=("$VENV/bin/python" -m sphfailure.progress --every "${PROGRESS_EVERY:-30}")
NS="${NS:-6 10 14 20}"
FORMS="${FORMS:-crk;standard;standard:tensile 0.3 4}"
NP="${NP:-2}"
OUT="${OUT:-$ROOT/out/cantilever_plate_validation}"
mkdir -p "$OUT"
cd "$ROOT/examples/cantilever_plate"
IFS=';' read -r -a forms <<< "$FORMS"
for form in "${forms[@]}"; do
  formulation="${form%%:*}"
  options=""
  [[ "$form" == *:* ]] && options="${form#*:}"
  tag="$formulation"
  [ -n "$options" ] && tag="${formulation}_$(echo "$options" | tr -d '.' | tr ' ' '_')"
  for n in $NS; do
    periods="${PERIODS:-$([ "$n" -eq 10 ] && echo 5 || echo 2)}"
    name="plate_${tag}_n${n}"
    if grep -q CANTILEVER_DONE "$OUT/$name.log" 2>/dev/null; then
      echo "validation: $name done before, kept"
      continue
    fi
    echo "validation: $name, $periods periods on $NP ranks ($(date +%H:%M:%S))"
    start=$(date +%s)
    "${PROGRESS[@]}" --log "$OUT/$name.log" -- \
      "$VENV/bin/mpirun" -np "$NP" "$VENV/bin/lmp" -in in.cantilever_plate -var n "$n" \
      -var formulation "$formulation" -var options "$options" -var periods "$periods" \
      -var out "$OUT/$name" -log "$OUT/$name.log" -screen none
    echo "$(( $(date +%s) - start )) $NP" > "$OUT/$name.wall_s"
  done
done
"$VENV/bin/python" validate.py "$OUT" --results "$ROOT/examples/cantilever_plate/results"
