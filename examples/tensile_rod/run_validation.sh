#!/usr/bin/env bash
# The tensile-rod validation runs of Owen (2005), sec. 3.1 (longer than the
# test suite allows): v0 = 10 and 100 m/s at 100x25, 200x50 and 400x100 nodes, then the
# figures, the mass distributions and the checks, written to
# examples/tensile_rod/results/ (validation.md and validation.json are committed).
#
#   bash examples/tensile_rod/run_validation.sh            # all runs
#   RUNS="100:10 200:10" NP=2 bash examples/tensile_rod/run_validation.sh
#   RUNS="200:10:1 200:10:2 800:100:4242:200" bash examples/tensile_rod/run_validation.sh
#
# RUNS lists nx:v0[:seed[:tend_us]] entries (seed 4242 and 500 us by default; a
# run with another seed or end time is named rod_<nx>x<ny>_v<v0>[_s<seed>][_t<tend_us>],
# and validate.py reports runs with other seeds as flaw-seed ensembles); NP is the
# number of MPI ranks per run. Runs whose
# final dump exists are not repeated (delete OUT to start over). Wall time on
# one rank (measured): 100x25 ~25 s, 200x50 ~4 min, 400x100 ~30-35 min per velocity.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$ROOT/scripts/setup.sh"
# progress lines (step, simulated time, wall time, time left) from the log every
# PROGRESS_EVERY seconds: LAMMPS itself prints nothing with -screen none
PROGRESS=("$VENV/bin/python" -m sphfailure.progress --every "${PROGRESS_EVERY:-30}")
RUNS="${RUNS:-100:10 200:10 400:10 100:100 200:100 400:100}"
NP="${NP:-2}"
OUT="${OUT:-$ROOT/out/tensile_rod_validation}"
mkdir -p "$OUT"
cd "$ROOT/examples/tensile_rod"
for run in $RUNS; do
  IFS=: read -r nx v0 seed tend_us extra <<< "$run"
  seed="${seed:-4242}"
  tend_us="${tend_us:-500}"
  if [ -n "$extra" ] || ! [[ "$nx" =~ ^[1-9][0-9]*$ && "$seed" =~ ^[1-9][0-9]*$ &&
                              "$tend_us" =~ ^[1-9][0-9]*$ && "$v0" =~ ^[0-9.]+$ ]]; then
    echo "validation: bad RUNS entry '$run': expected nx:v0[:seed[:tend_us]] with integer" \
         "nx, seed and tend_us (e.g. 200:10 or 800:100:4242:200)" >&2
    exit 1
  fi
  # the name says what differs from the default set-up: _s<seed>, _t<end time in us>
  name="rod_${nx}x$((nx / 4))_v${v0}"
  [ "$seed" = 4242 ] || name="${name}_s${seed}"
  [ "$tend_us" = 500 ] || name="${name}_t${tend_us}"
  if [ -s "$OUT/$name.final.dump" ]; then
    echo "validation: $name done before, kept"
    continue
  fi
  echo "validation: $name on $NP ranks ($(date +%H:%M:%S))"
  start=$(date +%s)
  "${PROGRESS[@]}" --log "$OUT/$name.log" -- \
    "$VENV/bin/mpirun" -np "$NP" "$VENV/bin/lmp" -in in.tensile_rod -var nx "$nx" -var v0 "$v0" \
    -var seed "$seed" -var tend "${tend_us}e-6" -var out "$OUT/$name" -log "$OUT/$name.log" -screen none
  echo "$(( $(date +%s) - start )) $NP" > "$OUT/$name.wall_s"
  grep -E "^TENSILE_ROD" "$OUT/$name.log" || true
done
"$VENV/bin/python" validate.py "$OUT" --results "$ROOT/examples/tensile_rod/results"
