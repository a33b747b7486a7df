# Helpers of the DEM fit tests (sourced by dem_rotary.sh, dem_joint.sh, dem_validate.sh,
# dem_beta.sh): the coarse decks and the numbers read back from the outputs.
set -euo pipefail
# Coarse decks (docs/calibration.md "Runs, cache and resume"): fragments below 4 mm are fines,
# 3-sphere fragment clumps, the timestep at 0.3 of the critical time; the plate stops 0.1 ms after
# its last breakage, the rotary tester (its quick preset, -var fast 1) 5 ms after it.
coarse=(--deck-var dump_dt=1 --deck-var series_dt=1e-2 --deck-var min_size=4e-3 --deck-var spheres=3
        --deck-var feed_spheres=8 --deck-var single_sphere_size=8e-3 --deck-var dt_fraction=0.3
        --deck-var plate:settle=1e-4 --deck-var rotary:fast=1 --deck-var rotary:settle=5e-3
        --deck-var rotary:progress_dt=0.02)
# The plate-only coarse deck of dem.sh and dem_variants.sh: fragments below 3 mm are fines.
plate_coarse=(--deck-var dump_dt=1 --deck-var series_dt=1e-3 --deck-var settle=1e-4 --deck-var min_size=3e-3
              --deck-var spheres=4 --deck-var feed_spheres=10 --deck-var single_sphere_size=6e-3)
# fitted_A DIR: tav_A of DIR/breakage.in
fitted_A() { awk '$2 == "tav_A" { print $4 }' "$1/breakage.in"; }
# near_A REPORT: "LOW HIGH", the candidates' A within the seeds' scatter of the best
near_A() { grep -o -E "span A [-0-9.e+]+-[-0-9.e+]+" "$1" | tail -1 | sed -E 's/span A ([-0-9.e+]+)-([-0-9.e+]+)/\1 \2/'; }
# check_recovered LABEL A TRUTH LOW HIGH MAXERR: A within MAXERR (relative) of the truth, and the
# truth inside the candidates near the best widened by that much
check_recovered() {
  awk -v l="$1" -v a="$2" -v t="$3" -v lo="$4" -v hi="$5" -v m="$6" 'BEGIN {
    e = (a - t) / t; if (e < 0) e = -e
    printf "%s: A = %s, %.1f %% from the truth %s; candidates near the best span A %s-%s\n", l, a, 100 * e, t, lo, hi
    if (e >= m) { print l ": FAIL: more than " 100 * m " % from the truth"; exit 1 }
    if (t < lo * (1 - m) || t > hi * (1 + m)) { print l ": FAIL: the truth is outside the near-best range"; exit 1 } }'
}
# all_cached REPORT: the last progress line says every run came from the cache
all_cached() {
  local last
  last=$(grep "candidate .* runs .* cached" "$1" | tail -1)
  [[ $last =~ runs\ ([0-9]+)\ of\ ([0-9]+)\ cached && ${BASH_REMATCH[1]} == "${BASH_REMATCH[2]}" ]] ||
    { echo "FAIL: the second call did not read every run from the cache: $last"; exit 1; }
  echo "resume: $last"
}
