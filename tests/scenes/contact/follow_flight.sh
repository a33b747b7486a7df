#!/bin/bash
# dt_action follow (docs/model.md §2.5): a light sphere that flies 40 mm at the deck's large
# timestep and hits a partner (PARTNER: mesh or sphere) at about 20 m/s must rebound as with the
# small fixed step dt_fraction·t_c of the sphere throughout: velocity and spin within 2 % (the
# scheme's own error at dt_fraction 0.1 is about 1 %: it is shown by the fixed step halved), with at
# least 5 times fewer steps. The same with the deck's timestep at the small step and dt_ceiling 16
# (free flight up to 16 times the deck's step). The same large step held fixed must fail (a
# control that shows the test can fail).
#   follow_flight.sh EXE PARTNER
exe=$1 partner=$2
# t_c = 2 sqrt(m / K_nu), K_nu = E L / e^2 (docs/model.md §2.5): 2 mm limestone-like sphere.
read -r small large < <(awk 'BEGIN { pi = atan2(0, -1); d = 0.002; m = 2700 * pi / 6 * d^3
  tc = 2 * sqrt(m / (2e10 * d / 0.25)); printf "%.17g %.17g\n", 0.1 * tc, 1.6 * tc }')
half=$(awk -v s="$small" 'BEGIN { printf "%.17g", s / 2 }')
final() {  # action dt [ceiling] -> "steps vx vz wy" at the end
  "$exe" -in tests/scenes/contact/in.follow_flight -var partner "$partner" -var action "$1" \
      -var dt "$2" -var ceiling "${3:-1}" -log none -echo none 2>&1 | awk '/^ *Step/ { getline; last = $1 " " $3 " " $4 " " $5 } END { print last }'
}
read -r n_ref vx_ref vz_ref w_ref < <(final none "$small")
read -r n_half vx_half vz_half w_half < <(final none "$half")
read -r n_fol vx_fol vz_fol w_fol < <(final follow "$large")
read -r n_big vx_big vz_big w_big < <(final none "$large")
read -r n_ceil vx_ceil vz_ceil w_ceil < <(final follow "$small" 16)
echo "steps: fixed small $n_ref, follow $n_fol, follow dt_ceiling 16 $n_ceil, fixed large $n_big"
echo "vx vz wy: small $vx_ref $vz_ref $w_ref | half $vx_half $vz_half $w_half | follow $vx_fol $vz_fol $w_fol | ceiling $vx_ceil $vz_ceil $w_ceil | large $vx_big $vz_big $w_big"
awk -v nr="$n_ref" -v nf="$n_fol" -v nc="$n_ceil" \
    -v a="$vx_ref $vz_ref $w_ref" -v h="$vx_half $vz_half $w_half" -v f="$vx_fol $vz_fol $w_fol" \
    -v c="$vx_ceil $vz_ceil $w_ceil" -v b="$vx_big $vz_big $w_big" 'BEGIN {
  split(a, r); split(h, s); split(f, g); split(c, q); split(b, x); bad = 0; off = 0
  if (nr == "" || nf == "" || nc == "" || r[2] <= 0) { print "FAIL: a run gave no result"; exit 1 }
  for (k = 1; k <= 3; k++) {
    if (abs(g[k] - r[k]) > 0.02 * abs(r[k])) { print "FAIL: follow " g[k] " vs fixed " r[k]; bad = 1 }
    if (abs(g[k] - s[k]) > 0.02 * abs(s[k])) { print "FAIL: follow " g[k] " vs fixed half " s[k]; bad = 1 }
    if (abs(q[k] - r[k]) > 0.02 * abs(r[k])) { print "FAIL: follow dt_ceiling 16 " q[k] " vs fixed " r[k]; bad = 1 }
    if (abs(x[k] - r[k]) > 0.1 * abs(r[k])) off = 1
  }
  if (nf * 5 > nr) { print "FAIL: follow took " nf " steps, the fixed small step " nr; bad = 1 }
  if (nc * 5 > nr) { print "FAIL: follow with dt_ceiling 16 took " nc " steps, the fixed small step " nr; bad = 1 }
  if (!off) { print "FAIL: the fixed large step rebounds like the small one: the test cannot fail"; bad = 1 }
  exit bad }
  function abs(v) { return v < 0 ? -v : v }'
