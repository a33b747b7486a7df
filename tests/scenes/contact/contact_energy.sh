#!/bin/bash
# The contact energy per atom of fix crush/contact, f_ID[1], against docs/model.md §2.4 computed here
# from LIGGGHTS's own force on the atom (fx, fy, fz; the contact's is the only force): at every step
# in contact, E_i = ½(F_n² + |F_t|²)/K_i' with K_i' = f·E_i·L_i (f the softening factor 0.1, L_i the
# sphere's diameter, E_i its own modulus: the partner's spring is not counted), to 1e-9 relative; and
# f_ID[2], the largest normal force, = the force along the normal from the partner (1e-9).
#   head       limestone sphere (20 mm) on a steel primitive wall, head-on (no tangential force)
#   oblique    the same at 45° (vx = 1 m/s, μ_s 0.5, μ_d 0.3): sticking and sliding, |F_t|² counted
#   mesh       oblique on a steel mesh wall (tests/scenes/contact/plate.stl), inside a triangle
#   mesh_edge  the same across the edge between the plate's two triangles
#   pair       limestone sphere (20 mm) on a steel sphere (12 mm, 7800 kg/m³), oblique: each atom
#              gets ½|F|²/K' with its own spring
#   pair_mpi   the same on 2 ranks, one sphere on each (the pair with a ghost partner counts once)
#   contact_energy.sh EXE CASE [MPIRUN]
set -euo pipefail
exe=$1 case=$2 mpirun=${3:-}
run=("$exe")
E=1.54e10 E2=2.4e11 soft=0.1 d=0.02 d2=0.012 rho2=7800 e=0.5 dt=1e-7 steps=700
partner=primitive kind=0 vx=0 x0=0 y0=0 tangential=0
case $case in
  head) ;;
  oblique) vx=1 tangential=1 ;;
  mesh) partner=mesh kind=1 vx=1 x0=-0.01 y0=0.005 tangential=1 ;;
  mesh_edge) partner=mesh kind=1 vx=1 x0=-2e-5 y0=0 tangential=1 ;;
  pair) partner=sphere kind=2 vx=1 tangential=1 ;;
  pair_mpi) partner=sphere kind=2 vx=1 tangential=1; run=("$mpirun" -np 2 "$exe") ;;
  *) echo "unknown case $case"; exit 2 ;;
esac
log=$(mktemp)
trap 'rm -f "$log"' EXIT
"${run[@]}" -in tests/scenes/contact/in.contact_energy -var kind $kind -var E $E -var E2 $E2 \
    -var e $e -var mus 0.5 -var mud 0.3 -var soft $soft -var d $d -var d2 $d2 -var rho2 $rho2 \
    -var vx $vx -var x0 $x0 -var y0 $y0 -var dt $dt -var steps $steps -log none -echo none > "$log"
if [[ $case == pair_mpi ]] && ! grep -q "1 by 1 by 2 MPI processor grid" "$log"; then
  echo "FAIL: the 2-rank run did not split the box between the spheres"; exit 1
fi
awk -v E=$E -v E2=$E2 -v f=$soft -v d=$d -v d2=$d2 -v p=$partner -v c=$case -v tangential=$tangential '
  function rel(a, b) { return (a - b) / (b > 0 ? b : 1e-300) }
  function abs(x) { return x < 0 ? -x : x }
  /^ *Step / { for (i = 1; i <= NF; i++) col[$i] = i; on = 1  # thermo columns by name (no c_, v_)
    for (k = split("e1 e2 f1 f2 fx1 fy1 fz1 nx ny nz", names, " "); k > 0; k--)
      if (!(names[k] in col)) { print "no thermo column " names[k]; exit 1 }
    next }
  /^Loop time/ { on = 0 }
  on && $1 ~ /^[0-9]+$/ {
    fx = $col["fx1"]; fy = $col["fy1"]; fz = $col["fz1"]
    F2 = fx * fx + fy * fy + fz * fz
    if (F2 == 0) { if ($col["e1"] != 0) { print "energy " $col["e1"] " without a force at step " $1; bad = 1 } next }
    n++
    fn = fx * $col["nx"] + fy * $col["ny"] + fz * $col["nz"]   # normal force on sphere 1
    ft2 = F2 - fn * fn; if (ft2 / F2 > share) share = ft2 / F2
    want1 = 0.5 * (fn * fn + ft2) / (f * E * d)
    if (abs(rel($col["e1"], want1)) > 1e-9) { worst_e++; if (worst_e <= 3) printf "step %d: e1 %.12g, want %.12g\n", $1, $col["e1"], want1 }
    if (abs(rel($col["f1"], fn)) > 1e-9) { worst_f++; if (worst_f <= 3) printf "step %d: fmax1 %.12g, want %.12g\n", $1, $col["f1"], fn }
    if (p == "sphere") {
      want2 = 0.5 * (fn * fn + ft2) / (f * E2 * d2)
      if (abs(rel($col["e2"], want2)) > 1e-9) { worst_e++; if (worst_e <= 3) printf "step %d: e2 %.12g, want %.12g\n", $1, $col["e2"], want2 }
      if (abs(rel($col["f2"], fn)) > 1e-9) { worst_f++; if (worst_f <= 3) printf "step %d: fmax2 %.12g, want %.12g\n", $1, $col["f2"], fn }
    }
    if ($col["e1"] > peak) { peak = $col["e1"]; peak_f = fn }
  }
  END {
    if (n < 100) { print c ": only " n " steps in contact"; exit 1 }
    printf "%s: %d steps in contact, peak energy %.6g J at F_n %.6g N, largest |F_t|^2/|F|^2 %.3g; %d energies and %d normal forces off\n",
           c, n, peak, peak_f, share, worst_e, worst_f
    if (tangential && share < 0.05) { print "FAIL: no tangential force to speak of"; exit 1 }
    if (!tangential && share > 1e-20) { print "FAIL: tangential force in a head-on impact"; exit 1 }
    exit (bad || worst_e || worst_f) }' "$log"
