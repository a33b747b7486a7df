#!/bin/bash
# A joint fit of both testers (docs/calibration.md, "DEM fit"): A from 50 (b' held) in [12, 95]
# fitted to the plate experiments and the rotary one of dem_rotary.sh's synthetic truth at once
# (made at A = 30 %, b' = 0.5; the rotary experiment weighted 2), 8 candidates, must recover A
# within 15 % with the truth inside the near-best range (widened by as much). Runs in
# dem_rotary.sh's folder: the rotary runs it made are read from the cache. Prints the cost.
# Usage: dem_joint.sh CRUSH_CALIBRATE OUT (OUT of dem_rotary.sh; from the repository root)
source "$(dirname "$0")/dem_lib.sh"
exe=$1 out=$2
[[ -s $out/truth.csv ]] || { echo "FAIL: no $out/truth.csv (run dem_rotary.sh first)"; exit 1; }
start=$(date +%s)
/usr/bin/time -f "dem_joint: %e s wall, %U s user + %S s system (crush-calibrate and its runs)" -o "$out/joint_time.txt" \
  "$exe" dem --experiments "$out/truth.csv" --out "$out/fit" --fit A=12:95:50 --set b_prime=0.5 --seeds 2 --budget 8 \
  "${coarse[@]}" | tee "$out/joint_report.txt"
cat "$out/joint_time.txt"
grep -q "3 experiment(s) from .* (2 plate, 1 rotary; preset recommended)" "$out/joint_report.txt" ||
  { echo "FAIL: the plan does not name both scenes"; exit 1; }
for f in fit.json breakage.in passing_e50b-linear-discount.png passing_e50b-linear-discount.svg; do
  [[ -s $out/fit/$f ]] || { echo "FAIL: missing $out/fit/$f"; exit 1; }
done
A=$(fitted_A "$out/fit")
read -r lo hi < <(near_A "$out/joint_report.txt")
check_recovered "joint fit" "$A" 30 "$lo" "$hi" 0.15
