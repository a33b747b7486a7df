#!/bin/bash
# Energy budget of a head-on collision without breakage (tests/scenes/contact/in.energy_budget,
# docs/model.md §8), at the decks' timestep (0.1 of the critical time): at every printed step the
# kinetic energy at the start equals kinetic + elastic stored + dissipated (normal hysteresis +
# friction) + (lost − created) within 1 % of it, nothing is created or lost, and at the end the
# dissipated energy is (1 − e²) of the kinetic energy at the start, within 1 % of that (of the
# start's kinetic energy for e = 1). With e = 1 the timestep is half the decks' (dt_fraction 0.05):
# at an output step in contact velocity Verlet's kinetic energy is ahead of the work of the forces
# by dt²|F|²/8m per body, (dt/t_c)² of the stored energy, and with e = 1 all the impact energy is
# stored at the peak (1 % of it at dt_fraction 0.1 for a pair; the decks' e ≤ 0.2 store 4 % of it).
#   energy_budget.sh EXE PARTNER E [MPIRUN]   (PARTNER sphere|mesh; MPIRUN: run on 2 ranks with it)
set -euo pipefail
exe=$1 partner=$2 e=$3 mpirun=${4:-}
cmd=("$exe")
[[ -n $mpirun ]] && cmd=("$mpirun" -np 2 "$exe")
log=$(mktemp)
trap 'rm -f "$log"' EXIT
"${cmd[@]}" -in tests/scenes/contact/in.energy_budget -var partner "$partner" -var e "$e" \
  -var steps 800 -var dt_fraction "$(awk -v e="$e" 'BEGIN { print (e == 1 ? 0.05 : 0.1) }')" -log none -echo none > "$log" 2>&1 || { tail -20 "$log"; echo "FAIL: the deck did not run"; exit 1; }
awk -v e="$e" -v p="$partner" -v ranks="${mpirun:+2}" '
  function abs(x) { return x < 0 ? -x : x }
  # The column names of the "budget" lines, from the "budget_columns" line of the deck.
  $1 == "budget_columns" { for (i = 2; i <= NF; i++) col[$i] = i; next }
  function field(name) { if (!(name in col)) { print "FAIL: no column " name " in budget_columns"; missing = 1; exit 1 }; return $col[name] }
  $1 == "budget_start" { ke0 = $2; next }
  $1 != "budget" { next }
  { ke = field("ke"); el = field("elastic"); hy = field("hysteresis"); fr = field("friction")
    created = field("created"); lost = field("lost"); walls = field("walls_trapezoidal"); n++
    accounted = ke + el + hy + fr + lost - created
    r = abs(ke0 + walls - accounted) / ke0; if (r > worst) worst = r
    if (created != 0 || lost != 0) other = 1 }
  END {
    if (missing) exit 1
    if (n < 10 || !(ke0 > 0)) { print "FAIL: too few budget lines (" n ") or no kinetic energy at the start"; exit 1 }
    expected = (1 - e * e) * ke0; d = hy + fr
    scale = e < 1 ? expected : ke0
    printf "%s e = %s%s: kinetic %.6g -> %.6g J, dissipated %.6g J (expected %.6g, %+.3f %%), worst residual %.2e\n", \
           p, e, ranks ? " (2 ranks)" : "", ke0, ke, d, expected, 100 * (d - expected) / scale, worst
    bad = 0
    if (worst > 0.01) { print "FAIL: the budget does not close within 1 %"; bad = 1 }
    if (abs(d - expected) > 0.01 * scale) { print "FAIL: dissipated energy is not (1 - e^2) KE_0 within 1 %"; bad = 1 }
    if (other) { print "FAIL: energy created or lost without breakage"; bad = 1 }
    exit bad }' "$log"
echo "energy_budget: pass"
