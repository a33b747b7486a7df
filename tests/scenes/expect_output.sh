#!/bin/bash
# Runs a deck and checks its screen output: a pattern must occur exactly COUNT times, and the
# exit status must be the expected one.
#   expect_output.sh EXE DECK PATTERN COUNT EXIT_STATUS
set -uo pipefail
exe=$1 deck=$2 pattern=$3 count=$4 status=$5
dir=$(dirname "$deck")
out=$(cd "$dir" && "$exe" -in "$(basename "$deck")" -log none 2>&1)
rc=$?
found=$(grep -c -- "$pattern" <<<"$out")
if [[ $rc -ne $status || $found -ne $count ]]; then
  echo "$out"
  echo "expect_output: exit $rc (want $status), '$pattern' found $found times (want $count)"
  exit 1
fi
echo "expect_output: '$pattern' found $found times, exit $rc"
