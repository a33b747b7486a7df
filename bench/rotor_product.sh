#!/bin/bash
# Does the fast rotor change the product? The rotary scene with -var rotor fast and with
# -var rotor reference (body and pipes turned by fix move/mesh every step), the same seeds, through
# scripts/sweep; then per measure (eta, t10 and % passing at each standard sieve of crush-post) the
# mean and 95 % confidence interval over the seeds (Student t) of each, whether each mean lies in the
# other's interval, and Welch's two-sample t of the difference of the means against its 95 % critical
# value (Welch-Satterthwaite degrees of freedom). The Student-t quantiles come from Boost.Math, as in
# crush-post batch (bench/student_t, built with the project).
#   bench/rotor_product.sh [--compare-only] [SEEDS] [OUT] [-- DECK VARIABLES]
#     SEEDS "1 2 3 4 5", OUT /tmp/rotor_product (runs in OUT/fast and OUT/reference, as scripts/sweep
#     writes them); e.g. -- -var fast 1 for the quick preset. --compare-only: only the comparison.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
compare_only=0
[[ ${1:-} == --compare-only ]] && { compare_only=1; shift; }
seeds=${1:-1 2 3 4 5} out=${2:-/tmp/rotor_product}
shift $(( $# < 2 ? $# : 2 )) || true
[[ ${1:-} == -- ]] && shift
post=$root/${CRUSH_BUILD:-build}/crush-post
student_t=$root/${CRUSH_BUILD:-build}/bench/student_t
[[ -x $student_t ]] || { echo "rotor_product: $student_t is missing; build the project (target student_t)"; exit 1; }
for rotor in fast reference; do
  if ((!compare_only)); then
    "$root/scripts/sweep" --seeds "$seeds" --out "$out/$rotor" -- "$@" -var rotor $rotor > "$out.$rotor.txt" 2>&1 ||
      { tail -5 "$out.$rotor.txt"; echo "rotor_product: the $rotor sweep failed"; exit 1; }
  fi
  for d in "$out/$rotor"/rpm*_seed*; do
    "$post" product "$d/ledger.csv" --out "$d/product" > /dev/null
    awk -F, -v r=$rotor 'NR > 1 { print r, "passing_" $1 "mm", $2 }' "$d/product/sieves.csv"
    grep -o '"\(eta\|t10_percent\)": [-0-9.e+]*' "$d/product/product.json" | tr -d '":' | awk -v r=$rotor '{ print r, $1, $2 }'
  done
done | awk -v student_t="$student_t" '
  # The 0.975 quantile of Student t with df degrees of freedom (at least 1), from bench/student_t.
  function tcrit(df,   cmd) {
    if (df < 1) df = 1
    if (!(df in tq)) {
      cmd = student_t " 0.975 " df
      if ((cmd | getline tq[df]) <= 0) { print "rotor_product: " cmd " failed" > "/dev/stderr"; exit 1 }
      close(cmd)
    }
    return tq[df]
  }
  { key = $2; if (!(key in seen)) { seen[key] = 1; order[++m] = key }
    n[$1, key]++; s[$1, key] += $3; q[$1, key] += $3 * $3 }
  END {
    printf "%-16s %-26s %-26s %s\n", "measure", "fast: mean +- 95 % CI", "reference: mean +- 95 % CI", "fast in ref CI, ref in fast CI, Welch t"
    for (i = 1; i <= m; i++) {
      k = order[i]
      for (r = 0; r < 2; r++) {
        name = r ? "reference" : "fast"; c = n[name, k]; mean[r] = s[name, k] / c
        var = c > 1 ? (q[name, k] - c * mean[r]^2) / (c - 1) : 0; if (var < 0) var = 0
        half[r] = c > 1 ? tcrit(c - 1) * sqrt(var / c) : 0
        se2[r] = c > 1 ? var / c : 0; dof[r] = c - 1
      }
      fast_in = (mean[0] >= mean[1] - half[1] && mean[0] <= mean[1] + half[1])
      ref_in = (mean[1] >= mean[0] - half[0] && mean[1] <= mean[0] + half[0])
      if (!fast_in) fast_out++
      if (!ref_in) ref_out++
      se = sqrt(se2[0] + se2[1]); welch = se > 0 ? (mean[0] - mean[1]) / se : 0
      df = (se2[0] + se2[1])^2 / ((dof[0] ? se2[0]^2 / dof[0] : 0) + (dof[1] ? se2[1]^2 / dof[1] : 0) + 1e-300)
      significant = (welch < 0 ? -welch : welch) > tcrit(df)
      if (significant) differ++
      printf "%-16s %10.4g +- %-12.3g %10.4g +- %-12.3g %-4s %-4s t %+5.2f (crit %.2f)%s\n", k, mean[0], half[0], mean[1], half[1],
        fast_in ? "yes" : "NO", ref_in ? "yes" : "NO", welch, tcrit(df), significant ? " DIFFERENT" : ""
    }
    printf "of %d measures: the fast mean outside the reference interval %d, the reference mean outside the fast interval %d; a significant difference (Welch, 95 %%) %d\n", m, fast_out + 0, ref_out + 0, differ + 0 }'
echo "runs under $out"
