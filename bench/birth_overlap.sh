#!/bin/bash
# Birth overlaps before and after (docs/model.md §3.6): the plate and rotary decks over seeds, at a
# preset, with one build of liggghts-crush, labelled (e.g. before / after). Per run: the events
# whose e_c jumped by more than 2 x the fracture energy in one step (crush-post's count), the
# breakage events, fragments, fines %, t10, passing at the plate's sieves, largest fragment, mass
# above 10 mm, eta, dissipated energy, CPU time, the worst energy-budget residual and the mass
# balance. Appends the rows to RESULTS/samples.csv; --compare writes, per scene and preset, the
# means with 95 % intervals and the difference after - before (Welch) with bench/compare_settings.
#
#   bench/birth_overlap.sh --label NAME [--build DIR] [--scene plate|rotary] [--preset P]
#                          [--seeds "1 2 ..."] [--runs DIR] [--results DIR] [--jobs N]
#                          [--extra "-var NAME VALUE ..."] [--collect]
#   bench/birth_overlap.sh --compare [--results DIR]
#
# Defaults: build/, plate, recommended, seeds 1..20 (plate) or 1..10 (rotary), runs under
# out/birth_overlap, results in bench/results/birth_overlap, jobs 1; --extra adds deck variables
# (e.g. "-var settle 0.1": stop 0.1 s after the last breakage, for the rotary deck's full preset);
# --collect only gathers the finished runs. A run whose folder holds
# cpu.txt is not run again. CPU time is user + system (the machine may be shared).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build scene=plate preset=recommended seeds="" label="" compare=0 jobs=1 extra="" collect=0
runs=$root/out/birth_overlap results=$root/bench/results/birth_overlap
while (($#)); do
  case $1 in
    --label) label=$2; shift 2 ;;
    --build) build=$(cd "$2" && pwd); shift 2 ;;
    --scene) scene=$2; shift 2 ;;
    --preset) preset=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --results) results=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --extra) extra=$2; shift 2 ;;
    --collect) collect=1; shift ;;
    --compare) compare=1; shift ;;
    *) echo "birth_overlap: unknown option '$1'; allowed: --label, --build, --scene, --preset, --seeds, --runs, --results, --jobs, --extra, --collect, --compare" >&2; exit 2 ;;
  esac
done
sieves="0.85 2.36 3.35 4.75 9.5 10"
columns="setting,seed,cpu_s,steps,jump_events,breakage_events,count,fines_percent,t10_percent,largest_mm,above_10mm_percent,eta,e_dissipated_J_per_kg,energy_residual_max,mass_error"
columns+=$(printf ',passing_%s' $sieves)
mkdir -p "$results"

if ((compare)); then
  [[ -x $build/bench/compare_settings ]] || { echo "birth_overlap: $build/bench/compare_settings is missing" >&2; exit 1; }
  samples=$results/samples.csv
  for key in $(awk -F, 'NR > 1 { print $1 }' "$samples" | sed -E 's/^[^:]*://' | sort -u); do
    table=$results/${key//:/_}
    # compare_settings wants setting,seed,cpu_s,steps,<measures>,passing_<mm>: drop scene/preset from the name.
    awk -F, -v key="$key" 'NR == 1 { print; next } { split($1, p, ":"); if (p[2] ":" p[3] == key) { $1 = p[1]; print } }' OFS=, \
        "$samples" > "$table.samples.csv"
    "$build/bench/compare_settings" "$table.samples.csv" before "$table"
    echo "birth_overlap: $table.md"
  done
  exit 0
fi

[[ -n $label ]] || { echo "birth_overlap: --label NAME is required (e.g. before, after)" >&2; exit 2; }
case $scene in
  plate) deck=$root/input/impact_plate/in.impact_plate; seeds=${seeds:-$(seq -s' ' 1 20)} ;;
  rotary) deck=$root/input/rotary_impact/in.rotary_impact; seeds=${seeds:-$(seq -s' ' 1 10)} ;;
  *) echo "birth_overlap: --scene $scene is not allowed; allowed: plate, rotary" >&2; exit 2 ;;
esac
for tool in "$build/liggghts-crush" "$build/crush-post"; do
  [[ -x $tool ]] || { echo "birth_overlap: $tool is missing; build the project first" >&2; exit 1; }
done

run_one() {
  local seed=$1 dir=$runs/$label/$scene/$preset/seed$1
  [[ -f $dir/cpu.txt ]] && return 0
  rm -rf "$dir" && mkdir -p "$dir"
  if (cd "$root" && /usr/bin/time -f "%e %U %S" -o "$dir/time.tmp" "$build/liggghts-crush" -in "$deck" \
        -var seed "$seed" -var out "$dir" -var preset "$preset" $extra -log none > "$dir/screen.txt" 2>&1); then
    read -r wall user system < "$dir/time.tmp"
    awk -v u="$user" -v s="$system" 'BEGIN { print u + s }' > "$dir/cpu.txt"
    echo "birth_overlap: $label $scene $preset seed $seed: $(cat "$dir/cpu.txt") s CPU, $wall s wall"
  else
    echo "birth_overlap: $label $scene $preset seed $seed FAILED (see $dir/screen.txt)" >&2
  fi
}
export -f run_one
export runs label scene preset deck build root extra
((collect)) || printf "%s\n" $seeds | xargs -r -P "$jobs" -I{} bash -c 'run_one {}'

# A JSON number of product.json by key (top level), empty when null.
json_value() { grep -E "^  \"$1\":" "$2" | sed -E 's/.*: *([^,]*),?$/\1/; s/^null$//'; }
# The % passing sieve S (mm) of product.json (each passing entry: "percent", then "sieve_mm").
passing_at() {
  awk -v s="$1" '/"percent":/ { gsub(/[",]/, ""); p = $2 } /"sieve_mm":/ { gsub(/[",]/, ""); if ($2 + 0 == s + 0) print p }' "$2" | head -1
}
# The largest value of a column of the run's time series, by its header name.
series_max() {
  awk -v name="$1" 'index($0, "#") == 1 { n = split(substr($0, 2), h, " "); for (i = 1; i <= n; i++) { sub(/\(.*$/, "", h[i]); if (h[i] == name) c = i }; next }
    c && $c + 0 > m { m = $c + 0 } END { print (c ? m : "") }' "$2"
}
samples=$results/samples.csv
[[ -f $samples ]] || echo "$columns" > "$samples"
for seed in $seeds; do
  dir=$runs/$label/$scene/$preset/seed$seed
  [[ -f $dir/cpu.txt && -f $dir/ledger.csv ]] || continue
  key="$label:$scene:$preset"
  grep -q "^$key,$seed," "$samples" && continue
  "$build/crush-post" product "$dir/ledger.csv" --sieves "${sieves// /,}" --json "$dir/product.json" > /dev/null
  steps=$(grep -so "step [0-9]*" "$dir/screen.txt" | tail -1 | cut -d" " -f2 || true)
  feed=$(json_value feed_mass_kg "$dir/product.json") fines=$(json_value fines_mass_kg "$dir/product.json")
  mass_error=$(awk -F, 'NR > 2 { m += $5 } NR == 1 { for (i = 1; i <= NF; i++) if ($i ~ /^feed_mass=/) { split($i, a, "="); f = a[2] } }
                        END { printf "%.3g", (m - f) / f }' FS='[ ,]' "$dir/ledger.csv" 2> /dev/null || true)
  row="$key,$seed,$(cat "$dir/cpu.txt"),${steps:-}"
  for k in jump_events breakage_events count; do row+=",$(json_value "$k" "$dir/product.json")"; done
  row+=",$(awk -v a="$fines" -v b="$feed" 'BEGIN { print 100 * a / b }')"
  row+=",$(json_value t10_percent "$dir/product.json"),$(json_value largest_mm "$dir/product.json")"
  row+=",$(awk -v p="$(passing_at 10 "$dir/product.json")" 'BEGIN { print 100 - p }')"
  row+=",$(json_value eta "$dir/product.json"),$(json_value e_dissipated_J_per_kg "$dir/product.json")"
  row+=",$(series_max energy_residual "$dir/timeseries.txt"),$mass_error"
  for s in $sieves; do
    row+=",$(passing_at "$s" "$dir/product.json")"
  done
  echo "$row" >> "$samples"
done
echo "birth_overlap: $samples"
