#!/bin/bash
# Stream scene, short: every particle of the feed is inserted, none is lost, and the ledger holds
# one row per particle with the feed mass (mass balance) and positions inside the tester.
#   scene_stream.sh EXE OUT
source "$(dirname "$0")/scene_lib.sh"
exe=$1 out=$2
rate=100 duration=0.05
run_deck "$exe" input/stream/in.stream "$out" -var rate $rate -var duration $duration -var tend 0.06 \
  -var v0 3 -var progress_dt 0.01 -var dump_dt 1
want=$(awk -v r=$rate -v d=$duration 'BEGIN { printf "%d", r * d + 0.5 }')
root_r=$(tester anvil_root_radius) floor_z=$(tester chamber_floor_z) top=$(tester feed_top_z)
awk -F, -v want="$want" -v rr="$root_r" -v zf="$floor_z" -v zt="$top" '
  NR == 1 { n = split($0, w, " "); for (i = 1; i <= n; i++) if (w[i] ~ /^feed_mass=/) feed = substr(w[i], 11); next }
  NR == 2 { next }
  { rows++; mass += $5; r = sqrt($12 * $12 + $13 * $13)
    if ($1 != "body" || r >= rr || $14 <= zf || $14 >= zt) { print "FAIL: row " rows " outside the tester: " $0; exit 1 } }
  END { printf "%d ledger rows (want %d), mass %.6g kg, feed_mass %.6g kg\n", rows, want, mass, feed
        if (rows != want) { print "FAIL: not every particle of the feed is in the ledger"; exit 1 }
        if (mass - feed > 1e-9 * feed || feed - mass > 1e-9 * feed) { print "FAIL: mass balance"; exit 1 } }
' "$out/ledger.csv"
echo "scene_stream: pass"
