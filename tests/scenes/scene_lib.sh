# Helpers of the scene tests (sourced). run_deck EXE DECK OUT [-var ...]: runs a deck from the
# repository root with its output in OUT (log in OUT/log.liggghts, screen in OUT/screen.txt: LIGGGHTS
# crashes reading a mesh with -screen none); fails with the log's tail. The scene tests check the
# finest setting: -var preset full unless the arguments name a preset (the first -var wins).
# tester NAME: a dimension from meshes/tester.in. logged PATTERN FIELD: a number from the log.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

fail() { echo "FAIL: $*"; exit 1; }

run_deck() {
  local exe=$1 deck=$2 out=$3 cmd; shift 3
  read -ra cmd <<<"$exe"  # EXE may be a command line: "MPIRUN -np 2 EXE"
  rm -rf "$out" && mkdir -p "$out"
  if ! (cd "$root" && "${cmd[@]}" -in "$deck" -var out "$out" "$@" -var preset full -log "$out/log.liggghts" -screen "$out/screen.txt"); then
    tail -20 "$out/log.liggghts"; fail "$deck did not run"
  fi
  grep -q "^finish: wrote" "$out/log.liggghts" || { tail -20 "$out/log.liggghts"; fail "$deck did not finish"; }
}

tester() { awk -v n="$1" '$1 == "variable" && $2 == n { print $4 }' "$root/meshes/tester.in"; }

# logged LOGFILE REGEX: the first number after REGEX in the log
logged() { grep -a -o -E "$2 *[-0-9.eE+]+" "$1" | head -1 | grep -o -E "[-0-9.eE+]+$"; }

# Columns by header name (awk): put "$by_name" in front of an awk program. header(), on a header
# line, maps each name to its column in col[]: a time series' "# time(s) bodies ..." (the units in
# parentheses dropped) or LIGGGHTS's thermo "Step ..." (which drops the v_ and c_ of variables and
# computes). field(NAME) is that field of the current line; a name the last header did not have
# prints FAIL and sets failed (END blocks begin with `if (failed) exit 1`).
by_name='
  function header(   i, k, name) { split("", col); k = ($1 == "#") ? 1 : 0
    for (i = 1 + k; i <= NF; i++) { name = $i; sub(/\(.*$/, "", name); col[name] = i - k } }
  function field(name) {
    if (!(name in col)) { print "FAIL: no column " name " in the header" > "/dev/stderr"; failed = 1; exit 1 }
    return $col[name] }
'
