#!/bin/bash
# Full-budget DEM calibration on synthetic truth (docs/calibration.md, "DEM fit"; not part of
# ctest): "measurements" of the impact plate made by the simulator at A = 30 %, b' = 0.5 (e50b,
# linear progeny; particle 5 at 18 and 25 m/s, seeds 1..SEEDS), then a fit of A and b' together
# from A = 50 %, b' = 0.3 on BUDGET candidates, and of A alone with b' held. Prints the recovered
# values, their errors, and t10 at x = 1.3 (e_c,b / E50b of a typical event), the combination
# the plate data determine. Run from the repository root:
#   bench/dem_calibration.sh CRUSH_CALIBRATE OUT [SEEDS=3] [BUDGET=40] [coarse|full]
set -euo pipefail
exe=$1 out=$2 seeds=${3:-3} budget=${4:-40} preset=${5:-coarse}
mkdir -p "$out"
deck=(--deck-var dump_dt=1 --deck-var series_dt=1e-3 --deck-var settle=1e-4)
[[ $preset == coarse ]] && deck+=(--deck-var min_size=3e-3 --deck-var spheres=4 --deck-var feed_spheres=10
                                  --deck-var single_sphere_size=6e-3)
"$exe" dem --experiments tests/calibration/dem/synthetic_template.csv --out "$out/truth" --set A=30 --set b_prime=0.5 \
  --seeds "$seeds" "${deck[@]}" --no-plots --write-simulated "$out/truth.csv" > "$out/truth.txt"
summary() {  # name, then the breakage.in of the fit
  awk -v name="$1" '$2 == "tav_A" { a = $4 } $2 == "tav_b_prime" { b = $4 }
    END { t = a * (1 - exp(-b * 1.3)); t0 = 30 * (1 - exp(-0.5 * 1.3));
          printf "%s: A %.4g (%+.1f %%), b_prime %.4g (%+.1f %%), t10(x = 1.3) %.4g (%+.1f %%)\n",
                 name, a, 100 * (a / 30 - 1), b, 100 * (b / 0.5 - 1), t, 100 * (t / t0 - 1) }' "$2"
}
for fit in both A_only; do
  args=(--fit A=12:95:50 --fit b_prime=0.08:3:0.3)
  [[ $fit == A_only ]] && args=(--fit A=12:95:50 --set b_prime=0.5)
  start=$(date +%s)
  "$exe" dem --experiments "$out/truth.csv" --out "$out/$fit" "${args[@]}" --seeds "$seeds" --budget "$budget" "${deck[@]}" \
    > "$out/$fit.txt"
  echo "$fit: $(( $(date +%s) - start )) s wall, $(grep -c candidate "$out/$fit.txt") candidates, $(grep 'stop:' "$out/$fit.txt")"
  summary "$fit" "$out/$fit/breakage.in"
done | tee "$out/summary.txt"
