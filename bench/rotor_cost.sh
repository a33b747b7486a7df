#!/bin/bash
# Cost of the rotary scene's rotor, the rotary deck input/rotary_impact/in.rotary_impact (particle 7
# polyhedron of docs/model.md §4, breakage on, 1000 rpm) with -var rotor:
#   static     the pipes never move (the cost floor; its particle is not flung, so it runs fewer steps)
#   reference  body and pipes turned every step by fix move/mesh (the plain LIGGGHTS way)
#   fast       the default: static body with a surface velocity, pipes turned by fix crush/rotor
# Same seed, serially, one after the other; LIGGGHTS's loop time summed over the deck's run chunks.
#   bench/rotor_cost.sh [EXE] [TEND] [SEED] [ROTORS] [-- DECK VARIABLES]
#     EXE build/liggghts-crush, TEND 0.2 (the deck's clock starts with the fall, ~0.1 s), SEED 1,
#     ROTORS "static reference fast". TEND 0.5 is the whole main scene (it stops once every body is at
#     rest). Arguments after -- go to every run (e.g. -- -var fast 1 for the quick preset).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=$(realpath "${1:-$root/build/liggghts-crush}") tend=${2:-0.2} seed=${3:-1} rotors=${4:-static reference fast}
shift $(( $# < 4 ? $# : 4 )) || true
[[ ${1:-} == -- ]] && shift
[[ -x $exe ]] || { echo "rotor_cost: no executable $exe (build target liggghts-crush)"; exit 2; }
out=$(mktemp -d /tmp/rotor_cost.XXXXXX)
declare -A per_step loop_s
for rotor in $rotors; do
  mkdir -p "$out/$rotor"
  (cd "$root" && "$exe" -in input/rotary_impact/in.rotary_impact -var rotor "$rotor" -var tend "$tend" -var seed "$seed" \
     -var dump_dt 1 -var out "$out/$rotor" "$@" -var preset full -log "$out/$rotor/log.liggghts" -screen "$out/$rotor/screen.txt")
  read -r loop steps < <(awk '/^Loop time of/ { t += $4; n += $9 } END { print t, n }' "$out/$rotor/log.liggghts")
  loop_s[$rotor]=$loop
  per_step[$rotor]=$(awk -v t="$loop" -v n="$steps" 'BEGIN { printf "%.3f", 1e6 * t / n }')
  end=$(grep -a "^progress: t = " "$out/$rotor/log.liggghts" | tail -1 | grep -o "t = [0-9.]* s" || true)
  printf "%-9s %9d steps to %s, loop %8.2f s, %7s us/step\n" "$rotor" "$steps" "${end#t = }" "$loop" "${per_step[$rotor]}"
done
ratio() {  # ratio NAME A B: A/B of per-step cost and of loop time, when both ran
  [[ -n ${per_step[$2]:-} && -n ${per_step[$3]:-} ]] || return 0
  awk -v n="$1" -v a="${per_step[$2]}" -v b="${per_step[$3]}" -v ta="${loop_s[$2]}" -v tb="${loop_s[$3]}" \
    'BEGIN { printf "%-18s per step %.2f, whole run %.2f\n", n, a / b, ta / tb }'
}
ratio reference/static reference static
ratio fast/static fast static
ratio reference/fast reference fast
echo "logs under $out"
