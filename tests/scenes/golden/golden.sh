#!/bin/bash
# Golden regression test of the contact models (hysteretic/linear + linear/coulomb, pairs and a mesh
# wall), as LAMMPS's unittest/force-styles: tests/scenes/golden/in.golden (32 spheres, a plate)
# gives the forces, torques and elastic contact energies of tests/scenes/golden/contact_golden.csv
# after setup (step 0) and after 100 and 200 steps, to 1e-12 relative (of the column's largest
# magnitude at that step), serially, on 2 ranks, and after a restart at step 100 read on 1 and on
# 2 ranks (steps 200; the restarted run's setup-pass dump at step 100 is not compared, see the deck).
#   golden.sh EXE MPIRUN OUT          check
#   golden.sh EXE MPIRUN OUT --write  write contact_golden.csv from a serial run (after a deliberate
#                                     change of the models; say why in the commit)
set -euo pipefail
exe=$1 mpirun=$2 out=$3 write=${4:-}
here=$(dirname "$0")
golden=$here/contact_golden.csv
tol=1e-12
rm -rf "$out" && mkdir -p "$out"
deck() {  # deck NAME MODE [RANKS]: runs the deck into $out/NAME, its dump as CSV in $out/NAME.csv
  local name=$1 mode=$2 ranks=${3:-1} cmd=("$exe")
  [[ $ranks == 2 ]] && cmd=("$mpirun" -np 2 "$exe")
  mkdir -p "$out/$name"
  [[ $mode == second ]] && cp "$out/restart/golden.restart" "$out/$name/"
  "${cmd[@]}" -in "$here/in.golden" -var out "$out/$name" -var mode "$mode" -log none -echo none \
    > "$out/$name/screen.txt" 2>&1 || { tail -5 "$out/$name/screen.txt"; echo "golden: FAIL: $name did not run"; exit 1; }
  awk 'BEGIN { print "step,id,fx,fy,fz,tqx,tqy,tqz,contact_energy" }
       /^ITEM: TIMESTEP/ { getline; step = $1; next } /^ITEM/ { next }
       NF == 8 { printf "%s", step; for (k = 1; k <= 8; k++) printf ",%s", $k; print "" }' \
    "$out/$name/golden.txt" > "$out/$name.csv"
}
deck serial full
if [[ $write == --write ]]; then
  { echo "# tests/scenes/golden/in.golden run serially (tests/scenes/golden/golden.sh --write): forces (N), torques (N m), elastic contact energy (J)"
    cat "$out/serial.csv"; } > "$golden"
  echo "golden: wrote $golden"; exit 0
fi
deck np2 full 2
grep -q "2 by 1 by 1 MPI processor grid" "$out/np2/screen.txt" || { echo "golden: FAIL: the 2-rank run did not split the box"; exit 1; }
deck restart first
deck restarted second
deck restarted_np2 second 2
# compare REFERENCE RUN SKIP_STEP: every value of RUN against the reference (columns by header name).
compare() {
  awk -F, -v tol="$tol" -v skip="$3" -v run="$2" '
    FNR == 1 { file++; header = 0 }
    /^#/ { next }
    !header { header = 1; for (k = 1; k <= NF; k++) col[file, $k] = k; next }
    { key = $col[file, "step"] SUBSEP $col[file, "id"] }
    file == 1 { for (c in names) { x = $col[1, c]; ref[key, c] = x; a = x < 0 ? -x : x; s = $col[1, "step"]
                  if (a > scale[s, c]) scale[s, c] = a }; next }
    { s = $col[2, "step"]; if (s == skip) next
      for (c in names) { if (!((key, c) in ref)) { print "golden: FAIL: " run ": no reference for step " s " id " $col[2, "id"]; bad = 1; exit 1 }
        d = $col[2, c] - ref[key, c]; if (d < 0) d = -d; r = scale[s, c] > 0 ? d / scale[s, c] : d
        if (r > worst) { worst = r; at = "step " s " id " $col[2, "id"] " " c }; n++ } }
    BEGIN { split("fx fy fz tqx tqy tqz contact_energy", list, " "); for (i in list) names[list[i]] = 1 }
    END { if (bad) exit 1
      if (worst == 0) printf "golden: %-14s %4d values, identical to the reference\n", run, n
      else printf "golden: %-14s %4d values, largest difference %.2g (%s; allowed %s)\n", run, n, worst, at, tol
      if (n < 32 * 7) { print "golden: FAIL: " run ": too few values"; exit 1 }
      exit !(worst <= tol) }' "$1" "$out/$2.csv" || { echo "golden: FAIL: $2 differs from the reference"; exit 1; }
}
compare "$golden" serial ""
compare "$golden" np2 ""
compare "$golden" restart ""
compare "$golden" restarted 100
compare "$golden" restarted_np2 100
# The reference itself must show contacts loading, unloading and sliding, not an idle box.
awk -F, '!/^#/ && $2 != "id" { if ($9 > 0) stored++; if ($6 != 0) torque++ }
  END { if (stored < 32 || torque < 32) { print "golden: FAIL: the reference has too few contacts"; exit 1 } }' "$golden"
echo "golden: pass"
