#!/bin/bash
# Head-on collisions against docs/model.md §2.1: for each restitution e, a 20 mm limestone-density
# sphere hits a partner at 2 m/s (sphere–sphere, ±1 m/s each) or 1 m/s (walls). Checks restitution
# (1 %), contact time (π/2)·√(m*/K_nl)·(1+e) (2 %), peak force v0·√(m*·K_nl) (1 %) and the residual
# overlap at separation s_max·(1−e²) (1 % of s_max).
#   collision.sh EXE PARTNER(sphere|primitive|mesh) E_PARTICLE E_PARTNER E1 [E2 ...]
source "$(dirname "$0")/../scene_lib.sh"   # by_name: thermo columns by name
exe=$1 partner=$2 E=$3 Ew=$4
shift 4
d=0.02 rho=2700 gap=1e-6
failures=0
for e in "$@"; do
  # m* and K_nl (docs/model.md §2.2): K_i = E·L; walls 1/K = 1/(E L) + 1/(Ew L);
  # pairs 1/K = 2/(E L).
  read -r mstar knl vrel dt steps < <(awk -v d=$d -v rho=$rho -v E="$E" -v Ew="$Ew" -v e="$e" \
      -v p="$partner" -v gap=$gap 'BEGIN {
    pi = atan2(0, -1); m = rho * pi * d^3 / 6; L = d
    if (p == "sphere") { ms = m / 2; k = E * L / 2; v = 2 } else { ms = m; k = 1 / (1/(E*L) + 1/(Ew*L)); v = 1 }
    tc = pi / 2 * sqrt(ms / k) * (1 + e); dt = tc / 4000
    printf "%.12g %.12g %g %.12g %d\n", ms, k, v, dt, int((2 * gap / v + 1.2 * tc) / dt) + 20 }')
  log=$(mktemp)
  "$exe" -in tests/scenes/contact/in.collision -var partner "$partner" -var e "$e" -var E "$E" \
      -var Ew "$Ew" -var dt "$dt" -var steps "$steps" -var gap $gap -log none -echo none > "$log"
  if ! awk -v e="$e" -v ms="$mstar" -v k="$knl" -v v0="$vrel" -v dt="$dt" -v p="$partner" "$by_name"'
    /^ *Step / { header(); on = 1; next }
    /^Loop time/ { on = 0 }
    on && $1 ~ /^[0-9]+$/ {
      n++; fn = field("fn"); s = field("overlap"); if (n == 1) { v1 = field("vz1"); v2 = field("vz2") }
      if (fn > 0) { steps++; if (fn > peak) peak = fn; touched = 1 }
      if (s > smax) smax = s
      if (touched && fn == 0 && !ended) { ended = 1; residual = s }
      vf1 = field("vz1"); vf2 = field("vz2") }
    END { if (failed) exit 1
      pi = atan2(0, -1)
      want_e = e; got_e = (vf1 - vf2) / (v2 - v1)
      want_t = pi / 2 * sqrt(ms / k) * (1 + e); got_t = steps * dt
      want_f = v0 * sqrt(ms * k); got_f = peak
      want_r = smax * (1 - e * e); got_r = residual
      bad = 0
      if (n < 10) { print "no thermo output"; exit 1 }
      if (sqrt((got_e - want_e)^2) > 0.01 * want_e) bad = 1
      if (sqrt((got_t - want_t)^2) > 0.02 * want_t) bad = 1
      if (sqrt((got_f - want_f)^2) > 0.01 * want_f) bad = 1
      if (sqrt((got_r - want_r)^2) > 0.01 * smax) bad = 1
      printf "%s e=%s: restitution %.5f (want %.5f), contact time %.5g s (want %.5g), peak force %.5g N (want %.5g), residual overlap %.4g m (want %.4g)%s\n",
        p, e, got_e, want_e, got_t, want_t, got_f, want_f, got_r, want_r, bad ? "  FAIL" : ""
      exit bad }' "$log"; then
    failures=$((failures + 1))
  fi
  rm -f "$log"
done
exit $((failures > 0))
