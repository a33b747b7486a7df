#!/bin/bash
# Work of moving walls, f_crush_contact[5] (tests/scenes/contact/in.wall_work), against the analytic
# answers of a wall moving at a constant velocity vp, whose work is vp times the impulse it gives:
#   lift (plate moving up into a sphere at rest, e = 0.5 and 1): W = m (1+e) vp², vz = (1+e) vp (1e-5)
#   belt (plate sliding under a resting sphere until it rolls): vx = 2/7 vp and W = 2/7 m vp² (1 %),
#        and W = m vp vx (the wall's is the only horizontal force; 1e-3)
#   static (a sphere falling on a plate at rest): W = 0 exactly
#   restart (the lift's restart file read on 1 and 2 ranks): the same W exactly, and the same
#        energy budget sums (f_ID[12] wall work as applied, [11] contacts' work, [7] hysteresis)
#   wall_work.sh EXE MPIRUN
set -euo pipefail
exe=$1 mpirun=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() {  # run CASE VP E STEPS [DECK ARGUMENTS]: prints W m vx vz (and the budget sums to $tmp/budget)
  "$exe" -in tests/scenes/contact/in.wall_work -var case "$1" -var vp "$2" -var e "$3" -var mud 0.3 \
    -var dt 1e-6 -var steps "$4" "${@:5}" -log none -echo none |
    awk -v out="$tmp/budget" '/^wall_work:/ { print $2, $3, $4, $5; print $6, $7, $8 > out }'
}
check() {  # check NAME GOT WANT TOLERANCE(relative; 0: exact)
  awk -v n="$1" -v g="$2" -v w="$3" -v t="$4" 'BEGIN {
    d = g - w; if (d < 0) d = -d; ok = (t == 0) ? (g == w) : (d <= t * (w < 0 ? -w : w))
    printf "%-28s %.8g (want %.8g)%s\n", n, g, w, ok ? "" : "  FAIL"; exit !ok }'
}
bad=0
for e in 0.5 1; do
  save=(); [[ $e == 1 ]] && save=(-var save 1 -var restart_to "$tmp/lift.restart")
  read -r W m vx vz < <(run lift 0.5 $e 4000 "${save[@]}")
  [[ $e == 1 ]] && W_saved=$W && budget_saved=$(cat "$tmp/budget")
  check "lift e=$e: work (J)" "$W" "$(awk -v m="$m" -v e=$e 'BEGIN { printf "%.12g", m * (1 + e) * 0.25 }')" 1e-5 || bad=1
  check "lift e=$e: vz (m/s)" "$vz" "$(awk -v e=$e 'BEGIN { printf "%.12g", (1 + e) * 0.5 }')" 1e-5 || bad=1
done
for np in 1 2; do
  read -r read_back budget_back < <("$mpirun" -np $np "$exe" -in tests/scenes/contact/in.wall_work_read \
    -var file "$tmp/lift.restart" -log none -echo none | awk '/^wall_work_read:/ { print $2, $3 " " $4 " " $5 }')
  check "lift e=1 restart, $np ranks (J)" "$read_back" "$W_saved" 0 || bad=1
  [[ "$budget_back" == "$budget_saved" ]] || { echo "lift e=1 restart, $np ranks: budget sums $budget_back, saved $budget_saved  FAIL"; bad=1; }
done
read -r W m vx vz < <(run belt 0.1 0.5 25000)
check "belt: vx (m/s)" "$vx" "$(awk 'BEGIN { printf "%.12g", 2 / 7 * 0.1 }')" 1e-2 || bad=1
check "belt: work (J)" "$W" "$(awk -v m="$m" 'BEGIN { printf "%.12g", 2 / 7 * m * 0.01 }')" 1e-2 || bad=1
check "belt: work = m vp vx (J)" "$W" "$(awk -v m="$m" -v vx="$vx" 'BEGIN { printf "%.12g", m * 0.1 * vx }')" 1e-3 || bad=1
read -r W m vx vz < <(run static 0.5 0.5 4000)
check "static plate: work (J)" "$W" 0 0 || bad=1
exit $bad
