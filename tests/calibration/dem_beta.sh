#!/bin/bash
# The progeny's shape as a fit parameter (docs/calibration.md, "What is fitted"): "measurements"
# made by the simulator (impact plate, particle 5 at 18 and 25 m/s, seeds 1-2, the coarse deck of
# dem.sh, the limestone's A and b') with progeny beta and the table tests/calibration/dem/
# beta_truth.txt (alpha_2 = 0.4); then a fit of alpha_2 (beta_alpha_2) from 0.6 in [0.15, 0.75]
# with the other rows held, 8 candidates: 0.4 must lie inside the range of the candidates within the
# seeds' scatter of the best (J is rough: the best is up to 30 % off), that range less than half
# the search interval (in log), and breakage.in must name a table with the fitted row that the
# deck reads.
# Usage: dem_beta.sh CRUSH_CALIBRATE OUT (run from the repository root; liggghts-crush beside it)
source "$(dirname "$0")/dem_lib.sh"
exe=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
deck=("${plate_coarse[@]}")
beta=(--progeny beta --beta-table tests/calibration/dem/beta_truth.txt)
"$exe" dem --experiments tests/calibration/dem/synthetic_template.csv --out "$out/truth" "${beta[@]}" --seeds 2 "${deck[@]}" \
  --no-plots --write-simulated "$out/truth.csv" > "$out/truth.txt"
start=$(date +%s)
"$exe" dem --experiments "$out/truth.csv" --out "$out/fit" "${beta[@]}" --fit beta_alpha_2=0.15:0.75:0.6 --seeds 2 --budget 8 \
  "${deck[@]}" --no-plots | tee "$out/report.txt"
echo "dem_beta: fit took $(( $(date +%s) - start )) s"
table=$(awk '$2 == "beta_table" { print $4 }' "$out/fit/breakage.in")
[[ -s $table ]] || { echo "FAIL: breakage.in names no beta table"; exit 1; }
alpha=$(awk '$1 == 2 { print $2 }' "$table")
read -r lo hi < <(grep -o -E "span beta_alpha_2 [-0-9.e+]+-[-0-9.e+]+" "$out/report.txt" | sed -E 's/.* ([-0-9.e+]+)-([-0-9.e+]+)/\1 \2/')
awk -v a="$alpha" -v lo="$lo" -v hi="$hi" 'BEGIN { e = (a - 0.4) / 0.4; if (e < 0) e = -e
  printf "dem_beta: alpha_2 = %s, %.1f %% from the truth 0.4; the candidates within the seeds'"'"' scatter of the best span %s-%s\n", a, 100 * e, lo, hi
  if (e >= 0.3) { print "FAIL: more than 30 % from the truth"; exit 1 }
  if (0.4 < lo || 0.4 > hi) { print "FAIL: the truth is outside that range"; exit 1 }
  if (log(hi / lo) > 0.5 * log(0.75 / 0.15)) { print "FAIL: that range spans more than half the search interval"; exit 1 } }'
awk '$1 == 4 && $2 == 0.8 { ok = 1 } END { exit !ok }' "$table" || { echo "FAIL: the held row n = 4 changed"; exit 1; }
"$(dirname "$exe")/liggghts-crush" -in input/impact_plate/in.impact_plate -log "$out/check.log" -screen "$out/check.txt" \
  -var breakage_file "$out/fit/breakage.in" -var out "$out/check" -var tend 1e-4 -var dump_dt 1 > /dev/null
grep -q "^breakage.in: breakage variables read from $out/fit/breakage.in" "$out/check.log" || { echo "FAIL: the deck did not read it"; exit 1; }
