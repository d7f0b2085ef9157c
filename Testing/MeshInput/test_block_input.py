"""Composite and clockwise mesh input (issue 21) through the plugin, as the
GUI builds it, and the tool.

Run by pvpython:
    pvpython test_block_input.py PLUGIN VERIFY_MESH TOOL WORK_DIR

  (a) two Plane sources side by side ([0, 1] and [1, 2] x [0, 1]), each
      through Delaunay2D, grouped by GroupDatasets, into Ruppert Mesh at 30
      degrees with a maximum area: one conforming mesh, the verifier with
      every block boundary edge (the shared border among them) as a segment
      and the union's area; a region a block; no doubled points on the
      border;
  (b) a leaf of another type (an image) and a 3D cell in a leaf: one error
      line naming the block, an empty output;
  (c) the tool on a .node/.ele pair whose triangles are clockwise, and the
      plugin on the clockwise polydata: the same mesh as the tool makes of
      the counter-clockwise pair, through the verifier.
Exits 1 when a check fails.
"""
import os
import subprocess
import sys

plugin, verifier, tool, work = sys.argv[1:5]
os.makedirs(work, exist_ok=True)

from paraview import simple  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mesh_input_support  # noqa: E402
from vtkmodules.vtkCommonCore import vtkCommand, vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import (  # noqa: E402
    VTK_TETRA, vtkImageData, vtkMultiBlockDataSet, vtkPolyData, vtkUnstructuredGrid)
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader  # noqa: E402

simple.LoadPlugin(plugin, ns=globals())

check = mesh_input_support.Checks()
triangles_of = mesh_input_support.triangles_of


def verify(mesh, input_points, input_segments, what, **bounds):
    mesh_input_support.verify(check, verifier, work, mesh, input_points, input_segments, what, **bounds)


def block_borders(blocks):
    """The blocks' points (each coordinate once) and every block's boundary
    edges (edges of one of its cells), each once."""
    index, points, segments = {}, [], set()
    for block in blocks:
        ids = []
        for i in range(block.GetNumberOfPoints()):
            p = block.GetPoint(i)[:2]
            if p not in index:
                index[p] = len(points)
                points.append(p)
            ids.append(index[p])
        uses = {}
        for t in triangles_of(block):
            for k in range(len(t)):
                e = tuple(sorted((ids[t[k]], ids[t[(k + 1) % len(t)]])))
                uses[e] = uses.get(e, 0) + 1
        segments |= {e for e, n in uses.items() if n == 1}
    return points, sorted(segments)


# ---------------------------------------------------------------- (a)
squares = []
for x0 in (0.0, 1.0):
    plane = simple.Plane(Origin=[x0, 0, 0], Point1=[x0 + 1, 0, 0], Point2=[x0, 1, 0], XResolution=4, YResolution=4)
    squares.append(simple.Delaunay2D(Input=plane))
group = simple.GroupDatasets(Input=squares)
mesher = RuppertMesh(Input=group)
domain = mesher.GetProperty("Input").SMProperty.GetDomain("input_type")
check(domain.IsInDomain(group.SMProxy, 0) and not domain.IsInDomain(simple.Wavelet().SMProxy, 0),
      "(a) the input domain offers the filter on the group (not on an image)")
mesher.MinimumAngle = 30.0
mesher.MaximumArea = 0.01
mesher.UpdatePipeline()
mesh = simple.servermanager.Fetch(mesher)
check(mesh.IsA("vtkUnstructuredGrid"), "(a) one unstructured grid out of a %s" % group.GetDataInformation().GetDataSetTypeAsString())
leaves = [simple.servermanager.Fetch(square) for square in squares]
points, segments = block_borders(leaves)
check(any(abs(points[a][0] - 1) < 1e-15 and abs(points[b][0] - 1) < 1e-15 for a, b in segments),
      "(a) the shared border x = 1 is among the segments the verifier checks")
check(mesh.GetNumberOfCells() > sum(leaf.GetNumberOfCells() for leaf in leaves),
      "(a) refined: %d triangles" % mesh.GetNumberOfCells())
verify(mesh, points, segments, "(a) two grouped Delaunay2D squares", min_angle=30.0, max_area=0.01, expected_area=2.0)
region = mesh.GetCellData().GetArray("Region")
sides = {}
for c, t in enumerate(triangles_of(mesh)):
    x = sum(mesh.GetPoint(v)[0] for v in t) / 3
    sides.setdefault(x < 1, set()).add(region.GetValue(c))
check(sides == {True: {0.0}, False: {1.0}}, "(a) a region a block: %s" % sides)
border = [mesh.GetPoint(v)[1] for v in range(mesh.GetNumberOfPoints()) if mesh.GetPoint(v)[0] == 1.0]
check(len(border) == len(set(border)) >= 5, "(a) no doubled point on the border (%d points)" % len(border))


# ---------------------------------------------------------------- (b)
def mesh_blocks(blocks):
    producer = simple.TrivialProducer()
    producer.GetClientSideObject().SetOutput(blocks)
    bad = RuppertMesh(Input=producer)
    errors = []

    def on_error(obj, event, data=None):
        errors.append(str(data))
    on_error.CallDataType = "string0"
    bad.GetClientSideObject().AddObserver(vtkCommand.ErrorEvent, on_error)
    bad.UpdatePipeline()
    return simple.servermanager.Fetch(bad), errors


def one_leaf_error(leaf, needle, what):
    """A multiblock of the first square and `leaf`: one error containing
    needle, an empty output."""
    first_leaf = vtkPolyData()
    first_leaf.ShallowCopy(leaves[0])
    blocks = vtkMultiBlockDataSet()
    blocks.SetBlock(0, first_leaf)
    blocks.SetBlock(1, leaf)
    out, errors = mesh_blocks(blocks)
    check(len(errors) == 1 and needle in errors[0] and out.GetNumberOfCells() == 0,
          "(b) %s: one error, empty output: %s" % (what, errors))


image = vtkImageData()
image.SetDimensions(2, 2, 1)
one_leaf_error(image, "block 1 is a vtkImageData", "an image leaf")
corners = vtkPoints()
for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]:
    corners.InsertNextPoint(p)
tetra = vtkUnstructuredGrid()
tetra.SetPoints(corners)
tetra.InsertNextCell(VTK_TETRA, 4, [0, 1, 2, 3])
one_leaf_error(tetra, "block 1: cell 0 is a vtkTetra, a 3D cell", "a tetra in a leaf")


# ---------------------------------------------------------------- (c)
def tool_on_triangles(name, triangles):
    base = os.path.join(work, name)
    square = leaves[0]
    with open(base + ".node", "w") as stream:
        stream.write("%d 2 0 0\n" % square.GetNumberOfPoints())
        for i in range(square.GetNumberOfPoints()):
            stream.write("%d %r %r\n" % ((i + 1,) + square.GetPoint(i)[:2]))
    with open(base + ".ele", "w") as stream:
        stream.write("%d 3 0\n" % len(triangles))
        for i, t in enumerate(triangles):
            stream.write("%d %d %d %d\n" % (i + 1, t[0] + 1, t[1] + 1, t[2] + 1))
    output = base + "-mesh.vtu"
    result = subprocess.run([tool, base + ".ele", output, "-q", "30", "-a", "0.01", "--quiet"],
                            capture_output=True, text=True)
    check(result.returncode == 0, "(c) the tool on %s: exit %d %s" % (name, result.returncode, result.stderr.strip()))
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(output)
    reader.Update()
    return reader.GetOutput()


ccw = triangles_of(leaves[0])
cw = [(a, c, b) for a, b, c in ccw]
from_ccw = tool_on_triangles("square-ccw", ccw)
from_cw = tool_on_triangles("square-cw", cw)
check(from_cw.GetNumberOfCells() == from_ccw.GetNumberOfCells() > 0,
      "(c) clockwise .ele: %d triangles, as counter-clockwise (%d)" % (from_cw.GetNumberOfCells(), from_ccw.GetNumberOfCells()))
points, segments = block_borders([leaves[0]])
verify(from_cw, points, segments, "(c) tool on a clockwise .ele", min_angle=30.0, max_area=0.01, expected_area=1.0)
# The plugin on the same square with every triangle turned clockwise.
turned = vtkPolyData()
turned.DeepCopy(leaves[0])
for c in range(turned.GetNumberOfCells()):
    turned.ReverseCell(c)
producer = simple.TrivialProducer()
producer.GetClientSideObject().SetOutput(turned)
plugin_cw = RuppertMesh(Input=producer, MinimumAngle=30.0, MaximumArea=0.01)
from_plugin = simple.servermanager.Fetch(plugin_cw)
check(from_plugin.GetNumberOfCells() == from_ccw.GetNumberOfCells(),
      "(c) the plugin on clockwise triangles: %d triangles, as the tool on counter-clockwise ones" % from_plugin.GetNumberOfCells())
verify(from_plugin, points, segments, "(c) plugin on clockwise triangles", min_angle=30.0, max_area=0.01, expected_area=1.0)

print("%d check(s) failed" % len(check.failures))
sys.exit(1 if check.failures else 0)
