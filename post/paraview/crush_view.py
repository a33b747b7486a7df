# ParaView macro: shows a liggghts-crush run folder in one step, the tester meshes and the particle
# dumps at their simulated times (particles.pvd, rotor.pvd written by fix crush/output), the spheres
# as balls of their radius coloured by the size of their body, each body's spheres in one colour band.
#
# In the ParaView GUI: Macros > Import new macro... > this file; then cd to (or set CRUSH_RUN to) the
# run folder and click the macro. From a shell (also off-screen, for a picture of the last dump):
#   pvpython post/paraview/crush_view.py [RUN_FOLDER] [--screenshot FILE.png] [--state FILE.pvsm]
#       [--interact] [--color body_id|generation|body_size|normal_force]
#   (Debian: python3 with PYTHONPATH at an unpacked python3-paraview, docs/paraview.md)
#   paraview --script=post/paraview/crush_view.py        (uses $CRUSH_RUN or the current folder)
# --state writes a ParaView state file of the same view (particles.pvd, rotor.pvd and the tester
# meshes, coloured by body size): File > Load State opens it in the GUI, without Python.
# docs/paraview.md says how to install ParaView beside this project's packages.
import argparse
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction, GetScalarBar,
                             Glyph, PVDReader, Render, ResetCamera, SaveScreenshot, SaveState, Show, STLReader)

COLORS = ("body_size", "body_id", "generation", "normal_force")


def arguments(argv=None):
    parser = argparse.ArgumentParser(
        prog="crush_view.py", description="Show a liggghts-crush run folder in ParaView: the tester meshes, the "
        "rotor's pipes and the particle dumps at their simulated times, coloured by the size of their body.")
    parser.add_argument("run", nargs="?", default=os.environ.get("CRUSH_RUN", os.getcwd()),
                        help="run folder with particles.pvd (default: $CRUSH_RUN, else the current folder)")
    parser.add_argument("--screenshot", metavar="FILE.png", help="write a picture of the last dump (off-screen)")
    parser.add_argument("--state", metavar="FILE.pvsm", help="write a ParaView state file of the view")
    parser.add_argument("--interact", action="store_true", help="open a window to turn the view and play the dumps")
    parser.add_argument("--color", choices=COLORS, default="body_size", help="the point data to colour by (default: body_size)")
    # the GUI's macro and paraview --script pass no arguments (or an empty one)
    return parser.parse_args([a for a in (sys.argv[1:] if argv is None else argv) if a])


def show_run(run, color="body_size"):
    view = GetActiveViewOrCreate("RenderView")
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    tester = os.path.join(run, "vtk", "tester_0.stl")
    if os.path.exists(tester):  # every mesh at the start (chamber, rotor, plate, feed tube)
        meshes = STLReader(registrationName="tester", FileNames=[tester])
        d = Show(meshes, view)
        d.ColorArrayName = [None, ""]  # one solid colour (ColorBy(d, None) fails on ParaView 5.11)
        d.DiffuseColor = [0.75, 0.75, 0.78]
        d.Opacity = 0.25
    rotor = os.path.join(run, "rotor.pvd")
    if os.path.exists(rotor):  # the moving pipes at the dump times
        pipes = PVDReader(registrationName="rotor", FileName=rotor)
        d = Show(pipes, view)
        d.ColorArrayName = [None, ""]  # one solid colour (ColorBy(d, None) fails on ParaView 5.11)
        d.DiffuseColor = [0.45, 0.47, 0.52]
    particles_file = os.path.join(run, "particles.pvd")
    if not os.path.exists(particles_file):
        raise SystemExit("crush_view: no particles.pvd in %s (a run folder of liggghts-crush)" % run)
    particles = PVDReader(registrationName="particles", FileName=particles_file)
    balls = Glyph(registrationName="spheres", Input=particles, GlyphType="Sphere")
    balls.ScaleArray = ["POINTS", "radius"]
    balls.ScaleFactor = 2.0  # the glyph's unit sphere has diameter 1
    balls.GlyphMode = "All Points"
    balls.GlyphType.ThetaResolution = 16
    balls.GlyphType.PhiResolution = 12
    d = Show(balls, view)
    particles.UpdatePipeline(particles.TimestepValues[-1] if particles.TimestepValues else 0.0)
    names = particles.PointData.keys()
    if color not in names:
        color = "body_size" if "body_size" in names else "radius"
    ColorBy(d, ("POINTS", color))
    lut = GetColorTransferFunction(color)
    lut.ApplyPreset("Turbo" if color != "generation" else "Rainbow Uniform", True)
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = scene.EndTime
    d.RescaleTransferFunctionToDataRange(False, True)
    d.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = color + (" (m)" if color == "body_size" else " (N)" if color == "normal_force" else "")
    bar.ComponentTitle = ""
    bar.TitleColor = [0, 0, 0]
    bar.LabelColor = [0, 0, 0]
    bar.TitleFontSize = 14
    bar.LabelFontSize = 12
    bar.ScalarBarLength = 0.3
    view.CameraPosition = [0.0, -1.6, 1.2]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    ResetCamera(view)
    return view, scene


if __name__ in ("__main__", "__vtkconsole__"):
    options = arguments()
    view, scene = show_run(options.run, options.color)
    if options.screenshot:
        scene.AnimationTime = scene.EndTime
        Render(view)
        SaveScreenshot(options.screenshot, view, ImageResolution=[1200, 800])
        print("crush_view: wrote %s (t = %g s)" % (options.screenshot, scene.EndTime))
    else:
        Render(view)
    if options.state:
        SaveState(options.state)
        print("crush_view: wrote %s (File > Load State; its files are those of %s)" % (options.state, options.run))
    if options.interact:
        from paraview.simple import Interact
        Interact(view)
