#!/bin/bash
# Runs one bad input and checks how it is refused:
#   - the exit status is STATUS (not a crash: no signal, no "Segmentation fault"/"Aborted"), within
#     the ctest timeout (no hang);
#   - one line of the output holds PATTERN's parts in order (PATTERN is split at ". ", which stands
#     for the "; " a CMake list cannot hold; each part is a fixed string in which "?" stands for a
#     square bracket, which would also upset CMake's lists);
#   - the output is clean text: valid UTF-8 without control characters (no freed memory printed
#     after the message).
#   expect_refusal.sh STATUS PATTERN COMMAND...
set -uo pipefail
status=$1 pattern=$2
shift 2
out=$("$@" 2>&1)
rc=$?
fail() { printf '%s\n' "$out" | tail -n 30; echo "expect_refusal: $*"; exit 1; }
((rc == status)) || fail "exit $rc (want $status)"
grep -aqE "Segmentation fault|Aborted|core dumped|terminate called" <<<"$out" && fail "crashed"
printf '%s' "$out" | iconv -f UTF-8 -t UTF-8 > /dev/null 2>&1 || fail "output is not valid UTF-8 (garbage bytes)"
LC_ALL=C grep -aq $'[\x01-\x08\x0b\x0c\x0e-\x1f\x7f]' <<<"$out" && fail "control characters in the output (garbage bytes)"
awk -v p="$pattern" 'BEGIN {
    n = split(p, parts, /\. /)
    for (i = 1; i <= n; i++) {  # fixed text -> regular expression, "?" -> a square bracket
      r = ""
      for (c = 1; c <= length(parts[i]); c++) {
        ch = substr(parts[i], c, 1)
        r = r (ch == "?" ? "[][]" : index("\\^$.|()*+{}[]", ch) ? "\\" ch : ch)
      }
      re[i] = r
    } }
  { s = $0; ok = 1
    for (i = 1; i <= n; i++) { if (!match(s, re[i])) { ok = 0; break }; s = substr(s, RSTART + RLENGTH) }
    if (ok) found = 1 }
  END { exit !found }' <<<"$out" || fail "no line with '$pattern'"
echo "expect_refusal: exit $rc, '$pattern' found"
