#!/bin/bash
# Rotary impact scene, serial against 2 ranks (quick preset, to t = 0.15 s: the particle is in a
# pipe): the same mechanical energy and the same work of the rotor (dissipated energy, fix
# crush/contact f_ID[5] summed over the ranks) at the end, within 1e-9.
#   scene_rotary_mpi.sh EXE MPIRUN OUT
source "$(dirname "$0")/scene_lib.sh"
exe=$1 mpirun_cmd=$2 out=$3
run_deck "$exe" input/rotary_impact/in.rotary_impact "$out/serial" -var fast 1 -var tend 0.15 -var dump_dt 1
run_deck "$mpirun_cmd -np 2 $exe" input/rotary_impact/in.rotary_impact "$out/np2" -var fast 1 -var tend 0.15 -var dump_dt 1
# The last rows of the two time series (columns by name).
awk "$by_name"'
  function rel(a, b) { d = a - b; if (d < 0) d = -d; return d / (b < 0 ? -b : b) }
  /^#/ { header(); next }
  { k = (FILENAME == ARGV[1]) ? 1 : 2; t[k] = field("time"); em[k] = field("e_mech"); ed[k] = field("e_dissipated") }
  END { if (failed) exit 1
    if (t[1] == "" || t[2] == "" || rel(t[1], t[2]) > 1e-12) { print "FAIL: the series end at t = " t[1] " and " t[2] " s"; exit 1 }
    e = rel(em[1], em[2]); w = rel(ed[1], ed[2])
    printf "t %.6g s: e_mech %.12g vs %.12g (%.2g), e_dissipated %.12g vs %.12g (%.2g)\n", t[1], em[1], em[2], e, ed[1], ed[2], w
    exit !(e < 1e-9 && w < 1e-9 && ed[1] > 0) }' "$out/serial/timeseries.txt" "$out/np2/timeseries.txt"
