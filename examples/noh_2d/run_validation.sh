#!/usr/bin/env bash
# Noh implosion study: the rings of dp = 0.02 and 0.01 with formulation crk,
# standard (continuity density) and standard with density summation, to
# t = 0.6, then the table and the profiles in examples/noh_2d/results/.
#
#   bash examples/noh_2d/run_validation.sh
#   DPS="0.02" FORMS="crk" NP=2 bash examples/noh_2d/run_validation.sh
#
# FORMS: formulations separated by ";" (pair options after a colon, e.g.
# "standard:density summation"). Runs whose final dump exists are kept.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$ROOT/scripts/setup.sh"
# progress lines (step, simulated time, wall time, time left) from the log every
# PROGRESS_EVERY seconds: LAMMPS itself prints nothing with -screen none
PROGRESS=("$VENV/bin/python" -m sphfailure.progress --every "${PROGRESS_EVERY:-30}")
DPS="${DPS:-0.02 0.01}"
FORMS="${FORMS:-crk;standard;standard:density summation}"
NP="${NP:-2}"
OUT="${OUT:-$ROOT/out/noh_2d_validation}"
mkdir -p "$OUT"
cd "$ROOT/examples/noh_2d"
IFS=';' read -r -a forms <<< "$FORMS"
for dp in $DPS; do
  [ -s "$OUT/rings_$dp.data" ] || "$VENV/bin/python" make_rings.py --dp "$dp" -o "$OUT/rings_$dp.data"
  for form in "${forms[@]}"; do
    formulation="${form%%:*}"
    options=""
    [[ "$form" == *:* ]] && options="${form#*:}"
    tag="$formulation"
    [ -n "$options" ] && tag="${formulation}_$(echo "$options" | tr -d '.' | tr ' ' '_')"
    name="noh_${tag}_dp${dp}"
    if [ -s "$OUT/$name.final.dump" ]; then
      echo "validation: $name done before, kept"
      continue
    fi
    echo "validation: $name on $NP ranks ($(date +%H:%M:%S))"
    start=$(date +%s)
    "${PROGRESS[@]}" --log "$OUT/$name.log" -- \
      "$VENV/bin/mpirun" -np "$NP" "$VENV/bin/lmp" -in in.noh_2d -var data "$OUT/rings_$dp.data" \
      -var dp "$dp" -var formulation "$formulation" -var options "$options" -var out "$OUT/$name" \
      -log "$OUT/$name.log" -screen none
    echo "$(( $(date +%s) - start )) $NP" > "$OUT/$name.wall_s"
  done
done
"$VENV/bin/python" validate.py "$OUT" --results "$ROOT/examples/noh_2d/results"
