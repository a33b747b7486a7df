# Sourced by bench/main_cost.sh and bench/speed_error.sh: the rows of a samples table for
# bench/compare_settings, one per run folder, from its ledger (crush-post product) and screen.
# product_header SIEVES: the header row; product_row POST SIEVES SETTING SEED DIR: the run's row
# (its cpu.txt, the last "step N" of its screen.txt, eta, t10, largest, count, dissipated energy,
# passing at the sieves; an empty field where a value is missing).
product_header() {
  printf "setting,seed,cpu_s,steps,eta,t10_percent,largest_mm,count,e_dissipated_J_per_kg"
  for s in ${1//,/ }; do printf ",passing_%s" "$s"; done
  printf "\n"
}
product_row() {
  local post=$1 sieves=$2 setting=$3 seed=$4 dir=$5 steps key v
  "$post" product "$dir/ledger.csv" --sieves "$sieves" --json "$dir/product.json" --sieve-csv "$dir/sieves.csv" > /dev/null
  steps=$(grep -aso "step [0-9]*" "$dir/screen.txt" | tail -1 | cut -d" " -f2 || true)
  printf "%s,%s,%s,%s" "$setting" "$seed" "$(cat "$dir/cpu.txt" 2> /dev/null)" "${steps:-}"
  for key in eta t10_percent largest_mm count e_dissipated_J_per_kg; do
    v=$(grep -E "^  \"$key\":" "$dir/product.json" | sed -E 's/.*: *([^,]*),?$/\1/')
    [[ $v == null ]] && v=""
    printf ",%s" "$v"
  done
  awk -F, 'NR > 1 { printf ",%s", $2 }' "$dir/sieves.csv"
  printf "\n"
}
