#!/bin/bash
# e = 1, μ = 0: a gas of 525 spheres in a box of primitive walls (in.gas) conserves its energy over
# more than 10^4 collisions. The conserved quantity is the kinetic energy plus the elastic energy
# held in the contacts in flight (f_cc[2], docs/model.md §2.4): it must stay within
# 0.5 % of the initial kinetic energy at every output. The kinetic energy alone dips by what the
# contacts hold at that instant (one head-on collision of two typical spheres holds ~2/525 of it at
# full compression); its time average must stay within 0.5 % too.
# Collisions are counted from the pair contacts: with e = 1 every sphere–sphere collision lasts
# t_c = π·√(m/(E·d)) (m* = m/2, K_nl = E·d/2), so collisions = Σ_steps (pairs in contact)·dt/t_c;
# wall collisions come on top and are not counted.
#   gas.sh EXE
source "$(dirname "$0")/../scene_lib.sh"   # by_name: thermo columns by name
exe=$1
dt=7.5e-7 steps=160000
log=$(mktemp)
trap 'rm -f "$log"' EXIT
"$exe" -in tests/scenes/contact/in.gas -var dt $dt -var steps $steps -var every 1000 \
    -var seed 32452843 -log none -echo none > "$log"
awk -v dt=$dt -v steps=$steps "$by_name"'
  /^ *Step / { header(); on = ("energy" in col); next } /^Loop time/ { on = 0 }   # the run of the gas
  on && $1 ~ /^[0-9]+$/ { n++; energy = field("energy"); if (n == 1) e0 = energy
    dev = energy / e0 - 1; if (dev < 0) dev = -dev; if (dev > worst) worst = dev
    dip = 1 - (field("KinEng") + field("rke")) / e0; sum += dip; if (dip > deepest) deepest = dip; pairs = field("pairs") }
  END { if (failed) exit 1
    if (n < 100) { print "no thermo output"; exit 1 }
    pi = atan2(0, -1); m = 2700 * pi * 0.004^3 / 6; tc = pi * sqrt(m / (2.48e8 * 0.004))
    collisions = pairs * steps * dt / tc; mean = sum / n
    bad = collisions < 1e4 || worst > 0.005 || mean > 0.005
    printf "gas e=1 mu=0: %d sphere-sphere collisions, kinetic + contact energy within %.2g of the start (allowed 0.005), kinetic energy alone %.2g below it on average (deepest %.2g)%s\n",
      collisions, worst, mean, deepest, bad ? "  FAIL" : ""
    exit bad }' "$log"
