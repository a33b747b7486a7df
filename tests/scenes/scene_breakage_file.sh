#!/bin/bash
# -var breakage_file FILE (input/common/breakage.in): the file's values are the run's. With tav_A 20
# and t10_norm dimensional (an equal-style and an index variable) every breakage event of the
# plate has t10 = A [1 - exp(-b' e_c)] with A = 20 and b' = 0.033 of input/common/breakage.in
# (the limestone's own A 63.4 and t10_norm e50b give t10 of about 2 %); a -var t10_norm on the
# command line still wins over the file.
#   scene_breakage_file.sh EXE OUT
source "$(dirname "$0")/scene_lib.sh"
exe=$1 out=$2
mkdir -p "$out"
printf '# breakage variables of a test\nvariable tav_A    equal 20   # %%\nvariable t10_norm index dimensional\n' > "$out/fit.in"
coarse=(-var tend 0.001 -var dump_dt 1 -var min_size 3e-3 -var spheres 4)
run_deck "$exe" input/impact_plate/in.impact_plate "$out/file" -var breakage_file "$out/fit.in" "${coarse[@]}"
grep -q "^breakage.in: breakage variables read from $out/fit.in" "$out/file/log.liggghts" || fail "the deck did not say it read the file"
awk -F, 'NR > 2 && $3 == "breakage" { n++; want = 20 * (1 - exp(-0.033 * $7))
    if ($11 < want * (1 - 1e-6) || $11 > want * (1 + 1e-6)) { print "FAIL: event at step " $2 ": t10 " $11 ", want " want; bad = 1 } }
  END { if (n == 0) { print "FAIL: no breakage event"; exit 1 }; if (bad) exit 1
        print n " breakage events, each with t10 = 20 [1 - exp(-0.033 e_c)] (tav_A and t10_norm of the file)" }' \
  "$out/file/events.csv"
run_deck "$exe" input/impact_plate/in.impact_plate "$out/var_wins" -var t10_norm e50b -var breakage_file "$out/fit.in" "${coarse[@]}"
awk -F, 'NR > 2 && $3 == "breakage" { n++; if ($11 > 5) { print "FAIL: t10 " $11 " % with -var t10_norm e50b: the file won"; exit 1 } }
  END { if (n == 0) { print "FAIL: no breakage event"; exit 1 }; print n " events with -var t10_norm e50b: t10 below 5 % (the command line wins)" }' \
  "$out/var_wins/events.csv"
