#!/bin/bash
# Speed against error of the accuracy settings (docs/model.md §2.5, §3.6; README "Choosing
# settings"): each setting of a scene over the same seeds, its wall time and its product against
# the reference (the finest setting): eta, t10, largest fragment, count, dissipated energy (means
# with 95 % CIs, the difference with its CI and Welch's p) and the passing curve's largest
# difference (% points). Writes RESULTS/<scene>.csv, .md, and speed_error_<scene>.png/.svg
# (speed-up against |Δ eta| and the largest passing difference).
#
#   bench/speed_error.sh [--scene plate|rotary] [--seeds "1 2 ..."] [--settings "NAME ..."]
#                        [--runs DIR] [--results DIR] [--jobs N] [--no-run NAME...] [--list]
#
# Defaults: --scene plate, seeds 1..10, every setting of the scene, runs under out/speed_error,
# results in bench/results/speed_error, jobs = number of cores. The cost of a run is its CPU time
# (user + system). Runs already finished (their cpu.txt exists) are not run again, so an interrupted sweep resumes and more seeds or settings
# can be added later (a run folder with a file `reused` holds the product of an identical earlier
# run, without its time); --no-run "NAME ..." leaves those settings' missing runs alone (another sweep
# is making them) and only analyses what is there. Every run of the rotary scene stops 0.1 s after its last breakage event
# (settle 0.1), the reference too. Timings compare only runs of one sweep on one machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/${CRUSH_BUILD:-build}
scene=plate seeds=$(seq -s' ' 1 10) only="" runs=$root/out/speed_error
results=$root/bench/results/speed_error jobs=$(nproc) list=0 no_run=" "
while (($#)); do
  case $1 in
    --scene) scene=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --settings) only=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --results) results=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --list) list=1; shift ;;
    --no-run) no_run+="$2 "; shift 2 ;;
    *) echo "speed_error: unknown option '$1'; allowed: --scene, --seeds, --settings, --runs, --results, --jobs, --no-run, --list" >&2; exit 2 ;;
  esac
done

# Settings: NAME = deck variables, on top of -var preset full (the decks' own default is the
# recommended preset). The reference first; each other changes one thing, the presets several.
declare -A vars
names=()
setting() { names+=("$1"); vars[$1]=$2; }
case $scene in
  plate)
    deck=$root/input/impact_plate/in.impact_plate
    common=""
    setting reference ""
    setting dt_fraction_0.05 "-var dt_fraction 0.05"
    setting dt_fraction_0.2 "-var dt_fraction 0.2"
    setting softening_0.1 "-var softening 0.1"
    setting softening_0.01 "-var softening 0.01"
    setting min_size_2mm "-var min_size 2e-3"
    setting min_size_3mm "-var min_size 3e-3"
    setting spheres_4 "-var spheres 4"
    setting spheres_16 "-var spheres 16"
    setting single_sphere_8mm "-var single_sphere_size 8e-3"
    setting feed_spheres_10 "-var feed_spheres 10"
    setting follow "-var dt_action follow"
    setting retire "-var retire 1"
    setting recommended "-var dt_action follow -var retire 1 -var softening 0.1"
    setting recommended_ceiling_8 "-var dt_action follow -var retire 1 -var softening 0.1 -var dt_ceiling 8"
    ;;
  rotary)
    deck=$root/input/rotary_impact/in.rotary_impact
    common="-var settle 0.1"
    setting reference ""
    setting follow "-var dt_action follow"
    setting retire "-var retire 1"
    setting follow_retire "-var dt_action follow -var retire 1"
    setting softening_0.1 "-var softening 0.1"
    setting min_size_2mm "-var min_size 2e-3"
    setting spheres_4 "-var spheres 4"
    setting quick_preset "-var fast 1"
    setting recommended "-var dt_action follow -var retire 1 -var softening 0.1"
    setting recommended_ceiling_8 "-var dt_action follow -var retire 1 -var softening 0.1 -var dt_ceiling 8"
    ;;
  *) echo "speed_error: --scene $scene is not allowed; allowed: plate, rotary" >&2; exit 2 ;;
esac
if ((list)); then
  for n in "${names[@]}"; do printf "%-20s %s\n" "$n" "${vars[$n]:-(the defaults of the deck)}"; done
  exit 0
fi
selected=("${names[@]}")
if [[ -n $only ]]; then
  selected=(reference)
  for n in $only; do
    [[ -v vars[$n] ]] || { echo "speed_error: setting '$n' is not one of: ${names[*]}" >&2; exit 2; }
    [[ $n == reference ]] || selected+=("$n")
  done
fi
for tool in "$build/liggghts-crush" "$build/crush-post" "$build/bench/compare_settings"; do
  [[ -x $tool ]] || { echo "speed_error: $tool is missing; build the project first (scripts/setup)" >&2; exit 1; }
done

# One run: NAME SEED VARIABLES. Its folder gets cpu.txt (user + system seconds: less sensitive to
# other work on the machine than the wall time, in wall.txt) only when the run succeeded.
run_one() {
  local name=$1 seed=$2 settings=$3 dir=$runs/$scene/$1/seed$2
  [[ -f $dir/cpu.txt ]] && return 0
  rm -rf "$dir" && mkdir -p "$dir"
  # shellcheck disable=SC2086
  if (cd "$root" && /usr/bin/time -f "%e %U %S" -o "$dir/time.tmp" "$build/liggghts-crush" -in "$deck" \
        -var seed "$seed" -var out "$dir" $common $settings -var preset full -log none > "$dir/screen.txt" 2>&1); then
    read -r wall user system < "$dir/time.tmp"
    echo "$wall" > "$dir/wall.txt"
    awk -v u="$user" -v s="$system" 'BEGIN { print u + s }' > "$dir/cpu.txt"
    rm -f "$dir/time.tmp"
    echo "speed_error: $scene $name seed $seed: $(cat "$dir/cpu.txt") s CPU, $wall s wall"
  else
    echo "speed_error: $scene $name seed $seed FAILED (see $dir/screen.txt)" >&2
  fi
}
export -f run_one
export runs scene deck common build root
for seed in $seeds; do
  for n in "${selected[@]}"; do
    [[ $no_run == *" $n "* ]] || printf "%s\0%s\0%s\0" "$n" "$seed" "${vars[$n]}"
  done
done | xargs -0 -r -n 3 -P "$jobs" bash -c 'run_one "$0" "$1" "$2"'

# One row per finished run: CPU, steps, product measures, passing at the sieves
# (bench/product_row.sh).
# shellcheck source=bench/product_row.sh
source "$root/bench/product_row.sh"
sieves=0.85,1.18,1.7,2.36,3.35,4.75,6.7,9.5,13.2,16
mkdir -p "$results"
samples=$results/${scene}_samples.csv
{
  product_header "$sieves"
  for n in "${selected[@]}"; do
    for seed in $seeds; do
      dir=$runs/$scene/$n/seed$seed
      [[ -f $dir/ledger.csv && ( -f $dir/cpu.txt || -f $dir/reused ) ]] || continue
      product_row "$build/crush-post" "$sieves" "$n" "$seed" "$dir"
    done
  done
} > "$samples.tmp"
mv "$samples.tmp" "$samples"
"$build/bench/compare_settings" "$samples" reference "$results/$scene"
echo "speed_error: $results/$scene.md"
cat "$results/$scene.md"

# Speed-up against error: |Δ eta| and the largest passing difference, one point per setting.
if command -v gnuplot > /dev/null; then
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $c["speedup"] != "" { d = $c["eta_diff"]; p = $c["passing_max_diff_points"]
      printf "%s %s %s %s %s\n", $1, $c["speedup"], (d < 0 ? -d : d), (p < 0 ? -p : p), $c["eta_diff_ci95"] + 0 }' \
      "$results/$scene.csv" > "$results/$scene.dat"
  span=$(echo "$seeds" | awk '{ print $1 ".." $NF }')
  for format in png svg; do
    term="pngcairo size 900,420 font 'Sans,10'"
    [[ $format == svg ]] && term="svg size 900,420 font 'Sans,10'"
    gnuplot <<EOF
set terminal $term noenhanced
set output "$results/speed_error_$scene.$format"
set multiplot layout 1,2 title "$scene scene: speed-up over the reference against the error of the product (means over seeds $span)"
set logscale x
set xlabel "speed-up (reference CPU time / CPU time)"
set grid
set key off
set ylabel "|Δ eta| from the reference (bars: 95 % interval of Δ)"
plot "$results/$scene.dat" using 2:3:5 with yerrorbars pt 7 ps 1.2, "" using 2:3:1 with labels offset 0,0.8 font ",8"
set ylabel "largest |Δ passing| (% points)"
plot "$results/$scene.dat" using 2:4 with points pt 7 ps 1.2, "" using 2:4:1 with labels offset 0,0.8 font ",8"
unset multiplot
EOF
  done
fi
