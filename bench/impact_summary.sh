#!/bin/bash
# What a rotary run did before and at its first breakage: per run folder (timeseries.txt and
# events.csv of input/rotary_impact/in.rotary_impact) the time and speed of the tracked particle
# when it first passes r = R (the rotor rim is at 0.2 m; default R 0.21 m), and the time, specific
# contact energy e_c (J/kg), t10 (%) and fragment count of the first breakage event. One CSV row
# per folder on stdout.
#   bench/impact_summary.sh [--radius R] LABEL=DIR ...
set -euo pipefail
radius=0.21
[[ ${1:-} == --radius ]] && { radius=$2; shift 2; }
echo "run,exit_time_s,exit_speed_m_per_s,first_breakage_time_s,first_breakage_e_c_J_per_kg,first_breakage_t10_percent,first_breakage_fragments,breakage_events"
for spec in "$@"; do
  label=${spec%%=*} dir=${spec#*=}
  exit_row=$(awk -v R="$radius" '!/^#/ && sqrt($11 * $11 + $12 * $12) > R { print $1 "," $14; exit }' "$dir/timeseries.txt")
  first=$(awk -F, 'NR > 2 && $3 == "breakage" { n++; if (n == 1) row = $1 "," $7 "," $11 "," $12 } END { print (row == "" ? ",,," : row) "," n + 0 }' "$dir/events.csv")
  echo "$label,${exit_row:-,},$first"
done
