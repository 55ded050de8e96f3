#!/usr/bin/env bash
# The tensile-disk validation runs (Owen 2005, sec. 3.2, at his resolutions nr = 100
# and 200, v0 = 100 m/s, to 25 us; longer than the test suite allows), then the
# figures, the mass distributions and the checks, written to
# examples/tensile_disk/results/ (validation.md and validation.json are committed).
#
#   bash examples/tensile_disk/run_validation.sh
#   NRS="50 100" STRAIN=pseudoplastic NP=2 bash examples/tensile_disk/run_validation.sh
#
# NRS lists the radial resolutions, STRAIN the damage strain measure (stress,
# Owen 2005, eq. 2, or pseudoplastic), NP the MPI ranks per run. Runs whose final
# dump exists are not repeated. Wall time on 2 ranks: nr = 100 ~20 s, nr = 200 ~3 min.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$ROOT/scripts/setup.sh"
# progress lines (step, simulated time, wall time, time left) from the log every
# PROGRESS_EVERY seconds: LAMMPS itself prints nothing with -screen none
PROGRESS=("$VENV/bin/python" -m sphfailure.progress --every "${PROGRESS_EVERY:-30}")
NRS="${NRS:-100 200}"
NP="${NP:-2}"
STRAIN="${STRAIN:-stress}"
OUT="${OUT:-$ROOT/out/tensile_disk_validation}"
mkdir -p "$OUT"
cd "$ROOT/examples/tensile_disk"
for nr in $NRS; do
  name="disk_nr${nr}_${STRAIN}"
  if [ -s "$OUT/$name.final.dump" ]; then
    echo "validation: $name done before, kept"
    continue
  fi
  dr=$("$VENV/bin/python" -c "print(0.1 / $nr)")
  "$VENV/bin/python" make_disk.py --nr "$nr" --v0 100 -o "$OUT/disk_nr${nr}.data"
  echo "validation: $name on $NP ranks ($(date +%H:%M:%S))"
  start=$(date +%s)
  "${PROGRESS[@]}" --log "$OUT/$name.log" -- \
    "$VENV/bin/mpirun" -np "$NP" "$VENV/bin/lmp" -in in.tensile_disk -var data "$OUT/disk_nr${nr}.data" \
    -var dr "$dr" -var strain "$STRAIN" -var out "$OUT/$name" -log "$OUT/$name.log" -screen none
  echo "$(( $(date +%s) - start )) $NP" > "$OUT/$name.wall_s"
  grep -E "^TENSILE_DISK" "$OUT/$name.log" || true
done
"$VENV/bin/python" validate.py "$OUT" --results "$ROOT/examples/tensile_disk/results"
