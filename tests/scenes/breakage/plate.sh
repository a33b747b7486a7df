#!/bin/bash
# Scene checks of fix breakage/tavares on the plate deck (docs/model.md §3):
#   damage   a sub-critical impact only damages: E_n = E_{n-1}(1 - D*) with D* solving the damage
#            equation (residual checked here, independently of the model code)
#   repeat   the particle bounces between two plates (e = 1): damage accumulates over impacts
#            until it breaks; each event starts from the previous event's fracture energy
#   break    an impact above the strength breaks at once; mass of bodies + fines = feed mass to
#            1e-12; t10 and the fragment masses against the model (check_breakage_products);
#            momentum of every replacement conserved to 1e-9, no kinetic energy gained;
#            serial and 2 ranks write the same ledger; crush-post reads it
#   sphere   the same for a plain sphere atom (nve/sphere) instead of a fed polyhedron
#   cascade  the breakage goes on in the contact: in the step after the replacement a fragment
#            still overlaps the plate by the parent's overlap, the contact energy goes on (no more
#            than the parent stored: the rest was spent on the breakage), and fragments break again
#   squeeze  a particle squeezed between a floor and a slowly closing plate breaks again and again
#            at its contacts (generations >= 3), mass of bodies + fines = feed mass to 1e-12, and
#            the energy budget closes within 1 % with breakage taking stored energy out (>= 0)
#   pair     two fed particles sent at each other rebound with restitution e = 0.5 (within 5 %):
#            bodies that appear only at the first step still get pair neighbours
#   restart  a restart written after the breakage, read on 1 and on 2 ranks, continues to the
#            same ledger and event log as the uninterrupted run
#   plate.sh EXE CRUSH_POST CASE
set -euo pipefail
exe=$1 post=$2 case=$3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../scene_lib.sh"  # by_name: thermo columns by header name
mpirun_cmd=$here/../../../scripts/mpirun
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
deck=tests/scenes/breakage/in.plate_breakage
gamma=5

check_damage_rows() {  # every damage row: E_after = E_before (1 - D), D solves the equation
  awk -F, -v g=$gamma 'NR > 2 && $3 == "damage" {
      n++; r = $7 / $8; d = $10
      rhs = (2 * g / (2 * g - 5 * d + 5) * r) ^ (2 * g / 5)
      if (sqrt((rhs - d)^2) > 1e-10 || sqrt(($9 - $8 * (1 - d))^2) > 1e-12 * $8) {
        print "damage row " NR " inconsistent: ratio " r " D " d " residual " rhs - d; bad = 1 }
    } END { if (!n) { print "no damage event"; exit 1 } print n " damage events consistent"; exit bad }' "$1"
}

# Thermo rows of a LIGGGHTS log by column name (put "$thermo_rows" in front of an awk program whose
# rules start with `row &&`): header() at each "Step" line, row set on the numeric lines after it.
thermo_rows="$by_name"'
  /^ *Step/ { header(); on = 1; next } /^Loop time/ { on = 0 }
  { row = on && $1 ~ /^[0-9]+$/ }
'

# At least MIN_EVENTS breakage events in EVENTS (events.csv), reaching generation MIN_GENERATION.
check_generations() {
  awk -F, -v events="$2" -v generation="$3" 'NR > 2 && $3 == "breakage" { n++; if ($5 > g) g = $5 }
    END { printf "%d breakage events, generations up to %d\n", n, g; exit !(n >= events && g >= generation) }' "$1"
}

check_mass_balance() {  # sum of the ledger's masses against feed_mass
  awk -F, 'NR == 1 { match($0, /feed_mass=[^ ]*/); feed = substr($0, RSTART + 10, RLENGTH - 10) + 0 }
    NR > 2 { sum += $5; n++ }
    END { rel = (sum - feed) / feed; printf "%d rows, mass balance %.3g\n", n, rel
          exit (rel > 1e-12 || rel < -1e-12) }' "$1"
}

# The breakage of the fed body (id 1) against the model, independently of the C++ (docs/model.md
# §3.2, §3.4, §3.5, §3.7; the fix's default parameters, §5.2): t10 = A[1 − exp(−b′ e_c,b/E50b)] from
# the logged e_c,b and size L, E50 = E∞[1 + (d0/d)^φ], Emax = 4·E50, P the truncated lognormal
# (σ² = 0.09; erfc to 1.2e-7, Numerical Recipes' erfcc), E50b = P⁻¹(P(e_c,b)/2) by bisection (E50 if
# e_c,b ≥ Emax), to 1e-6; its fragments (ledger rows with parent 1) and fines (rows with id 1) add up
# to its mass, the feed mass (1e-12), as many fragments and as much fines mass as the event says;
# the product follows the linear progeny curve P(x) = min(100, 10·t10·x/L): the mass % passing every
# fines bin edge at or below L/10 equals P there (1e-6 relative), passing L/10 is within 5 % of t10,
# and the cumulative % at each fragment's size is within that fragment's own mass % of P (the
# residue of t10 < 10, which P puts at L, aside). Columns by header name. The event must be the
# only breakage (its fragments may not break again).
check_breakage_products() {  # EVENTS LEDGER
  awk -F, '
    function erfc(x,   t, z, r) { z = x < 0 ? -x : x; t = 1 / (1 + 0.5 * z)
      r = t * exp(-z * z - 1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418 + \
          t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587 + \
          t * (-0.82215223 + t * 0.17087277)))))))))
      return x >= 0 ? r : 2 - r }
    function cdf(e) { if (e <= 0) return 0; if (e >= emax) return 1
      return 0.5 * erfc(-(log(e * emax / (emax - e)) - log(e50 * emax / (emax - e50))) / sqrt(2 * 0.09)) }
    function abs(x) { return x < 0 ? -x : x }
    function curve(x) { return x >= L ? 100 : (10 * t10 * x / L < 100 ? 10 * t10 * x / L : 100) }
    FNR == 1 { file++ }
    FNR == 2 { split("", col); for (i = 1; i <= NF; i++) col[$i] = i; next }
    FNR == 1 && file == 2 { match($0, /feed_mass=[^ ]*/); feed = substr($0, RSTART + 10, RLENGTH - 10) + 0; next }
    FNR == 1 { next }
    file == 1 && $col["kind"] == "breakage" { breaks++
      if ($col["id"] == 1) { ec = $col["e_c"]; L = $col["size"]; t10_log = $col["t10"]; nfrag = $col["fragments"]; fines_log = $col["fines_mass"] } }
    file == 2 && $col["kind"] == "body" && $col["parent"] == 1 { n++; m[n] = $col["mass"]; d[n] = $col["d_eq"]; bodies += m[n] }
    file == 2 && $col["kind"] == "fines" && $col["id"] == 1 { k++; fm[k] = $col["mass"]; fd[k] = $col["d_eq"]; fines += fm[k] }
    END {
      if (breaks != 1 || L == "") { print "FAIL: want one breakage event, of body 1; got " breaks + 0; exit 1 }
      bad = 0
      e50 = 150 * (1 + (0.79e-3 / L)^1.3); emax = 4 * e50
      if (ec >= emax) e50b = e50
      else { lo = 0; hi = ec; half = cdf(ec) / 2
             for (i = 0; i < 200; i++) { mid = (lo + hi) / 2; if (cdf(mid) < half) lo = mid; else hi = mid }
             e50b = (lo + hi) / 2 }
      t10 = 63.4 * (1 - exp(-0.033 * ec / e50b))
      printf "body 1 (L %.4g m) broke at e_c,b %.6g J/kg: E50 %.6g, Emax %.6g, E50b %.6g J/kg: t10 %.8g %% (logged %.8g %%, relative difference %.2g)\n", L, ec, e50, emax, e50b, t10, t10_log, (t10 - t10_log) / t10
      if (abs(t10 - t10_log) > 1e-6 * t10) { print "FAIL: t10 differs from the model"; bad = 1 }
      t10 = t10_log
      total = bodies + fines
      printf "fragments %d (event: %d) %.10g kg + fines %d rows %.10g kg (event: %.10g kg) = %.12g kg, feed %.12g kg\n", n, nfrag, bodies, k, fines, fines_log, total, feed
      if (n != nfrag) { print "FAIL: the ledger has " n " fragments of body 1, the event " nfrag; bad = 1 }
      if (abs(fines - fines_log) > 1e-12 * feed) { print "FAIL: fines mass of the ledger differs from the event"; bad = 1 }
      if (abs(total - feed) > 1e-12 * feed) { print "FAIL: fragments + fines differ from the parent mass"; bad = 1 }
      # Passing at each fines bin edge up to L/10 (fines rows: their upper size; every fragment is coarser).
      for (j = 1; j <= k; j++) if (fd[j] <= L / 10) {
        below = 0; for (i = 1; i <= k; i++) if (fd[i] <= fd[j] * (1 + 1e-12)) below += fm[i]
        got = 100 * below / feed; want = curve(fd[j]); edges++
        if (abs(got - want) > 1e-6 * want) { printf "FAIL: passing %.6g m: %.8g %%, curve %.8g %%\n", fd[j], got, want; bad = 1 } }
      at = 0; for (i = 1; i <= k; i++) if (fd[i] <= L / 10) at += fm[i]
      for (i = 1; i <= n; i++) if (d[i] <= L / 10) at += m[i]
      at *= 100 / feed
      printf "passing L/10 = %.4g m: %.5g %% (t10 %.5g %%), %d fines edges on the curve\n", L / 10, at, t10, edges
      if (!edges || abs(at - t10) > 0.05 * t10) { print "FAIL: passing L/10 not within 5 % of t10"; bad = 1 }
      largest = 0; for (i = 1; i <= n; i++) if (m[i] > m[largest]) largest = i
      for (i = 1; i <= n; i++) {
        if (t10 < 10 && i == largest) continue   # the residue: P puts it at L
        below = fines; for (j = 1; j <= n; j++) if (d[j] <= d[i]) below += m[j]
        got = 100 * below / feed; want = curve(d[i]); w = 100 * m[i] / feed
        printf "fragment %.4g m (%.3g %% of the parent): %.4g %% passing, curve %.4g %%\n", d[i], w, got, want
        if (abs(got - want) > w + 1e-9) { print "FAIL: the fragment is off the progeny curve by more than its own mass"; bad = 1 } }
      exit bad }' "$1" "$2"
}

case $case in
damage)
  "$exe" -in $deck -log none -echo none -var speed 3 -var tend 2e-3 -var out "$work/d" > "$work/log"
  check_damage_rows "$work/d/events.csv"
  if grep -q ",breakage," "$work/d/events.csv"; then echo "a sub-critical impact broke the particle"; exit 1; fi
  ;;
repeat)
  "$exe" -in $deck -log none -echo none -var speed 14 -var e_wall 1.0 -var ceiling 0.027 \
      -var tend 3e-3 -var out "$work/r" > "$work/log"
  check_damage_rows "$work/r/events.csv"
  awk -F, 'NR > 2 && $4 == 1 {  # the fed body: damage, damage, ..., breakage, chained
      if (n && sqrt(($8 - last)^2) > 1e-12 * last) { print "event " NR ": E_before " $8 " != previous E_after " last; exit 1 }
      n++; last = $9; kind = $3
      if ($3 == "breakage") { if ($7 <= $8) { print "broke below its strength"; exit 1 } broke = 1; exit 0 }
    } END { if (!broke || n < 3) { print "body 1: " n " events, broke " broke+0 " (want >= 2 damages then breakage)"; exit 1 }
            print "body 1 damaged " n - 1 " times, then broke" }' "$work/r/events.csv"
  ;;
break|sphere)
  sphere=0; [[ $case == sphere ]] && sphere=1
  "$exe" -in $deck -log none -echo none -var tend 2.5e-4 -var sphere $sphere -var out "$work/s" > "$work/log1"
  grep -q ",breakage," "$work/s/events.csv" || { echo "no breakage at 25.2 m/s"; exit 1; }
  check_mass_balance "$work/s/ledger.csv"
  check_breakage_products "$work/s/events.csv" "$work/s/ledger.csv"
  # The global vector of the fix (thermo columns dp, dE: LIGGGHTS drops the v_) at the end of the run.
  awk "$thermo_rows"'
    row && NF > 5 { dp = field("dp"); de = field("dE") }
    END { if (failed) exit 1
          printf "momentum error %.3g, kinetic energy gain %.3g\n", dp, de; exit !(dp <= 1e-9 && de <= 1e-12) }' "$work/log1"
  "$post" product "$work/s/ledger.csv" --json "$work/product.json" > /dev/null
  grep -q '"t10_percent"' "$work/product.json"
  [[ $case == sphere ]] && exit 0
  "$mpirun_cmd" -np 2 "$exe" -in $deck -log none -echo none -var tend 2.5e-4 -var out "$work/p" > "$work/log2"
  if ! diff "$work/s/ledger.csv" "$work/p/ledger.csv" > /dev/null; then
    echo "serial and 2-rank ledgers differ"; diff "$work/s/ledger.csv" "$work/p/ledger.csv" | head; exit 1
  fi
  echo "serial and 2-rank ledgers identical ($(wc -l < "$work/s/ledger.csv") lines)"
  ;;
restart)
  "$exe" -in $deck -log none -echo none -var tend 2.5e-4 -var split 8000 -var out "$work/full" \
      -var restart_file "$work/state.restart" > "$work/log"
  grep -q ",breakage," "$work/full/events.csv" || { echo "no breakage before the restart"; exit 1; }
  for np in 1 2; do
    "$mpirun_cmd" -np $np "$exe" -in $deck -log none -echo none -var tend 2.5e-4 -var restarted 1 \
        -var out "$work/cont$np" -var restart_file "$work/state.restart" > "$work/log$np"
    for f in ledger.csv events.csv; do
      diff -q "$work/full/$f" "$work/cont$np/$f" > /dev/null || { echo "$f differs after restart on $np ranks"; exit 1; }
    done
    echo "restart read on $np ranks: same ledger and events as the uninterrupted run"
  done
  ;;
cascade)
  "$exe" -in $deck -log none -echo none -var tend 2.5e-4 -var every 1 -var seed 2 -var out "$work/c" > "$work/log"
  grep -q "broke at .* [1-9][0-9]* of [0-9]* contacts carried on" "$work/log" ||
    { grep "broke at" "$work/log"; echo "no contact carried on"; exit 1; }
  # Rows of the steps before (N - 1, N: the breakage step) and after the replacement (N + 1).
  awk "$thermo_rows"'
    row && NF > 5 { step = $1; low[step] = field("lowest"); ec[step] = field("ec")
                    if (!broke && field("breaks") >= 1) broke = step }
    END {
      if (failed) exit 1
      if (!broke) { print "no breakage"; exit 1 }
      b = broke; before = low[b]; after = low[b + 1]
      printf "step %d: lowest sphere %.4g m into the plate, next step %.4g m; contact energy %.4g -> %.4g J/kg\n",
             b, -before, -after, ec[b], ec[b + 1]
      if (!(after < 0 && after <= 0.95 * before)) { print "the contact ended at the replacement"; exit 1 }
      rate = ec[b] - ec[b - 1]
      if (!(ec[b + 1] > 0)) { print "no contact energy after the replacement"; exit 1 }
      if (!(ec[b + 1] <= ec[b] + 2 * rate)) { print "the replacement stored more energy than the parent had"; exit 1 }
    }' "$work/log"
  check_generations "$work/c/events.csv" 2 0
  ;;
squeeze)
  "$exe" -in tests/scenes/breakage/in.squeeze -log none -echo none -var out "$work/q" > "$work/log"
  check_generations "$work/q/events.csv" 3 3
  check_mass_balance "$work/q/ledger.csv"
  # The budget closes within 1 % at every thermo row once the lid has done work (> 1 mJ).
  awk "$thermo_rows"'
    row { input = field("input"); if (input <= 1e-3) next
      rows++; r = field("output") / input - 1; if (r < 0) r = -r; if (r > worst) worst = r
      f = field("fracture"); if (!(f >= -1e-9)) negative = 1 }
    END { if (failed) exit 1
          printf "%d rows: largest energy residual %.3g, last fracture term %.4g J\n", rows, worst, f
          exit !(rows >= 5 && worst <= 0.01 && !negative) }' "$work/log"
  ;;
pair)
  "$exe" -in tests/scenes/breakage/in.pair_feed -log none -echo none -var out "$work/pair" > "$work/log"
  awk -F, 'NR > 2 && $1 == "body" { n++; if ($14 * $17 <= 0) bad = 1; v = ($17 < 0 ? -$17 : $17); if (v < 0.95 * 2.5 || v > 1.05 * 2.5) bad = 1
             printf "body %s: z %.4g m, vz %.4g m/s\n", $2, $14, $17 }
           END { exit (n != 2 || bad) }' "$work/pair/ledger.csv"
  ;;
*) echo "unknown case $case"; exit 2 ;;
esac
