#!/bin/bash
# Energy budget of a deck (docs/model.md §8), read from its timeseries.txt by column name: at every
# row energy_residual = |input − accounted| / input ≤ LIMIT (default 0.01), and the net energy
# breakage took out of the contacts (e_fracture = lost − created) is ≥ 0 when FRACTURE is "positive"
# (default; "any" only reports it). Prints the largest residual and the budget of the last row.
#   scene_energy_budget.sh EXE OUT DECK LIMIT FRACTURE [DECK ARGUMENTS...]
source "$(dirname "$0")/scene_lib.sh"
exe=$1 out=$2 deck=$3 limit=$4 fracture=$5; shift 5
run_deck "$exe" "$deck" "$out" "$@"
awk -v limit="$limit" -v fracture="$fracture" '
  # The header row "# name(unit) ...": a column is found by its name without the unit.
  /^#/ { for (i = 2; i <= NF; i++) { name = $i; sub(/\(.*/, "", name); col[name] = i - 1 }; next }
  function field(name) { if (!(name in col)) { print "FAIL: no column " name; failed = 1; exit 1 }; return $col[name] }
  { rows++; r = field("energy_residual"); if (r > worst) { worst = r; at = field("time") }
    f = field("e_fracture"); if (f < low) low = f
    input = field("e_input"); if (rows == 1) first = input
    if (!(r <= limit)) bad_rows++ }
  END { if (failed) exit 1
    if (rows < 10) { print "FAIL: only " rows " rows"; exit 1 }
    printf "%d rows: largest energy_residual %.3g at t = %s s (limit %s); lowest e_fracture %.4g J/kg\n", rows, worst, at, limit, low
    printf "last row (J/kg): input %s = kinetic %s + potential %s + elastic %s + hysteresis %s + friction %s + fracture %s (lost %s - created %s) + fines %s\n", \
      field("e_input"), field("e_kinetic"), field("e_potential"), field("e_elastic"), field("e_hysteresis"), \
      field("e_friction"), field("e_fracture"), field("e_lost"), field("e_created"), field("e_fines")
    bad = 0
    if (bad_rows) { print "FAIL: " bad_rows " rows with energy_residual above " limit; bad = 1 }
    if (fracture == "positive" && low < -1e-9 * first) { print "FAIL: e_fracture below 0 (breakage created stored energy)"; bad = 1 }
    exit bad }' "$out/timeseries.txt"
echo "scene_energy_budget: pass"
