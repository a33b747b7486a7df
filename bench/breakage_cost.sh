#!/bin/bash
# Cost of breakage in a run: the plate deck (tests/scenes/breakage/in.plate_breakage, particle 5 at
# 25.2 m/s onto the steel plate) with `breakage yes` against the same particle made unbreakable
# (`breakage no`: fix breakage/tavares still follows energies and damage), same timestep and
# steps, serially; every run twice, the faster kept (the machine is shared). Two breakable cases:
#   study   the deck as it is (docs/model.md §5.2 values, b' = 0.033): t10 ≈ 2 %, a few fragments
#   fifty   the deck with `b_prime 0.193` added to the fix: the same event, t10 ≈ 12 %, about 50
#           fragments at min_size 2 mm (a body breaks as soon as e_c exceeds its strength, so
#           e_c,b ≈ E and only b' or the progeny family change the fragment count)
# Two ways of running each deck:
#   single  the deck's one `run`
#   split   the same steps as three `run`s: up to 5 steps before the first breakage (found by a
#           probe run), a window of WINDOW steps holding the breakage and the replacement of the
#           parent, and the rest. The in-run cost of the first event is the window's loop time
#           (yes − no) less WINDOW times the extra cost per step of the fragments (third parts).
#           The later parts start with atoms present, so LIGGGHTS sizes the pair neighbour
#           cutoff from them; in a single run it sees no atom at set-up (crush/feed creates the
#           particle at step 1) and bodies get no pair neighbours: the neighbour counts printed
#           show whether fragments could touch each other.
# Times are LIGGGHTS's "Loop time" (summed over the parts) and the wall time of the process.
#   bench/breakage_cost.sh [EXE] [TEND] [DT]   (defaults: build/liggghts-crush 1.5e-3 1e-8)
# DT = 1e-8 keeps dt/t_c below fix crush/contact's 0.1 for 2 mm fragments (2e-8 gives 0.16);
# TEND = 1.5e-3 s runs until the fragments have left the plate (last contact about 1.3e-3 s).
# DECK, SEED, SPEED, MIN_SIZE, WINDOW (environment) override the deck, 1, 25.2, 2e-3, 20.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=$(realpath "${1:-$root/build/liggghts-crush}") tend=${2:-1.5e-3} dt=${3:-1e-8}
deck=$(realpath "${DECK:-$root/tests/scenes/breakage/in.plate_breakage}")
seed=${SEED:-1} speed=${SPEED:-25.2} min_size=${MIN_SIZE:-2e-3} window=${WINDOW:-20}
[[ -x $exe ]] || { echo "breakage_cost: no executable $exe (build target liggghts-crush)"; exit 2; }
[[ -f $deck ]] || { echo "breakage_cost: no deck $deck"; exit 2; }
cd "$root"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
total=$(awk -v t="$tend" -v d="$dt" 'BEGIN { printf "%d", t / d + 0.5 }')

# The deck with extra fix keywords ($1); split (3 = yes) cuts its last `run` into three parts.
make_deck() {  # $1 extra keywords, $2 parts (1|3), $3 output
  awk -v extra="$1" -v parts="$2" '
    /^fix/ && /breakage\/tavares/ { $0 = $0 " " extra; found = 1 }
    { line[NR] = $0; if ($1 == "run") last = NR }
    END { if (!found || !last) exit 1
          for (i = 1; i <= NR; i++)
            if (i != last) print line[i]
            else if (parts == 3) print "run ${bench_n1}\nrun ${bench_nw}\nrun ${bench_total} upto"
            else print "run ${bench_total} upto" }' "$deck" > "$3" ||
    { echo "breakage_cost: $deck has no fix breakage/tavares line or no run"; exit 2; }
}
for parts in 1 3; do
  make_deck "" $parts "$tmp/in.study.$parts"
  make_deck "b_prime 0.193" $parts "$tmp/in.fifty.$parts"
done
vars=(-var seed "$seed" -var speed "$speed" -var min_size "$min_size" -var dt "$dt"
      -var tend "$tend" -var bench_total "$total")

"$exe" -in "$tmp/in.study.1" "${vars[@]}" -var out "$tmp/probe" -log none -echo none -screen none
probe=$(awk -F, 'NR > 2 && $3 == "breakage" { print $2; exit }' "$tmp/probe/events.csv")
[[ -n $probe ]] || { echo "breakage_cost: the particle does not break within $tend s"; exit 1; }
n1=$((probe - 5))
vars+=(-var bench_n1 "$n1" -var bench_nw "$window")

declare -A loop wall loopw loop3 atoms bodies breaks frag1 neigh events_w
run_case() {  # $1 case, $2 deck case, $3 yes|no, $4 parts
  local key=$1.$4 k log t0 w l lw l3
  for k in 1 2; do
    log=$tmp/$key.$k.log
    t0=$(date +%s.%N)
    "$exe" -in "$tmp/in.$2.$4" "${vars[@]}" -var breakage "$3" -var out "$tmp/$key" \
        -log "$log" -echo none -screen none
    w=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
    read -r l lw l3 < <(awk '/^Loop time of/ { t[++n] = $4; s += $4 } END { print s, t[2] + 0, t[3] + 0 }' "$log")
    if [[ -z ${loop[$key]:-} ]] || awk -v a="$l" -v b="${loop[$key]}" 'BEGIN { exit !(a < b) }'; then
      loop[$key]=$l loopw[$key]=$lw loop3[$key]=$l3 wall[$key]=$w
    fi
  done
  read -r atoms[$key] bodies[$key] breaks[$key] neigh[$key] < <(awk '
    /^ *Step/ { for (i = 1; i <= NF; i++) col[$i] = i; on = 1; next } /^Loop time/ { on = 0 }
    on && $1 ~ /^[0-9]+$/ { a = $col["Atoms"] + 0; b = $col["bodies"]; n = $col["breaks"]; if (a > amax) amax = a }
    /^Total # of neighbors/ { if ($NF > nmax) nmax = $NF }
    END { print amax, b, n, nmax + 0 }' "$log")
  frag1[$key]=$(awk -F, 'NR > 2 && $3 == "breakage" { print $12; exit }' "$tmp/$key/events.csv")
  events_w[$key]=$(awk -F, -v lo=$n1 -v hi=$((n1 + window)) \
      'NR > 2 && $3 == "breakage" && $2 > lo && $2 <= hi { n++ } END { print n + 0 }' "$tmp/$key/events.csv")
}
for parts in 1 3; do
  run_case no study no $parts
  run_case study study yes $parts
  run_case fifty fifty yes $parts
done

echo "breakage_cost: plate deck, particle 5 at $speed m/s, seed $seed, min_size $min_size m," \
     "$total steps of $dt s (tend $tend s), first breakage at step $probe;" \
     "$(basename "$exe"), serial, $(nproc) cores, best of 2"
for parts in 1 3; do
  mode=$([[ $parts == 1 ]] && echo single || echo split)
  for name in no study fifty; do
    key=$name.$parts
    awk -v m="$mode" -v n="$name" -v w="${wall[$key]}" -v l="${loop[$key]}" -v a="${atoms[$key]}" \
        -v b="${bodies[$key]}" -v e="${breaks[$key]:-0}" -v f="${frag1[$key]:--}" -v p="${neigh[$key]}" 'BEGIN {
      printf "  %-6s %-5s wall %6.3f s, loop %6.3f s; <= %3d atoms, %2d bodies at the end, %2d breakages (first into %s fragments), pair neighbours <= %d\n",
             m, n, w, l, a, b, e, f, p }'
  done
  for name in study fifty; do
    key=$name.$parts
    awk -v m="$mode" -v n="$name" -v ly="${loop[$key]}" -v l0="${loop[no.$parts]}" \
        -v wy="${wall[$key]}" -v w0="${wall[no.$parts]}" -v e="${breaks[$key]:-0}" 'BEGIN {
      printf "  %-6s %-5s ratio yes/no: loop %.2f, wall %.2f; extra loop time %.3f s over %d breakage events\n",
             m, n, ly / l0, wy / w0, ly - l0, e }'
  done
done
for name in study fifty; do
  key=$name.3
  awk -v n="$name" -v wiy="${loopw[$key]}" -v wi0="${loopw[no.3]}" -v r3y="${loop3[$key]}" \
      -v r30="${loop3[no.3]}" -v s3=$((total - n1 - window)) -v win="$window" -v ew="${events_w[$key]}" \
      -v f="${frag1[$key]:--}" 'BEGIN {
    extra_step = (r3y - r30) / s3
    printf "  event  %-5s first breakage in the run (into %s fragments; %d breakage(s) in the window): %.2f ms\n",
           n, f, ew, 1e3 * (wiy - wi0 - win * extra_step)
    printf "               (window of %d steps %.2f ms, unbreakable %.2f ms; the fragments then cost %.2f us/step more)\n",
           win, 1e3 * wiy, 1e3 * wi0, 1e6 * extra_step }'
done
