#!/bin/bash
# What a user reads on screen: the impact plate (breakage, so the timestep falls between progress
# lines) prints its timesteps in 4 significant digits (the deck's `timestep ... (critical time ...)`
# line and the `dt` of every progress line), and LIGGGHTS's multisphere energy warning, which LIGGGHTS
# repeats at every run, appears once.
#   scene_messages.sh EXE OUT
source "$(dirname "$0")/scene_lib.sh"
exe=$1 out=$2
run_deck "$exe" input/impact_plate/in.impact_plate "$out" -var tend 0.0006 -var progress_dt 1e-4 \
  -var dump_dt 1
log=$out/log.liggghts
warnings=$(grep -c "WARNING: Energy calculated for multisphere" "$log" || true)
((warnings == 1)) || fail "the multisphere energy warning appears $warnings times, not once"
# Significant digits of a number as printed (mantissa digits without leading zeros).
digits() { local m=${1%%[eE]*}; m=${m//[-.]/}; m=${m##+(0)}; echo ${#m}; }
shopt -s extglob
read -r dt crit < <(sed -n -E 's/^impact_plate: .*timestep ([^ ]+) s \(critical time ([^ ]+) s\).*/\1 \2/p' "$log" | head -1)
[[ -n $dt ]] || fail "no 'timestep ... (critical time ...)' line"
for x in $dt $crit; do (($(digits "$x") <= 4)) || fail "'$x' in the timestep line has more than 4 digits"; done
mapfile -t steps < <(sed -n -E 's/^progress: .*, dt ([^ ]+) s,.*/\1/p' "$log")
((${#steps[@]} >= 3)) || fail "only ${#steps[@]} progress lines"
for x in "${steps[@]}"; do (($(digits "$x") <= 4)) || fail "progress dt '$x' has more than 4 digits"; done
distinct=$(printf '%s\n' "${steps[@]}" | sort -u | wc -l)
((distinct >= 2)) || fail "the timestep never changed (${steps[*]}): the test needs a breakage"
echo "timestep $dt s, critical $crit s; progress dt: ${steps[*]}; warning shown once"
echo "scene_messages: pass"
