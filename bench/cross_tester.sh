#!/bin/bash
# The worked example of docs/calibrating.md ("Calibrate on one tester, predict the other"; not part
# of ctest): "measurements" made by the simulator at A = 30 %, b' = 0.5 (seeds 1..SEEDS) of the
# cases of tests/calibration/dem/validate_template.csv (particle 5 on the plate at 25 and 30 m/s,
# particle 7 in the rotary tester at 1500 rev/min), on the coarse decks of
# tests/calibration/dem_lib.sh (preset recommended); then
#   1. A fitted (b' held) to the two plate curves, and the rotary case predicted with it
#      (crush-calibrate validate, VSEEDS seeds the fit did not use);
#   2. A fitted to the rotary case, and the two plate curves predicted with it.
# Prints each fit's A, each validation's points and verdict, and the CPU and wall time.
#   bench/cross_tester.sh CRUSH_CALIBRATE OUT [SEEDS=4] [BUDGET=10] [VSEEDS=20] [TOLERANCE=0.2]
set -euo pipefail
exe=$1 out=$2 seeds=${3:-4} budget=${4:-10} vseeds=${5:-20} tolerance=${6:-0.2}
source "$(dirname "$0")/../tests/calibration/dem_lib.sh"
mkdir -p "$out"
timed() {  # timed NAME COMMAND...: runs it, its wall and CPU time (children included) in OUT/NAME.time
  local name=$1 status=0; shift
  /usr/bin/time -f "$name: %e s wall, %U s user + %S s system" -o "$out/$name.time" "$@" > "$out/$name.txt" 2>&1 || status=$?
  cat "$out/$name.time"
  return $status
}
timed truth "$exe" dem --experiments tests/calibration/dem/validate_template.csv --out "$out/truth" --set A=30 --set b_prime=0.5 \
  --seeds "$seeds" "${coarse[@]}" --no-plots --write-simulated "$out/truth.csv"
awk -F, '/^#/ || $1 == "experiment" || $2 == "plate"' "$out/truth.csv" > "$out/plate.csv"
awk -F, '/^#/ || $1 == "experiment" || $2 == "rotary"' "$out/truth.csv" > "$out/rotary.csv"
for from in plate rotary; do
  to=$([[ $from == plate ]] && echo rotary || echo plate)
  timed "fit_$from" "$exe" dem --experiments "$out/$from.csv" --out "$out/fit_$from" --fit A=12:95:50 --set b_prime=0.5 \
    --seeds "$seeds" --budget "$budget" "${coarse[@]}"
  echo "fit on $from: A = $(fitted_A "$out/fit_$from") (truth 30); $(grep -o 'the candidates within .*' "$out/fit_$from.txt")"
  status=0
  timed "predict_$to" "$exe" validate --fit "$out/fit_$from" --experiments "$out/$to.csv" --out "$out/predict_$to" \
    --seeds "$vseeds" --tolerance "$tolerance" || status=$?
  sed -n '/^validation (/,/^$/p' "$out/predict_$to.txt"
  echo "predict $to from the $from fit: exit status $status ($([[ $status == 0 ]] && echo 'every point within' || echo 'points outside')) the tolerance $tolerance"
done
