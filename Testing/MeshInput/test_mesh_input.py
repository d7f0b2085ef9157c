"""Mesh input (issue 21): a triangulation refined as Triangle's -r does.

Run by pvpython:
    pvpython test_mesh_input.py PLUGIN DATA_DIR VERIFY_MESH TOOL VENV_PYTHON WORK_DIR SITE_PACKAGES

  (a) 200 random points (vtkPointSource, fixed seed, flattened) -> vtkDelaunay2D
      -> the filter at 30 degrees: the verifier (angle bound away from input
      angles, every input vertex a mesh vertex, the hull's area), every input
      point kept (InputPointId), triangle count at most 1.1x Triangle's -rq30
      on the same triangulation (PyPI triangle in VENV_PYTHON; the ratio printed);
  (b) the filter's output fed again with a quarter of the area bound, through
      the C++ filter and through the plugin (paraview.simple): count, bounds,
      area bound, verifier;
  (c) the tool on a .vtu and on a .node/.ele/.area triple;
  (d) bad input, one line each and an empty output: a curved surface, a
      folded (inverted) cell, overlapping cells, an area array of the wrong
      length, a 3D cell;
  plus the fields carried over (a linear point field is reproduced exactly,
  InputCellId), Remesh, AreaArrayName regions and quads/polygons.
Exits 1 when a check fails.
"""
import json
import math
import os
import subprocess
import sys

plugin, data_dir, verifier, tool, venv_python, work, site_packages = sys.argv[1:8]
sys.path.insert(0, site_packages)  # vtkruppertmesh, the C++ filter's Python wrapping
os.makedirs(work, exist_ok=True)

from paraview import simple  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mesh_input_support  # noqa: E402
from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray, vtkIdList, vtkMinimalStandardRandomSequence, vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import (  # noqa: E402
    VTK_QUAD, VTK_TETRA, VTK_TRIANGLE, vtkCellArray, vtkPolyData, vtkUnstructuredGrid)
from vtkmodules.vtkFiltersCore import vtkDelaunay2D  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkPointSource  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter  # noqa: E402

simple.LoadPlugin(plugin, ns=globals())
import vtkruppertmesh  # noqa: E402

check = mesh_input_support.Checks()
failures = check.failures


class Errors:
    """The filter's error events, counted, their text kept."""

    def __init__(self, algorithm):
        self.texts = []
        algorithm.AddObserver(vtkCommand.ErrorEvent, self._on)

    def _on(self, obj, event, data=None):
        self.texts.append(str(data))
    _on.CallDataType = "string0"


def mesh_with(input_data, **properties):
    f = vtkruppertmesh.vtkRuppertMeshFilter()
    errors = Errors(f)
    f.SetInputData(input_data)
    for key, value in properties.items():
        getattr(f, "Set" + key)(value)
    f.Update()
    out = vtkUnstructuredGrid()
    out.ShallowCopy(f.GetOutput())
    return out, errors.texts


triangles_of = mesh_input_support.triangles_of


def area2(p, q, r):
    return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])


def boundary_edges(triangles):
    count = {}
    for t in triangles:
        for k in range(len(t)):
            e = tuple(sorted((t[k], t[(k + 1) % len(t)])))
            count[e] = count.get(e, 0) + 1
    return [e for e, n in count.items() if n == 1]


def verify(mesh, input_points, input_segments, what, min_angle=0.0, max_area=0.0, expected_area=None):
    mesh_input_support.verify(check, verifier, work, mesh, input_points, input_segments, what, min_angle, max_area,
                              expected_area)


def points_of(data):
    return [data.GetPoint(i) for i in range(data.GetNumberOfPoints())]


def cell_array(mesh, name):
    a = mesh.GetCellData().GetArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfTuples())] if a else None


def point_array(mesh, name):
    a = mesh.GetPointData().GetArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfTuples())] if a else None


# ---------------------------------------------------------------- (a)
random = vtkMinimalStandardRandomSequence()
random.SetSeed(8775070)
source = vtkPointSource()
source.SetRandomSequence(random)
source.SetNumberOfPoints(200)
source.SetRadius(1.0)
source.Update()
flat = vtkPoints()
flat.SetDataTypeToDouble()
for i in range(200):
    x, y, _ = source.GetOutput().GetPoint(i)
    flat.InsertNextPoint(x, y, 0.0)
cloud = vtkPolyData()
cloud.SetPoints(flat)
# A linear point field: carried over exactly (linear interpolation in the
# input triangles reproduces it everywhere).
field = vtkDoubleArray()
field.SetName("Linear")
for i in range(200):
    x, y, _ = flat.GetPoint(i)
    field.InsertNextValue(3.0 * x - 2.0 * y + 1.0)
cloud.GetPointData().AddArray(field)
delaunay = vtkDelaunay2D()
delaunay.SetInputData(cloud)
delaunay.Update()
dt = vtkPolyData()
dt.ShallowCopy(delaunay.GetOutput())
dt_tris = triangles_of(dt)
dt_points = points_of(dt)
hull = boundary_edges(dt_tris)
dt_area = sum(abs(area2(*(dt_points[i] for i in t))) / 2 for t in dt_tris)
print("Delaunay2D: %d points, %d triangles, area %.6f" % (len(dt_points), len(dt_tris), dt_area))

mesh, errors = mesh_with(dt, MinimumAngle=30.0)
check(not errors, "(a) no error: %s" % errors)
check(mesh.GetNumberOfCells() > len(dt_tris), "(a) refined: %d triangles" % mesh.GetNumberOfCells())
verify(mesh, dt_points, hull, "(a) Delaunay2D refined at 30", min_angle=30.0, expected_area=dt_area)
kept = set(point_array(mesh, "InputPointId")) - {-1}
check(kept == set(range(200)), "(a) every input vertex kept (%d of 200)" % len(kept))
check(min(cell_array(mesh, "MinAngle")) >= 30.0 - 1e-9, "(a) smallest angle %.3f >= 30" % min(cell_array(mesh, "MinAngle")))
linear = point_array(mesh, "Linear")
worst = max(abs(linear[v] - (3.0 * mesh.GetPoint(v)[0] - 2.0 * mesh.GetPoint(v)[1] + 1.0)) for v in range(mesh.GetNumberOfPoints()))
check(worst < 1e-12, "(a) the linear point field is carried over exactly (worst %.2e)" % worst)
ids = cell_array(mesh, "InputCellId")
centroid_ok = True
for c, t in enumerate(triangles_of(mesh)):
    cx = sum(mesh.GetPoint(v)[0] for v in t) / 3
    cy = sum(mesh.GetPoint(v)[1] for v in t) / 3
    a, b, d = (dt_points[i] for i in dt_tris[ids[c]])
    p = (cx, cy)
    s = [area2(a, b, p), area2(b, d, p), area2(d, a, p)]
    eps = -1e-12
    centroid_ok = centroid_ok and (all(x >= eps for x in s) or all(x <= -eps for x in s))
check(centroid_ok, "(a) InputCellId: every triangle's centroid lies in the input cell it names")

with open(os.path.join(work, "dt.json"), "w") as stream:
    json.dump({"vertices": [p[:2] for p in dt_points], "triangles": dt_tris}, stream)
triangle_script = (
    "import json, sys, triangle\n"
    "t = json.load(open(sys.argv[1]))\n"
    "r = triangle.triangulate({'vertices': t['vertices'], 'triangles': t['triangles']}, sys.argv[2])\n"
    "print(len(r['triangles']))\n")
result = subprocess.run([venv_python, "-c", triangle_script, os.path.join(work, "dt.json"), "rq30"],
                        capture_output=True, text=True)
if check(result.returncode == 0, "(a) Triangle -rq30 ran: %s" % result.stderr.strip()[-200:]):
    theirs = int(result.stdout.split()[-1])
    ratio = mesh.GetNumberOfCells() / theirs
    print("RATIO vs Triangle -rq30: ours %d, Triangle %d, ratio %.3f" % (mesh.GetNumberOfCells(), theirs, ratio))
    check(ratio <= 1.1, "(a) at most 1.1x Triangle's -rq30 count (%.3f)" % ratio)

# Constrain every edge: the old meaning, many more triangles.
constrained, errors = mesh_with(dt, MinimumAngle=30.0, MeshInput=3)
check(not errors and constrained.GetNumberOfCells() > 2 * mesh.GetNumberOfCells(),
      "(a) MeshInput Constrain every edge keeps every edge: %d triangles" % constrained.GetNumberOfCells())
# Remesh: only the hull's vertices are kept.
remeshed, errors = mesh_with(dt, MinimumAngle=30.0, MeshInput=2)
hull_points = {i for e in hull for i in e}
kept = set(point_array(remeshed, "InputPointId")) - {-1}
check(not errors and kept == hull_points, "(a) Remesh keeps the %d boundary vertices only (%d kept)" % (len(hull_points), len(kept)))
verify(remeshed, [dt_points[i] for i in sorted(hull_points)],
       [(sorted(hull_points).index(a), sorted(hull_points).index(b)) for a, b in hull],
       "(a) Remesh at 30", min_angle=30.0, expected_area=dt_area)

# ---------------------------------------------------------------- (b)
largest = max(cell_array(mesh, "Area"))
bound = largest / 4.0
again, errors = mesh_with(mesh, MinimumAngle=30.0, MaximumArea=bound)
check(not errors, "(b) C++ filter on its own output: no error %s" % errors)
check(again.GetNumberOfCells() > mesh.GetNumberOfCells(), "(b) C++: %d -> %d triangles" % (mesh.GetNumberOfCells(), again.GetNumberOfCells()))
check(max(cell_array(again, "Area")) <= bound * (1 + 1e-12), "(b) C++: every triangle within a quarter of the area bound")
check(all(abs(a - b) < 1e-12 for a, b in zip(again.GetBounds(), mesh.GetBounds())), "(b) C++: same bounds")
mesh_points = points_of(mesh)
verify(again, mesh_points, boundary_edges(triangles_of(mesh)), "(b) C++ refined again", min_angle=30.0,
       max_area=bound, expected_area=dt_area)
kept = set(point_array(again, "InputPointId")) - {-1}
check(kept == set(range(mesh.GetNumberOfPoints())), "(b) C++: every vertex of the first mesh kept")

# Through the plugin, as pvpython users do.
producer = simple.TrivialProducer()
producer.GetClientSideObject().SetOutput(dt)
first = RuppertMesh(Input=producer)
first.MinimumAngle = 30.0
first.UpdatePipeline()
second = RuppertMesh(Input=first)
second.MinimumAngle = 30.0
second.MaximumArea = bound
second.UpdatePipeline()
m1 = simple.servermanager.Fetch(first)
m2 = simple.servermanager.Fetch(second)
check(m1.GetNumberOfCells() == mesh.GetNumberOfCells(), "(b) plugin: the first mesh is the C++ filter's (%d)" % m1.GetNumberOfCells())
check(m2.GetNumberOfCells() == again.GetNumberOfCells(), "(b) plugin: refined again, %d triangles as in C++" % m2.GetNumberOfCells())
check(max(cell_array(m2, "Area")) <= bound * (1 + 1e-12) and all(abs(a - b) < 1e-12 for a, b in zip(m2.GetBounds(), m1.GetBounds())),
      "(b) plugin: area bound met, same bounds")
check(first.ListProperties().count("MeshInput") == 1 and "RegionArrayName" in first.ListProperties()
      and "AreaArrayName" in first.ListProperties(), "(b) plugin: MeshInput, RegionArrayName, AreaArrayName properties")

# ---------------------------------------------------------------- (c)
def run_tool(*args):
    r = subprocess.run([tool] + list(args), capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr.strip()


def read_vtu(path):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


vtu = os.path.join(work, "first-mesh.vtu")
writer = vtkXMLUnstructuredGridWriter()
# Inline base64: Debian 12's expat makes VTK 9.2's XML reader refuse raw
# appended data (see Tools/ruppert-mesh.cxx).
writer.SetDataModeToBinary()
writer.SetInputData(mesh)
writer.SetFileName(vtu)
writer.Write()
out_vtu = os.path.join(work, "tool-vtu.vtu")
code, _, err = run_tool(vtu, out_vtu, "-q", "30", "-a", repr(bound), "--quiet")
if check(code == 0, "(c) ruppert-mesh on a .vtu: exit %d %s" % (code, err)):
    tool_mesh = read_vtu(out_vtu)
    check(tool_mesh.GetNumberOfCells() == again.GetNumberOfCells(), "(c) the tool's .vtu mesh is the filter's (%d)" % tool_mesh.GetNumberOfCells())
    verify(tool_mesh, mesh_points, boundary_edges(triangles_of(mesh)), "(c) tool on .vtu", min_angle=30.0,
           max_area=bound, expected_area=dt_area)

base = os.path.join(work, "dt.1")
with open(base + ".node", "w") as stream:
    stream.write("%d 2 0 0\n" % len(dt_points))
    for i, p in enumerate(dt_points):
        stream.write("%d %r %r\n" % (i + 1, p[0], p[1]))
with open(base + ".ele", "w") as stream:
    stream.write("%d 3 0\n" % len(dt_tris))
    for i, t in enumerate(dt_tris):
        stream.write("%d %d %d %d\n" % (i + 1, t[0] + 1, t[1] + 1, t[2] + 1))
# Per-triangle bounds: small on the left half (x < 0), none (-1) elsewhere.
small = dt_area / 400.0
areas = []
for t in dt_tris:
    cx = sum(dt_points[i][0] for i in t) / 3
    areas.append(small if cx < 0 else -1.0)
with open(base + ".area", "w") as stream:
    stream.write("%d\n" % len(dt_tris))
    for i, a in enumerate(areas):
        stream.write("%d %r\n" % (i + 1, a))
out_ele = os.path.join(work, "tool-ele.vtu")
code, _, err = run_tool(base + ".ele", out_ele, "-q", "30", "--quiet")
if check(code == 0, "(c) ruppert-mesh on .node/.ele/.area: exit %d %s" % (code, err)):
    ele_mesh = read_vtu(out_ele)
    ids = cell_array(ele_mesh, "InputCellId")
    tri_areas = cell_array(ele_mesh, "Area")
    bounded = [tri_areas[c] for c in range(len(ids)) if areas[ids[c]] > 0]
    free = [tri_areas[c] for c in range(len(ids)) if areas[ids[c]] <= 0]
    check(bounded and max(bounded) <= small * (1 + 1e-12), "(c) .area: every triangle in a bounded cell within its bound (%d triangles, largest %.3g <= %.3g)" % (len(bounded), max(bounded) if bounded else 0, small))
    check(free and max(free) > small, "(c) .area: triangles in unbounded cells are larger (largest %.3g)" % (max(free) if free else 0))
    kept = set(point_array(ele_mesh, "InputPointId")) - {-1}
    check(kept == set(range(len(dt_points))), "(c) .ele: every node kept")
    # Only the boundary is a constraint: the .area bounds are an area field
    # (the bound of the cell holding a triangle's centroid, as in Triangle).
    cells_of_edge = {}
    for c, t in enumerate(dt_tris):
        for k in range(3):
            cells_of_edge.setdefault(tuple(sorted((t[k], t[(k + 1) % 3]))), []).append(c)
    ele_segments = [e for e, cs in cells_of_edge.items() if len(cs) == 1]
    verify(ele_mesh, dt_points, ele_segments, "(c) tool on .node/.ele/.area", min_angle=30.0, expected_area=dt_area)
    # Triangle -rq30a (with the .area bounds) on the same triple, for the record.
    with open(os.path.join(work, "dt_area.json"), "w") as stream:
        json.dump({"vertices": [p[:2] for p in dt_points], "triangles": dt_tris, "area": areas}, stream)
    area_script = (
        "import json, sys, triangle, numpy\n"
        "t = json.load(open(sys.argv[1]))\n"
        "r = triangle.triangulate({'vertices': t['vertices'], 'triangles': t['triangles'],"
        " 'triangle_max_area': numpy.array(t['area'])}, 'rq30a')\n"
        "print(len(r['triangles']))\n")
    result = subprocess.run([venv_python, "-c", area_script, os.path.join(work, "dt_area.json")], capture_output=True, text=True)
    if result.returncode == 0:
        print("RATIO with .area vs Triangle -rq30a: ours %d, Triangle %s, ratio %.3f" % (
            ele_mesh.GetNumberOfCells(), result.stdout.split()[-1], ele_mesh.GetNumberOfCells() / int(result.stdout.split()[-1])))
code, _, err = run_tool(base + ".ele", os.path.join(work, "x.vtu"), "--mesh-input", "bogus")
check(code == 2 and "--mesh-input" in err and "\n" not in err, "(c) --mesh-input bogus: usage error in one line: %s" % err)

# ---------------------------------------------------------------- (d)
def one_error(what, errors, mesh, needle):
    check(len(errors) == 1 and needle in errors[0] and mesh.GetNumberOfCells() == 0,
          "(d) %s: one error naming it, empty output: %s" % (what, [e.strip().splitlines()[-1] if e.strip() else e for e in errors]))


# A curved surface: the Delaunay triangles lifted onto a paraboloid.
curved = vtkPolyData()
curved.DeepCopy(dt)
for i in range(curved.GetNumberOfPoints()):
    x, y, _ = curved.GetPoint(i)
    curved.GetPoints().SetPoint(i, x, y, 0.3 * (x * x + y * y))
out, errors = mesh_with(curved, MinimumAngle=30.0)
one_error("a curved surface", errors, out, "not planar")


def grid_of(points, cells, cell_type=VTK_TRIANGLE):
    g = vtkUnstructuredGrid()
    p = vtkPoints()
    p.SetDataTypeToDouble()
    for q in points:
        p.InsertNextPoint(q[0], q[1], q[2] if len(q) > 2 else 0.0)
    g.SetPoints(p)
    for c in cells:
        ids = vtkIdList()
        for v in c:
            ids.InsertNextId(v)
        g.InsertNextCell(cell_type if len(c) == 3 or cell_type != VTK_TRIANGLE else VTK_QUAD, ids)
    return g


# A folded cell: the second triangle turned over onto the first.
folded = grid_of([(0, 0), (1, 0), (0, 1), (0.3, 0.3)], [(0, 1, 2), (1, 2, 3)])
out, errors = mesh_with(folded)
one_error("an inverted (folded) cell", errors, out, "inverted")
# Overlapping cells that share no edge.
overlap = grid_of([(0, 0), (1, 0), (0, 1), (0.2, 0.2), (1.2, 0.2), (0.2, 1.2)], [(0, 1, 2), (3, 4, 5)])
out, errors = mesh_with(overlap)
one_error("overlapping cells", errors, out, "overlap")
# An edge shared by three cells.
fan = grid_of([(0, 0), (1, 0), (0.5, 1), (0.5, -1), (0.6, 2)], [(0, 1, 2), (0, 1, 3), (0, 1, 4)])
out, errors = mesh_with(fan)
one_error("an edge of three cells", errors, out, "shared by 3 cells")
# An area array of the wrong length.
wrong = vtkUnstructuredGrid()
wrong.DeepCopy(grid_of([(0, 0), (1, 0), (1, 1), (0, 1)], [(0, 1, 2), (0, 2, 3)]))
bad_area = vtkDoubleArray()
bad_area.SetName("Bound")
bad_area.InsertNextValue(0.01)
wrong.GetCellData().AddArray(bad_area)
out, errors = mesh_with(wrong, AreaArrayName="Bound")
one_error("an area array of the wrong length", errors, out, "has 1 values; the input has 2 cells")
out, errors = mesh_with(wrong, AreaArrayName="Missing")
one_error("a missing area array", errors, out, "no cell array 'Missing'")
# A 3D cell.
tet = grid_of([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)], [])
ids = vtkIdList()
for v in range(4):
    ids.InsertNextId(v)
tet.InsertNextCell(VTK_TETRA, ids)
out, errors = mesh_with(tet)
one_error("a 3D cell", errors, out, "a 3D cell")
# For the MPI test: triangles beside a tetra.
tetra_file = grid_of([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)], [(1, 4, 2)])
tetra_file.InsertNextCell(VTK_TETRA, ids)
writer.SetInputData(tetra_file)
writer.SetFileName(os.path.join(work, "tetra.vtu"))
writer.Write()
# The tool says it in one line too.
bad_vtu = os.path.join(work, "folded.vtu")
writer.SetInputData(folded)
writer.SetFileName(bad_vtu)
writer.Write()
code, _, err = run_tool(bad_vtu, os.path.join(work, "y.vtu"))
check(code == 1 and "inverted" in err and "\n" not in err, "(d) the tool on a folded .vtu: one line, exit 1: %s" % err)

# ---------------------------------------------------------------- regions, quads, polygons
# A 4x4 grid of unit quads in two regions (Region cell array) and an area
# array on the right half: region borders are constraints, the area bounds an
# area field (the border between bounds is free).
pts = [(x, y) for y in range(5) for x in range(5)]
quads = [(y * 5 + x, y * 5 + x + 1, (y + 1) * 5 + x + 1, (y + 1) * 5 + x) for y in range(4) for x in range(4)]
grid = grid_of(pts, quads, VTK_QUAD)
region = vtkDoubleArray()
region.SetName("Region")
bounds = vtkDoubleArray()
bounds.SetName("Bound")
for q in quads:
    cx = sum(pts[v][0] for v in q) / 4
    cy = sum(pts[v][1] for v in q) / 4
    region.InsertNextValue(7.0 if cy < 2 else 9.0)
    bounds.InsertNextValue(0.05 if cx > 2 else 0.0)
grid.GetCellData().AddArray(region)
grid.GetCellData().AddArray(bounds)
out, errors = mesh_with(grid, MinimumAngle=30.0, AreaArrayName="Bound")
check(not errors, "quads: no error %s" % errors)
regions = cell_array(out, "Region")
check(set(regions) == {7.0, 9.0}, "quads: the Region values are the output's regions (%s)" % sorted(set(regions)))
ok_regions = all((regions[c] == 7.0) == (sum(out.GetPoint(v)[1] for v in t) / 3 < 2) for c, t in enumerate(triangles_of(out)))
check(ok_regions, "quads: the border between the regions is kept (every triangle on its side)")
right = [cell_array(out, "Area")[c] for c, t in enumerate(triangles_of(out)) if sum(out.GetPoint(v)[0] for v in t) / 3 > 2]
check(right and max(right) <= 0.05 * (1 + 1e-12), "quads: AreaArrayName bounds the right half (largest %.4f)" % max(right))
border = [(10 + x, 11 + x) for x in range(4)] + boundary_edges(quads)
verify(out, pts, border, "quads in regions with area bounds", min_angle=30.0, expected_area=16.0)
# A non-convex polygon (an L) as one cell: meshed as its union.
ell = grid_of([(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)], [])
ids = vtkIdList()
for v in range(6):
    ids.InsertNextId(v)
from vtkmodules.vtkCommonDataModel import VTK_POLYGON  # noqa: E402
ell.InsertNextCell(VTK_POLYGON, ids)
out, errors = mesh_with(ell, MinimumAngle=30.0)
check(not errors and out.GetNumberOfCells() > 0, "L polygon: meshed (%d triangles) %s" % (out.GetNumberOfCells(), errors))
verify(out, points_of(ell), [(i, (i + 1) % 6) for i in range(6)], "L polygon cell", min_angle=30.0, expected_area=3.0)
check(set(cell_array(out, "InputCellId")) == {0}, "L polygon: InputCellId 0 everywhere")

# A grid with a hole (the walk across the triangles leaves them there and
# the locator answers): a linear field carried exactly, every centroid in the
# input cell InputCellId names.
holed_quads = [q for q in quads if not (1 <= q[0] % 5 <= 2 and 1 <= q[0] // 5 <= 2)]
holed = grid_of(pts, holed_quads, VTK_QUAD)
linear = vtkDoubleArray()
linear.SetName("Linear")
for x, y in pts:
    linear.InsertNextValue(0.5 * x + 2.0 * y - 3.0)
holed.GetPointData().AddArray(linear)
out, errors = mesh_with(holed, MinimumAngle=30.0, MaximumArea=0.02)
check(not errors and out.GetNumberOfCells() > 0, "holed grid: meshed (%d triangles)" % out.GetNumberOfCells())
values = point_array(out, "Linear")
worst = max(abs(values[v] - (0.5 * out.GetPoint(v)[0] + 2.0 * out.GetPoint(v)[1] - 3.0)) for v in range(out.GetNumberOfPoints()))
check(worst < 1e-12, "holed grid: the linear field carried exactly (worst %.2e)" % worst)
ids = cell_array(out, "InputCellId")
inside = True
for c, t in enumerate(triangles_of(out)):
    cx = sum(out.GetPoint(v)[0] for v in t) / 3
    cy = sum(out.GetPoint(v)[1] for v in t) / 3
    q = quads[ids[c]] if False else holed_quads[ids[c]]
    xs = [pts[v][0] for v in q]
    ys = [pts[v][1] for v in q]
    inside = inside and min(xs) - 1e-12 <= cx <= max(xs) + 1e-12 and min(ys) - 1e-12 <= cy <= max(ys) + 1e-12
check(inside, "holed grid: every centroid in the input cell InputCellId names")
verify(out, pts, boundary_edges(holed_quads), "holed grid", min_angle=30.0, max_area=0.02, expected_area=12.0)

print("%d check(s) failed" % len(failures))
sys.exit(1 if failures else 0)
