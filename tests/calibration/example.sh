#!/bin/bash
# crush-calibrate lab on examples/calibration (synthetic limestone data): every output is written,
# the report has each fit with its interval, and a deck reads the breakage.in it writes as
# -var breakage_file (input/common/breakage.in checks its lines).
# Usage: example.sh CRUSH_CALIBRATE LIGGGHTS_CRUSH OUT (run from the repository root)
set -euo pipefail
exe=$1 liggghts=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
"$exe" lab --strength examples/calibration/strength.csv --t10 examples/calibration/t10.csv \
  --repeated examples/calibration/repeated.csv --out "$out/fit" | tee "$out/report.txt"
for f in fit.json breakage.in strength_cdf strength_e50 t10_e50b t10_fracture t10_dimensional damage_impacts; do
  case $f in *.*) files=("$out/fit/$f") ;; *) files=("$out/fit/$f.png" "$out/fit/$f.svg") ;; esac
  for file in "${files[@]}"; do [[ -s $file ]] || { echo "example: missing $file"; exit 1; }; done
done
for pattern in "e_inf .*95 % CI" "emax_ratio .*95 % CI" "pooled" "e50b .*95 % CI" "dimensional .*kg/J" \
               "best: " "gamma .*95 % CI .*profile likelihood" "Pearson chi2"; do
  grep -q -- "$pattern" "$out/report.txt" || { echo "example: no '$pattern' in the report"; exit 1; }
done
printf 'include input/common/breakage.in\nprint "read: gamma=${tav_gamma} A=${tav_A} norm=${t10_norm}"\n' > "$out/in.check"
"$liggghts" -in "$out/in.check" -log none -var breakage_file "$out/fit/breakage.in" | tee "$out/liggghts.txt"
grep -q "read: gamma=4\.8.* norm=" "$out/liggghts.txt"
