#!/bin/bash
# Rotary impact scene, serial against 2 ranks (quick preset, to t = 0.15 s: the particle is in a
# pipe): the same mechanical energy and the same work of the rotor (dissipated energy, fix
# crush/contact f_ID[5] summed over the ranks) at the end, within 1e-9.
#   scene_rotary_mpi.sh EXE MPIRUN OUT
source "$(dirname "$0")/scene_lib.sh"
exe=$1 mpirun_cmd=$2 out=$3
run_deck "$exe" input/rotary_impact/in.rotary_impact "$out/serial" -var fast 1 -var tend 0.15 -var dump_dt 1
run_deck "$mpirun_cmd -np 2 $exe" input/rotary_impact/in.rotary_impact "$out/np2" -var fast 1 -var tend 0.15 -var dump_dt 1
paste <(tail -1 "$out/serial/timeseries.txt") <(tail -1 "$out/np2/timeseries.txt") | awk '
  function rel(a, b) { d = a - b; if (d < 0) d = -d; return d / (b < 0 ? -b : b) }
  { n = NF / 2; e = rel($4, $(n + 4)); w = rel($5, $(n + 5))
    printf "t %.6g s: e_mech %.12g vs %.12g (%.2g), e_dissipated %.12g vs %.12g (%.2g)\n", $1, $4, $(n + 4), e, $5, $(n + 5), w
    exit !(e < 1e-9 && w < 1e-9 && $5 > 0) }'
