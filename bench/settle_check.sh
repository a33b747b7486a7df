#!/bin/bash
# Would -var settle S have changed the product of these runs? For each run folder (events.csv and
# the progress lines of screen.txt, log.liggghts or progress.txt; scripts/sweep writes the first
# two) of a run made without the settle stop or beyond it: where the stop of
# input/common/run_until_rest.in would have ended it (the first chunk end at least S after the chunk of the last breakage event so far), and
# how many events, and breakage events, came after that. No breakage event after it: the product
# at the stop is the product of the run.
#   bench/settle_check.sh S DIR...
set -euo pipefail
settle=$1; shift
for d in "$@"; do
  log=$d/progress.txt
  for f in log.liggghts screen.txt; do [[ -f $d/$f ]] && log=$d/$f; done
  awk -v s="$settle" -v name="$d" '
    FNR == 1 { file++ }
    file == 1 && FNR > 2 { split($0, f, ","); step[++ne] = f[2]; kind[ne] = f[3] }
    file == 2 && /^progress: t = / {
      match($0, /t = [0-9.e+-]+/); t = substr($0, RSTART + 4, RLENGTH - 4) + 0
      match($0, /step [0-9]+/); nc++; chunk_t[nc] = t; chunk_step[nc] = substr($0, RSTART + 5, RLENGTH - 5) + 0 }
    END {
      j = 1; broken = 0; stop = 0
      for (c = 1; c <= nc && !stop; c++) {
        while (j <= ne && step[j] <= chunk_step[c]) { if (kind[j] == "breakage") { broken++; t_last = chunk_t[c] } j++ }
        if (broken && chunk_t[c] - t_last >= s - 5e-7) stop = c  # times printed to 1e-6 s
      }
      after = 0; broken_after = 0
      if (stop) for (k = 1; k <= ne; k++) if (step[k] > chunk_step[stop]) { after++; if (kind[k] == "breakage") broken_after++ }
      if (!stop) printf "%s: ran to t = %g s; settle %g s: no stop (last breakage at the chunk ending %g s)\n", name, chunk_t[nc], s, t_last
      else printf "%s: ran to t = %g s; settle %g s would stop at t = %g s (last breakage at the chunk ending %g s); after it: %d events, %d breakage events\n",
        name, chunk_t[nc], s, chunk_t[stop], t_last, after, broken_after }' "$d/events.csv" "$log"
done
