#!/bin/bash
# Energy budget of a deck (docs/model.md §8), read from its timeseries.txt by column name, recomputed
# here from its component columns rather than taken from the deck's own energy_residual:
#  - at every row accounted = kinetic − Verlet's offset + potential + elastic + hysteresis + friction + (lost − created)
#    + fines, and |input − accounted| / input ≤ LIMIT (default 0.01); the deck's energy_residual
#    (which sums the contacts' work W instead of its parts) agrees with it within 1e-6;
#  - e_fracture = e_lost − e_created, and it is ≥ 0 when FRACTURE is "positive" (breakage takes
#    energy out of the contacts; "any" only reports it);
#  - the input changes only by the work of the walls: e_input − e_walls is the same on every row;
#  - WALLS "static:SPEED": nothing moves the walls, so their work is 0 on every row and the input is
#    the kinetic energy of a particle shot at SPEED m/s, SPEED²/2 J/kg (within 1e-6: the one step
#    before the start of the contact phase); "moving": the walls did positive work by the end.
# Prints the largest residual and the budget of the last row.
#   scene_energy_budget.sh EXE OUT DECK LIMIT FRACTURE WALLS [DECK ARGUMENTS...]
source "$(dirname "$0")/scene_lib.sh"
exe=$1 out=$2 deck=$3 limit=$4 fracture=$5 walls=$6; shift 6
run_deck "$exe" "$deck" "$out" "$@"
awk -v limit="$limit" -v fracture="$fracture" -v walls="$walls" "$by_name"'
  function abs(x) { return x < 0 ? -x : x }
  /^#/ { header(); next }
  { rows++
    input = field("e_input"); w = field("e_walls"); lost = field("e_lost"); created = field("e_created")
    accounted = field("e_kinetic") - field("e_verlet") + field("e_potential") + field("e_elastic") + field("e_hysteresis") + \
                field("e_friction") + lost - created + field("e_fines")
    r = abs(input - accounted) / input
    if (r > worst) { worst = r; at = field("time") }
    if (!(r <= limit)) bad_rows++
    if (abs(r - field("energy_residual")) > 1e-6) { if (!deck_differs) deck_differs = field("time") }
    f = field("e_fracture"); if (rows == 1 || f < low) low = f
    # the columns have 10 significant digits: a printed value is within 5e-10 of itself (relative),
    # so a sum or difference of printed values is exact to 1e-9 of the magnitudes it is made of
    if (abs(f - (lost - created)) > 1e-9 * input + 1e-9 * (abs(f) + abs(lost) + abs(created))) fracture_differs++
    start = input - w; if (rows == 1) { first = start; scale = input; first_sum = abs(input) + abs(w) }
    if (abs(start - first) > 1e-9 * scale + 1e-9 * (abs(input) + abs(w) + first_sum)) input_moves++
    if (abs(w) > 1e-12 * input) wall_work_rows++
    last_walls = w }
  END { if (failed) exit 1
    if (rows < 10) { print "FAIL: only " rows " rows"; exit 1 }
    printf "%d rows: largest residual recomputed from the components %.3g at t = %s s (limit %s); lowest e_fracture %.4g J/kg\n", \
      rows, worst, at, limit, low
    printf "last row (J/kg): input %s = kinetic %s + potential %s + elastic %s + hysteresis %s + friction %s + fracture %s (lost %s - created %s) + fines %s; walls %s\n", \
      field("e_input"), field("e_kinetic"), field("e_potential"), field("e_elastic"), field("e_hysteresis"), \
      field("e_friction"), field("e_fracture"), field("e_lost"), field("e_created"), field("e_fines"), last_walls
    bad = 0
    if (bad_rows) { print "FAIL: " bad_rows " rows with a residual above " limit; bad = 1 }
    if (deck_differs) { print "FAIL: the deck'"'"'s energy_residual differs from the components'"'"' at t = " deck_differs " s"; bad = 1 }
    if (fracture_differs) { print "FAIL: e_fracture is not e_lost - e_created on " fracture_differs " rows"; bad = 1 }
    if (fracture == "positive" && low < -1e-9 * first) { print "FAIL: e_fracture below 0 (breakage created stored energy)"; bad = 1 }
    if (input_moves) { print "FAIL: e_input - e_walls changes on " input_moves " rows (the input changed by more than the walls'"'"' work)"; bad = 1 }
    if (walls ~ /^static:/) {
      speed = substr(walls, 8); expected = speed * speed / 2
      printf "static walls: work 0 on %d of %d rows; input %.10g J/kg, speed^2/2 = %.10g J/kg\n", rows - wall_work_rows, rows, first, expected
      if (wall_work_rows) { print "FAIL: static walls did work on " wall_work_rows " rows"; bad = 1 }
      if (abs(first - expected) > 1e-6 * expected) { print "FAIL: the input is not the kinetic energy speed^2/2 of the shot"; bad = 1 }
    } else if (walls == "moving") {
      printf "moving walls: %.6g J/kg of work by the end\n", last_walls
      if (!(last_walls > 0)) { print "FAIL: the moving walls did no positive work"; bad = 1 }
    } else { print "FAIL: WALLS must be static:SPEED or moving, not " walls; bad = 1 }
    exit bad }' "$out/timeseries.txt"
echo "scene_energy_budget: pass"
