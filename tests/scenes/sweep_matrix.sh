#!/bin/bash
# scripts/sweep and scripts/study on a 2 x 2 x 2 mini-matrix of short rotary runs (0.11 s, breakage
# off: a few seconds each). Usage: sweep_matrix.sh BUILD OUT CASE, CASE one of
#   partitions  the matrix in one mpirun as 2 partitions of 1 rank, into a folder with spaces: every
#               run folder complete, its ledger the one a process of its own writes (byte for byte),
#               a relaunch keeps all runs
#   processes   the matrix as processes; a relaunch keeps the finished runs and reruns exactly a run
#               without a ledger, one marked FAILED and one left RUNNING
#   broken      one run broken (rpm 99999, refused by the deck) in each mode: reported with the
#               deck's error, the others finish and enter the batch, exit status 1
#   study       scripts/study on the matrix with a broken run, into a folder with spaces: tables,
#               figures and README of the others, the broken run listed
#   slurm       --slurm writes a job array of the runs to do and prints its tasks; one task run
#               here as SLURM would (SLURM_ARRAY_TASK_ID) makes its run folder
#   bad         bad matrix options: exit status 2 and a message naming the option, the value and
#               what is allowed; nothing run
source "$(dirname "$0")/scene_lib.sh"
build=$(realpath "$1") out=$2 case=$3
export CRUSH_BUILD=$build
rm -rf "$out" && mkdir -p "$out"
short=(-- -var tend 0.11 -var breakage no)
matrix=(--rpm "1000 1300" --shape "5 7" --seeds "1 2")
folders() { for r in 1000 1300; do for s in 5 7; do for n in 1 2; do echo "$1/rpm${r}_shape${s}_seed${n}"; done; done; done; }

# Every run folder: a complete ledger of its own rpm, shape and seed, its log, no marks left.
check_runs() {
  local d head
  while IFS= read -r d; do
    [[ -f $d/ledger.csv && -f $d/log.liggghts && -s $d/screen.txt ]] || fail "$d: no ledger.csv, log.liggghts or screen.txt"
    # scripts/sweep runs each deck inside its folder: out is the folder's name there.
    # (../../NAME from the partitions' folder OUT/.sweep/launchN).
    grep -q -e "^finish: wrote under $d:" -e "^finish: wrote under ${d##*/}:" -e "^finish: wrote under ../../${d##*/}:" \
        "$d/screen.txt" || fail "$d: screen.txt is not the run's screen"
    [[ ! -e $d/FAILED && ! -e $d/RUNNING ]] || fail "$d: marked $(ls "$d" | grep -E '^(FAILED|RUNNING)$')"
    head=$(head -n1 "$d/ledger.csv")
    [[ $head =~ \ seed=([0-9]+)\  && ${BASH_REMATCH[1]} == "${d##*seed}" ]] || fail "$d: ledger header seed: $head"
    [[ $head == *" rpm=$(basename "$d" | sed 's/rpm\([0-9]*\)_.*/\1/') "* ]] || fail "$d: ledger header rpm: $head"
    [[ $head == *" shape=$(basename "$d" | sed 's/.*shape\([0-9]*\)_.*/\1/') "* ]] || fail "$d: ledger header shape: $head"
  done < <(folders "$1")
}

case $case in
  partitions)
    m="$out/sweep with spaces"  # LIGGGHTS splits deck lines at spaces; the sweep must not care
    "$root/scripts/sweep" "${matrix[@]}" --jobs 2 --mode partitions --out "$m" "${short[@]}" > "$out/first.txt" 2>&1 ||
      { tail -20 "$out/first.txt"; fail "the partition sweep failed"; }
    grep -q "launch 1: 8 run(s) on 2 partition(s) of 1 rank(s)" "$out/first.txt" || fail "not one launch of 2 partitions"
    grep -q "progress: done 8/8, running 0, failed 0, to go 0" "$out/first.txt" || fail "no final progress line"
    check_runs "$m"
    ls "$m"/.sweep/launch1/log.partition.0 "$m"/.sweep/launch1/log.partition.1 > /dev/null || fail "no partition logs"
    [[ -f $m/batch/batch.csv && -f $m/batch/eta_vs_rpm.png ]] || fail "no batch tables and plots"
    # Runs after the first of a partition (clear, crush/run_scope) equal a fresh process's.
    for run in "1300 7 2" "1000 7 2"; do
      read -r r s n <<<"$run"
      run_deck "$build/liggghts-crush" input/rotary_impact/in.rotary_impact "$out/alone_$r$s$n" -var preset recommended \
          -var tend 0.11 -var breakage no -var rpm "$r" -var shape "$s" -var seed "$n"
      cmp "$out/alone_$r$s$n/ledger.csv" "$m/rpm${r}_shape${s}_seed${n}/ledger.csv" ||
        fail "rpm $r shape $s seed $n: the partition's ledger differs from a process of its own"
    done
    stamp=$(stat -c %Y "$m/rpm1000_shape5_seed1/ledger.csv")
    "$root/scripts/sweep" "${matrix[@]}" --jobs 2 --mode partitions --out "$m" "${short[@]}" > "$out/again.txt" 2>&1 ||
      fail "the relaunch failed"
    grep -q "8 runs: 8 finished before (kept), 0 to run" "$out/again.txt" || fail "relaunch did not keep the runs: $(head -1 "$out/again.txt")"
    ! grep -q "launch 1" "$out/again.txt" || fail "the relaunch started an mpirun"
    [[ $(stat -c %Y "$m/rpm1000_shape5_seed1/ledger.csv") == "$stamp" ]] || fail "a kept run was written again"
    ;;
  processes)
    "$root/scripts/sweep" "${matrix[@]}" --jobs 2 --out "$out/m" "${short[@]}" > "$out/first.txt" 2>&1 ||
      { tail -20 "$out/first.txt"; fail "the process sweep failed"; }
    check_runs "$out/m"
    grep -q "progress: done [1-7]/8, .*left" "$out/first.txt" || fail "no progress line with the time left"
    # Three runs not finished, in the three ways a relaunch must see.
    rm "$out/m/rpm1000_shape5_seed2/ledger.csv"
    echo "exit 1: a test's mark" > "$out/m/rpm1300_shape5_seed1/FAILED"
    touch "$out/m/rpm1300_shape7_seed1/RUNNING"
    stamp=$(stat -c %Y "$out/m/rpm1000_shape7_seed1/ledger.csv")
    "$root/scripts/sweep" "${matrix[@]}" --jobs 2 --out "$out/m" "${short[@]}" > "$out/again.txt" 2>&1 ||
      { tail -20 "$out/again.txt"; fail "the relaunch failed"; }
    grep -q "8 runs: 5 finished before (kept), 3 to run" "$out/again.txt" || fail "relaunch: $(head -1 "$out/again.txt")"
    [[ $(grep -c "^sweep: done " "$out/again.txt") == 3 ]] || fail "not exactly 3 runs done again"
    check_runs "$out/m"
    [[ $(stat -c %Y "$out/m/rpm1000_shape7_seed1/ledger.csv") == "$stamp" ]] || fail "a kept run was written again"
    grep -q "(0 failed runs)" "$out/again.txt" || fail "the relaunch did not end with every run done"
    ;;
  broken)
    for mode in processes partitions; do
      status=0
      "$root/scripts/sweep" --rpm "1000 99999" --shape 7 --seeds "1 2" --jobs 2 --mode $mode --out "$out/$mode" \
          "${short[@]}" > "$out/$mode.txt" 2>&1 || status=$?
      [[ $status == 1 ]] || { tail -20 "$out/$mode.txt"; fail "$mode: exit status $status, expected 1"; }
      for n in 1 2; do
        grep -q "^sweep: failed run .*rpm99999_shape7_seed$n: exit 1: ERROR: rotary_impact: variable rpm: 99999 is not allowed" "$out/$mode.txt" ||
          fail "$mode: broken run seed $n not reported with the deck's error"
        [[ -f $out/$mode/rpm1000_shape7_seed$n/ledger.csv && ! -e $out/$mode/rpm1000_shape7_seed$n/FAILED ]] ||
          fail "$mode: the good run seed $n did not finish"
      done
      grep -q "batch tables and plots in .* (2 failed runs)" "$out/$mode.txt" || fail "$mode: the others were not aggregated"
      grep -q ",1000,7,2," "$out/$mode/batch/batch.csv" || fail "$mode: batch.csv lacks the set of the 2 good runs"
    done
    ;;
  study)
    sf="$out/study with spaces"
    status=0
    "$root/scripts/study" --shapes "5 7" --rpm "1000 99999" --seeds "1 2" --jobs 2 --out "$sf" "${short[@]}" > "$out/study.txt" 2>&1 ||
      status=$?
    [[ $status == 1 ]] || { tail -20 "$out/study.txt"; fail "study: exit status $status, expected 1 (a broken run)"; }
    res=$sf/results
    for f in README.md tables/batch.csv tables/batch_rpm.csv tables/batch_C.csv tables/batch_classes.csv \
             figures/eta_vs_rpm.png figures/eta_vs_rpm.svg figures/eta_vs_C.png figures/largest_vs_rpm.png \
             figures/mass_classes_shape5.png figures/number_classes_shape7.svg; do
      [[ -s $res/$f ]] || fail "study: no $f"
    done
    [[ ! -e $res/tables/batch_V.csv ]] || fail "study: a V table from one shape of 1-5"
    grep -q "4 runs finished, 4 failed or missing" "$res/README.md" || fail "study README: counts"
    grep -q "rpm99999_shape5_seed1: exit 1: ERROR: rotary_impact: variable rpm" "$res/README.md" || fail "study README: the broken run"
    grep -q "^| 5 | 1.000 ± 0.000 (2) | – |" "$res/README.md" || fail "study README: the η table of shape 5"
    grep -q "η against V needs two or more of shapes 1-5" "$res/README.md" || fail "study README: the V note"
    [[ $(grep -vc "^#" "$res/tables/batch_classes.csv") -gt 2 ]] || fail "study: no size classes"
    # The trends against C (shapes 5 and 7 at 1000 rpm): tables with their header first and their
    # metadata beside them, and the README's sentences; against rpm one speed per shape: no trend.
    for f in trends_C differences_C trends_rpm; do
      head -n1 "$res/tables/$f.csv" | grep -q "^axis,series,measure," || fail "study: $f.csv does not start with its header"
      grep -q "\"table\": \"$f.csv\"" "$res/tables/$f.json" || fail "study: no metadata $f.json"
    done
    grep -q "^C,,eta,2,4,10;25," "$res/tables/trends_C.csv" || fail "study: η against C at 1000 rpm"
    [[ $(wc -l < "$res/tables/trends_rpm.csv") == 1 ]] || fail "study: a trend against rpm from one speed"
    grep -q "^## What the data resolve" "$res/README.md" || fail "study README: no trends section"
    grep -q "^- η against the face count C (Jonckheere–Terpstra over the runs)\|^- η .* with the face count C" "$res/README.md" ||
      fail "study README: no η sentence against C"
    # --from-results recomputes the same tables from them, the trends over the case means.
    "$root/scripts/study" --from-results "$res" --out "$out/f" > "$out/from.txt" 2>&1 || { tail -5 "$out/from.txt"; fail "study --from-results failed"; }
    cmp -s "$res/tables/batch.csv" "$out/f/results/tables/batch.csv" || fail "study --from-results: batch.csv differs"
    cmp -s "$res/tables/differences_C.csv" "$out/f/results/tables/differences_C.csv" || fail "study --from-results: differences_C.csv differs"
    grep -q "Welch straight-line trend over the case means" "$out/f/results/README.md" || fail "study --from-results: README trends"
    [[ -s $out/f/results/figures/eta_vs_C.png && -s $out/f/results/figures/mass_classes_shape5.png ]] || fail "study --from-results: figures"
    # A second call runs nothing more (the broken runs are tried again and fail again).
    CRUSH_BUILD=$build "$root/scripts/study" --shapes "5 7" --rpm "1000" --seeds "1 2" --out "$sf" "${short[@]}" > "$out/again.txt" 2>&1 ||
      { tail -5 "$out/again.txt"; fail "study again: failed"; }
    grep -q "4 runs: 4 finished before (kept), 0 to run" "$out/again.txt" || fail "study again: $(head -1 "$out/again.txt")"
    ;;
  slurm)
    "$root/scripts/sweep" "${matrix[@]}" --jobs 3 --out "$out/m" --slurm "$out/array.sh" --slurm-option "--time=00:10:00" \
        "${short[@]}" > "$out/dry.txt" 2>&1 || fail "the dry run failed: $(cat "$out/dry.txt")"
    [[ $(grep -c "^sweep: slurm task [1-8]: rpm .* -> $out/m/rpm" "$out/dry.txt") == 8 ]] || fail "not 8 tasks printed"
    grep -qx "#SBATCH --array=1-8%3" "$out/array.sh" || fail "no array of 8 tasks, 3 at a time"
    grep -qx "#SBATCH --time=00:10:00" "$out/array.sh" || fail "--slurm-option not in the script"
    ! ls "$out"/m/rpm* > /dev/null 2>&1 || fail "the dry run ran something"
    task=$(grep "^sweep: slurm task 3:" "$out/dry.txt" | sed 's/.*-> //')
    SLURM_ARRAY_TASK_ID=3 bash "$out/array.sh" > "$out/task3.txt" 2>&1 || { tail "$out/task3.txt"; fail "task 3 failed"; }
    [[ -f $task/ledger.csv && ! -e $task/FAILED ]] || fail "task 3 did not make $task"
    [[ $(ls -d "$out"/m/rpm* | wc -l) == 1 ]] || fail "task 3 ran more than its run"
    "$root/scripts/sweep" "${matrix[@]}" --jobs 3 --out "$out/m" --slurm "$out/array.sh" "${short[@]}" > "$out/dry2.txt" 2>&1
    grep -qx "#SBATCH --array=1-7%3" "$out/array.sh" || fail "the second array does not leave out the finished run"
    ;;
  bad)
    expect() {  # expected-message-part, then the command's options
      local want=$1 msg status=0; shift
      msg=$("$@" 2>&1) || status=$?
      [[ $status == 2 ]] || fail "'${*:2}': exit status $status, expected 2 ($msg)"
      [[ $msg == *"$want"* ]] || fail "'${*:2}': message '$msg' lacks '$want'"
    }
    sweep=$root/scripts/sweep study=$root/scripts/study
    expect "sweep: --rpm: 'fast' is not allowed; allowed are rotor speeds above 0 (rev/min)" "$sweep" --rpm "1000 fast" --out "$out/x"
    expect "sweep: --rpm: '0' is not allowed" "$sweep" --rpm 0 --out "$out/x"
    expect "sweep: --shape: '8' is not allowed; allowed are particle shapes 1 to 7" "$sweep" --shape "7 8" --out "$out/x"
    expect "sweep: --seeds: '0' is not allowed; allowed are whole numbers 1 to 400" "$sweep" --seeds 0 --out "$out/x"
    expect "sweep: --seeds: '2' is given twice; allowed are distinct values" "$sweep" --seeds "1 2 2" --out "$out/x"
    expect "sweep: --seeds: no value given" "$sweep" --seeds " " --out "$out/x"
    expect "sweep: --jobs: 'two' is not allowed; allowed is a whole number of at least 1" "$sweep" --jobs two --out "$out/x"
    expect "sweep: --mode: 'mpi' is not allowed; allowed are processes, partitions" "$sweep" --mode mpi --out "$out/x"
    expect "sweep: --ranks-per-run: '2' needs --mode partitions" "$sweep" --ranks-per-run 2 --out "$out/x"
    expect "sweep: --preset: 'fast' is not allowed; allowed are full, recommended" "$sweep" --preset fast --out "$out/x"
    expect "sweep: deck argument -var seed: set by the sweep; allowed is its option --seeds" "$sweep" --out "$out/x" -- -var seed 3
    expect "sweep: option --rpm needs a value" "$sweep" --rpm
    expect "study: --shapes: '9' is not allowed; allowed are particle shapes 1 to 7" "$study" --shapes "1 9" --out "$out/x"
    expect "study: --rpm: '-1000' is not allowed" "$study" --rpm -1000 --out "$out/x"
    expect "study: unknown option '--speeds'" "$study" --speeds 1000
    expect "study: --out: '$out/none' is not a folder" "$study" --no-run --out "$out/none"
    ! ls "$out"/x/rpm* > /dev/null 2>&1 || fail "a bad option still ran something"
    ;;
  *) fail "unknown case $case" ;;
esac
echo "PASS $case"
