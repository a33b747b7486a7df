#!/bin/bash
# Runs crush-calibrate with the given arguments and passes when it exits with status 1 and its
# error output contains PATTERN (grep -F), in which ". " stands for "; " (CMake lists split at
# semicolons). Usage: expect_error.sh EXE PATTERN ARGS...
exe=$1 pattern=${2//. /; }
shift 2
err=$("$exe" "$@" 2>&1 >/dev/null)
status=$?
echo "$err"
[[ $status -eq 1 ]] || { echo "expect_error: exit status $status, expected 1"; exit 1; }
grep -qF -- "$pattern" <<<"$err" || { echo "expect_error: no '$pattern' in the error output"; exit 1; }
