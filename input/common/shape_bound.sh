#!/bin/sh
# Writes the distance of the farthest vertex of an STL file from its origin (m) to OUT, for
# particle.in (LIGGGHTS reads it back as a file-style variable): the radius of the sphere about the
# feed position that holds the particle in any orientation.
#   shape_bound.sh FILE.stl OUT
set -eu
awk '$1 == "vertex" { r = sqrt($2 * $2 + $3 * $3 + $4 * $4); if (r > m) m = r; n++ }
     END { if (!n) { print "shape_bound.sh: no vertex in " FILENAME > "/dev/stderr"; exit 1 }
           printf "%.9g\n", m }' "$1" > "$2.tmp"
mv "$2.tmp" "$2"
