#!/bin/bash
# crush-calibrate dem on the rotary impact tester (docs/calibration.md, "DEM fit"): "measurements"
# made by the simulator itself (tests/calibration/dem/joint_template.csv: particle 5 on the plate
# at 18 and 25 m/s, particle 7 in the rotary tester at 1000 rev/min, seeds 1-2, coarse decks,
# preset recommended) at A = 30 %, b' = 0.5; then a fit of A from 50 (b' held) in [12, 95] to the
# rotary experiment alone, 8 candidates, must recover A within 15 % with the truth inside the
# near-best range (widened by as much), and a second call reads every run back (the resume).
# Leaves OUT/truth.csv and the run cache OUT/fit for dem_joint.sh and dem_validate.sh.
# Usage: dem_rotary.sh CRUSH_CALIBRATE OUT (run from the repository root; liggghts-crush beside it)
source "$(dirname "$0")/dem_lib.sh"
exe=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
start=$(date +%s)
"$exe" dem --experiments tests/calibration/dem/joint_template.csv --out "$out/truth" --set A=30 --set b_prime=0.5 \
  --seeds 2 "${coarse[@]}" --no-plots --write-simulated "$out/truth.csv" > "$out/truth.txt"
echo "dem_rotary: truth took $(( $(date +%s) - start )) s"
grep -q '"preset": "recommended"' "$out/truth/fit.json" || { echo "FAIL: fit.json does not name the preset"; exit 1; }
awk -F, '/^#/ || $1 == "experiment" || $2 == "rotary"' "$out/truth.csv" > "$out/rotary.csv"
fit=("$exe" dem --experiments "$out/rotary.csv" --out "$out/fit" --fit A=12:95:50 --set b_prime=0.5 --seeds 2 --budget 8
     "${coarse[@]}" --no-plots)
start=$(date +%s)
"${fit[@]}" | tee "$out/rotary_report.txt"
echo "dem_rotary: fit took $(( $(date +%s) - start )) s"
grep -q "1 experiment(s) from .* (0 plate, 1 rotary; preset recommended)" "$out/rotary_report.txt" ||
  { echo "FAIL: the plan does not name the rotary experiment and the preset"; exit 1; }
grep -q "rotor: mass above 9.5 mm" "$out/rotary_report.txt" || { echo "FAIL: no mass-above term"; exit 1; }
A=$(fitted_A "$out/fit")
read -r lo hi < <(near_A "$out/rotary_report.txt")
check_recovered "rotary fit" "$A" 30 "$lo" "$hi" 0.15
"${fit[@]}" > "$out/again.txt"
all_cached "$out/again.txt"
[[ $(fitted_A "$out/fit") == "$A" ]] || { echo "FAIL: the resumed fit found another A"; exit 1; }
