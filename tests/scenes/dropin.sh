#!/bin/bash
# Drop-in check: a shortened copy of a Debian LIGGGHTS tutorial runs through /usr/bin/liggghts and
# through liggghts-crush on the same number of ranks; their thermo output must be identical.
#   dropin.sh TUTORIAL_DIR DECK STEP_DIVISOR NPROCS WORKDIR CRUSH_EXE LIGGGHTS_EXE
set -euo pipefail
tutorial=$1 deck=$2 divisor=$3 nprocs=$4 work=$5 crush=$6 stock=$7
here=$(cd "$(dirname "$0")" && pwd)
mpirun_cmd=$here/../../scripts/mpirun

rm -rf "$work"
mkdir -p "$work"
cp -r "$tutorial"/. "$work"
cd "$work"
mkdir -p post
# Shorten: drop the stale serial-only `processors 1 1 1`, drop dumps, divide run, thermo and
# timestep-check intervals.
awk -v d="$divisor" '
  /^[ \t]*processors[ \t]+1[ \t]+1[ \t]+1/ { next }
  /^[ \t]*dump[ \t]/ { next }
  $1 == "run" || $1 == "thermo" { $2 = int($2 / d); if ($2 < 1) $2 = 1 }
  $4 == "check/timestep/gran" { $5 = int($5 / d); if ($5 < 1) $5 = 1 }
  { print }' "$deck" > in.dropin

run() {  # $1 executable, $2 output name (LIGGGHTS reading a mesh needs a screen: no -screen none)
  if ((nprocs > 1)); then
    "$mpirun_cmd" -np "$nprocs" "$1" -in in.dropin -log "$2.log" -screen "$2.screen"
  else
    "$1" -in in.dropin -log "$2.log" -screen "$2.screen"
  fi
}
thermo() {  # thermo blocks of a log: from each "Step" header to its "Loop time" line
  awk '/^ *Step /{on=1} /^Loop time/{on=0} on' "$1"
}

run "$stock" stock
run "$crush" crush
thermo stock.log > thermo.stock
thermo crush.log > thermo.crush
lines=$(wc -l < thermo.stock)
if ((lines < 3)); then
  echo "dropin: no thermo output from $stock on $deck"; exit 1
fi
if ! diff thermo.stock thermo.crush; then
  echo "dropin: thermo of liggghts-crush differs from liggghts ($deck, $nprocs ranks)"; exit 1
fi
echo "dropin: $lines thermo lines identical ($deck, $nprocs ranks)"
