#!/bin/bash
# Every "NAME [DEFAULT]" of a deck's header ("# Variables ... default in brackets") is the value the
# deck runs with when NAME is not given: the deck is run from a fresh folder as a user would (its
# default out folder under it), included by a wrapper that prints each variable after the deck is
# done, and each printed value must equal the header's (numbers to 1e-12, words exactly). tend is
# the one variable given (a short run): its header default is compared with the deck's own
# `variable tend index` line, which nothing overrides.
#   deck_defaults.sh EXE OUT DECK TEND
source "$(dirname "$0")/scene_lib.sh"
exe=$1 out=$2 deck=$root/$3 tend=$4
name=$(basename "$deck")
# the header's pairs: lines from "# Variables" to the first line that is not a comment
mapfile -t pairs < <(awk '/^# Variables/ { on = 1; next } on && !/^#/ { exit }
  on { line = $0
       while (match(line, /[A-Za-z_][A-Za-z_0-9]* \[[^]]*\]/)) {
         pair = substr(line, RSTART, RLENGTH); line = substr(line, RSTART + RLENGTH)
         split(pair, w, " \\["); sub(/\]$/, "", w[2]); print w[1] "=" w[2] } }' "$deck")
((${#pairs[@]} >= 10)) || fail "$name: only ${#pairs[@]} NAME [DEFAULT] pairs in the header"
rm -rf "$out" && mkdir -p "$out"
{
  echo "include $deck"
  for p in "${pairs[@]}"; do
    n=${p%%=*}
    [[ $n == tend ]] || echo "print \"deck_default: $n=\${$n}\""
  done
} > "$out/in.wrapper"
(cd "$out" && env -u CRUSH_ROOT "$exe" -in in.wrapper -var crush_root "$root" -var tend "$tend" -log log.liggghts \
  -screen screen.txt) || { tail -20 "$out/log.liggghts"; fail "$name did not run"; }
deck_tend=$(awk '$1 == "variable" && $2 == "tend" && $3 == "index" { print $4; exit }' "$deck")
checked=0 wrong=0
for p in "${pairs[@]}"; do
  n=${p%%=*} want=${p#*=}
  if [[ $n == tend ]]; then
    got=$deck_tend
  else
    got=$(sed -n "s/^deck_default: $n=//p" "$out/log.liggghts" | head -1)
  fi
  if awk -v a="$want" -v b="$got" 'BEGIN {
       num = "^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$"
       if (a ~ num && b ~ num) { d = a - b; if (d < 0) d = -d; m = (a < 0 ? -a : a); exit !(d <= 1e-12 * m + 1e-300) }
       exit !(a == b) }'; then
    checked=$((checked + 1))
  else
    echo "FAIL: $name: the header says $n [$want], the deck uses '$got'"
    wrong=$((wrong + 1))
  fi
done
((wrong == 0)) || exit 1
echo "$name: $checked header defaults equal the values the deck runs with"
echo "deck_defaults: pass"
