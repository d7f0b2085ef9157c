"""Files as ParaView users save them: SaveData's default for XML files is
appended raw data, which Debian 12's expat (its backported reparse deferral)
stops VTK 9.2's readers from reading (Tools/AppendedDataReaders.h). The tool
must read them:

- a Sphere -> Slice circle saved as .vtp, meshed as a PSLG (the verifier: every
  slice point a vertex, every slice segment a chain of edges, 30 degrees, the
  area of the slice's convex polygon);
- a Plane -> Triangulate mesh saved as .vtp and .vtu, refined (the verifier, and more
  triangles than it had);
- a Wavelet image saved as .vti, the background of --size-field.

    pvpython test_paraview_saved_files.py TOOL VERIFY_MESH WORK_DIR
"""
import json
import os
import subprocess
import sys

from paraview.simple import AppendDatasets, Calculator, Plane, SaveData, Slice, Sphere, Triangulate, Wavelet, servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mesh_input_support import Checks, verify  # noqa: E402

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader  # noqa: E402

tool, verifier, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
check = Checks()


def saved(proxy, name):
    """SaveData with ParaView's defaults; the file must hold raw appended data."""
    path = os.path.join(work, name)
    SaveData(path, proxy=proxy)
    with open(path, "rb") as stream:
        check(b'encoding="raw"' in stream.read(), "%s is written with raw appended data" % name)
    return path


def run_tool(*arguments):
    stats = os.path.join(work, "stats.json")
    result = subprocess.run([tool, *arguments, "--stats", stats, "--quiet"], capture_output=True, text=True)
    check(result.returncode == 0, "ruppert-mesh %s: exit 0 (%s)" % (" ".join(arguments), result.stderr.strip()))
    if result.returncode != 0:
        return None, None
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(arguments[1])
    reader.Update()
    with open(stats) as stream:
        return reader.GetOutput(), json.load(stream)


def loop_area(points, segments):
    """Area inside the one closed loop that segments make (shoelace)."""
    neighbours = {}
    for a, b in segments:
        neighbours.setdefault(a, []).append(b)
        neighbours.setdefault(b, []).append(a)
    loop = [segments[0][0], segments[0][1]]
    while len(loop) <= len(segments):
        a, b = neighbours[loop[-1]]
        loop.append(a if a != loop[-2] else b)
    check(loop[-1] == loop[0], "the slice is one closed loop of %d segments" % len(segments))
    return 0.5 * abs(sum(points[loop[i]][0] * points[loop[i + 1]][1] - points[loop[i + 1]][0] * points[loop[i]][1]
                         for i in range(len(loop) - 1)))


# A PSLG: the circle where a sphere meets the plane z = 0.
circle = Slice(Input=Sphere(ThetaResolution=48, PhiResolution=48))
circle.SliceType.Normal = [0, 0, 1]
circle_file = saved(circle, "circle.vtp")
lines = servermanager.Fetch(circle)
points = [lines.GetPoint(i)[:2] for i in range(lines.GetNumberOfPoints())]
segments = []
for c in range(lines.GetNumberOfCells()):
    ids = lines.GetCell(c).GetPointIds()
    segments += [(ids.GetId(k), ids.GetId(k + 1)) for k in range(ids.GetNumberOfIds() - 1)]
mesh, stats = run_tool(circle_file, os.path.join(work, "circle-mesh.vtu"), "-q", "30", "-a", "0.005")
if mesh is not None:
    check(stats["input_segments"] == len(segments), "the tool read the slice's %d segments (stats: %d)"
          % (len(segments), stats["input_segments"]))
    verify(check, verifier, work, mesh, points, segments, "slice circle", min_angle=30.0, max_area=0.005,
           expected_area=loop_area(points, segments))

# A mesh: Plane -> Triangulate, refined, saved as polydata (.vtp) and as an
# unstructured grid (.vtu, through Append Datasets).
plane = Triangulate(Input=Plane(XResolution=4, YResolution=4))
for plane_file in (saved(plane, "plane.vtp"), saved(AppendDatasets(Input=plane), "plane.vtu")):
    name = os.path.basename(plane_file)
    mesh, stats = run_tool(plane_file, os.path.join(work, name + "-refined.vtu"), "-q", "30", "-a", "0.002")
    if mesh is not None:
        check(mesh.GetNumberOfCells() > 32, "%s: its 32 triangles refined to %d" % (name, mesh.GetNumberOfCells()))
        corners = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
        verify(check, verifier, work, mesh, corners, [], "refined " + name, min_angle=30.0, max_area=0.002,
               expected_area=1.0)

# A size field: a Wavelet image, its values mapped to sizes 0.02 .. 0.1.
field = Calculator(Input=Wavelet(WholeExtent=[-10, 10, -10, 10, 0, 0]), ResultArrayName="size",
                   Function="0.02 + 0.08 * (RTData - 37) / 240")
field_file = saved(field, "field.vti")
mesh, stats = run_tool(circle_file, os.path.join(work, "sized-mesh.vtu"), "-q", "25",
                       "--size-field", field_file, "--size-array", "size")
if mesh is not None:
    check(mesh.GetNumberOfCells() > 0, "the circle meshed to the image's size field: %d triangles"
          % mesh.GetNumberOfCells())
    verify(check, verifier, work, mesh, points, segments, "sized circle", min_angle=25.0)

if check.failures:
    print("FAIL: %d check(s)" % len(check.failures))
    sys.exit(1)
