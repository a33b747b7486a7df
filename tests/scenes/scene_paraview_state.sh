#!/bin/bash
# The committed ParaView state (post/paraview/demo.pvsm, the demo's view, docs/paraview.md) opens a
# run of the rotary deck: it is well-formed XML, every file it reads (relative to the repository root:
# out/demo/...) is one the deck writes into its out folder, and the point arrays it glyphs and colours
# by (radius, body_size) are in the particle dumps.
#   scene_paraview_state.sh EXE OUT
source "$(dirname "$0")/scene_lib.sh"
exe=$1 out=$2
run_deck "$exe" input/rotary_impact/in.rotary_impact "$out" -var preset recommended -var tend 0.104 -var dump_dt 0.002
python3 - "$root/post/paraview/demo.pvsm" "$out" <<'PY'
import os, re, sys
import xml.etree.ElementTree as ET

state, run = sys.argv[1], sys.argv[2]
root = ET.parse(state).getroot()  # raises on malformed XML
files = set()
for prop in root.iter("Property"):
    if prop.get("name") in ("FileName", "FileNames"):
        files.update(e.get("value") for e in prop.iter("Element") if e.get("value"))
expected = {"out/demo/particles.pvd", "out/demo/rotor.pvd", "out/demo/vtk/tester_0.stl"}
if files != expected:
    sys.exit("FAIL: the state reads %s, expected %s" % (sorted(files), sorted(expected)))
for name in sorted(files):
    path = os.path.join(run, name[len("out/demo/"):])
    if not os.path.isfile(path):
        sys.exit("FAIL: the state reads %s, which the deck did not write (%s)" % (name, path))
arrays = set()
for prop in root.iter("Property"):
    if prop.get("name") in ("ScaleArray", "ColorArrayName"):
        values = [e.get("value") for e in prop.iter("Element")]
        if values and values[-1]:  # the array's name is the last element
            arrays.add(values[-1])
dumps = re.findall(r'file="([^"]+)"', open(os.path.join(run, "particles.pvd")).read())
last = open(os.path.join(run, dumps[-1]), "rb").read(20000).decode("latin-1")
written = set(re.findall(r'<DataArray[^>]*Name="([^"]+)"', last))
for name in ("radius", "body_size"):
    if name not in arrays:
        sys.exit("FAIL: the state does not use the point array %s (it uses %s)" % (name, sorted(arrays)))
    if name not in written:
        sys.exit("FAIL: the particle dump %s has no array %s (it has %s)" % (dumps[-1], name, sorted(written)))
print("scene_paraview_state: %d files, arrays %s found in %s" % (len(files), sorted(arrays & written), run))
PY
echo "scene_paraview_state: pass"
