#!/bin/bash
# Strong scaling of the stream scene (input/stream: breakable polyhedra, breakage on) on 1 and 2
# ranks, where the time goes, and whether the products of the rank counts agree statistically.
#   bench/stream_scaling.sh [--exe EXE] [--mpirun CMD] [--ranks "1 2"] [--seeds "1 2 3"] [--out DIR] [-- DECK VARIABLES]
# Defaults: build/liggghts-crush, scripts/mpirun, ranks "1 2", seeds "1 2 3", out bench/results/stream.
# Every (ranks, seed) runs the same stream (the bench scene below, plus the deck variables after --)
# with -var run_post yes, so that LIGGGHTS prints its timing breakdown after every chunk; a run whose
# folder already holds a finished ledger is not run again. Writes under DIR:
#   runs/np<N>.seed<S>/   the runs (ledger, events, feed, stream series, log)
#   scaling.csv           per run: ranks, seed, wall s, CPU s of all ranks, steps, loop s, then
#                         Pair, Neigh, Comm, Output, Modify, Other s (summed over the chunks; Modify
#                         holds our fixes), breakage_fix s (fix breakage/tavares f_crush[14], part of
#                         Modify), particles fed, breakage events, product pieces
#   summary.txt           per rank count: mean wall, CPU and the breakdown in % of the loop, the
#                         speed-up against 1 rank; then the statistical comparison:
#                         two-sample Kolmogorov-Smirnov test of the pieces' d_eq (bodies, retired and
#                         lost rows; fines have no individual sizes), pooled over the seeds, 1 rank
#                         against each other count (asymptotic p-value; pieces of one run are not
#                         independent, so p is optimistic), and Welch's t-test of the per-run mass
#                         fraction of the product finer than 4.75 mm (fines included).
# The machine's load counts in wall times: compare CPU seconds when others run at the same time.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=$root/build/liggghts-crush mpirun_cmd=$root/scripts/mpirun ranks="1 2" seeds="1 2 3" out=$root/bench/results/stream
while [[ $# -gt 0 ]]; do
  case $1 in
    --exe) exe=$(realpath "$2"); shift 2 ;;
    --mpirun) mpirun_cmd=$2; shift 2 ;;
    --ranks) ranks=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --) shift; break ;;
    -h|--help) sed -n 2,22p "$0"; exit 0 ;;
    *) echo "stream_scaling: unknown option $1 (allowed: --exe --mpirun --ranks --seeds --out --)"; exit 2 ;;
  esac
done
[[ -x $exe ]] || { echo "stream_scaling: no executable $exe (build target liggghts-crush)"; exit 2; }
for n in $ranks; do [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "stream_scaling: --ranks: '$n' is not a rank count >= 1"; exit 2; }; done
for s in $seeds; do [[ $s =~ ^[1-9][0-9]*$ ]] || { echo "stream_scaling: --seeds: '$s' is not a seed >= 1"; exit 2; }; done
# The bench scene: quick settings (tests/scenes/scene_stream.sh) over a longer feed, about 12 particles.
scene=(-var preset recommended -var rate 1.5 -var z0 0.075 -var zone_height 0.02 -var v0 8 -var rpm 2000
       -var min_size 6e-3 -var feed_spheres 8 -var spheres 4 -var duration 0.06 -var tend 0.08 -var dump_dt 1
       -var progress_dt 0.005 -var run_post yes)
mkdir -p "$out/runs"
csv=$out/scaling.csv
echo "ranks,seed,wall_s,cpu_s,steps,loop_s,pair_s,neigh_s,comm_s,output_s,modify_s,other_s,breakage_fix_s,fed,breakage_events,pieces" > "$csv.tmp"
for s in $seeds; do  # the rank counts of a seed one after the other: under the same load
  for n in $ranks; do
    dir=$out/runs/np$n.seed$s
    if ! [[ -f $dir/ledger.csv && -f $dir/cost.txt ]] || head -1 "$dir/ledger.csv" | grep -q "interrupted=\|failed="; then
      rm -rf "$dir" && mkdir -p "$dir"
      cmd=("$exe")
      [[ $n -gt 1 ]] && cmd=($mpirun_cmd -np "$n" "$exe")
      echo "stream_scaling: $n rank(s), seed $s ..."
      (cd "$root" && /usr/bin/time -f "%e %U %S" -o "$dir/cost.txt" "${cmd[@]}" -in input/stream/in.stream -var seed "$s" \
         -var out "$dir" "${scene[@]}" "$@" -log "$dir/log.liggghts" -screen "$dir/screen.txt") ||
        { echo "stream_scaling: the run np$n.seed$s failed (see $dir/log.liggghts)"; exit 1; }
    fi
    read -r wall user sys < <(tail -1 "$dir/cost.txt")
    breakdown=$(awk '/^Loop time of/ { loop += $4; steps += $9 }
      /^Pair  time/ { pair += $5 } /^Neigh time/ { neigh += $5 } /^Comm  time/ { comm += $5 }
      /^Outpt time/ { outp += $5 } /^Modfy time/ { mod += $5 } /^Other time/ { other += $5 }
      /^stream: fix crush own wall time/ { fix = $7 }
      END { printf "%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g", steps, loop, pair, neigh, comm, outp, mod, other, fix }' "$dir/log.liggghts")
    fed=$(awk -F, 'NR > 2' "$dir/feed.csv" | wc -l)
    events=$(awk -F, 'NR > 2 && $3 == "breakage"' "$dir/events.csv" | wc -l)
    pieces=$(awk -F, 'NR > 2 && $1 != "fines"' "$dir/ledger.csv" | wc -l)
    echo "$n,$s,$wall,$(awk -v u="$user" -v y="$sys" 'BEGIN { print u + y }'),$breakdown,$fed,$events,$pieces" >> "$csv.tmp"
  done
done
mv "$csv.tmp" "$csv"

{
  echo "# stream_scaling: $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "# scene: ${scene[*]} $*"
  awk -F, 'NR > 1 { n = $1; k[n]++; w[n] += $3; c[n] += $4; st[n] += $5; l[n] += $6; p[n] += $7; ne[n] += $8; co[n] += $9
                    o[n] += $10; m[n] += $11; ot[n] += $12; b[n] += $13; f[n] += $14; e[n] += $15 }
    END { printf "%5s %9s %9s %9s %9s %6s %6s %6s %6s %6s %6s %9s %8s %8s\n", "ranks", "wall_s", "cpu_s", "steps", "loop_s",
                 "pair%", "neigh%", "comm%", "out%", "modif%", "other%", "breakage%", "fed", "events"
          for (n in k) printf "%5d %9.1f %9.1f %9d %9.1f %6.1f %6.1f %6.1f %6.1f %6.1f %6.1f %9.1f %8.1f %8.1f\n", n, w[n] / k[n],
              c[n] / k[n], st[n] / k[n], l[n] / k[n], 100 * p[n] / l[n], 100 * ne[n] / l[n], 100 * co[n] / l[n], 100 * o[n] / l[n],
              100 * m[n] / l[n], 100 * ot[n] / l[n], 100 * b[n] / l[n], f[n] / k[n], e[n] / k[n]
          if (1 in k) for (n in k) if (n != 1) printf "speed-up %d ranks: wall %.2f, loop %.2f; CPU ratio %.2f\n", n,
              (w[1] / k[1]) / (w[n] / k[n]), (l[1] / k[1]) / (l[n] / k[n]), (c[n] / k[n]) / (c[1] / k[1]) }' "$csv"
  # Pieces' sizes (d_eq, mm) per rank count, and per run the mass fraction finer than 4.75 mm.
  for n in $ranks; do
    for s in $seeds; do awk -F, 'NR > 2 && $1 != "fines" { print 1e3 * $7 }' "$out/runs/np$n.seed$s/ledger.csv"; done > "$out/d_eq.np$n.txt"
    for s in $seeds; do
      awk -F, 'NR > 2 { t += $5; if ($7 <= 4.75e-3) f += $5 } END { printf "%.9g\n", f / t }' "$out/runs/np$n.seed$s/ledger.csv"
    done > "$out/fine.np$n.txt"
  done
  first=${ranks%% *}
  for n in $ranks; do
    [[ $n == "$first" ]] && continue
    sort -g "$out/d_eq.np$first.txt" > "$out/a.tmp"; sort -g "$out/d_eq.np$n.txt" > "$out/b.tmp"
    # KS: D = sup |F1 - F2| over the pooled sizes; p = Q_KS(sqrt(m n / (m + n)) D) (asymptotic).
    awk 'NR == FNR { a[++na] = $1; next } { b[++nb] = $1 }
      END { i = 1; j = 1; d = 0
            while (i <= na && j <= nb) { x = (a[i] <= b[j]) ? a[i] : b[j]
              while (i <= na && a[i] <= x) i++; while (j <= nb && b[j] <= x) j++
              g = (i - 1) / na - (j - 1) / nb; if (g < 0) g = -g; if (g > d) d = g }
            lam = sqrt(na * nb / (na + nb)) * d; p = 0
            for (k = 1; k <= 100; k++) p += 2 * (k % 2 ? 1 : -1) * exp(-2 * k * k * lam * lam)
            if (lam < 0.3) p = 1; if (p > 1) p = 1; if (p < 0) p = 0
            printf "KS d_eq, ranks '"$first"' vs '"$n"': %d vs %d pieces, D = %.4f, p = %.3g (%s at the 5 %% level)\n", na, nb, d, p,
                   p < 0.05 ? "DIFFERENT" : "no difference detectable" }' "$out/a.tmp" "$out/b.tmp"
    rm -f "$out/a.tmp" "$out/b.tmp"
    # Welch t of the per-run fine fraction.
    awk 'NR == FNR { a[++na] = $1; sa += $1; next } { b[++nb] = $1; sb += $1 }
      END { ma = sa / na; mb = sb / nb; for (i = 1; i <= na; i++) va += (a[i] - ma) ^ 2; for (i = 1; i <= nb; i++) vb += (b[i] - mb) ^ 2
            if (na < 2 || nb < 2) { print "Welch: needs 2 seeds or more per rank count"; exit }
            va /= na - 1; vb /= nb - 1; se = sqrt(va / na + vb / nb)
            printf "Welch fraction finer than 4.75 mm, ranks '"$first"' vs '"$n"': %.4f +- %.4f vs %.4f +- %.4f (sd), t = %.3g\n",
                   ma, sqrt(va), mb, sqrt(vb), (se > 0 ? (ma - mb) / se : 0) }' "$out/fine.np$first.txt" "$out/fine.np$n.txt"
  done
} > "$out/summary.txt.tmp"
mv "$out/summary.txt.tmp" "$out/summary.txt"
cat "$out/summary.txt"
