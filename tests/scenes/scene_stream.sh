#!/bin/bash
# Stream of breakable polyhedra (input/stream), short and fast (quick settings below: the first
# particles reach the anvils and break at about 0.04 s).
#   scene_stream.sh EXE MPIRUN OUT np2       on 2 ranks from the start
#   scene_stream.sh EXE MPIRUN OUT restart   1 rank to 0.03 s (restart.end), then on 2 ranks to the end
# Checks: bodies broke, in both halves of the box (the 2-rank split is at y = 0: the fines rows sit
# where their parent broke); the feed followed the rate (mass fed = rate x time within one
# particle); mass balance exact (ledger rows = feed_mass = sum of feed.csv = hold-up + discharged of
# stream.csv); no body lost (no lost rows, every fed particle is in the ledger or broke); with
# restart: the resumed run goes on with the same stream (the particles fed after the restart are
# the ones the seed draws next, numbered on, and stream.csv goes on past the restart time).
source "$(dirname "$0")/scene_lib.sh"
exe=$1 mpirun_cmd=$2 out=$3 mode=$4
rate=1.5 duration=0.04 tend=0.05
quick=(-var preset recommended -var rate $rate -var z0 0.075 -var zone_height 0.02 -var v0 8 -var rpm 2000
       -var min_size 6e-3 -var feed_spheres 8 -var spheres 4 -var duration $duration -var dump_dt 1 -var progress_dt 0.005)
case $mode in
  np2) run_deck "$mpirun_cmd -np 2 $exe" input/stream/in.stream "$out" "${quick[@]}" -var tend $tend ;;
  restart)
    run_deck "$exe" input/stream/in.stream "$out/np1" "${quick[@]}" -var tend 0.03 -var save_restart 1
    [[ -f $out/np1/restart.end ]] || fail "no restart.end written"
    fed_before=$(awk -F, 'NR > 2' "$out/np1/feed.csv" | wc -l)
    mkdir -p "$out/np2" && cp "$out/np1/restart.end" "$out/restart.end"
    run_deck "$mpirun_cmd -np 2 $exe" input/stream/in.stream "$out/np2" "${quick[@]}" -var tend $tend -var restart "$out/restart.end"
    grep -q "2 MPI processor grid\|1 by 2 by 1\|2 by 1 by 1" "$out/np2/log.liggghts" || fail "the resumed run is not on 2 ranks"
    # The feed goes on: the first rows are those of the run before the restart, the next ones numbered on.
    head -n $((fed_before + 2)) "$out/np2/feed.csv" | tail -n +3 | cmp -s - <(tail -n +3 "$out/np1/feed.csv") ||
      fail "feed.csv of the resumed run does not begin with the particles fed before the restart"
    awk -F, -v n="$fed_before" 'NR > 2 { if ($1 != NR - 3) { print "FAIL: particle numbers not consecutive: " $0; exit 1 } }
      END { if (NR - 2 <= n) { print "FAIL: no particle fed after the restart"; exit 1 } }' "$out/np2/feed.csv"
    awk -F, 'NR > 2 { t = $1 } END { if (!(t > 0.049)) { print "FAIL: stream.csv ends at " t " s"; exit 1 } }' "$out/np2/stream.csv"
    out=$out/np2 ;;
  *) fail "mode $mode: allowed are np2, restart" ;;
esac

feed_sum=$(awk -F, 'NR > 2 { m += $6 } END { printf "%.17g", m }' "$out/feed.csv")
awk -F, -v fs="$feed_sum" -v rate=$rate -v duration=$duration '
  FILENAME ~ /feed.csv$/ { if (FNR > 2) { fed[$2] = $6; n++; if ($6 > biggest) biggest = $6 } next }
  FILENAME ~ /events.csv$/ { if (FNR > 2 && $3 == "breakage") { breaks++; if ($5 == 0) broke[$4] = 1 } next }
  FNR == 1 { n_words = split($0, w, " "); for (i = 1; i <= n_words; i++) if (w[i] ~ /^feed_mass=/) feed = substr(w[i], 11)
             if ($0 ~ / lost=/) lost = 1; next }
  FNR == 2 { next }
  { mass += $5; if ($1 == "lost") lost = 1; if ($3 == 0) seen[$2] = 1
    if ($1 == "fines") { if ($13 > 0) up++; else down++ } }
  END {
    printf "fed %d particles (%.6g kg), %d breakage events, fines of parents broken at y > 0: %d, y < 0: %d\n", n, fs, breaks, up, down
    printf "ledger: %.17g kg in rows, feed_mass %.17g kg, feed.csv %.17g kg\n", mass, feed, fs
    if (breaks == 0) { print "FAIL: nothing broke"; exit 1 }
    if (up == 0 || down == 0) { print "FAIL: bodies did not break on both sides of the rank boundary y = 0"; exit 1 }
    d = mass - feed; if (d < 0) d = -d; if (d > 1e-12 * feed) { print "FAIL: ledger mass balance"; exit 1 }
    d = feed - fs; if (d < 0) d = -d; if (d > 1e-12 * feed) { print "FAIL: feed_mass is not the mass of feed.csv"; exit 1 }
    if (fs > rate * duration + biggest || fs < rate * duration - biggest) { print "FAIL: mass fed is not rate x duration"; exit 1 }
    if (lost) { print "FAIL: bodies lost"; exit 1 }
    for (id in fed) if (!(id in seen) && !(id in broke)) { print "FAIL: fed particle " id " is neither in the ledger nor broke"; exit 1 }
  }' "$out/feed.csv" "$out/events.csv" "$out/ledger.csv"
awk -F, -v fs="$feed_sum" 'NR > 2 { last = $0; h = $4; d = $5; f = $3 }
  END { r = h + d - f; if (r < 0) r = -r; printf "stream.csv end: fed %.9g kg = hold-up %.9g + discharged %.9g\n", f, h, d
        e = f - fs; if (e < 0) e = -e
        if (r > 1e-12 * f || e > 1e-12 * f) { print "FAIL: stream.csv mass balance"; exit 1 } }' "$out/stream.csv"
echo "scene_stream $mode: pass"
