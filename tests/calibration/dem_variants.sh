#!/bin/bash
# crush-calibrate dem compares discrete model choices (docs/calibration.md, "DEM fit"): synthetic
# "measurements" made with progeny gaudin-schumann (limestone parameters of docs/model.md §5.2,
# particle 5 at 18 and 25 m/s, seeds 1-2, the coarse deck of dem.sh); A is fitted for progeny
# linear and gaudin-schumann, and gaudin-schumann must fit best, by a factor of 2 in J at least.
# Usage: dem_variants.sh CRUSH_CALIBRATE OUT (run from the repository root; liggghts-crush beside it)
set -euo pipefail
exe=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
deck=(--deck-var dump_dt=1 --deck-var series_dt=1e-3 --deck-var settle=1e-4 --deck-var min_size=3e-3
      --deck-var spheres=4 --deck-var feed_spheres=10 --deck-var single_sphere_size=6e-3)
"$exe" dem --experiments tests/calibration/dem/synthetic_template.csv --out "$out/truth" --progeny gaudin-schumann \
  --seeds 2 "${deck[@]}" --no-plots --write-simulated "$out/truth.csv" > "$out/truth.txt"
start=$(date +%s)
"$exe" dem --experiments "$out/truth.csv" --out "$out/fit" --fit A=22:97:40 --progeny linear,gaudin-schumann --seeds 2 \
  --budget 8 "${deck[@]}" --no-plots | tee "$out/report.txt"
echo "dem_variants: fit took $(( $(date +%s) - start )) s"
grep -q "best: t10_norm e50b, progeny gaudin-schumann, inherited discount" "$out/report.txt" ||
  { echo "dem_variants: the variant that made the data did not fit best"; exit 1; }
ratio=$(sed -n 's/.*best: .* (J \([0-9.e+-]*\)x lower than .*/\1/p' "$out/report.txt")
awk -v r="$ratio" 'BEGIN { printf "dem_variants: J of linear / J of gaudin-schumann = %s\n", r; exit !(r >= 2) }'
grep -q "progeny gaudin-schumann" "$out/fit/breakage.in"
