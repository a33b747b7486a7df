#!/bin/bash
# Per-step cost of the rotary scene's rotor (issue 9): the rotary deck (copy in bench/rotor/, SPEC
# particle 7 polyhedron, breakage on, 1000 rpm) with the pipes (a) static, (b) turned every step by
# fix move/mesh (reference), (c) turned by fix crush/rotor (fast: exact while a body can reach the
# rotor, held otherwise), same seed, same simulated time, serially, one after the other; LIGGGHTS's
# loop time summed over the deck's run chunks, per step, and the ratios.
#   bench/rotor_cost.sh [EXE] [TEND] [SEED]   (defaults: build/liggghts-crush 0.2 1; the clock of the deck starts with the fall, ~0.1 s)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=$(realpath "${1:-$root/build/liggghts-crush}") tend=${2:-0.2} seed=${3:-1}
[[ -x $exe ]] || { echo "rotor_cost: no executable $exe (build target liggghts-crush)"; exit 2; }
out=$(mktemp -d /tmp/rotor_cost.XXXXXX)
declare -A per_step
for rotor in static reference fast; do
  mkdir -p "$out/$rotor"
  (cd "$root" && "$exe" -in bench/rotor/in.rotary_impact -var rotor $rotor -var tend "$tend" -var seed "$seed" \
     -var dump_dt 1 -var out "$out/$rotor" -log "$out/$rotor/log.liggghts" -screen "$out/$rotor/screen.txt")
  read -r loop steps < <(awk '/^Loop time of/ { t += $4; n += $9 } END { print t, n }' "$out/$rotor/log.liggghts")
  per_step[$rotor]=$(awk -v t="$loop" -v n="$steps" 'BEGIN { printf "%.3f", 1e6 * t / n }')
  held=$(grep -a -o "^crush/rotor held [0-9.e+]*" "$out/$rotor/log.liggghts" | tail -1 || true)
  printf "%-9s %8d steps, loop %7.2f s, %7s us/step %s\n" $rotor "$steps" "$loop" "${per_step[$rotor]}" "$held"
done
awk -v s="${per_step[static]}" -v r="${per_step[reference]}" -v f="${per_step[fast]}" 'BEGIN {
  printf "ratios: reference/static %.2f, fast/static %.2f, reference/fast %.2f\n", r / s, f / s, r / f }'
echo "logs under $out"
