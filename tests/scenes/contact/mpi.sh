#!/bin/bash
# Serial and 2-rank runs of in.settle_mpi (125 spheres settling in a box, pair and wall contacts,
# contacts across the rank boundary) give the same thermo output: kinetic and rotational energy,
# largest normal contact force and total contact energy of fix crush/contact. Values may differ in
# the last digits only: global sums are reduced in another order, and the forces on an atom are
# added in its neighbour-list order, which the domain split changes. Allowed: 1e-9 relative.
# A contact with a ghost partner counted twice (or not at all) changes f_cc[2] far beyond that.
#   mpi.sh EXE MPIRUN
set -euo pipefail
exe=$1 mpirun=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$exe" -in tests/scenes/contact/in.settle_mpi -var steps 10000 -log none -echo none > "$tmp/np1"
"$mpirun" -np 2 "$exe" -in tests/scenes/contact/in.settle_mpi -var steps 10000 -log none -echo none > "$tmp/np2"
grep -q "1 by 1 by 2 MPI processor grid" "$tmp/np2" || { echo "mpi: the 2-rank run did not split the box"; exit 1; }
thermo() { awk '/^ *Step /{on=1; next} /^Loop time/{on=0} on && NF == 6' "$1"; }
# The column of the largest normal force (f_cc[1]) by its name in the thermo header.
force=$(awk '/^ *Step / { for (i = 1; i <= NF; i++) if ($i == "cc[1]") { print i; exit } }' "$tmp/np1")
[[ -n $force ]] || { echo "mpi: no column cc[1] in the thermo header"; exit 1; }
paste <(thermo "$tmp/np1") <(thermo "$tmp/np2") | awk -v force="$force" '
  { n++; for (k = 1; k <= 6; k++) { a = $k; b = $(k + 6); d = a - b; if (d < 0) d = -d
      m = (a < 0 ? -a : a); if ((b < 0 ? -b : b) > m) m = (b < 0 ? -b : b)
      if (d > 1e-9 * m + 1e-30) { bad++; if (bad < 5) print "differs at line " n " column " k ": " a " vs " b }
      if (m > 0 && d / m > worst) worst = d / m }
    if ($force > 0) contacts++ }
  END { if (n < 30 || contacts < 10) { print "mpi: too little thermo output or no contacts"; exit 1 }
    printf "serial vs 2 ranks: %d thermo lines, largest relative difference %.2g (allowed 1e-9)%s\n", n, worst, bad ? "  FAIL" : ""
    exit bad > 0 }'
