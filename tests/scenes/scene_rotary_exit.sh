#!/bin/bash
# Rotary impact scene, short: the particle (the particle-7 polyhedron, breakage off: this is about
# transport) reaches the rotor, travels along a pipe, leaves the rim at the speed of the
# friction-corrected estimate (within 15 %), hits an anvil, and never leaves the chamber or passes
# through a mesh (its centre stays inside the bore, at least half its size/2 from the bore walls:
# its contact spheres lie inside the polyhedron). dt_fraction 0.25 keeps the test short.
#   scene_rotary_exit.sh EXE OUT SEED
# Estimate: a body sliding outwards along the trailing wall of a radial pipe turning at w, pressed
# on it by the Coriolis force 2 m w v_r, with sliding friction mu (docs/model.md §5.1: dynamic mu_d
# = 0.01 of limestone-steel: the body slides along the pipe):
#   r'' = w^2 r - 2 mu w r'  ->  v_r(R) = w sqrt(R^2 - r0^2) k,  k = sqrt(1 + mu^2) - mu
# (exact for mu = 0, and for r0 << R); leaving the rim at v = w sqrt(R^2 + k^2 (R^2 - r0^2)).
source "$(dirname "$0")/scene_lib.sh"
exe=$1 out=$2 seed=$3
rpm=1000
mu=$(awk '$1 == "variable" && $2 == "mu_d_ls" { print $4 }' "$root/input/common/materials.in")
[[ -n $mu ]] || fail "no mu_d_ls in input/common/materials.in"
run_deck "$exe" input/rotary_impact/in.rotary_impact "$out" -var rpm $rpm -var seed "$seed" -var tend 0.245 \
  -var offset 0.0055 -var breakage no -var dt_fraction 0.25 -var dump_dt 1 -var progress_dt 0.01 -var series_dt 2e-5

R=$(tester rim_radius) r0=$(tester entry_radius) a=$(tester bore_radius) tip=$(tester anvil_tip_radius)
root_r=$(tester anvil_root_radius) floor_z=$(tester chamber_floor_z) lid_z=$(tester chamber_lid_z)
rp=$(awk -F'size ' '/^rotary_impact: particle/ {split($2, w, " "); if (w[2] !~ /^mm/) exit 1; print w[1] / 2000; exit}' "$out/log.liggghts") || fail "no particle size in mm in the log"
awk -v rpm=$rpm -v mu=$mu -v R="$R" -v r0="$r0" -v a="$a" -v tip="$tip" -v root_r="$root_r" \
    -v zf="$floor_z" -v zl="$lid_z" -v rp="$rp" "$by_name"'
  function abs(x) { return x < 0 ? -x : x }
  BEGIN { pi = atan2(0, -1); w = rpm * 2 * pi / 60; k = sqrt(1 + mu * mu) - mu
          v_est = w * sqrt(R * R + k * k * (R * R - r0 * r0)); exit_v = 0; in_pipe = 0; bad = 0; rmax = 0 }
  /^#/ { header(); next }
  { t = field("time"); bodies = field("bodies"); x = field("x1"); y = field("y1"); r = sqrt(x * x + y * y)
    z = field("z1"); v = field("v1"); tl = field("liggghts_time")
    r_max = field("r_max"); z_min = field("z_min"); z_max = field("z_max")
    if (bodies != 1) { print "FAIL: " bodies " bodies at t = " t; bad = 1; exit }
    if (r_max >= root_r || z_min <= zf || z_max >= zl) { print "FAIL: a body left the chamber at t = " t " (r " r_max ", z " z_min ".." z_max ")"; bad = 1; exit }
    if (!exit_v && r > r0 + rp && r < R - 0.005) {   # inside a pipe: in the bore of the nearest pipe
      d = atan2(y, x) - w * tl; d -= (pi / 2) * int(d / (pi / 2)); if (d < 0) d += pi / 2; if (d > pi / 4) d -= pi / 2
      side = r * sin(d)
      if (abs(side) > a - 0.5 * rp || z < 0.5 * rp || z > 2 * a - 0.5 * rp) {
        print "FAIL: outside the bore at t = " t " (r " r ", tangential " side ", z " z ")"; bad = 1; exit }
      in_pipe++ }
    if (!exit_v && r > R + 0.01) { exit_v = v; exit_t = t }
    if (exit_v && r > rmax) { rmax = r; t_rmax = t }
    if (exit_v && t > t_rmax + 0.002 && !after) { after = v } }
  END { if (bad || failed) exit 1
        printf "estimate %.3f m/s (frictionless %.3f), exit speed %.3f m/s at t = %.4f s (%+.1f %%), %d samples in a pipe\n", \
               v_est, w * sqrt(2 * R * R - r0 * r0), exit_v, exit_t, 100 * (exit_v - v_est) / v_est, in_pipe
        printf "farthest r = %.4f m at t = %.4f s (anvil tips at %.3f m), speed 2 ms later %.3f m/s\n", rmax, t_rmax, tip, after
        if (in_pipe < 20) { print "FAIL: the particle did not travel along a pipe"; exit 1 }
        if (!exit_v) { print "FAIL: the particle did not leave the rotor"; exit 1 }
        if (abs(exit_v - v_est) > 0.15 * v_est) { print "FAIL: exit speed not within 15 % of the estimate"; exit 1 }
        if (rmax < tip - rp - 0.003) { print "FAIL: the particle did not reach the anvils"; exit 1 }
        if (!after || after > 0.5 * exit_v) { print "FAIL: no impact on an anvil (speed after " after ")"; exit 1 } }
' "$out/timeseries.txt"
echo "scene_rotary_exit: pass"
