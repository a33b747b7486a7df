#!/bin/bash
# Multisphere body against the equivalent plain sphere (docs/model.md §2.2: a clump's stiffness
# comes from the body's size L, the volume-equivalent diameter from its mass and density, never from
# its sub-spheres). A body falls at 1 m/s onto a steel primitive wall (limestone, no gravity):
#   plain   plain sphere of diameter L (nve/sphere)
#   stack3  3 touching spheres of 8 mm stacked vertically (same volume): only the bottom one touches
#   pair2   2 touching spheres of 10 mm side by side: two contacts at once, each with the body's K_nl
# For each restitution e it checks: every body rebounds with e (1 %) and every clump with the
# restitution of the plain sphere (2 %), without spin (rotational energy below 1e-4 of the kinetic
# energy: the Monte Carlo centre of mass of a template is off by ~1e-5 m); contact time
# (π/2)·√(m/(n·K_nl))·(1+e) (2 %) and peak force per contact v0·√(m·K_nl/n) (1 %), n the number of
# touching spheres, m the body's mass, K_nl from the body's own L; and stack3 has the contact time and peak force of the plain sphere of its mass (1 %).
# (fix particletemplate/multisphere refuses 1-sphere templates, so the plain sphere is the 1-sphere
# body.)
# Template volumes are sums of sphere volumes (the templates' spheres touch but do not overlap).
#   multisphere.sh EXE E1 [E2 ...]
set -euo pipefail
source "$(dirname "$0")/../scene_lib.sh"   # by_name: thermo columns by name
exe=$1
shift
here=tests/scenes/contact
rho=2700 E=1.54e10 Ew=2.4e11 gap=2e-5
failures=0

run_body() {  # body e -> "m_expected n_touch tc_expected log"
  local body=$1 e=$2 kind=clump file=$here/$1.multisphere
  if [[ $body == plain ]]; then kind=plain; file=$here/stack3.multisphere; fi  # same volume
  read -r V zlow ntouch nspheres < <(awk -v plain=$kind '{ v = 4 / 3 * atan2(0, -1) * $4^3; V += v; zc += v * $3
      bottom[NR] = $3 - $4; n++ }
    END { zc /= V; low = 1e30; for (i = 1; i <= n; i++) if (bottom[i] < low) low = bottom[i]
      for (i = 1; i <= n; i++) if (bottom[i] - low < 1e-12) t++
      if (plain == "plain") { low = zc - (6 * V / atan2(0, -1))^(1 / 3) / 2; t = 1 }
      printf "%.12g %.12g %d %d\n", V, zc - low, t, n }' "$file")
  read -r m L K tc dt steps zc < <(awk -v V="$V" -v rho=$rho -v E=$E -v Ew=$Ew -v e="$e" \
      -v n="$ntouch" -v zlow="$zlow" -v gap=$gap 'BEGIN { pi = atan2(0, -1)
    m = rho * V; L = (6 * V / pi)^(1 / 3); K = 1 / (1 / (E * L) + 1 / (Ew * L))
    tc = pi / 2 * sqrt(m / (n * K)) * (1 + e); dt = tc / 2000
    printf "%.12g %.12g %.12g %.12g %.12g %d %.12g\n", m, L, K, tc, dt, int((gap + 3e-5 + 1.3 * tc) / dt), zlow + gap }')
  local log=$tmp/$body.$e.log
  "$exe" -in $here/in.multisphere -var kind $kind -var body "$body" -var nspheres "$nspheres" \
      -var d "$L" -var e "$e" -var dt "$dt" -var steps "$steps" -var zc "$zc" -log none -echo none > "$log"
  # Measured: restitution sqrt(ke_end/ke_0), rebound direction, spin, contact time, peak force, mass.
  awk -v dt="$dt" "$by_name"'/^ *Step / { header(); on = ("cc[1]" in col); next } /^Loop time/ { on = 0 }
    on && $1 ~ /^[0-9]+$/ { n++; ke = field("ke"); f = field("cc[1]"); if (n == 1) ke0 = ke
      if (f > 0) { steps++; if (f > peak) peak = f }
      if (field("erot") > spin) spin = field("erot"); vz = field("vz") }
    END { if (failed || n < 10) { print "no-output"; exit 1 }
      printf "%.9g %.9g %.9g %.9g %.9g %.9g\n", sqrt(ke / ke0), vz, spin / ke0, steps * dt, peak, 2 * ke0 }' "$log" \
    | { read -r res vz spin t peak mass; echo "$res $vz $spin $t $peak $mass $K $ntouch"; }
}

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for e in "$@"; do
  declare -A R
  for body in plain stack3 pair2; do
    R[$body]=$(run_body $body "$e")
  done
  if ! awk -v e="$e" -v plain="${R[plain]}" -v stack3="${R[stack3]}" \
      -v pair2="${R[pair2]}" 'function rel(a, b) { return sqrt((a - b)^2) / b }
    BEGIN { pi = atan2(0, -1); bad = 0
      split(plain, p); names = "plain stack3 pair2"; split(names, nm)
      for (i = 1; i <= 3; i++) {
        if (nm[i] == "plain") r = plain; else if (nm[i] == "stack3") r = stack3; else r = pair2
        split(r, x)   # res vz spin t peak mass K n
        want_t = pi / 2 * sqrt(x[6] / (x[8] * x[7])) * (1 + e); want_f = sqrt(x[6] * x[7] / x[8])
        fail = rel(x[1], e) > 0.01 || rel(x[1], p[1]) > 0.02 || x[2] <= 0 || x[3] > 1e-4 ||
               rel(x[4], want_t) > 0.02 || rel(x[5], want_f) > 0.01
        if (nm[i] == "stack3") { same = rel(x[4], p[4]) <= 0.01 && rel(x[5], p[5]) <= 0.01; if (!same) fail = 1
          printf "stack3 vs plain: contact time %.5g s vs %.5g s, peak force %.5g N vs %.5g N\n", x[4], p[4], x[5], p[5] }
        printf "%s e=%s: mass %.6g kg, restitution %.5f (want %.5f, plain %.5f), spin/ke0 %.2g, contact time %.5g s (want %.5g), peak force %.5g N (want %.5g)%s\n",
          nm[i], e, x[6], x[1], e, p[1], x[3], x[4], want_t, x[5], want_f, fail ? "  FAIL" : ""
        bad += fail }
      exit bad > 0 }'; then
    failures=$((failures + 1))
  fi
done
exit $((failures > 0))
