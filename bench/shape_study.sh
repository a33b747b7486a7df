#!/bin/bash
# What shape does, and whether it depends on the clump (docs/model.md §3.10, §7.7): the rotary
# study (scripts/study) at 1000 and 1500 rpm for shapes 1-7 twice, with today's clumps (cover:
# the feed 20 spheres, fragments 8) and with the surface-reaching ones (surface: the feed 40
# spheres, fragments by size up to 8), then the two side by side (crush-post batch against
# feed_clump: per shape and speed the Welch difference surface - cover of every measure with its
# 95 % interval and the seeds that would resolve it at 80 % power).
#
#   bench/shape_study.sh [--seeds "1 2 ... 10"] [--shapes "1 ... 7"] [--rpm "1000 1500"] [--jobs N]
#                        [--out DIR] [--results DIR] [--impact-radius R] [--no-run]
#
# Runs go to OUT/cover and OUT/surface (default out/shape_study; finished runs are kept, so a
# relaunch adds what is missing), each with its study results; the comparison to OUT/compare.
# --results DIR copies the three results folders' tables, figures and READMEs into DIR (e.g.
# bench/results/shape). --impact-radius R is crush-post's (scripts/study --impact-radius: where the
# first impact is looked for, instead of each ledger's impact_radius); --no-run only aggregates the
# runs there. CRUSH_BUILD names another build folder (default build/).
set -euo pipefail
root=$(realpath "$(dirname "$0")/..")
seeds="1 2 3 4 5 6 7 8 9 10" shapes="1 2 3 4 5 6 7" rpms="1000 1500" jobs=$(nproc) out=out/shape_study results=
post=() study=()
while (($#)); do
  if [[ $1 == --no-run ]]; then study+=(--no-run); shift; continue; fi
  (($# >= 2)) || { echo "shape_study: option $1 needs a value" >&2; exit 2; }
  case $1 in
    --impact-radius) post=(--impact-radius "$2"); study+=(--impact-radius "$2") ;;
    --seeds) seeds=$2 ;;
    --shapes) shapes=$2 ;;
    --rpm) rpms=$2 ;;
    --jobs) jobs=$2 ;;
    --out) out=$2 ;;
    --results) results=$2 ;;
    *) echo "shape_study: unknown option '$1'; allowed: --seeds --shapes --rpm --jobs --out --results --impact-radius --no-run" >&2; exit 2 ;;
  esac
  shift 2
done
bin=$(realpath -m "${CRUSH_BUILD:-$root/build}")
mkdir -p "$out"
out=$(realpath "$out")
declare -A settings=(
  [cover]="-var feed_clump cover -var feed_spheres 20 -var fragment_clump cover"
  [surface]="-var feed_clump surface -var feed_spheres 40 -var fragment_clump surface")
status=0
for clump in cover surface; do
  # shellcheck disable=SC2086 # the settings are words
  CRUSH_BUILD=$bin "$root/scripts/study" --shapes "$shapes" --rpm "$rpms" --seeds "$seeds" --jobs "$jobs" \
      --out "$out/$clump" "${study[@]}" -- ${settings[$clump]} || status=$?
done
# The two clumps side by side: the clump settings vary together, so only feed_clump is the axis.
rm -rf "$out/compare.tmp"
"$bin/crush-post" batch "${post[@]}" "$out/cover" "$out/surface" --axes feed_clump,rpm \
    --ignore feed_spheres,fragment_clump,fragment_spheres --out "$out/compare.tmp" > "$out/compare.tmp.txt"
mv "$out/compare.tmp.txt" "$out/compare.tmp/batch.txt"
rm -rf "$out/compare" && mv "$out/compare.tmp" "$out/compare"
if [[ -n $results ]]; then
  mkdir -p "$results"
  for clump in cover surface; do
    rm -rf "${results:?}/$clump" && mkdir -p "$results/$clump"
    cp -r "$out/$clump/results/tables" "$out/$clump/results/figures" "$out/$clump/results/README.md" "$results/$clump/"
  done
  rm -rf "${results:?}/compare" && cp -r "$out/compare" "$results/compare"
fi
echo "shape_study: runs in $out/{cover,surface}, comparison in $out/compare${results:+, copied to $results}"
exit "$status"
