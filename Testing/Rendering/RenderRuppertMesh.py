"""Rendering regression test of the RuppertMesh plugin.

pvpython (under Xvfb: Debian's ParaView renders through X only) meshes a fixed
input with the Ruppert Mesh filter, draws it as "Surface With Edges" coloured
by MinAngle with a fixed colour map, camera and image size, and compares the
picture with a baseline PNG:

    pvpython RenderRuppertMesh.py --plugin RuppertMesh.so --data Data/letter-a.poly
        --baseline RuppertMeshLetterA.png --output out.png [--threshold T]
        [--roll DEG] [--expect-difference] [--regenerate]

The comparison is vtkImageDifference's thresholded error (per-pixel colour
differences below its own small threshold are ignored, the rest are summed and
averaged); the test passes when the error is at most --threshold. A picture of
another size than the baseline always fails.

--roll DEG turns the camera about its view direction: with --expect-difference
the run passes only when the comparison ran and found the pictures different,
which is how ctest checks that the comparison can fail at all.

--regenerate writes the picture to --baseline instead of comparing (see
Testing/Rendering/README.md).
"""

import argparse
import os
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, CreateView, Delete, GetColorTransferFunction, GetRenderViews,
                             LoadPlugin, OpenDataFile, Render, SaveScreenshot, Show)

from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader

# The scene. Everything that decides a pixel is fixed here, not derived from
# the machine: the mesh (letter-a.poly at 30 degrees with triangles of at most
# 0.1 area, a few hundred triangles), the colour map and its range, the
# camera and the image size.
MINIMUM_ANGLE = 30.0
MAXIMUM_AREA = 0.1
IMAGE_SIZE = [400, 400]
COLOR_RANGE = (0.0, 60.0)
# letter-a.poly spans x in [0.5, 9.5], y in [0, 10] in the plane z = 0: look
# straight down the z axis at the middle of the letter, with a parallel
# projection whose half height (the parallel scale) is the letter's half
# height plus a margin.
CAMERA_FOCAL_POINT = [5.0, 5.0, 0.0]
CAMERA_POSITION = [5.0, 5.0, 30.0]
CAMERA_VIEW_UP = [0.0, 1.0, 0.0]
CAMERA_PARALLEL_SCALE = 5.4

# vtkImageDifference ignores a pixel whose colour differs from the best match
# among the baseline's pixel and its neighbours (it allows one pixel of shift
# for anti-aliased edges) by less than this sum of |dR| + |dG| + |dB|. VTK's
# default, 105, lets a colour map shifted by a tenth of its range through.
PIXEL_THRESHOLD = 12


class Failure(Exception):
    """A check that failed: reported as FAILED and exit status 1."""


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", required=True, help="path to RuppertMesh.so")
    parser.add_argument("--data", required=True, help="the .poly file to mesh")
    parser.add_argument("--baseline", required=True, help="baseline PNG")
    parser.add_argument("--output", help="where to write the rendered PNG")
    parser.add_argument("--threshold", type=float, default=1.0,
                        help="largest vtkImageDifference thresholded error accepted")
    parser.add_argument("--roll", type=float, default=0.0,
                        help="turn the camera about its view direction (degrees)")
    parser.add_argument("--expect-difference", action="store_true",
                        help="pass only when the picture differs from the baseline")
    parser.add_argument("--regenerate", action="store_true",
                        help="write the baseline instead of comparing")
    arguments = parser.parse_args()
    if not arguments.regenerate and not arguments.output:
        parser.error("--output is needed unless --regenerate is given")
    return arguments


def render(arguments, png_path):
    LoadPlugin(arguments.plugin, remote=False, ns=globals())
    pslg = OpenDataFile(arguments.data)
    mesh = RuppertMesh(Input=pslg, MinimumAngle=MINIMUM_ANGLE,  # noqa: F821 (from LoadPlugin)
                      MaximumArea=MAXIMUM_AREA)
    mesh.UpdatePipeline()
    triangles = servermanager.Fetch(mesh)
    if triangles.GetNumberOfCells() == 0:
        raise Failure("the Ruppert Mesh filter gave no triangles for %s" % arguments.data)

    view = CreateView("RenderView")
    view.ViewSize = IMAGE_SIZE
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    # A background of its own, not the palette of the user's settings.
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0

    display = Show(mesh, view)
    display.SetRepresentationType("Surface With Edges")
    display.EdgeColor = [0.1, 0.1, 0.1]
    ColorBy(display, ("CELLS", "MinAngle"))
    lut = GetColorTransferFunction("MinAngle")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(*COLOR_RANGE)
    display.SetScalarBarVisibility(view, False)

    view.CameraParallelProjection = 1
    view.CameraFocalPoint = CAMERA_FOCAL_POINT
    view.CameraPosition = CAMERA_POSITION
    view.CameraViewUp = CAMERA_VIEW_UP
    view.CameraParallelScale = CAMERA_PARALLEL_SCALE
    if arguments.roll:
        view.GetActiveCamera().Roll(arguments.roll)
    Render(view)
    SaveScreenshot(png_path, view, ImageResolution=IMAGE_SIZE)
    return triangles.GetNumberOfCells()


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    if image.GetNumberOfPoints() == 0:
        raise Failure("cannot read the PNG %s" % path)
    return image


def thresholded_error(picture_path, baseline_path):
    """vtkImageDifference's thresholded error of the picture against the
    baseline (0 for identical pictures), or None when their sizes differ."""
    picture, baseline = read_png(picture_path), read_png(baseline_path)
    if picture.GetDimensions() != baseline.GetDimensions():
        print("picture is %s pixels, baseline %s" %
              (picture.GetDimensions()[:2], baseline.GetDimensions()[:2]))
        return None
    difference = vtkImageDifference()
    difference.SetInputData(picture)
    difference.SetImageData(baseline)
    difference.SetThreshold(PIXEL_THRESHOLD)
    difference.Update()
    return difference.GetThresholdedError()


def main():
    arguments = parse_arguments()
    if arguments.regenerate:
        triangles = render(arguments, arguments.baseline)
        print("baseline written to %s (%d triangles)" % (arguments.baseline, triangles))
        return 0
    if not os.path.isfile(arguments.baseline):
        raise Failure("no baseline at %s (see Testing/Rendering/README.md)" % arguments.baseline)

    triangles = render(arguments, arguments.output)
    error = thresholded_error(arguments.output, arguments.baseline)
    same = error is not None and error <= arguments.threshold
    print("%d triangles; picture %s; thresholded error %s (threshold %g)" %
          (triangles, arguments.output, "n/a" if error is None else "%.4g" % error,
           arguments.threshold))
    if arguments.expect_difference:
        if same:
            print("FAILED: the picture with the camera rolled by %g degrees matches "
                  "the baseline: the comparison cannot tell pictures apart" % arguments.roll)
            return 1
        print("the changed picture is told apart from the baseline, as it must be")
        return 0
    if not same:
        print("FAILED: the picture differs from the baseline %s" % arguments.baseline)
        return 1
    print("the picture matches the baseline")
    return 0


if __name__ == "__main__":
    try:
        status = main()
    except Failure as failure:
        print("FAILED: %s" % failure)
        status = 1
    # pvpython aborts with an X error (GLXBadContext) when sys.exit is called
    # while a render view is alive: delete the views first.
    for render_view in GetRenderViews():
        Delete(render_view)
    sys.exit(status)
