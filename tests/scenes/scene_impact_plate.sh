#!/bin/bash
# Impact plate scene: the particle hits the plate at the requested speed (within 1 %), straight down,
# and is one body until then; a sphere moves up again afterwards (a tumbling clump need not:
# an edge-first hit can pivot it down onto the plate again); a sphere (-var particle sphere) rebounds with the limestone-steel restitution coefficient
# of input/common/materials.in. The breakage itself is checked by tests/scenes/breakage/.
#   scene_impact_plate.sh EXE OUT SPEED SHAPE [DECK ARGUMENTS...]
source "$(dirname "$0")/scene_lib.sh"
exe=$1 out=$2 speed=$3 shape=$4; shift 4
run_deck "$exe" input/impact_plate/in.impact_plate "$out" -var speed "$speed" -var shape "$shape" \
  -var tend 0.0015 -var series_dt 2e-6 -var dump_dt 1 "$@"
sphere=0; [[ " $* " == *" particle sphere "* ]] && sphere=1
e=$(awk '$1 == "variable" && $2 == "e_ls" { print $4 }' "$root/input/common/materials.in")
awk -v speed="$speed" -v e="$e" -v sphere=$sphere "$by_name"'
  function abs(x) { return x < 0 ? -x : x }
  /^#/ { header(); next }
  # Before the contact gravity alone acts and the speed grows; the contact begins at the first drop.
  { f = field("contact_force"); v = field("v1"); z = field("z1"); vz_sign = (z > last_z) ? 1 : -1
    if (!hit && NR > 2 && v < last_v) { hit = 1; v_in = last_v }
    if (hit && !out && vz_sign > 0 && f < 1e-9 * f_peak) { out = 1 }
    if (hit && f > f_peak) f_peak = f
    if (out) v_out = v
    bodies = field("bodies")
    if (!hit && bodies != 1) { print "FAIL: " bodies " bodies before the impact"; bad = 1; exit 1 }
    if (bodies < 1) { print "FAIL: no body left"; bad = 1; exit 1 }
    last_v = v; last_z = z }
  END { if (bad || failed) exit 1
        if (!out) v_out = v
        if (!hit) { print "FAIL: no contact with the plate"; exit 1 }
        printf "impact speed %.4f m/s (requested %s, %+.3f %%), rebound %.4f m/s (ratio %.4f, e = %s)\n", \
               v_in, speed, 100 * (v_in - speed) / speed, v_out, v_out / v_in, e
        if (abs(v_in - speed) > 0.01 * speed) { print "FAIL: impact speed not within 1 %"; exit 1 }
        if (sphere && vz_sign < 0) { print "FAIL: no rebound"; exit 1 }
        if (sphere && abs(v_out / v_in - e) > 0.02) { print "FAIL: rebound ratio differs from e by more than 0.02"; exit 1 } }
' "$out/timeseries.txt"
# A polyhedron's first loading cycle is the plate impact (events.csv, docs/model.md §3.1): its
# onset speed is the impact speed within 1 %, head-on (within 1°: straight down onto the level
# plate, whose normal from the body points down), with the plate; crush-post reports it.
if ((!sphere)); then
  awk -F, -v speed="$speed" '
    function abs(x) { return x < 0 ? -x : x }
    NR == 1 { if ($0 !~ /^# crush-events v3/) { print "FAIL: events.csv is not v3: " $0; exit 1 } next }
    NR == 2 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $c["cycle"] == 1 && $c["generation"] == 0 { n++; s = $c["onset_speed"]; a = $c["onset_angle"]; w = $c["onset_wall"] }
    END { if (n != 1) { print "FAIL: " n + 0 " events of the first cycle of the fed body"; exit 1 }
          printf "first cycle: onset speed %.4f m/s (%+.3f %%), angle %.3f deg, wall %d\n", s, 100 * (s - speed) / speed, a, w
          if (abs(s - speed) > 0.01 * speed || a > 1 || w != 1) { print "FAIL: not the plate impact"; exit 1 } }
  ' "$out/events.csv"
  "$(dirname "$exe")/crush-post" product "$out/ledger.csv" | grep -q "^first wall impact beyond impact_radius: " ||
    { echo "FAIL: crush-post product reports no first impact"; exit 1; }
fi
echo "scene_impact_plate: pass"
