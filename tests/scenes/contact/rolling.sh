#!/bin/bash
# Sliding-to-rolling sphere (docs/model.md §2.3) on a primitive floor, launched at v0 = 1 m/s
# without spin, μ_s = 0.6, μ_d = 0.4. Kinetic friction μ_d·m·g slows it and spins it up until v =
# ω·R: it ends rolling at 5/7·v0 (1 %) after sliding 12·v0²/(49·μ_d·g) (1 %) for a time
# 2·v0/(7·μ_d·g) (1 %); once it rolls, its speed stays constant (fitted deceleration below 2 % of
# the epsd2 case's). With MODE epsd2 the same run uses `rolling_friction epsd2` (μ_r = 0.05): a
# rolling resistance torque μ_r·R·F_n makes the rolling sphere decelerate at 5/7·μ_r·g (3 %,
# least-squares slope of v(t), which averages out the undamped oscillation of the sticking
# tangential spring).
#   rolling.sh EXE slide|epsd2
source "$(dirname "$0")/../scene_lib.sh"   # by_name: thermo columns by name
exe=$1 mode=$2
v0=1 mus=0.6 mud=0.4 mur=0.05 g=9.81 R=0.01 dt=5e-6 steps=30000
rolling="rolling_friction off"
[[ $mode == epsd2 ]] && rolling="rolling_friction epsd2"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
"$exe" -in tests/scenes/contact/in.rolling -var v0 $v0 -var mus $mus -var mud $mud -var mur $mur \
    -var rolling "$rolling" -var dt $dt -var steps $steps -log none -echo none > "$log"
awk -v mode="$mode" -v v0=$v0 -v mud=$mud -v mur=$mur -v g=$g -v R=$R "$by_name"'
  /^ *Step / { header(); on = 1; next } /^Loop time/ { on = 0 }
  on && $1 ~ /^[0-9]+$/ { n++; t[n] = field("t"); x[n] = field("x"); v[n] = field("vx"); w[n] = field("wy"); z[n] = field("z") }
  END { if (failed) exit 1
    if (n < 100) { print "no thermo output"; exit 1 }
    # End of sliding: first zero of the slip velocity v − ω·R, interpolated between outputs.
    for (k = 2; k <= n && !ts; k++) {
      s0 = v[k - 1] - w[k - 1] * R; s1 = v[k] - w[k] * R
      if (s1 <= 0) { f = s0 / (s0 - s1); ts = t[k - 1] + f * (t[k] - t[k - 1]); xs = x[k - 1] + f * (x[k] - x[k - 1]) - x[1] }
    }
    if (!ts) { print "the sphere never stopped sliding"; exit 1 }
    # Rolling phase from 0.01 s after that: mean speed and least-squares slope of v(t).
    for (k = 1; k <= n; k++) if (t[k] > ts + 0.01) { m++; st += t[k]; sv += v[k]; stt += t[k]^2; stv += t[k] * v[k] }
    mean = sv / m; slope = (m * stv - st * sv) / (m * stt - st^2)
    bad = 0
    want_a = 5 / 7 * mur * g
    if (mode == "slide") {
      want_x = 12 * v0^2 / (49 * mud * g); want_t = 2 * v0 / (7 * mud * g); want_v = 5 / 7 * v0
      if (sqrt((xs - want_x)^2) > 0.01 * want_x) bad = 1
      if (sqrt((ts - want_t)^2) > 0.01 * want_t) bad = 1
      if (sqrt((mean - want_v)^2) > 0.01 * want_v) bad = 1
      if (sqrt(slope^2) > 0.02 * want_a) bad = 1
      printf "slide to roll: sliding distance %.6g m (want %.6g), sliding time %.6g s (want %.6g), rolling speed %.6g m/s (want %.6g), rolling deceleration %.3g m/s^2 (want 0)%s\n",
        xs, want_x, ts, want_t, mean, want_v, -slope, bad ? "  FAIL" : ""
    } else {
      if (sqrt((-slope - want_a)^2) > 0.03 * want_a) bad = 1
      printf "rolling_friction epsd2: rolling from t = %.4g s, deceleration %.5g m/s^2 (want 5/7 mu_r g = %.5g), mean speed %.5g m/s%s\n",
        ts, -slope, want_a, mean, bad ? "  FAIL" : ""
    }
    exit bad }' "$log"
