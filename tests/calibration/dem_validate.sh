#!/bin/bash
# crush-calibrate validate (docs/calibration.md, "Validation") on dem_joint.sh's fit, for the
# cases of tests/calibration/dem/validate_template.csv (the plate at 25 and 30 m/s, the rotary
# tester at 1500 rev/min; only the first was fitted): data made with the fitted parameters (seeds
# 11-14) are accepted, data made with A = 12 % (the fit found about 34 %; seeds 11-12) are refused
# with exit status 3, both predicted with seeds 3-8 (the fit used 1-2; the second call reads the
# same runs from the cache), tolerance 0.3 relative or 3 % points. The figure's data are the table's points: every row of validation.dat is the
# measured value, predicted mean, half the 95 % interval and verdict of a row of validation.csv.
# Usage: dem_validate.sh CRUSH_CALIBRATE OUT (OUT of dem_rotary.sh and dem_joint.sh)
source "$(dirname "$0")/dem_lib.sh"
exe=$1 out=$2
[[ -s $out/fit/breakage.in ]] || { echo "FAIL: no $out/fit/breakage.in (run dem_joint.sh first)"; exit 1; }
A=$(fitted_A "$out/fit")
made() {  # made NAME A SEEDS: the validation cases simulated at A (b' 0.5), seeds 11..10+SEEDS
  "$exe" dem --experiments tests/calibration/dem/validate_template.csv --out "$out/made_$1" --set A="$2" --set b_prime=0.5 \
    --first-seed 11 --seeds "$3" "${coarse[@]}" --no-plots --write-simulated "$out/data_$1.csv" > "$out/made_$1.txt"
}
made fitted "$A" 4
made other 12 2
validate=("$exe" validate --fit "$out/fit" --out "$out/validate" --seeds 6 --tolerance 0.3 --tolerance-abs 3)
start=$(date +%s)
"${validate[@]}" --experiments "$out/data_fitted.csv" | tee "$out/validate_fitted.txt"
echo "dem_validate: validation of the fitted data took $(( $(date +%s) - start )) s"
grep -q "seeds 3..8 (the fit used 1..2), preset recommended" "$out/validate_fitted.txt" || { echo "FAIL: not seeds 3..8"; exit 1; }
grep -q "validate: all [0-9]* points within the tolerance" "$out/validate_fitted.txt" || { echo "FAIL: the fitted data were refused"; exit 1; }
# The figure draws the table: the % block of validation.dat is the table's % rows, in order.
awk -F, 'NR > 1 && $5 == "%" { printf "%.6g %.6g %.6g %d\n", $6, $7, ($12 - $11) / 2, $15 }' "$out/validate/validation.csv" > "$out/table_points.txt"
awk '/^# unit %/ { on = 1; next } /^# unit/ { on = 0 } on && NF == 5 { printf "%.6g %.6g %.6g %d\n", $1, $2, $3, $5 }' \
  "$out/validate/validation.dat" > "$out/figure_points.txt"
[[ -s $out/table_points.txt ]] || { echo "FAIL: no % points in validation.csv"; exit 1; }
awk 'NR == FNR { t[FNR] = $0; n = FNR; next }
     { m = FNR; split(t[FNR], a, " ")
       for (i = 1; i <= 3; i++) { d = a[i] - $i; if (d < 0) d = -d; s = (a[i] < 0 ? -a[i] : a[i]); if (d > 1e-4 * (s + 1)) bad = 1 }
       if (a[4] != $4) bad = 1 }
     END { if (bad || m != n) { print "FAIL: validation.dat does not draw validation.csv (" m " rows against " n ")"; exit 1 }
           print "figure: " n " points drawn as the table gives them" }' "$out/table_points.txt" "$out/figure_points.txt"
for f in validation.json validation.png validation.svg validation.gp; do
  [[ -s $out/validate/$f ]] || { echo "FAIL: missing $out/validate/$f"; exit 1; }
done
set +e
"${validate[@]}" --experiments "$out/data_other.csv" > "$out/validate_other.txt" 2>&1
status=$?
set -e
cat "$out/validate_other.txt"
((status == 3)) || { echo "FAIL: data made at A = 12 gave exit status $status, want 3"; exit 1; }
grep -q "points outside the tolerance" "$out/validate_other.txt" || { echo "FAIL: no message"; exit 1; }
grep -q "runs, $(( 3 * 6 )) read from the cache" "$out/validate_other.txt" || { echo "FAIL: the predictions were run again"; exit 1; }
