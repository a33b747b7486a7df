#!/bin/bash
# The impact plate product (25.2 m/s, shape 5 unless the variables say otherwise) of several
# settings over the same seeds, as mean ± 95 % CI (crush-post batch, Student t): breakage events,
# fragments (simulated bodies), fines % of the feed, % passing 0.85 / 2.36 / 3.35 / 4.75 / 9.5 mm,
# largest fragment, eta and the specific energy dissipated; plus the wall time of each setting.
#   bench/plate_product.sh OUT "SEEDS" NAME="DECK VARIABLES" [NAME="..." ...]
#     e.g. bench/plate_product.sh /tmp/plate "$(seq -s' ' 1 10)" default="" count="-var inherited count"
#   CRUSH_EXE_<NAME> runs setting NAME with another executable (e.g. a build of an older version).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$1 seeds=$2
shift 2
exe_default=$root/${CRUSH_BUILD:-build}/liggghts-crush
post=$root/${CRUSH_BUILD:-build}/crush-post
sieves=0.85,2.36,3.35,4.75,9.5
printf "%-12s %5s %8s %-18s %-18s %-16s %-16s %-16s %-16s %-16s %-16s %-16s %-14s %-14s\n" setting runs wall_s \
  breakage_events fragments fines_% pass_0.85 pass_2.36 pass_3.35 pass_4.75 pass_9.5 largest_mm eta e_diss_J/kg
for setting in "$@"; do
  name=${setting%%=*} vars=${setting#*=}
  exe_var=CRUSH_EXE_$name exe=${!exe_var:-$exe_default}
  start=$(date +%s.%N)
  for seed in $seeds; do
    dir=$out/$name/seed$seed
    mkdir -p "$dir"
    # shellcheck disable=SC2086
    "$exe" -in "$root/input/impact_plate/in.impact_plate" -var seed "$seed" -var out "$dir" $vars \
        -var preset full -log none > "$dir/screen.txt" 2>&1 || { echo "plate_product: $name seed $seed failed (see $dir/screen.txt)"; exit 1; }
  done
  wall=$(echo "$(date +%s.%N) - $start" | bc)
  "$post" batch "$out/$name" --sieves $sieves --csv "$out/$name.csv" > /dev/null
  # Breakage events per run, mean ± 95 % CI with the same Student t as crush-post (from its table).
  events=$(for seed in $seeds; do grep -c ",breakage," "$out/$name/seed$seed/events.csv" || true; done)
  awk -F, -v name="$name" -v wall="$wall" -v events="$events" '
    /^#/ { next }
    !header { for (i = 1; i <= NF; i++) col[$i] = i; header = 1; next }
    function pm(key, scale) { return sprintf("%.4g ± %.3g", $col[key "_mean"] * scale, $col[key "_ci95"] * scale) }
    { n = split(events, e, "\n"); s = 0; for (i = 1; i <= n; i++) s += e[i]
      printf "%-12s %5d %8.1f %-18s %-18s %-16s %-16s %-16s %-16s %-16s %-16s %-16s %-14s %-14s\n", name, $col["runs"], wall,
        sprintf("%.3g (mean)", s / n), pm("count", 1), pm("fines_mass_kg", 100 / 0.009),
        pm("passing_0.85", 1), pm("passing_2.36", 1), pm("passing_3.35", 1), pm("passing_4.75", 1), pm("passing_9.5", 1),
        pm("largest_mm", 1), pm("eta", 1), pm("e_dissipated_J_per_kg", 1) }' "$out/$name.csv"
done
