#!/bin/bash
# Interrupted runs, on the plate deck (particle 5 at 25.2 m/s, breakage, to 4 ms):
#   resume   SIGTERM after 8 progress chunks: exit 143, the ledger marked interrupted=SIGTERM with
#            tend, restart.interrupted under out; crush-post refuses the ledger (exit 1) and reads it
#            with --allow-incomplete; -var restart resumes it to the same ledger and event log as an
#            uninterrupted run, byte for byte
#   sigint   the same with SIGINT: exit 130
#   setup    SIGTERM during set-up (a shell sleep before the box exists): exit 143, nothing run
#   mpi      SIGTERM to scripts/mpirun of 2 ranks (which passes it on as SIGUSR2, what mpirun
#            forwards): both ranks stop at the same step, non-zero exit, the ledger marked
#            interrupted=SIGUSR2 and the restart file; resumed on 2 ranks, the same ledger and event
#            log as the uninterrupted serial run
#   error    a deck that writes its ledger in a first run and then stops with an error (error->all,
#            and error->one, which aborts): exit 1, the ledger marked failed=error, crush-post
#            refuses it
#   running  a run that writes its ledger as it goes (ledger_every): status=running while it runs,
#            refused by crush-post; its out folder's lock names it and refuses a second run into
#            the folder; after SIGKILL the ledger still says running, and the next run into the
#            folder takes the stale lock over, removes the old ledger and ends status=complete
#   diskfull out on a small tmpfs that fills up: exit 1 naming the write that failed, the ledger
#            never says complete, crush-post refuses it
#   cost     dt_fraction 1e-6: the steps to tend said before the run with a warning above 1e8,
#            and progress lines every progress_wall s of wall time with no progress_dt chunk done
#   interrupt.sh EXE CRUSH_POST CASE WORK [MPIRUN]
set -uo pipefail
exe=$1 post=$2 case=$3 work=$4 mpirun=${5:-}
rm -rf "$work" && mkdir -p "$work"
deck=input/impact_plate/in.impact_plate
args=(-log none -echo none -var preset full -var tend 0.004 -var progress_dt 0.0001 -var dump_dt 1)
fail() { echo "interrupt.sh: $*"; exit 1; }

launch=("$exe")
[[ $case == mpi ]] && launch=("$mpirun" -np 2 "$exe")

# Starts the deck, waits for N progress lines, sends SIGNAL; prints the exit status.
interrupt() {  # OUT N SIGNAL [deck arguments...]
  local out=$1 n=$2 signal=$3
  shift 3
  "${launch[@]}" -in $deck "${args[@]}" -var out "$out" "$@" > "$out.screen" 2>&1 &
  local pid=$!
  for _ in $(seq 1 1200); do
    (($(grep -ac "^progress: t" "$out.screen") >= n)) && break
    kill -0 $pid 2> /dev/null || break
    sleep 0.05
  done
  kill -"$signal" $pid
  wait $pid
  echo $?
}

case $case in
resume|sigint)
  signal=TERM want=143
  [[ $case == sigint ]] && signal=INT want=130
  rc=$(interrupt "$work/cut" 8 $signal)
  [[ $rc == "$want" ]] || { tail -5 "$work/cut.screen"; fail "exit $rc after SIG$signal, want $want"; }
  header=$(head -n1 "$work/cut/ledger.csv")
  [[ $header == *" interrupted=SIG$signal tend=0.004"* ]] || fail "ledger header not marked: $header"
  [[ $header == "# crush-ledger v3 status=running "* ]] || fail "interrupted ledger not status=running: $header"
  [[ -e $work/cut/run.lock ]] && fail "the interrupted run left its lock"
  [[ -s $work/cut/restart.interrupted ]] || fail "no restart file under out"
  ls restart_forced_liggghts_* > /dev/null 2>&1 && fail "a forced restart file in the working directory"
  grep -aq "liggghts-crush: interrupted by SIG$signal at step" "$work/cut.screen" || fail "no interruption line"
  echo "SIG$signal: exit $rc, $header"
  [[ $case == sigint ]] && exit 0
  "$post" product "$work/cut/ledger.csv" > "$work/post.txt" 2>&1
  rc=$?
  ((rc == 1)) || fail "crush-post product took the interrupted ledger (exit $rc)"
  grep -q "the run was interrupted by SIGTERM" "$work/post.txt" || fail "crush-post does not say why: $(cat "$work/post.txt")"
  "$post" product "$work/cut/ledger.csv" --allow-incomplete > /dev/null 2>&1 || fail "--allow-incomplete refused"
  # Resumes that do not belong to the restart are refused before anything runs.
  restart=$work/cut/restart.interrupted
  head -c 1000 "$restart" > "$work/cut.restart"
  refused() {  # WANT DECK ARGS...: exit 1 within 60 s, the ERROR line holding WANT
    local want=$1 with_deck=$2
    shift 2
    timeout 60 "$exe" -in "$with_deck" -log none -echo none -var out "$work/refused" "$@" > "$work/refused.screen" 2>&1
    local rc=$?
    ((rc == 1)) || fail "resume with $*: exit $rc, want 1"
    grep -aqF "ERROR: $want" "$work/refused.screen" || fail "resume with $*: $(grep -a ERROR "$work/refused.screen")"
  }
  refused "impact_plate: variable restart: '$work/cut.restart' is cut short or not a restart file of liggghts-crush (no seal at its end)" \
      $deck "${args[@]}" -var restart "$work/cut.restart"
  refused "rotary_impact: variable restart: '$restart' was written by deck impact_plate, not rotary_impact" \
      input/rotary_impact/in.rotary_impact -var restart "$restart"
  refused "fix crush/checkpoint: the restart file does not belong to this run: speed 25.2 (restart) vs 30 (this run); shape 5 (restart) vs 4 (this run)" \
      $deck "${args[@]}" -var restart "$restart" -var speed 30 -var shape 4
  refused "fix crush/checkpoint: the restart file does not belong to this run: tend 0.0001 s is not after the restart's time" \
      $deck -var tend 0.0001 "${args[@]}" -var restart "$restart"
  echo "refused: a cut-short restart, another deck's resume, changed variables, a tend before the restart's time"
  "$exe" -in $deck "${args[@]}" -var out "$work/full" > "$work/full.screen" 2>&1 || fail "uninterrupted run failed"
  mkdir -p "$work/resumed"
  "$exe" -in $deck "${args[@]}" -var out "$work/resumed" -var restart "$work/cut/restart.interrupted" \
      > "$work/resumed.screen" 2>&1 || { tail -5 "$work/resumed.screen"; fail "resumed run failed"; }
  grep -aq "crush/checkpoint: clock set to the restart's time" "$work/resumed.screen" || fail "clock not set"
  for f in ledger.csv events.csv; do
    cmp -s "$work/full/$f" "$work/resumed/$f" || { diff "$work/full/$f" "$work/resumed/$f" | head -5; fail "$f differs from the uninterrupted run"; }
  done
  echo "resumed from $(grep -a -m1 "clock set" "$work/resumed.screen"): same ledger and events as the uninterrupted run"
  ;;
mpi)
  rc=$(interrupt "$work/cut" 8 TERM)
  ((rc != 0)) || fail "mpirun exit 0 after SIGTERM"
  (($(grep -ac "liggghts-crush: SIGUSR2: stopping" "$work/cut.screen") == 2)) || { tail -5 "$work/cut.screen"; fail "not both ranks got the stop request"; }
  grep -aq "Segmentation\|signal 11" "$work/cut.screen" && fail "crashed"
  [[ $(head -n1 "$work/cut/ledger.csv") == *" interrupted=SIGUSR2 tend=0.004"* ]] || fail "ledger header not marked"
  [[ -s $work/cut/restart.interrupted ]] || fail "no restart file under out"
  "$exe" -in $deck "${args[@]}" -var out "$work/full" > "$work/full.screen" 2>&1 || fail "uninterrupted run failed"
  mkdir -p "$work/resumed"
  "$mpirun" -np 2 "$exe" -in $deck "${args[@]}" -var out "$work/resumed" -var restart "$work/cut/restart.interrupted" \
      > "$work/resumed.screen" 2>&1 || { tail -5 "$work/resumed.screen"; fail "resumed run failed"; }
  for f in ledger.csv events.csv; do
    cmp -s "$work/full/$f" "$work/resumed/$f" || { diff "$work/full/$f" "$work/resumed/$f" | head -5; fail "$f differs from the uninterrupted serial run"; }
  done
  echo "2 ranks: exit $rc after SIGTERM to scripts/mpirun, resumed on 2 ranks: same ledger and events as the uninterrupted serial run"
  ;;
setup)
  printf 'shell touch %s/ready\nshell sleep 3\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\nprint "setup: went on"\n' \
      "$work" > "$work/in.setup"
  "$exe" -in "$work/in.setup" -log none > "$work/setup.screen" 2>&1 &
  pid=$!
  for _ in $(seq 1 200); do [[ -f $work/ready ]] && break; sleep 0.05; done
  kill -TERM $pid
  wait $pid
  rc=$?
  ((rc == 143)) || fail "exit $rc after SIGTERM in set-up, want 143"
  grep -q "setup: went on" "$work/setup.screen" && fail "the input went on after the signal"
  grep -q "interrupted by SIGTERM during set-up" "$work/setup.screen" || fail "no interruption line"
  echo "SIGTERM during set-up: exit 143, the input stopped"
  ;;
error)
  for ending in 'crush/error deck: stopped on purpose' 'print "${no_such_variable}"'; do
    rm -f "$work/ledger.csv"
    sed "s|^\${line}$|fix checkpoint all crush/checkpoint restart $work/r.restart ledger $work/ledger.csv|" \
        tests/reliability/in.bad_line | sed "s|^fix             b all breakage/tavares out \${out}$|fix b all breakage/tavares out $work|" > "$work/in.error"
    printf '%s\n' "crush/feed b shape input/shapes/particle5.stl density 2700 position 0 0 0" "run 10" "$ending" > "$work/tail.in"
    sed -i "s|^run             10$|include $work/tail.in|" "$work/in.error"
    "$exe" -in "$work/in.error" -log none -echo none > "$work/error.screen" 2>&1
    rc=$?
    ((rc == 1)) || { tail -5 "$work/error.screen"; fail "exit $rc after '$ending', want 1"; }
    [[ $(head -n1 "$work/ledger.csv") == *" failed=error"* ]] || fail "ledger not marked failed after '$ending'"
    [[ $(head -n1 "$work/ledger.csv") == "# crush-ledger v3 status=running "* ]] || fail "failed ledger not status=running"
    "$post" product "$work/ledger.csv" > "$work/post.txt" 2>&1 && fail "crush-post took the failed run's ledger"
    grep -q "the run failed (failed=error" "$work/post.txt" || fail "crush-post does not say why: $(cat "$work/post.txt")"
    echo "'$ending': exit 1, ledger marked failed=error, crush-post refuses it"
  done
  ;;
running)
  out=$work/cut
  "$exe" -in $deck "${args[@]}" -var ledger_every 100 -var out "$out" > "$work/cut.screen" 2>&1 &
  pid=$!
  for _ in $(seq 1 1200); do
    [[ -f $out/ledger.csv ]] && (($(grep -ac "^progress: t" "$work/cut.screen") >= 4)) && break
    kill -0 $pid 2> /dev/null || fail "the run ended early: $(tail -3 "$work/cut.screen")"
    sleep 0.05
  done
  # Held where it is (stopped, still alive and holding its lock), so that a loaded machine cannot
  # let it finish before the checks below.
  kill -STOP $pid
  header=$(head -n1 "$out/ledger.csv")
  [[ $header == "# crush-ledger v3 status=running "* ]] || fail "ledger of a running run: $header"
  "$post" product "$out/ledger.csv" > "$work/post.txt" 2>&1 && fail "crush-post took the ledger of a running run"
  grep -q "$out/ledger.csv: the run has not finished (status=running in its header at time" "$work/post.txt" ||
    fail "crush-post does not say why: $(cat "$work/post.txt")"
  [[ $(cat "$out/run.lock") == "pid=$pid host="* ]] || fail "the lock does not name the run: $(cat "$out/run.lock")"
  "$exe" -in $deck "${args[@]}" -var out "$out" > "$work/second.screen" 2>&1
  rc=$?
  ((rc == 1)) || fail "a second run into the folder: exit $rc, want 1"
  grep -q "ERROR: impact_plate: variable out: output folder '$out' is in use by another run: process $pid on " "$work/second.screen" ||
    fail "second run: $(grep ERROR "$work/second.screen")"
  kill -KILL $pid
  wait $pid
  header=$(head -n1 "$out/ledger.csv")
  [[ $header == "# crush-ledger v3 status=running "* ]] || fail "ledger after SIGKILL: $header"
  "$post" product "$out/ledger.csv" > /dev/null 2>&1 && fail "crush-post took the ledger left by SIGKILL"
  echo "running: status=running, refused by crush-post and by a second run (process $pid); the same after SIGKILL"
  "$exe" -in $deck "${args[@]}" -var out "$out" > "$work/third.screen" 2>&1 || fail "the next run failed: $(grep ERROR "$work/third.screen")"
  grep -q "liggghts-crush: took over the stale lock $out/run.lock of process $pid (no such process)" "$work/third.screen" ||
    fail "no word of the stale lock"
  grep -q "liggghts-crush: removed the ledger $out/ledger.csv of an earlier run (this run writes its own)" "$work/third.screen" ||
    fail "no word of the old ledger"
  [[ $(head -n1 "$out/ledger.csv") == "# crush-ledger v3 status=complete "* ]] || fail "finished run's ledger: $(head -n1 "$out/ledger.csv")"
  [[ -e $out/run.lock ]] && fail "the finished run left its lock"
  "$post" product "$out/ledger.csv" > /dev/null || fail "crush-post refused the finished run"
  echo "the next run took the stale lock over and ended status=complete"
  ;;
diskfull)
  # A full disk: out on a 256 KiB tmpfs (needs root, as CI has; exit 77, skipped, where it cannot be
  # mounted), filled by the VTK dumps and the time series until a ledger write fails.
  disk=$work/disk out=$work/disk/out
  mkdir -p "$disk"
  mount -t tmpfs -o size=256k tmpfs "$disk" 2> /dev/null || { echo "interrupt.sh: cannot mount a tmpfs: skipped"; exit 77; }
  trap 'umount "$disk"' EXIT
  "$exe" -in $deck -log none -echo none -var preset full -var tend 0.004 -var progress_dt 0.0001 -var dump_dt 0.0001 \
      -var out "$out" > "$work/full.screen" 2>&1
  rc=$?
  ((rc == 1)) || fail "exit $rc with the disk full, want 1"
  grep -aq "ERROR on proc 0: fix breakage/tavares: cannot write $out/ledger.csv.tmp" "$work/full.screen" ||
    fail "no word of the failed write: $(grep -a ERROR "$work/full.screen")"
  [[ $(head -n1 "$out/ledger.csv") == "# crush-ledger v3 status=running "* ]] || fail "ledger says: $(head -n1 "$out/ledger.csv")"
  "$post" product "$out/ledger.csv" > "$work/post.txt" 2>&1 && fail "crush-post took the ledger of a run that could not write"
  # (failed=error when the mark still fitted on the disk)
  grep -Eq "the run has not finished \(status=running|the run failed \(failed=error" "$work/post.txt" ||
    fail "crush-post does not say why: $(cat "$work/post.txt")"
  [[ -e $out/run.lock ]] && fail "the failed run left its lock"
  echo "disk full: exit 1, $(grep -a -m1 ERROR "$work/full.screen"); the ledger says status=running, crush-post refuses it"
  ;;
cost)
  # dt_fraction 1e-6: billions of steps, said before the run, and a progress line every
  # progress_wall second of wall time although no progress_dt chunk ends.
  "$exe" -in $deck "${args[@]}" -var dt_fraction 1e-6 -var dt_action adapt -var progress_wall 1 -var out "$work/cost" \
      > "$work/cost.screen" 2>&1 &
  pid=$!
  for _ in $(seq 1 600); do
    (($(grep -ac "^liggghts-crush: progress (wall clock): t = " "$work/cost.screen") >= 2)) && break
    kill -0 $pid 2> /dev/null || fail "the run ended early: $(tail -3 "$work/cost.screen")"
    sleep 0.05
  done
  kill -TERM $pid
  wait $pid
  grep -aq "^liggghts-crush: cost: about .* steps to tend 0.004 s at the timestep .* s (it changes as fragments appear)" "$work/cost.screen" ||
    fail "no cost line"
  grep -aq "WARNING: liggghts-crush: about .* steps to tend, more than 1e8: hours of wall time; a larger dt_fraction or a shorter tend costs less" \
      "$work/cost.screen" || fail "no warning above 1e8 steps"
  (($(grep -ac "^liggghts-crush: progress (wall clock): t = .* s of tend 0.004 s (.* %), step .*, .* steps/s, about .* left" "$work/cost.screen") >= 2)) ||
    fail "no progress lines on the wall clock"
  grep -a "^progress: t" "$work/cost.screen" && fail "a progress_dt chunk ended: the test shows nothing"
  echo "cost: $(grep -a -m1 "liggghts-crush: cost" "$work/cost.screen"); 2 wall-clock progress lines"
  ;;
*) fail "unknown case $case" ;;
esac
