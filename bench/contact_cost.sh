#!/bin/bash
# Cost of the contact model hysteretic/linear + linear/coulomb against LIGGGHTS's stock `hooke` and
# `hooke/hysteresis` (both with tangential history) on the same dense settling scene
# (bench/contact/in.settle: n×n×layers spheres, same timestep and steps for all three), serially.
# Reads LIGGGHTS's "Pair time" and the mean number of sphere–sphere contacts per step from each log
# and prints pair time, time per contact-step and the ratios ours/hooke and ours/hooke-hysteresis.
# Pair time covers every neighbour pair (in contact or not); walls are not in it. The models settle
# differently (hooke damps viscously, ours only through hysteresis), so the contact counts differ
# a little: both the plain pair-time ratio and the per-contact ratio are printed.
#   bench/contact_cost.sh [EXE] [N_SIDE] [LAYERS] [STEPS]     (defaults: build/liggghts-crush 22 22 2000)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=$(realpath "${1:-$root/build/liggghts-crush}") n=${2:-22} layers=${3:-22} steps=${4:-2000}
cd "$root"
dt=1e-6
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
declare -A pair contacts
names=(hooke hooke-hysteresis hysteretic-linear)
models=("hooke tangential history" "hooke/hysteresis tangential history"
        "hysteretic/linear tangential linear/coulomb")
echo "contact_cost: $((n * n * layers)) spheres, $steps steps of $dt s, $(basename "$exe"), $(nproc) cores, serial"
for k in 0 1 2; do
  log=$tmp/${names[k]}.log
  "$exe" -in bench/contact/in.settle -var model "${models[k]}" -var n "$n" -var layers "$layers" \
      -var dt $dt -var steps "$steps" -log "$log" -echo none -screen none
  pair[${names[k]}]=$(awk '/^Pair  time/ { print $5 }' "$log")
  contacts[${names[k]}]=$(awk '/^ *Step /{on=1; next} /^Loop time/{on=0} on && NF == 4 { c = $4 } END { print c }' "$log")
  awk -v name="${names[k]}" -v p="${pair[${names[k]}]}" -v c="${contacts[${names[k]}]}" -v s="$steps" \
    'BEGIN { printf "  %-18s pair time %8.3f s, %8.1f contacts per step, %6.1f ns per contact-step\n", name, p, c, 1e9 * p / (c * s) }'
done
awk -v p0="${pair[hooke]}" -v p1="${pair[hooke-hysteresis]}" -v p2="${pair[hysteretic-linear]}" \
    -v c0="${contacts[hooke]}" -v c1="${contacts[hooke-hysteresis]}" -v c2="${contacts[hysteretic-linear]}" 'BEGIN {
  printf "  pair time ratio   ours/hooke %.3f, ours/hooke-hysteresis %.3f (goal <= 1.1 x hooke)\n", p2 / p0, p2 / p1
  printf "  per-contact ratio ours/hooke %.3f, ours/hooke-hysteresis %.3f\n", (p2 / c2) / (p0 / c0), (p2 / c2) / (p1 / c1) }'
