#!/bin/bash
# Per-step cost of the feed particle's clump (docs/model.md §3.10): the impact plate deck run three
# times, with today's clump (feed_clump cover, 20 spheres), the cover at 40 and the surface-reaching
# clump (feed_clump surface, 40 spheres), the same seed, shape, preset and end time; one run each.
# Prints the steps, the CPU time of each run (user + system), the LIGGGHTS loop time per step and
# the ratios of surface-40 to both covers. With breakage no (default) the particle bounces off
# whole, so the cost is that of its clump alone; breakage yes adds its fragments, built by
# FRAGMENT_CLUMP (fragment_clump, default cover).
#   bench/clump_cost.sh [EXE] [BREAKAGE yes|no] [TEND s] [SHAPE] [FRAGMENT_CLUMP cover|surface]
#   (defaults: build/liggghts-crush no 0.004 5 cover)
# Not -screen none: LIGGGHTS 3.8.0 writes to the screen while it reads a mesh, and crashes without one.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=$(realpath "${1:-$root/build/liggghts-crush}") breakage=${2:-no} tend=${3:-0.004} shape=${4:-5}
fragment_clump=${5:-cover}
cd "$root"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "clump_cost: impact plate, shape $shape, breakage $breakage (fragments $fragment_clump), tend $tend s, $(basename "$exe"), serial"
declare -A cpu per_step
for run in "cover 20" "cover 40" "surface 40"; do
  set -- $run
  name=$1-$2
  /usr/bin/time -f "%U %S" -o "$tmp/$name.time" "$exe" -in input/impact_plate/in.impact_plate \
      -var shape "$shape" -var seed 1 -var tend "$tend" -var breakage "$breakage" -var dump_dt 1 \
      -var feed_clump "$1" -var feed_spheres "$2" -var fragment_clump "$fragment_clump" -var out "$tmp/$name" -log "$tmp/$name.log" -echo none > "$tmp/$name.out"
  cpu[$name]=$(awk '{ print $1 + $2 }' "$tmp/$name.time")
  read -r steps loop < <(awk '/^Loop time of/ { t += $4; s += $9 } END { print s, t }' "$tmp/$name.log")
  per_step[$name]=$(awk -v t="$loop" -v s="$steps" 'BEGIN { print 1e6 * t / s }')
  grep -m1 "^crush/feed: particle" "$tmp/$name.log" | sed 's/^/  /' | cut -c1-200
  awk -v n="$name" -v s="$steps" -v c="${cpu[$name]}" -v p="${per_step[$name]}" \
    'BEGIN { printf "  %-11s %7d steps, CPU %7.2f s, loop %7.2f us per step\n", n, s, c, p }'
done
for base in cover-20 cover-40; do
  awk -v b="$base" -v c0="${cpu[$base]}" -v c1="${cpu[surface-40]}" -v p0="${per_step[$base]}" -v p1="${per_step[surface-40]}" \
    'BEGIN { printf "  ratio surface-40 / %s: CPU time %.2f, loop time per step %.2f\n", b, c1 / c0, p1 / p0 }'
done
