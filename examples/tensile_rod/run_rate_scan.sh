#!/usr/bin/env bash
# The tensile rod's fragment size against strain rate: in.tensile_rod at the end
# velocities RATES (m/s; strain rate 2 v0 / L) and the resolutions SIZES (nodes
# along the rod), then rate_scan.py, which writes the table, the targets and
# the log-log plot of size against strain rate with the Grady-Kipp line into
# examples/tensile_rod/results/ (rate_scan.md, .json, .png; committed).
#
#   bash examples/tensile_rod/run_rate_scan.sh                    # 10 30 100 300 m/s x 100 200 400
#   SIZES="100 200" bash examples/tensile_rod/run_rate_scan.sh
#   SIZES=100 SEEDS="4242 1 2 3" bash examples/tensile_rod/run_rate_scan.sh
#   TAG=nocut VARS="cracks none" SIZES=100 bash examples/tensile_rod/run_rate_scan.sh
#
# SEEDS: flaw seeds (4242 first: the convergence distances use it). VARS: extra
# in.tensile_rod variables as NAME VALUE pairs (e.g. a crack model to compare),
# TAG: the name of that variant, appended to the run names (letters, digits, -).
# NP: MPI ranks per run. Runs whose final dump exists are kept. Wall time on one
# rank (measured, per run): 100x25 ~0.5 min, 200x50 ~4 min, 400x100 ~35 min.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$ROOT/scripts/setup.sh"
PROGRESS=("$VENV/bin/python" -m sphfailure.progress --every "${PROGRESS_EVERY:-30}")
RATES="${RATES:-10 30 100 300}"
SIZES="${SIZES:-100 200 400}"
SEEDS="${SEEDS:-4242}"
NP="${NP:-2}"
VARS="${VARS:-}"
TAG="${TAG:-}"
OUT="${OUT:-$ROOT/out/tensile_rod_rate_scan}"
if [ -n "$TAG" ] && ! [[ "$TAG" =~ ^[A-Za-z][A-Za-z0-9-]*$ ]]; then
  echo "rate scan: TAG '$TAG' must be letters, digits and '-', starting with a letter" >&2
  exit 1
fi
if [ -n "$VARS" ] && [ -z "$TAG" ]; then
  echo "rate scan: VARS needs a TAG that names the variant" >&2
  exit 1
fi
read -r -a var_words <<< "$VARS"
if [ $(( ${#var_words[@]} % 2 )) -ne 0 ]; then
  echo "rate scan: VARS must be NAME VALUE pairs, got '$VARS'" >&2
  exit 1
fi
var_args=()
for ((k = 0; k < ${#var_words[@]}; k += 2)); do
  var_args+=(-var "${var_words[k]}" "${var_words[k + 1]}")
done
mkdir -p "$OUT"
cd "$ROOT/examples/tensile_rod"
for nx in $SIZES; do
  for v0 in $RATES; do
    for seed in $SEEDS; do
      name="rod_${nx}x$((nx / 4))_v${v0}"
      [ "$seed" = 4242 ] || name="${name}_s${seed}"
      [ -z "$TAG" ] || name="${name}_${TAG}"
      if [ -s "$OUT/$name.final.dump" ]; then
        echo "rate scan: $name done before, kept"
        continue
      fi
      echo "rate scan: $name on $NP ranks ($(date +%H:%M:%S))"
      start=$(date +%s)
      "${PROGRESS[@]}" --log "$OUT/$name.log" -- \
        "$VENV/bin/mpirun" -np "$NP" "$VENV/bin/lmp" -in in.tensile_rod -var nx "$nx" \
        -var v0 "$v0" -var seed "$seed" "${var_args[@]}" -var out "$OUT/$name" \
        -log "$OUT/$name.log" -screen none
      echo "$(( $(date +%s) - start )) $NP" > "$OUT/$name.wall_s"
      grep -E "^TENSILE_ROD" "$OUT/$name.log" || true
    done
  done
done
"$VENV/bin/python" rate_scan.py "$OUT" --results "${RESULTS:-$ROOT/examples/tensile_rod/results}"
