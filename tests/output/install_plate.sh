#!/bin/bash
# The installed tree runs the plate deck from another working directory: cmake --install puts the
# executables, decks, meshes and shapes under a fresh prefix; liggghts-crush finds the deck's
# includes there by itself (${crush_root}); short settings (0.3 ms). Then the same installed deck
# with your own particle as a binary STL file (particle 5 scaled by 1.1, written here): the ledger's
# feed mass must be the one the file implies, 1.1^3 of the shape's 0.0090 kg (float precision).
# The documentation is installed where the README says (share/doc/liggghts-crush: every README,
# docs/, with every relative link of the installed README and docs pages leading to an installed
# file), and the examples beside the decks. Last, the installed crush-calibrate runs a one-candidate
# DEM calibration on the installed example experiments from that other folder, without --root: it
# must find the installed plate deck by itself.
#   install_plate.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
rm -rf "$work"
mkdir -p "$work/elsewhere"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
share=$work/prefix/share/liggghts-crush
for f in bin/liggghts-crush bin/crush-post share/liggghts-crush/input/impact_plate/in.impact_plate \
         share/liggghts-crush/input/common/output.in share/liggghts-crush/meshes/impact_plate.stl \
         share/liggghts-crush/input/shapes/particle5.stl share/liggghts-crush/paraview/crush_view.py; do
  [[ -e $work/prefix/$f ]] || { echo "FAIL: not installed: $f"; exit 1; }
done
doc=$work/prefix/share/doc/liggghts-crush
for f in README.md LICENSE post/README.md docs/model.md docs/outputs.md docs/styles/crush_stl.md \
         bench/results/speed_error/README.md; do
  [[ -s $doc/$f ]] || { echo "FAIL: not installed: share/doc/liggghts-crush/$f"; exit 1; }
done
[[ -s $share/examples/calibration/dem_experiments.csv && -s $share/examples/calibration/README.md ]] ||
  { echo "FAIL: examples/ not installed under share/liggghts-crush"; exit 1; }
# every relative link [text](target) of the installed README and docs pages names an installed file
links=0
while IFS= read -r page; do
  while IFS= read -r target; do
    target=${target%%#*}
    [[ -z $target || $target == http* ]] && continue
    links=$((links + 1))
    [[ -e $(dirname "$page")/$target ]] || { echo "FAIL: ${page#"$doc"/} links $target, which is not installed"; exit 1; }
  done < <(grep -o '\]([^)[:space:]]*)' "$page" | sed 's/^](//; s/)$//')
done < <(find "$doc" -name '*.md')
((links > 50)) || { echo "FAIL: only $links links checked in the installed documentation"; exit 1; }
echo "installed documentation: $links relative links, every one to an installed file"
cd "$work/elsewhere"
run() {  # run NAME [-var ...]
  local name=$1; shift
  env -u CRUSH_ROOT "$work/prefix/bin/liggghts-crush" -in "$share/input/impact_plate/in.impact_plate" \
    -var out "$name" -var tend 0.0003 -var dump_dt 1e-4 -log none "$@" > "$name.screen" 2>&1 ||
    { tail -20 "$name.screen"; echo "FAIL: the installed plate deck did not run ($name)"; exit 1; }
  [[ -s $name/ledger.csv && -s $name/timeseries.txt && -s $name/particles.pvd ]] ||
    { echo "FAIL: $name: no ledger, time series or particles.pvd"; exit 1; }
}
run plate
grep -q "crush_root index \"\?$work/prefix/share/liggghts-crush" plate.screen ||
  grep -q "crush/stl: $work/prefix/share/liggghts-crush/input/shapes/particle5.stl" plate.screen ||
  { echo "FAIL: the deck did not read the installed shapes"; exit 1; }
# particle 5 as a binary STL, scaled by 1.1 (perl: 80-byte header, count, 50 bytes per triangle)
perl -e '
  my @v; open(my $in, "<", $ARGV[0]) or die;
  while (<$in>) { push @v, [map { 1.1 * $_ } (split)[1..3]] if /^\s*vertex/ }
  my $n = @v / 3; open(my $out, ">:raw", $ARGV[1]) or die;
  print $out pack("a80", "binary STL: particle 5 x 1.1"), pack("V", $n);
  for my $t (0 .. $n - 1) { print $out pack("f<3", 0, 0, 0), map({ pack("f<3", @{$v[3 * $t + $_]}) } 0 .. 2), pack("v", 0) }
' "$share/input/shapes/particle5.stl" own.stl
run own -var particle_stl "$work/elsewhere/own.stl"
grep -q "own particle" own.screen || { echo "FAIL: crush/stl did not report the own particle"; exit 1; }
awk 'NR == 1 { for (i = 1; i <= NF; i++) if ($i ~ /^feed_mass=/) { split($i, kv, "="); m = kv[2] } }
     END { want = 0.0090 * 1.1 ^ 3
           printf "own binary STL particle: feed mass %.8g kg, expected %.8g kg\n", m, want
           if (!(m > 0) || (m - want) / want > 1e-5 || (want - m) / want > 1e-5) { print "FAIL: feed mass"; exit 1 } }' own/ledger.csv
# A one-candidate DEM calibration with the installed tool, the installed experiments and (found by
# itself) the installed plate deck; a coarse deck, one seed.
env -u CRUSH_ROOT "$work/prefix/bin/crush-calibrate" dem --experiments "$share/examples/calibration/dem_experiments.csv" \
  --out calibration --fit A=12:95:30 --set b_prime=0.5 --seeds 1 --budget 1 --design 0 --no-plots \
  --deck-var dump_dt=1 --deck-var series_dt=1e-3 --deck-var settle=1e-4 --deck-var min_size=3e-3 --deck-var spheres=4 \
  --deck-var feed_spheres=10 --deck-var single_sphere_size=6e-3 > calibration.txt 2>&1 ||
  { tail -20 calibration.txt; echo "FAIL: the installed crush-calibrate dem did not run"; exit 1; }
[[ -s calibration/fit.json && -s calibration/breakage.in ]] || { echo "FAIL: calibration: no fit.json or breakage.in"; exit 1; }
grep -q "tav_A" calibration/breakage.in || { echo "FAIL: calibration: breakage.in sets no tav_A"; exit 1; }
run_log=$(find calibration -name log.liggghts | head -1)
[[ -n $run_log ]] && grep -q "$work/prefix/share/liggghts-crush/input/common" "$run_log" ||
  { echo "FAIL: calibration: the plate runs did not use the installed deck's includes"; exit 1; }
echo "installed crush-calibrate dem: one candidate, $(find calibration -name ledger.csv | wc -l) plate runs"
echo "install_plate: pass"
