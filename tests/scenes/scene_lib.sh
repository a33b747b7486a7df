# Helpers of the scene tests (sourced). run_deck EXE DECK OUT [-var ...]: runs a deck from the
# repository root with its output in OUT (log in OUT/log.liggghts, screen in OUT/screen.txt: LIGGGHTS
# crashes reading a mesh with -screen none); fails with the log's tail.
# tester NAME: a dimension from meshes/tester.in. logged PATTERN FIELD: a number from the log.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

fail() { echo "FAIL: $*"; exit 1; }

run_deck() {
  local exe=$1 deck=$2 out=$3 cmd; shift 3
  read -ra cmd <<<"$exe"  # EXE may be a command line: "MPIRUN -np 2 EXE"
  rm -rf "$out" && mkdir -p "$out"
  if ! (cd "$root" && "${cmd[@]}" -in "$deck" -var out "$out" "$@" -log "$out/log.liggghts" -screen "$out/screen.txt"); then
    tail -20 "$out/log.liggghts"; fail "$deck did not run"
  fi
  grep -q "^finish: wrote" "$out/log.liggghts" || { tail -20 "$out/log.liggghts"; fail "$deck did not finish"; }
}

tester() { awk -v n="$1" '$1 == "variable" && $2 == n { print $4 }' "$root/meshes/tester.in"; }

# logged LOGFILE REGEX: the first number after REGEX in the log
logged() { grep -a -o -E "$2 *[-0-9.eE+]+" "$1" | head -1 | grep -o -E "[-0-9.eE+]+$"; }
