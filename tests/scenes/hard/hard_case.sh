#!/bin/bash
# Stability on hard cases (label hard): short runs of the decks at the edge of what they allow.
#   hard_case.sh CASE EXE CRUSH_POST MPIRUN OUT
# Every case checks its run with check_run (below): no NaN or inf in timeseries.txt, ledger.csv and
# events.csv; no body through a mesh (the time series' lowest / farthest sphere at every row and the
# ledger's bodies on the right side of the plate or inside the chamber, their centre no deeper in
# a wall than their diagonal); no body lost; the ledger's mass balance (crush-post product, 1e-9)
# and fragments + fines = the mass fed (1e-9); the energy budget closed within 1 % at every row
# (energy_residual, docs/model.md §8). Each case also asserts that its hard condition happened:
#   rpm3000         rotary deck at 3000 rpm (quick preset; the deck allows up to 5000 rpm, its rim
#                   check passes): the particle leaves the rotor faster than the rim and breaks
#   stiff_unloading e = 0.02 for both limestone pairs (K_nu = 2500 K_nl): the deck's critical time is
#                   the one of e = 0.02, a sphere rebounds from the plate at 0.02 of its speed, and
#                   the polyhedron breaks
#   light_fragments a 50 m/s plate impact with min_size 1 mm (softening 0.1): a fragment in the
#                   ledger has at most 1 % of its parent's mass (the fed body, or a body that broke:
#                   density x pi/6 x its size in events.csv cubed)
#   glancing        plate impact at 80 degrees from the normal at 150 m/s: the approach measured from
#                   the time series is at 80 degrees, the particle touches the plate and breaks
#   same_step_ranks two equally strong particles (sigma2 1e-8) on the plate mirrored about x = 0 on
#                   2 ranks (processors 2 1 1, in.twin_plate): events.csv has the breakage of both in the same step, the ledger puts their
#                   fragments and fines on the two sides of x = 0
#   pile            27 weak bodies thrown onto the chamber floor break as they land (in.pile): at
#                   the end a dense pile of fragments settling (slower than 0.2 m/s), in several
#                   layers (bodies resting on others, not on the floor)
#   stowaway        a body riding in the corner of another's polyhedron, clear of its spheres, when
#                   that one breaks (tests/scenes/breakage/in.stowaway): no event with a one-step
#                   jump of e_c above 2 x the fracture energy, no contact born overlapping, the
#                   budget within 1e-4, and the same events and ledger on 2 ranks
#   cross_rank      40 m/s plate impact on 2 ranks split at x = 0, the particle at x = 0: fragments are
#                   created on their parent's rank with their centre in the other rank's sub-domain
#                   (the breakage fix says so) and none is lost
source "$(dirname "$0")/../scene_lib.sh"
case=$1 exe=$2 post=$3 mpirun_cmd=$4 out=$5
plate=input/impact_plate/in.impact_plate
rotary=input/rotary_impact/in.rotary_impact

# check_run DIR FEED_MASS GEOMETRY: the checks every case shares (above). GEOMETRY plate or chamber.
check_run() {
  local dir=$1 feed=$2 geometry=$3 f
  for f in timeseries.txt ledger.csv events.csv; do
    [[ -s $dir/$f ]] || fail "no $f"
    # Every field of every data row a finite number, but for the words of the formats.
    awk -F'[ ,]+' -v file="$f" '/^#/ || /^(kind|time),/ { next }
      { for (i = 1; i <= NF; i++) if ($i != "" && $i !~ /^(body|fines|retired|lost|damage|breakage)$/ &&
                                      $i !~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/) {
          print "FAIL: " file " line " NR " field " i ": " $i; exit 1 } }' "$dir/$f" || fail "a value in $f is not a finite number"
  done
  grep -q "^lost," "$dir/ledger.csv" && fail "bodies lost (left the box)"
  "$post" product "$dir/ledger.csv" > /dev/null || fail "crush-post refuses the ledger (mass balance)"
  # Fragments + fines against the mass fed; bodies on the right side of the meshes.
  awk -F, -v feed="$feed" -v geometry="$geometry" -v floor="$(tester chamber_floor_z)" \
      -v lid="$(tester chamber_lid_z)" -v wall="$(tester chamber_radius)" -v half="$(tester plate_half_size)" '
    NR == 1 { match($0, /feed_mass=[^ ]*/); header = substr($0, RSTART + 10, RLENGTH - 10) + 0; next }
    NR == 2 { next }
    { mass += $5; if ($1 == "fines") next; bodies++
      x = $12; y = $13; z = $14; r = sqrt(x * x + y * y)
      # Contact is by the clump spheres, so a polyhedron may reach into a wall by more than the
      # spheres overlap it; a body whose centre lies deeper than its diagonal is all inside.
      diag = sqrt($9^2 + $10^2 + $11^2)
      if (geometry == "plate" && x > -half && x < half && y > -half && y < half && z < -diag) {
        print "FAIL: body " $2 " at z = " z " m, through the plate top"; bad = 1 }
      if (geometry == "chamber" && (r >= wall + diag || z <= floor - diag || z >= lid + diag)) {
        print "FAIL: body " $2 " at r = " r " m, z = " z " m, outside the chamber"; bad = 1 } }
    END { d = mass - feed; if (d < 0) d = -d
      printf "ledger: %d bodies; fragments + fines %.15g kg, fed %.15g kg (header %.15g kg), difference %.2g\n", bodies, mass, feed, header, d / feed
      if (d > 1e-9 * feed) { print "FAIL: fragments + fines differ from the mass fed"; bad = 1 }
      d = header - feed; if (d < 0) d = -d; if (d > 1e-9 * feed) { print "FAIL: feed_mass of the ledger is not the mass fed"; bad = 1 }
      exit bad }' "$dir/ledger.csv" || fail "ledger"
  # Time series: the energy budget and the spheres' extent at every row.
  awk "$by_name"' /^#/ { header(); next }
    { rows++; r = field("energy_residual") + 0; if (r > worst) { worst = r; at = field("time") }
      if (!(r <= 0.01)) high++
      zmin = field("z_min"); zmax = field("z_max"); rmax = field("r_max")
      if (geometry == "plate" && rmax < half && zmin <= 0) { print "FAIL: t = " field("time") ": a sphere centre at z = " zmin " m, through the plate"; bad = 1 }
      if (geometry == "chamber" && (rmax >= wall || zmin <= floor || zmax >= lid)) {
        print "FAIL: t = " field("time") ": spheres out of the chamber (r_max " rmax ", z " zmin " to " zmax ")"; bad = 1 } }
    END { if (failed) exit 1
      printf "time series: %d rows, largest energy_residual %.3g at t = %s s\n", rows, worst, at
      if (rows < 5) { print "FAIL: only " rows " rows"; bad = 1 }
      if (high) { print "FAIL: " high " rows with energy_residual above 1 %"; bad = 1 }
      exit bad }' geometry="$geometry" half="$(tester plate_half_size)" floor="$(tester chamber_floor_z)" \
      lid="$(tester chamber_lid_z)" wall="$(tester chamber_radius)" "$dir/timeseries.txt" || fail "time series"
}

# fed_mass LOG COUNT: COUNT times the particle mass the deck printed ("particle M kg").
fed_mass() { awk -v n="$2" '{ if (match($0, /particle [0-9.eE+-]+ kg/)) { split(substr($0, RSTART, RLENGTH), w, " "); print n * w[2]; exit } }' "$1"; }

# breakages EVENTS: the number of breakage rows.
breakages() { awk -F, 'NR > 2 && $3 == "breakage"' "$1" | wc -l; }

case $case in
rpm3000)
  # The rim check of the rotary deck allows 3000 rpm at the quick preset's timestep.
  run_deck "$exe" $rotary "$out" -var rpm 3000 -var fast 1 -var tend 0.15 -var dump_dt 1 -var progress_dt 0.005
  check_run "$out" "$(fed_mass "$out/log.liggghts" 1)" chamber
  rim=$(awk -v R="$(tester rim_radius)" 'BEGIN { printf "%.6g", 3000 * 2 * 3.141592653589793 / 60 * R }')
  awk "$by_name"' /^#/ { header(); next } { v = field("v_max") + 0; if (v > vmax) vmax = v }
    END { if (failed) exit 1; printf "fastest sphere %.4g m/s, rim speed %s m/s\n", vmax, rim; exit !(vmax > rim) }' \
      rim="$rim" "$out/timeseries.txt" || fail "the particle did not reach the rim speed"
  (($(breakages "$out/events.csv") > 0)) || fail "the particle did not break"
  ;;
stiff_unloading)
  e=0.02
  run_deck "$exe" $plate "$out/sphere" -var particle sphere -var e_ll $e -var e_ls $e -var tend 8e-4 -var dump_dt 1
  # Rebound of the unbreakable sphere: vz after / vz before from the time series (the centre's
  # vertical speed from z1 between rows).
  awk "$by_name"' /^#/ { header(); next }
    { t = field("time"); z = field("z1"); if (n++) { v = (z - zp) / (t - tp); if (n == 2) v0 = v; last = v } tp = t; zp = z }
    END { if (failed) exit 1; ratio = -last / v0; printf "sphere: approach %.4g m/s, rebound %.4g m/s, ratio %.4g (e = %s)\n", v0, last, ratio, e
          exit !(ratio > 0.9 * e && ratio < 1.1 * e) }' e=$e "$out/sphere/timeseries.txt" || fail "the rebound is not e = $e"
  run_deck "$exe" $plate "$out" -var e_ll $e -var e_ls $e -var tend 1e-3 -var dump_dt 1
  check_run "$out" "$(fed_mass "$out/log.liggghts" 1)" plate
  # The deck's critical time 2 sqrt(m / K_nu) with K_nu = E L / e^2 of e = 0.02.
  awk -v e=$e '/^impact_plate: particle/ { m = $3; L = $6 / 1000; tc = $(NF - 1)
      want = 2 * sqrt(m / (1.54e10 * L / (e * e))); printf "critical time %s s, of e = %s: %.4g s\n", tc, e, want
      ok = (tc / want > 0.999 && tc / want < 1.001) }
    END { exit !ok }' "$out/log.liggghts" || fail "the timestep is not that of e = $e"
  (($(breakages "$out/events.csv") > 0)) || fail "the particle did not break"
  ;;
light_fragments)
  run_deck "$exe" $plate "$out" -var speed 50 -var min_size 1e-3 -var softening 0.1 -var tend 4e-4 -var dump_dt 1
  feed=$(fed_mass "$out/log.liggghts" 1)
  check_run "$out" "$feed" plate
  # Each fragment's parent: the fed body (feed mass) or a body that broke, of mass density x
  # pi/6 x size^3 (its breakage row in events.csv; size is the volume-equivalent diameter).
  awk -F, -v feed="$feed" 'FNR == 1 { file++ } FNR <= 2 { next }
    file == 1 && $3 == "breakage" { size[$4] = $6 }
    file == 2 && $1 != "fines" { n++; rho = $5 / $6
      m_parent = ($3 == 1) ? feed : rho * 3.141592653589793 / 6 * size[$3]^3
      if (!(m_parent > 0)) { print "FAIL: no breakage of parent " $3 " of body " $2; exit 1 }
      r = $5 / m_parent; if (!low || r < low) { low = r; id = $2; parent = $3; m = $5; mp = m_parent }
      if ($5 < lightest || !lightest) lightest = $5 }
    END { printf "%d fragments; lightest relative to its parent: body %s, %.4g kg = %.3g %% of body %s (%.4g kg); lightest %.4g kg = %.3g %% of the fed %.4g kg\n", \
            n, id, m, 100 * low, parent, mp, lightest, 100 * lightest / feed, feed
          exit !(n > 0 && low <= 0.01) }' "$out/events.csv" "$out/ledger.csv" || fail "no fragment 100 times lighter than its parent"
  ;;
glancing)
  angle=80
  run_deck "$exe" $plate "$out" -var speed 150 -var angle $angle -var softening 0.1 -var tend 6e-4 -var series_dt 2e-6 -var dump_dt 1
  check_run "$out" "$(fed_mass "$out/log.liggghts" 1)" plate
  # The approach between the first two rows (before the contact): its angle from the normal (z).
  awk "$by_name"' /^#/ { header(); next }
    { n++; if (n == 1) { x0 = field("x1"); z0 = field("z1") } if (n == 2) { dx = field("x1") - x0; dz = z0 - field("z1") }
      f = field("peak_normal_force") + 0; if (f > fmax) fmax = f }
    END { if (failed) exit 1; a = atan2(dx, dz) * 45 / atan2(1, 1)
          printf "approach at %.3f degrees from the plate normal (asked %s), largest normal force %.4g N\n", a, angle, fmax
          exit !(a > angle - 0.5 && a < angle + 0.5 && fmax > 0) }' angle=$angle "$out/timeseries.txt" || fail "not a glancing impact at $angle degrees"
  (($(breakages "$out/events.csv") > 0)) || fail "the particle did not break"
  ;;
same_step_ranks)
  run_deck "$mpirun_cmd -np 2 $exe" tests/scenes/hard/in.twin_plate "$out" -var softening 0.1
  grep -q "2 by 1 by 1 MPI processor grid" "$out/log.liggghts" || fail "not on 2 ranks split along x"
  check_run "$out" "$(fed_mass "$out/log.liggghts" 2)" plate
  # The first breakage of each fed body (ids 1, 2); where their fines rows and fragments are.
  awk -F, 'FNR == 1 { file++ } FNR <= 2 { next }
    file == 1 && $3 == "breakage" && $5 == 0 { step[$4] = $2 }
    file == 2 && ($2 == 1 || $2 == 2) && $1 == "fines" { if ($12 < 0) left[$2]++; else right[$2]++ }
    file == 2 && ($3 == 1 || $3 == 2) && $1 != "fines" { if ($12 < 0) left[$3]++; else right[$3]++ }
    END { printf "body 1 broke at step %s (fines and fragments: %d at x < 0, %d at x > 0), body 2 at step %s (%d, %d)\n", \
            step[1], left[1], right[1], step[2], left[2], right[2]
          if (step[1] == "" || step[1] != step[2]) { print "FAIL: not in the same step"; exit 1 }
          if (!left[1] || !right[2]) { print "FAIL: the two breakages are not on the two sides of x = 0"; exit 1 } }' \
      "$out/events.csv" "$out/ledger.csv" || fail "no two breakages in the same step on different ranks"
  ;;
pile)
  run_deck "$exe" tests/scenes/hard/in.pile "$out" -var softening 0.01
  feed=$(awk '/^pile: [0-9]+ bodies/ { printf "%.17g", $2 * $5; exit }' "$out/log.liggghts")
  check_run "$out" "$feed" chamber
  (($(breakages "$out/events.csv") > 0)) || fail "nothing broke in the pile"
  # At the end (tend 0.04 s): a pile of fragments (generation >= 1) within 5 cm of the pile's
  # axis; bodies settling (slower than 0.2 m/s: clumps on clumps without viscous damping still rock
  # at 0.07 to 0.2 m/s after 0.04 s), some of them resting on others (their centre higher above the
  # floor than their longest dimension: not touching the floor). Also counted: those below 0.05 m/s.
  awk -F, -v floor="$(tester chamber_floor_z)" 'NR <= 2 || $1 == "fines" { next }
    { n++; if ($4 >= 1) fragments++; v = sqrt($15^2 + $16^2 + $17^2); d = sqrt(($12 - 0.4)^2 + $13^2); if (d > spread) spread = d
      if (v < 0.05) rest++
      if (v < 0.2) { slow++; if ($14 - floor > $9) upper++ } }
    END { printf "%d bodies, %d fragments, within %.3g m of the axis; %d slower than 0.2 m/s, %d of them resting on others; %d slower than 0.05 m/s\n", \
            n, fragments, spread, slow, upper, rest
          exit !(fragments >= 20 && spread <= 0.05 && slow >= 30 && upper >= 5) }' "$out/ledger.csv" || fail "no dense pile of fragments settling"
  ;;
cross_rank)
  run_deck "$mpirun_cmd -np 2 $exe" tests/scenes/hard/in.plate_ranks_x "$out" -var offset 0 -var speed 40 -var softening 0.1 -var tend 5e-4 -var dump_dt 1
  grep -q "2 by 1 by 1 MPI processor grid" "$out/log.liggghts" || fail "not on 2 ranks split along x"
  check_run "$out" "$(fed_mass "$out/log.liggghts" 1)" plate
  grep "fragments created across a rank boundary" "$out/log.liggghts" | head -3
  grep -q "step [0-9]*: [1-9][0-9]* fragments created across a rank boundary" "$out/log.liggghts" ||
    fail "no fragment was created across the rank boundary"
  ;;
stowaway)
  # tests/scenes/breakage/in.stowaway, serially and on 2 ranks split at x = 0.
  run_deck "$exe" tests/scenes/breakage/in.stowaway "$out"
  feed=$(awk '/^stowaway: cube/ { print $3 + 2700 * 216e-9; exit }' "$out/log.liggghts")
  check_run "$out" "$feed" plate
  # Cube A (body 1) broke; no event jumped by more than 2 x its fracture energy in one step (the
  # birth overlap of A's fragments with B would: B broke one step after a sibling's split at 131
  # times its strength before the fragments kept clear of neighbours' spheres).
  awk -F, 'NR > 2 && $3 == "breakage" && $4 == 1 { a = 1 } END { exit !a }' "$out/events.csv" || fail "cube A did not break"
  "$post" events "$out/events.csv" > "$out/events.txt"
  grep -q "above 2 x the fracture energy: 0 " "$out/events.txt" || { cat "$out/events.txt"; fail "events with a one-step jump of e_c"; }
  awk -F, 'NR > 2 && $4 == 2 { printf "body B: %s at e_c %.4g J/kg (fracture energy %.4g), largest one-step rise %.4g J/kg\n", $3, $7, $8, $15
      if ($15 > 2 * $8) bad = 1 } END { exit bad }' "$out/events.csv" || fail "B's e_c jumped"
  grep -q "contacts born overlapping .*: 0," "$out/log.liggghts" || fail "contacts born overlapping"
  # Energy budget within 1e-4 at every row.
  awk "$by_name"' /^#/ { header(); next } { r = field("energy_residual") + 0; if (r > worst) worst = r }
    END { if (failed) exit 1; printf "largest energy_residual %.3g\n", worst; exit !(worst <= 1e-4) }' \
      "$out/timeseries.txt" || fail "energy budget above 1e-4"
  # The same run on 2 ranks: the same events and ledger rows (words and integers equal, numbers
  # within 1e-6 relative: the sums over the ranks round differently, and the rounding grows in
  # the cascade; steps, ids and counts exactly).
  run_deck "$mpirun_cmd -np 2 $exe" tests/scenes/breakage/in.stowaway "$out/np2" -var px 2
  for f in events.csv ledger.csv; do
    paste -d'\n' <(tail -n +3 "$out/$f") <(tail -n +3 "$out/np2/$f") | awk -F, -v file=$f '
      NR % 2 { n = split($0, a, ","); next }
      { rows++; if (NF != n) { print "FAIL: " file " row " rows ": " n " and " NF " fields"; exit 1 }
        for (i = 1; i <= NF; i++) { x = a[i]; y = $i; if (x == y) continue
          d = x - y; s = (x < 0 ? -x : x) + (y < 0 ? -y : y); if (d < 0) d = -d
          if (x !~ /^[-+0-9.]/ || (d > 1e-6 * s && d > 1e-9)) { print "FAIL: " file " row " rows " field " i ": " x " and " y; exit 1 } } }
      END { print file ": " rows " rows agree on 1 and 2 ranks" }' || fail "$f differs between 1 and 2 ranks"
    (($(wc -l < "$out/$f") == $(wc -l < "$out/np2/$f"))) || fail "$f has other rows on 2 ranks"
  done
  ;;
*) fail "case $case: allowed are rpm3000, stiff_unloading, light_fragments, glancing, same_step_ranks, pile, cross_rank, stowaway" ;;
esac
echo "scene.hard.$case: pass"
