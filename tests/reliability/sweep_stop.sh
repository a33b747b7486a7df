#!/bin/bash
# scripts/sweep in a folder whose path has spaces, stopped by SIGTERM once its two runs are going:
# both runs get the stop (exit 143, restart file and interrupted ledger under their folders), the
# sweep waits for them, marks them FAILED, writes no batch and exits 1; no liggghts-crush is left.
#   sweep_stop.sh WORK
set -uo pipefail
work=$1
out="$work/sweep with spaces"
rm -rf "$work" && mkdir -p "$work"
fail() { echo "sweep_stop.sh: $*"; exit 1; }
scripts/sweep --rpm 1000 --seeds "1 2" --jobs 2 --preset full --out "$out" -- -var progress_dt 0.002 \
    > "$work/sweep.txt" 2>&1 &
pid=$!
for _ in $(seq 1 1200); do
  n=$(cat "$out"/rpm1000_shape7_seed*/screen.txt 2> /dev/null | grep -ac "^progress: t")
  ((n >= 2)) && break
  kill -0 $pid 2> /dev/null || fail "the sweep ended early: $(tail -5 "$work/sweep.txt")"
  sleep 0.1
done
kill -TERM $pid
wait $pid
rc=$?
((rc == 1)) || fail "sweep exit $rc after SIGTERM, want 1: $(tail -5 "$work/sweep.txt")"
grep -q "sweep: stopped by SIGTERM: the runs stopped and were waited for" "$work/sweep.txt" || fail "no stop line: $(tail -5 "$work/sweep.txt")"
for n in 1 2; do
  d="$out/rpm1000_shape7_seed$n"
  [[ $(cat "$d/FAILED") == "exit 143: stopped by signal 15" ]] || fail "$d/FAILED: $(cat "$d/FAILED" 2>&1)"
  [[ -s $d/restart.interrupted ]] || fail "no restart file in $d"
  [[ $(head -n1 "$d/ledger.csv") == "# crush-ledger v3 status=running "*" interrupted=SIGTERM"* ]] || fail "$d/ledger.csv: $(head -n1 "$d/ledger.csv")"
done
[[ -e $out/batch ]] && fail "a batch of stopped runs"
pgrep -f -- "-var out rpm1000_shape7_seed" > /dev/null && fail "a run is still going"
echo "sweep in '$out' stopped by SIGTERM: both runs stopped (exit 143), waited for, marked FAILED; no batch"
