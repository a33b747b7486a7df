#!/bin/bash
# crush-calibrate dem on synthetic truth (docs/calibration.md, "DEM fit"): "measurements" made by
# the simulator itself (impact plate, particle 5 at 18 and 25 m/s, seeds 1-3, a coarse deck:
# fragments below 3 mm are fines) at A = 30 %, b' = 0.5, e50b; then a fit of A from 50 (b' held)
# in [12, 95] on a budget of 12 candidates (the start, 4 design points, local steps) must
# recover A within 10 % (with seeds 1-2 it came 1.5 or 12.5 % off, by the weights of the
# objective: J is that rough; docs/calibration.md). Every output is written, LIGGGHTS reads
# the breakage.in, and a second call reads every run back from the cache (the resume).
# Usage: dem.sh CRUSH_CALIBRATE OUT (run from the repository root; liggghts-crush beside it)
set -euo pipefail
exe=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
deck=(--deck-var dump_dt=1 --deck-var series_dt=1e-3 --deck-var settle=1e-4 --deck-var min_size=3e-3
      --deck-var spheres=4 --deck-var feed_spheres=10 --deck-var single_sphere_size=6e-3)
"$exe" dem --experiments tests/calibration/dem/synthetic_template.csv --out "$out/truth" --set A=30 --set b_prime=0.5 \
  --seeds 3 "${deck[@]}" --no-plots --write-simulated "$out/truth.csv" > "$out/truth.txt"
fit=("$exe" dem --experiments "$out/truth.csv" --out "$out/fit" --fit A=12:95:50 --set b_prime=0.5 --seeds 3 --budget 12
     "${deck[@]}")
start=$(date +%s)
"${fit[@]}" | tee "$out/report.txt"
echo "dem: fit took $(( $(date +%s) - start )) s"
for f in fit.json breakage.in breakage_e50b-linear-discount.in passing_e50b-linear-discount.png \
         passing_e50b-linear-discount.svg history_e50b-linear-discount.csv; do
  [[ -s $out/fit/$f ]] || { echo "dem: missing $out/fit/$f"; exit 1; }
done
grep -q "residual per sieve" "$out/report.txt" || { echo "dem: no residual table"; exit 1; }
A=$(awk '$2 == "tav_A" { print $4 }' "$out/fit/breakage.in")
awk -v a="$A" 'BEGIN { e = (a - 30) / 30; if (e < 0) e = -e; printf "dem: A = %s, %.1f %% from the truth 30\n", a, 100 * e; exit !(e < 0.10) }'
printf 'include input/common/breakage.in\ninclude %s\nprint "read: A=${tav_A} b=${tav_b_prime} norm=${t10_norm} inherited=${inherited}"\n' \
  "$out/fit/breakage.in" > "$out/in.check"
"$(dirname "$exe")/liggghts-crush" -in "$out/in.check" -log none | tee "$out/liggghts.txt"
grep -q "read: A=$A b=0.5 norm=e50b inherited=discount" "$out/liggghts.txt"
# Resume: the same call again runs nothing.
"${fit[@]}" > "$out/again.txt"
last=$(grep "candidate .* runs .* cached" "$out/again.txt" | tail -1)
[[ $last =~ runs\ ([0-9]+)\ of\ ([0-9]+)\ cached && ${BASH_REMATCH[1]} == "${BASH_REMATCH[2]}" ]] ||
  { echo "dem: second call did not read every run from the cache: $last"; exit 1; }
[[ $(awk '$2 == "tav_A" { print $4 }' "$out/fit/breakage.in") == "$A" ]]
