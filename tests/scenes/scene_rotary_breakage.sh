#!/bin/bash
# Rotary impact scene with breakage (the deck's quick preset, -var fast 1): the particle is flung by
# the rotor and breaks on the anvils. Checks, from the time series and the ledger:
#   - the rotor's work (fix crush/contact f_ID[5], summed in the contacts) goes into the particle:
#     at its most, before the first breakage (in flight to the anvils), the mechanical energy has
#     gained more than 300 J/kg (frictionless exit at the rim, 29.4 m/s: 433; the pipe pushes the
#     body until its trailing side leaves the rim, so about 470 come) and the dissipated energy is
#     below 10 % of that gain (friction on the cone and in the pipe only);
#   - the anvil impact dissipates most of it: at the end e_dissipated is at least half the gain and
#     at most all the energy there was;
#   - it broke (events > 0, more than one body at the end) and the ledger's rows add up to the feed
#     mass (1e-9);
#   - crush-post's first impact (beyond the deck's impact_radius, docs/model.md §7.7) is the anvil's:
#     at 85-100 % of the speed of the mechanical energy before the first breakage (some of it is the
#     particle's spin) and within 10° of head-on (the faces are involutes that frictionless exit
#     paths meet perpendicularly).
#   scene_rotary_breakage.sh EXE OUT
source "$(dirname "$0")/scene_lib.sh"
exe=$1 out=$2
run_deck "$exe" input/rotary_impact/in.rotary_impact "$out" -var fast 1 -var seed 1 -var tend 0.22 \
  -var dump_dt 1 -var progress_dt 0.01
awk -v efile="$out/e_before.txt" "$by_name"'
  /^#/ { header(); next }
  { n++; e = field("e_mech"); d = field("e_dissipated"); events = field("breakage_events")
    if (n == 1) e0 = e
    if (events == 0 && e > e_before) { e_before = e; d_before = d }  # the flight to the anvils
    d_end = d; bodies = field("bodies") }
  END { if (failed) exit 1
    gain = e_before - e0; bad = 0
    printf "in flight to the anvils: mechanical energy gained %.1f J/kg, dissipated %.2f J/kg\n", gain, d_before
    printf "%.6f\n", e_before > efile
    printf "at the end: %d bodies after %d breakage events, dissipated %.1f J/kg\n", bodies, events, d_end
    if (!(gain > 300)) { print "FAIL: the rotor gave the particle too little energy"; bad = 1 }
    if (!(d_before >= 0 && d_before < 0.1 * gain)) { print "FAIL: dissipation before the anvils out of range"; bad = 1 }
    if (!(d_end >= 0.5 * gain && d_end <= e0 + gain + d_before + 2)) { print "FAIL: dissipation at the end out of range"; bad = 1 }
    if (!(events > 0 && bodies > 1)) { print "FAIL: the particle did not break"; bad = 1 }
    exit bad }' "$out/timeseries.txt"
awk -F, '
  NR == 1 { k = split($0, w, " "); for (i = 1; i <= k; i++) if (w[i] ~ /^feed_mass=/) { split(w[i], kv, "="); feed = kv[2] }; next }
  NR == 2 { for (i = 1; i <= NF; i++) if ($i == "mass") col = i; next }
  { total += $col; rows++ }
  END { rel = (total - feed) / feed; printf "ledger: %d rows, mass %.12g of feed %.12g kg (%.2g)\n", rows, total, feed, rel
        exit !(feed > 0 && rel < 1e-9 && rel > -1e-9) }' "$out/ledger.csv"
e_before=$(awk '{ print $NF }' "$out/e_before.txt")
first=$("$(dirname "$exe")/crush-post" product "$out/ledger.csv" | grep "^first wall impact beyond impact_radius: ") ||
  fail "crush-post product reports no first impact"
echo "$first"
awk -v e="$e_before" -v line="$first" 'BEGIN {
  split(line, w, " "); speed = w[6]; angle = w[9]; v = sqrt(2 * e)
  printf "first impact: %.2f m/s of %.2f m/s (%.1f %%), %.2f deg\n", speed, v, 100 * speed / v, angle
  if (!(speed >= 0.85 * v && speed <= v * 1.0001 && angle < 10)) { print "FAIL: not the anvil impact"; exit 1 } }'
