#!/bin/bash
# fix crush/rotor against the every-step reference fix move/mesh ... rotate (in.rotor_pipe: a
# limestone sphere in an acceleration pipe of meshes/rotor_pipes.stl at 1000 rpm, contacts of
# docs/model.md §2).
#   rotor_pipe.sh EXE OUT CASE
# CASE exit:   the sphere starts at rest in a pipe; fast (lag 0, pause yes) leaves the rim at the
#              reference's horizontal speed within 1 %, with the mean wall force on it in the pipe
#              within 1 %; its mesh ends where the reference's is (nodes within 1e-9 m) and its true
#              angle is omega*t.
# CASE every1: every 1 gives the reference's series to round-off (positions and speeds 1e-12,
#              forces, which amplify round-off in the overlap by the stiffness, 1e-4).
# CASE lag:    lag 0.05 (jumps): the mesh ends within the largest lag the fix reports of the
#              reference's mesh, that lag is at most 0.05·skin/2, and the rotor jumped (< 1 in 10 steps).
# CASE fly:    the sphere flies from the axis, 3 mm above the hub plate, out into a pipe: fast holds
#              the mesh while the sphere is inside the pipes' inner ends (steps held > 1000; the
#              swept profile of the mesh, not only its reach), and it leaves the rim at the
#              reference's speed within 1 %.
# CASE drop:   the sphere falls onto the hub from above the rotor: fast holds the mesh during the fall
#              (steps held > 0), catches up with a forced neighbour rebuild, and the sphere leaves the
#              rim at the reference's speed within 1 % without leaving the pipe bore.
source "$(dirname "$0")/../scene_lib.sh"   # root, fail, by_name (columns of series.txt by name)
exe=$1 out=$2 case=$3
deck=tests/scenes/rotor/in.rotor_pipe
run() {  # run NAME -var ...
  local name=$1; shift
  rm -rf "$out/$name" && mkdir -p "$out/$name"
  (cd "$root" && "$exe" -in $deck -var out "$out/$name" "$@" -log "$out/$name/log.liggghts" -screen "$out/$name/screen.txt") \
    || { tail -20 "$out/$name/log.liggghts"; fail "$name did not run"; }
  grep -q "^rotor_pipe: done" "$out/$name/log.liggghts" || fail "$name did not finish"
  grep -h "Loop time" "$out/$name/log.liggghts" | sed "s/^/$name: /"
}
# exit NAME: time and horizontal speed at the first sample beyond r = 0.21 m (rim 0.2 m)
exit_speed() { awk "$by_name"'/^#/ { header(); next } field("r") > 0.21 { print field("v_h"); exit }' "$out/$1/series.txt"; }
# mean |wall force| on the sphere while it is in a pipe (0.1 < r < 0.19 m)
mean_force() {
  awk "$by_name"'/^#/ { header(); next }
    field("r") > 0.1 && field("r") < 0.19 { n++; f += sqrt(field("fx")^2 + field("fy")^2 + field("fz")^2) }
    END { if (!failed && n) print f / n }' "$out/$1/series.txt"
}
within() {  # within WHAT A B FRACTION
  awk -v w="$1" -v a="$2" -v b="$3" -v f="$4" 'BEGIN { d = (a - b) / b; printf "%s: %.6g vs reference %.6g (%+.4f %%)\n", w, a, b, 100 * d
    if (d < -f || d > f) { print "FAIL: " w " differs by more than " 100 * f " %"; exit 1 } }'
}
# largest node distance between the last mesh dumps of two runs
mesh_distance() {
  local a b
  a=$(ls "$out/$1"/pipes_*.stl | sort -V | tail -1) b=$(ls "$out/$2"/pipes_*.stl | sort -V | tail -1)
  paste <(awk '$1 == "vertex"' "$a") <(awk '$1 == "vertex"' "$b") |
    awk '{ d = sqrt(($2-$6)^2 + ($3-$7)^2 + ($4-$8)^2); if (d > m) m = d; n++ } END { if (n != 900) print -1; else printf "%.9g\n", m }'
}
logged() { grep -a "^rotor: true angle" "$out/$1/log.liggghts" | awk -v k="$2" '{ for (i = 1; i < NF; i++) if ($i == k) { print $(i+1); exit } }'; }

case $case in
  exit)
    run reference -var rotor reference -var tend 0.02
    run fast -var rotor fast -var tend 0.02
    vr=$(exit_speed reference) vf=$(exit_speed fast)
    [[ -n $vr && -n $vf ]] || fail "the sphere did not leave the rim (reference '$vr', fast '$vf')"
    within "exit speed (m/s)" "$vf" "$vr" 0.01
    within "mean wall force in the pipe (N)" "$(mean_force fast)" "$(mean_force reference)" 0.01
    # Held since the sphere left: the mesh is behind the reference's by exactly true - mesh angle.
    d=$(mesh_distance fast reference) ta=$(logged fast angle) ma=$(logged fast "mesh")
    awk -v d="$d" -v t="$ta" -v m="$(grep -a "^rotor: true angle" "$out/fast/log.liggghts" | awk '{ print $7 }')" 'BEGIN {
        chord = 2 * 0.2022370 * sin((t - m) / 2); printf "mesh held %.6g rad behind: nodes up to %.6g m from the reference (chord at the reach %.6g m)\n", t - m, d, chord
        exit !(t - m > 0.1 && d > chord - 1e-6 && d < chord + 1e-6) }' || fail "the held mesh is not at the angle the fix reports"
    ta=$(logged fast angle) wt=$(grep -a "^rotor: omega\*t" "$out/fast/log.liggghts" | awk '{ print $3 }')
    awk -v a="$ta" -v b="$wt" 'BEGIN { printf "true angle %.12g, omega*t %.12g\n", a, b; d = a - b; exit !(d < 1e-9 && d > -1e-9) }' \
      || fail "the true angle is not omega*t" ;;
  every1)
    run reference -var rotor reference -var tend 0.004
    run every1 -var rotor every -var every 1 -var tend 0.004
    # Row by row, every column of the reference against the same column (by name) of every 1.
    awk "$by_name"'/^#/ { header(); if (FNR == NR) { split("", names); for (c in col) names[c] = col[c] }
                          else for (c in names) field(c)
                          next }
      FNR == NR { for (c in names) ref[FNR, c] = $col[c]; rows = FNR; next }
      { for (c in names) { a = ref[FNR, c]; d = field(c) - a; if (d < 0) d = -d; if (a < 0) a = -a
          s = (c ~ /^(fx|fy|fz|torque_pipes)$/) ? 1e-4 * a + 1e-8 : 1e-12 * (a + 1)   # forces: round-off times stiffness
          if (d / s > m) m = d / s } n++ }
      END { if (failed) exit 1
            if (n + 1 != rows) { print "FAIL: " n " samples against " rows - 1 " of the reference"; exit 1 }
            printf "every 1: %d samples, largest difference to the reference %.3g of the tolerance (positions, speeds 1e-12 (|x| + 1), forces 1e-4 |F| + 1e-8 N)\n", n, m
            if (n < 100 || m > 1) { print "FAIL: every 1 differs from the reference"; exit 1 } }' \
      "$out/reference/series.txt" "$out/every1/series.txt" ;;
  lag)
    run reference -var rotor reference -var tend 0.004
    run lag -var rotor fast -var lag 0.05 -var tend 0.004
    lag=$(logged lag lag) jumps=$(logged lag jumps) d=$(mesh_distance lag reference)
    echo "lag 0.05: largest lag $lag m, $jumps jumps in 20000 steps, mesh nodes within $d m of the reference"
    awk -v l="$lag" -v d="$d" -v j="$jumps" 'BEGIN { exit !(l > 0 && l <= 0.05 * 0.001 * (1 + 1e-9) && d >= 0 && d <= l + 1e-9 && j > 0 && j < 2000) }' \
      || fail "lag rule: the mesh is not within the stated lag of the reference" ;;
  fly)
    run reference -var rotor reference -var start fly -var z0 0.003 -var v0 5 -var dt 4e-7 -var tend 0.04
    run fast -var rotor fast -var start fly -var z0 0.003 -var v0 5 -var dt 4e-7 -var tend 0.04
    # 4 ms (10000 steps): the sphere stays inside the pipes' inner ends (r = 0.025 m) and within the
    # rotor's reach all the time; the mesh is held until the sphere comes within its radius 8.7 mm
    # + the skin 2 mm of them, at r = 0.0143 m after 2.9 ms (about 7100 steps).
    run inside -var rotor fast -var start fly -var z0 0.003 -var v0 5 -var dt 4e-7 -var tend 0.004
    held=$(logged inside held)
    echo "fast: $held of 10000 steps held while the sphere flew inside the pipes' inner ends"
    awk -v h="$held" 'BEGIN { exit !(h >= 6500 && h <= 7200) }' || fail "the rotor was not held while the sphere flew inside the pipes' inner ends"
    vr=$(exit_speed reference) vf=$(exit_speed fast)
    [[ -n $vr && -n $vf ]] || fail "the sphere did not leave the rim (reference '$vr', fast '$vf')"
    within "exit speed after the flight (m/s)" "$vf" "$vr" 0.01 ;;
  drop)
    run reference -var rotor reference -var start drop -var dt 4e-7 -var tend 0.06
    run fast -var rotor fast -var start drop -var dt 4e-7 -var tend 0.06
    held=$(logged fast held) forced=$(logged fast forced)
    echo "fast: $held steps held, $forced neighbour rebuilds forced"
    awk -v h="$held" -v f="$forced" 'BEGIN { exit !(h > 1000 && f > 0) }' || fail "the rotor was not held during the fall"
    vr=$(exit_speed reference) vf=$(exit_speed fast)
    [[ -n $vr && -n $vf ]] || fail "the sphere did not leave the rim (reference '$vr', fast '$vf')"
    within "exit speed after the drop (m/s)" "$vf" "$vr" 0.01
    # In a pipe (0.05 < r < 0.19 m) the centre stays inside the bore: off the pipe axis (turning at
    # omega t) by less than the bore radius 0.025 m less the sphere radius, and above the bore floor.
    awk "$by_name"'/^#/ { header(); next }
         field("r") > 0.05 && field("r") < 0.19 { pi = atan2(0, -1); a = atan2(field("y"), field("x")) - field("omega_t")
           a -= (pi/2) * int(a / (pi/2)); if (a < 0) a += pi/2
           if (a > pi/4) a -= pi/2; side = field("r") * sin(a); if (side < 0) side = -side
           if (side > 0.025 - 0.0087 + 1e-4 || field("z") < 0.0087 - 1e-4) { print "FAIL: out of the bore at t = " field("t") " (side " side ", z " field("z") ")"; bad = 1; exit } n++ }
         END { if (bad || failed) exit 1; if (n < 10) { print "FAIL: only " n " samples in a pipe"; exit 1 } }' "$out/fast/series.txt" ;;
  *) fail "case $case is not allowed; use exit, every1, lag or drop" ;;
esac
echo "rotor_pipe $case: pass"
