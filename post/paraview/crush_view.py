# ParaView macro: shows a liggghts-crush run folder in one step, the tester meshes and the particle
# dumps at their simulated times (particles.pvd, rotor.pvd written by fix crush/output), the spheres
# as balls of their radius coloured by the size of their body, each body's spheres in one colour band.
#
# In the ParaView GUI: Macros > Import new macro... > this file; then cd to (or set CRUSH_RUN to) the
# run folder and click the macro. From a shell (also off-screen, for a picture of the last dump):
#   pvpython post/paraview/crush_view.py RUN_FOLDER [--screenshot FILE.png] [--interact]
#       [--color body_id|generation|body_size|normal_force]
#   (Debian: python3 with PYTHONPATH at an unpacked python3-paraview, docs/paraview.md)
#   paraview --script=post/paraview/crush_view.py        (uses $CRUSH_RUN or the current folder)
# docs/paraview.md says how to install ParaView beside this project's packages.
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction, GetScalarBar,
                             Glyph, PVDReader, Render, ResetCamera, SaveScreenshot, Show, STLReader)


def arguments():
    args = [a for a in sys.argv[1:] if a]
    run = os.environ.get("CRUSH_RUN", os.getcwd())
    screenshot, color, interact = None, "body_size", False
    i = 0
    while i < len(args):
        if args[i] == "--screenshot" and i + 1 < len(args):
            screenshot = args[i + 1]
            i += 2
        elif args[i] == "--interact":
            interact = True
            i += 1
        elif args[i] == "--color" and i + 1 < len(args):
            color = args[i + 1]
            i += 2
        else:
            run = args[i]
            i += 1
    return run, screenshot, color, interact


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
        ColorBy(d, None)
        d.DiffuseColor = [0.75, 0.75, 0.78]
        d.Opacity = 0.25
    rotor = os.path.join(run, "rotor.pvd")
    if os.path.exists(rotor):  # the moving pipes at the dump times
        pipes = PVDReader(registrationName="rotor", FileName=rotor)
        d = Show(pipes, view)
        ColorBy(d, None)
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
    run, screenshot, color, interact = arguments()
    view, scene = show_run(run, color)
    if screenshot:
        scene.AnimationTime = scene.EndTime
        Render(view)
        SaveScreenshot(screenshot, view, ImageResolution=[1200, 800])
        print("crush_view: wrote %s (t = %g s)" % (screenshot, scene.EndTime))
    else:
        Render(view)
    if interact:
        from paraview.simple import Interact
        Interact(view)
