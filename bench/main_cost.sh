#!/bin/bash
# Cost of the main scene (the demo: input/rotary_impact/in.rotary_impact at the decks' default,
# the recommended preset, particle 7, 1000 rpm, to the end) for builds or settings side by side:
# each LABEL's runs over the same seeds, one run at a time, the cost of a run its CPU time
# (user + system), then the product of every LABEL against the first (bench/compare_settings:
# means with 95 % CIs, the difference with its CI and Welch's p of eta, t10, largest, count,
# dissipated energy, and the passing curve).
#
#   bench/main_cost.sh [--seeds "1 2 ..."] [--runs DIR] [--results DIR] LABEL=EXE[:VARS] ...
#
# LABEL=EXE runs EXE (a liggghts-crush) for LABEL, with the deck variables VARS if given after a
# colon (e.g. ceiling_8=build/liggghts-crush:"-var dt_ceiling 8"). Defaults: seeds 1..10, runs
# under out/main_cost/runs/LABEL/seedN, results (LABEL's samples, main_cost.csv, .md) in
# out/main_cost/results. A run whose cpu.txt exists is not run again. Timings compare only runs
# of one sitting on one machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seeds=$(seq -s' ' 1 10) runs=$root/out/main_cost/runs results=$root/out/main_cost/results
while [[ ${1:-} == --* ]]; do
  case $1 in
    --seeds) seeds=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --results) results=$2; shift 2 ;;
    *) echo "main_cost: unknown option '$1'; allowed: --seeds, --runs, --results" >&2; exit 2 ;;
  esac
done
(($#)) || { echo "main_cost: give at least one LABEL=EXE[:VARS]" >&2; exit 2; }
post=$root/build/crush-post compare=$root/build/bench/compare_settings
for tool in "$post" "$compare"; do
  [[ -x $tool ]] || { echo "main_cost: $tool is missing; build the project first" >&2; exit 1; }
done
labels=()
for spec in "$@"; do
  label=${spec%%=*} rest=${spec#*=}
  exe=${rest%%:*} vars=""
  [[ $rest == *:* ]] && vars=${rest#*:}
  [[ -x $exe ]] || { echo "main_cost: $label: no executable $exe" >&2; exit 2; }
  labels+=("$label")
  for seed in $seeds; do
    dir=$runs/$label/seed$seed
    [[ -f $dir/cpu.txt ]] && continue
    rm -rf "$dir" && mkdir -p "$dir"
    # shellcheck disable=SC2086
    if (cd "$root" && /usr/bin/time -f "%e %U %S" -o "$dir/time.txt" "$exe" -in input/rotary_impact/in.rotary_impact \
          -var rpm 1000 -var shape 7 -var seed "$seed" $vars -var out "$dir" -log none > "$dir/screen.txt" 2>&1); then
      awk '{ print $2 + $3 }' "$dir/time.txt" > "$dir/cpu.txt"
      echo "main_cost: $label seed $seed: $(cat "$dir/cpu.txt") s CPU ($(cut -d' ' -f1 "$dir/time.txt") s wall)"
    else
      echo "main_cost: $label seed $seed FAILED (see $dir/screen.txt)" >&2
    fi
  done
done

# One row per run: CPU, steps, product measures, passing at the sieves (bench/product_row.sh).
# shellcheck source=bench/product_row.sh
source "$root/bench/product_row.sh"
sieves=0.85,1.18,1.7,2.36,3.35,4.75,6.7,9.5,13.2,16
mkdir -p "$results"
samples=$results/main_cost_samples.csv
{
  product_header "$sieves"
  for label in "${labels[@]}"; do
    for seed in $seeds; do
      dir=$runs/$label/seed$seed
      if [[ -f $dir/ledger.csv && -f $dir/cpu.txt ]]; then product_row "$post" "$sieves" "$label" "$seed" "$dir"; fi
    done
  done
} > "$samples.tmp"
mv "$samples.tmp" "$samples"
"$compare" "$samples" "${labels[0]}" "$results/main_cost"
cat "$results/main_cost.md"
