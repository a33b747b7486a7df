#!/bin/bash
# Rotary impact scene: the pipes turn at the requested speed, or follow the linear ramp from rest.
# The angle of one pipe vertex at the rim is read from consecutive rotor dumps (vtk/rotor_STEP.vtp,
# ASCII XML: -var rotor_ascii 1) at the times of the deck clock that rotor.pvd lists for them (fix crush/output); its
# mean angular speed between two dumps must equal rpm * 2 pi / 60 (constant) or, within a ramp, that
# times the mid-time of the interval over the ramp time (within 0.2 %).
#   scene_rotor_speed.sh EXE OUT RPM RAMP
source "$(dirname "$0")/scene_lib.sh"
exe=$1 out=$2 rpm=$3 ramp=$4
# The deck starts its clock at the end of the analytic fall (about 0.1 s); 12 ms of rotation.
run_deck "$exe" input/rotary_impact/in.rotary_impact "$out" -var rotor reference -var rotor_ascii 1 -var rpm "$rpm" -var ramp "$ramp" -var tend 0.112 \
  -var dump_dt 0.001 -var progress_dt 0.004
pvd=$out/rotor.pvd
[[ -s $pvd ]] || fail "no $pvd"
sed -n 's/.*timestep="\([^"]*\)".*file="\([^"]*\)".*/\1 \2/p' "$pvd" | while read -r t file; do
  # third point of the Points array: a vertex of pipe 1 on the rim
  awk -v t="$t" '/<Points>/ { points = 1; next }
    points && /<DataArray/ { data = 1; next }
    data { for (i = 1; i <= NF; i++) v[++n] = $i; if (n >= 8) { printf "%.17g %s %s\n", t, v[7], v[8]; exit } }' "$out/$file"
done | sort -g | awk -v rpm="$rpm" -v ramp="$ramp" '
  function abs(x) { return x < 0 ? -x : x }
  BEGIN { pi = atan2(0, -1); w = rpm * 2 * pi / 60; n = 0; worst = 0 }
  { angle = atan2($3, $2)
    if (NR > 1) {
      d = angle - last; while (d < -pi) d += 2 * pi; while (d > pi) d -= 2 * pi
      t_mid = 0.5 * ($1 + last_t)                         # the deck clock: fall time + LIGGGHTS time
      want = (ramp > 0 && t_mid < ramp) ? w * t_mid / ramp : w
      got = d / ($1 - last_t)
      err = abs(got - want) / want; if (err > worst) worst = err
      n++ }
    last = angle; last_t = $1 }
  END { printf "%d intervals, rpm %s ramp %s s: largest deviation of the angular speed %.4f %%\n", n, rpm, ramp, 100 * worst
        if (n < 5) { print "FAIL: too few rotor dumps"; exit 1 }
        if (worst > 0.002) { print "FAIL: angular speed off by more than 0.2 %"; exit 1 } }'
echo "scene_rotor_speed: pass"
