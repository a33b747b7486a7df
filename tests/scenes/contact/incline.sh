#!/bin/bash
# Flat multisphere block (cannot roll) on an incline made by tilting gravity (in.incline), μ_s = 0.5,
# μ_d = 0.2, four contacts with K_t = K_nl from the body size L:
#   stick  tanθ = 0.3 (μ_d < tanθ < μ_s): the block stays put apart from the elastic displacement of
#          its tangential springs, δ = M·g·sinθ/(4·K_t): over the hold phase its mean displacement
#          is δ within 20 % (the block also pitches a little) and it moves less than 0.2·δ (no creep).
#   slide  tanθ = 0.7 (> μ_s, below the tipping limit 3): it slides with acceleration
#          g·(sinθ − μ_d·cosθ), 2 % (least-squares slope of v(t) over the hold phase).
#   incline.sh EXE stick|slide
source "$(dirname "$0")/../scene_lib.sh"   # by_name: thermo columns by name
exe=$1 mode=$2
mus=0.5 mud=0.2 g=9.81 dt=2e-6 nsettle=10000 nramp=5000 nhold=15000
tan=0.3
[[ $mode == slide ]] && tan=0.7
log=$(mktemp)
trap 'rm -f "$log"' EXIT
"$exe" -in tests/scenes/contact/in.incline -var tan $tan -var mus $mus -var mud $mud -var dt $dt \
    -var nsettle $nsettle -var nramp $nramp -var nhold $nhold -log none -echo none > "$log"
# Body of flat4.multisphere: 4 spheres r = 4 mm (volume 4·(4/3)πr³, 2700 kg/m³), E = 1e7 Pa for
# block and floor: K_nl = 1/(1/(E L) + 1/(E L)) = E·L/2, L = (6V/π)^(1/3).
awk -v mode="$mode" -v tan=$tan -v mud=$mud -v g=$g -v nsettle=$nsettle "$by_name"'
  /^ *Step / { run++; header(); on = 1; next } /^Loop time/ { on = 0 }
  on && run == 2 && $1 ~ /^[0-9]+$/ { x0 = field("x") }           # settled position: last output of the settle run
  on && run == 4 && $1 ~ /^[0-9]+$/ { n++; t[n] = field("t"); x[n] = field("x"); v[n] = field("vx") }
  END { if (failed) exit 1
    if (n < 100) { print "no thermo output"; exit 1 }
    pi = atan2(0, -1); r = 0.004; V = 4 * 4 / 3 * pi * r^3; M = 2700 * V
    L = (6 * V / pi)^(1 / 3); Kt = 1e7 * L / 2
    th = atan2(tan, 1); bad = 0
    if (mode == "stick") {
      delta = M * g * sin(th) / (4 * Kt); lo = 1e30; hi = -1e30
      for (k = 1; k <= n; k++) { d = x[k] - x0; s += d; if (d < lo) lo = d; if (d > hi) hi = d }
      mean = s / n
      if (sqrt((mean - delta)^2) > 0.2 * delta || hi - lo > 0.2 * delta) bad = 1
      printf "incline tan=%s < mu_s: mean displacement %.4g m (elastic delta = M g sin/(4 K_t) = %.4g m), range over the hold %.3g m%s\n",
        tan, mean, delta, hi - lo, bad ? "  FAIL" : ""
    } else {
      for (k = 1; k <= n; k++) { st += t[k]; sv += v[k]; stt += t[k]^2; stv += t[k] * v[k] }
      a = (n * stv - st * sv) / (n * stt - st^2); want = g * (sin(th) - mud * cos(th))
      if (sqrt((a - want)^2) > 0.02 * want) bad = 1
      printf "incline tan=%s > mu_s: acceleration %.5g m/s^2 (want g(sin - mu_d cos) = %.5g)%s\n", tan, a, want, bad ? "  FAIL" : ""
    }
    exit bad }' "$log"
