#!/bin/bash
# The settle stop of input/common/run_until_rest.in on the impact plate deck (the particle breaks at
# 25.2 m/s, the fragments fly up, touch each other and the plate now and then): with -var settle S
# the run ends at the first chunk end at least S after the chunk of the last breakage event, though
# damage events still come, and its product (the ledger's kind, id, parent, generation, mass,
# volume, sizes) is that of the same run to tend without the stop, which breaks nothing later.
#   scene_settle.sh EXE OUT
source "$(dirname "$0")/scene_lib.sh"
exe=$1 out=$2
settle=0.0006 chunk=0.0002 tend=0.004  # chunk: the deck's progress_dt
run_deck "$exe" input/impact_plate/in.impact_plate "$out/settle" -var tend $tend -var settle $settle -var dump_dt 1
run_deck "$exe" input/impact_plate/in.impact_plate "$out/full" -var tend $tend -var dump_dt 1
t_last=$(logged "$out/settle/log.liggghts" "^progress: settled: no breakage event since t =") ||
  fail "the run did not stop on settle"
t_stop=$(head -1 "$out/settle/ledger.csv" | grep -o -E " time=[-0-9.eE+]+" | cut -d= -f2)
t_event=$(awk -F, 'NR > 2 && $3 == "breakage" { t = $1 } END { print t }' "$out/full/events.csv")
damage_after=$(awk -F, -v t="$t_stop" 'NR > 2 && $3 == "damage" && $1 > t { n++ } END { print n + 0 }' "$out/full/events.csv")
echo "last breakage at $t_event s (its chunk ends at $t_last s), stopped at $t_stop s (settle $settle s);" \
  "$damage_after damage events after the stop in the run to tend"
awk -v s=$settle -v c=$chunk -v a="$t_last" -v b="$t_stop" -v e="$t_event" -v tend=$tend 'BEGIN {
  if (!(e <= a && a < e + c + 1e-12)) { print "FAIL: the last breakage is not in the chunk that ends at " a; exit 1 }
  if (!(b - a >= s - 1e-12 && b - a < s + c + 1e-12)) { print "FAIL: stopped " b - a " s after it, want [settle, settle + chunk)"; exit 1 }
  if (!(b < tend - c)) { print "FAIL: the settle stop came only at tend"; exit 1 } }' || exit 1
((damage_after > 0)) || fail "no damage event after the stop: the case does not show that damage does not hold it"
diff <(cut -d, -f1-8 "$out/settle/ledger.csv" | tail -n +2) <(cut -d, -f1-8 "$out/full/ledger.csv" | tail -n +2) ||
  fail "the settled product differs from the product at tend"
echo "product at the settle stop = product at tend ($(($(wc -l < "$out/full/ledger.csv") - 2)) ledger rows)"
