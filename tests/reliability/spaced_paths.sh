#!/bin/bash
# A plate run whose out folder, log and particle_stl all have spaces in their paths (LIGGGHTS
# splits deck lines into words at spaces; liggghts-crush hands the deck links without spaces):
# exit status 0, the ledger complete in the spaced folder, the particle read from the spaced file,
# the links said and gone after the run, no stray folder in the working folder.
#   spaced_paths.sh EXE WORK
set -uo pipefail
exe=$1 work=$2
rm -rf "$work" && mkdir -p "$work/my shapes" "$work/cwd"
fail() { echo "spaced_paths.sh: $*"; exit 1; }
out="$work/dir with spaces/x"
stl="$work/my shapes/rock 5.stl"
cp input/shapes/particle5.stl "$stl"
deck=$(realpath input/impact_plate/in.impact_plate)
(cd "$work/cwd" && "$exe" -in "$deck" -echo none -log "$work/log with spaces.txt" -var tend 0.0005 \
    -var out "$out" -var particle_stl "$stl") > "$work/screen.txt" 2>&1
rc=$?
((rc == 0)) || fail "exit $rc: $(grep -a -m1 ERROR "$work/screen.txt")"
head -n1 "$out/ledger.csv" | grep -q "^# crush-ledger v3 status=complete " || fail "ledger: $(head -n1 "$out/ledger.csv" 2>&1)"
[[ -s $out/events.csv && -s $out/particles.pvd && -d $out/vtk ]] || fail "the run's files are not all in '$out'"
[[ -s "$work/log with spaces.txt" ]] || fail "no log"
note="liggghts-crush: -var out '$out' has a space, so the deck reads it as "
line=$(grep -aF "$note" "$work/screen.txt") || fail "no line says what the deck reads for out"
link=${line#"$note"} link=${link%%,*}
[[ $line == "$note$link, a link to the same folder (removed at the end of the run)" ]] || fail "out's line: $line"
[[ $link == */out/x ]] || fail "the link $link is not named after its folder"
[[ ! -e $link && ! -e ${link%/out/x} ]] || fail "the link $link or its folder is left after the run"
grep -aq "liggghts-crush: -var particle_stl '$stl' has a space, so the deck reads it as /.*/particle_stl/rock_5.stl, a link to the same file" \
    "$work/screen.txt" || fail "no line says what the deck reads for particle_stl"
grep -aq "^particle.in: .*particle_stl = /.*/particle_stl/rock_5.stl$" "$work/screen.txt" || fail "the deck did not read the particle through its link"
[[ -z $(ls -A "$work/cwd") ]] || fail "files outside out: $(ls -A "$work/cwd")"
[[ $(ls -A "$work") == $'cwd\ndir with spaces\nlog with spaces.txt\nmy shapes\nscreen.txt' ]] || fail "stray files: $(ls -A "$work")"
echo "spaced paths: out, log and particle_stl with spaces: exit 0, ledger complete in '$out', links gone"
