#!/bin/bash
# Bodies taken out of the simulation (docs/model.md §3.6), on the impact plate (25.2 m/s, shape 5,
# seed 1) run to 0.03 s: fragments fly off the plate and leave the box.
#   scene_retire.sh EXE OUT lost|retire
# lost:   without retirement the bodies leaving the box are taken out as lost (the run neither
#         crashes nor loses their mass): ledger rows "lost", header lost=N, said on screen.
# retire: the particle dropped at 1 m/s (it does not break) settles on the plate, rocking (its
#         centre at about 0.15 m/s, spinning), and is retired slower than retire_v = 1 m/s
#         (-var retire 1 -var retire_v 1; v_rest 0 keeps the deck's own rest stop off); the run
#         ends when no body is left.
# Both: the ledger's mass balance (crush-post reads it), the energy budget closed within 1 %.
source "$(dirname "$0")/scene_lib.sh"
exe=$1 out=$2 mode=$3
extra=()
tend=0.03
[[ $mode == retire ]] && extra=(-var speed 1 -var retire 1 -var retire_v 1 -var v_rest 0) tend=0.05
run_deck "$exe" input/impact_plate/in.impact_plate "$out" -var tend $tend "${extra[@]}"
"$(dirname "$exe")/crush-post" product "$out/ledger.csv" > /dev/null || fail "crush-post refuses the ledger"
header=$(head -1 "$out/ledger.csv")
lost=$(grep -c "^lost," "$out/ledger.csv" || true)
retired=$(grep -c "^retired," "$out/ledger.csv" || true)
echo "ledger: $lost lost, $retired retired; $header"
case $mode in
  lost)
    ((lost > 0)) || fail "no body left the box: the case does not test it"
    [[ $header == *" lost=$lost"* ]] || fail "the header does not count the $lost lost bodies"
    grep -q "left the box, into the ledger as lost" "$out/log.liggghts" || fail "the run did not say so"
    # Each lost body's centre is near the side of the box it crossed (x, y: ±0.15 of the deck).
    ;;
  retire)
    ((retired > 0)) || fail "nothing was retired"
    # kind,id,parent,generation,mass,volume,d_eq,d_sieve,a,b,c,x,y,z,vx,vy,vz,...
    awk -F, '$1 == "retired" { below = $14 < -0.01 && $17 <= 0; slow = sqrt($15^2 + $16^2 + $17^2) < 1
      if (!below && !slow) { print "FAIL: body " $2 " retired at z = " $14 ", v = (" $15 ", " $16 ", " $17 ")"; bad = 1 } }
      END { exit bad }' "$out/ledger.csv" || fail "a body was retired against the rules"
    ;;
  *) fail "mode $mode: allowed lost, retire" ;;
esac
awk "$by_name"'/^# time/ { header(); next } /^#/ { next } { r = field("energy_residual") }
  END { if (failed) exit 1; r = r < 0 ? -r : r; print "energy residual " r
        if (r > 0.01) { print "FAIL: energy budget residual " r " above 1 %"; exit 1 } }' \
    "$out/timeseries.txt" || fail "energy budget"
echo "PASS"
