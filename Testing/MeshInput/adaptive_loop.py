"""The adaptive loop (issue 21): solve, estimate, mark, refine, four rounds.

Run by pvpython (ctest MeshInput.AdaptiveLoop):
    pvpython adaptive_loop.py PLUGIN VERIFY_MESH WORK_DIR [--png OUT.png]

Round 0 is the unit square (a PSLG: four points, four lines) through the
plugin's Ruppert Mesh at 30 degrees with a maximum area of 0.01. Each round
then:
  solve     u(x, y) = tanh((x + 0.3 y - 0.6) / 0.02) at the mesh's points (the
            point array "u"), a front 0.02 wide along x + 0.3 y = 0.6;
  estimate  per triangle, |u(centroid) - (u(a) + u(b) + u(c)) / 3|: the error
            of the linear interpolant of the point values at the centroid. It
            is what a P1 field on this mesh gets wrong, it is zero for linear
            fields (so flat regions are never marked) and it costs one
            evaluation per cell. (A solver that only has its nodal values would
            use the jump of the gradient across edges instead; here the "solve"
            is the exact field, so the interpolation error is the honest one.)
  mark      the triangles whose indicator is above THRESHOLD get the cell array
            "Bound" = a quarter of their area; the others 0 (no bound);
  refine    Ruppert Mesh on that mesh: MeshInput Refine, MinimumAngle 30,
            AreaArrayName "Bound".
Checked on every mesh (each can fail): verify-mesh (its input: the previous
mesh's points and, as segments, its boundary; min-angle 30 away from input
angles; expected area 1), the area sums to 1 (1e-12 relative), the smallest
MinAngle is >= 30 (the square's corners are 90), each triangle meets the bound
of its InputCellId cell (the cell holding its centroid: the bounds are the
engine's area field, the borders between them free to flip), some triangles are marked and none far from the front; per round:
more triangles than the round before, the largest indicator below the round
before's; over the rounds: the triangles near the front
(centroid |x + 0.3 y - 0.6| <= 0.2) at least double from round 0 to round 4,
while those far from it (> 0.2) stay within 1.5x of round 0.
With --png, the last round's mesh coloured by u is drawn into OUT.png (needs
an X server: run it under Testing/xvfb-run-free.sh; see docs/filter.md).
Exits 1 when a check fails.
"""
import math
import os
import subprocess
import sys
import time

args = sys.argv[1:]
png = None
if "--png" in args:
    k = args.index("--png")
    png = args[k + 1]
    del args[k:k + 2]
plugin, verifier, work = args[:3]
os.makedirs(work, exist_ok=True)

from paraview import simple  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mesh_input_support  # noqa: E402
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData, vtkUnstructuredGrid  # noqa: E402

simple.LoadPlugin(plugin, remote=False, ns=globals())

WIDTH = 0.02
THRESHOLD = 0.02
ROUNDS = 4
NEAR = 0.2

check = mesh_input_support.Checks()
failures = check.failures


def front(x, y):
    return x + 0.3 * y - 0.6


def u_at(x, y):
    return math.tanh(front(x, y) / WIDTH)


triangles_of = mesh_input_support.triangles_of


def cell_values(mesh, name):
    a = mesh.GetCellData().GetArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfTuples())]


def through_filter(data, **properties):
    """data through the plugin's Ruppert Mesh in pvpython; the output fetched."""
    producer = simple.TrivialProducer()
    producer.GetClientSideObject().SetOutput(data)
    mesh = RuppertMesh(Input=producer, **properties)  # noqa: F821 (LoadPlugin's ns)
    mesh.UpdatePipeline()
    out = vtkUnstructuredGrid()
    out.DeepCopy(simple.servermanager.Fetch(mesh))
    simple.Delete(mesh)
    simple.Delete(producer)
    return out


def verify(mesh, input_points, input_segments, what):
    """verify-mesh on a round's mesh: 30 degrees, area 1, the previous mesh's
    points kept and its constraints present."""
    mesh_input_support.verify(check, verifier, work, mesh, input_points, input_segments, "adaptive-" + what,
                              min_angle=30.0, expected_area=1.0)


def constraints(mesh, bounds):
    """The segments Refine keeps of mesh: its boundary edges (the cell
    bounds are an area field, not constraints: `bounds` is not needed)."""
    cells_of_edge = {}
    for c, t in enumerate(triangles_of(mesh)):
        for k in range(3):
            cells_of_edge.setdefault(tuple(sorted((t[k], t[(k + 1) % 3]))), []).append(c)
    return [e for e, cs in cells_of_edge.items() if len(cs) == 1]


def solve_and_estimate(mesh):
    """Adds the point array u; returns the per-cell indicator and near/far counts."""
    u = vtkDoubleArray()
    u.SetName("u")
    for i in range(mesh.GetNumberOfPoints()):
        x, y, _ = mesh.GetPoint(i)
        u.InsertNextValue(u_at(x, y))
    mesh.GetPointData().AddArray(u)
    indicator, near, far = [], 0, 0
    for t in triangles_of(mesh):
        p = [mesh.GetPoint(v) for v in t]
        cx = sum(q[0] for q in p) / 3
        cy = sum(q[1] for q in p) / 3
        indicator.append(abs(u_at(cx, cy) - sum(u.GetValue(v) for v in t) / 3))
        if abs(front(cx, cy)) <= NEAR:
            near += 1
        else:
            far += 1
    return indicator, near, far


def check_mesh(mesh, what):
    areas = cell_values(mesh, "Area")
    total = sum(areas)
    check(abs(total - 1.0) <= 1e-12, "%s: area %.15f equals 1 (1e-12 relative)" % (what, total))
    smallest = min(cell_values(mesh, "MinAngle"))
    check(smallest >= 30.0 - 1e-9, "%s: smallest angle %.3f >= 30" % (what, smallest))


# ---------------------------------------------------------------- round 0
started = time.time()
square = vtkPolyData()
points = vtkPoints()
points.SetDataTypeToDouble()
corners = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
for x, y in corners:
    points.InsertNextPoint(x, y, 0.0)
square.SetPoints(points)
lines = vtkCellArray()
for k in range(4):
    lines.InsertNextCell(2)
    lines.InsertCellPoint(k)
    lines.InsertCellPoint((k + 1) % 4)
square.SetLines(lines)
mesh = through_filter(square, MinimumAngle=30.0, MaximumArea=0.01)
check(mesh.GetNumberOfCells() > 0, "round 0: the square meshed (%d triangles)" % mesh.GetNumberOfCells())
check(max(cell_values(mesh, "Area")) <= 0.01 * (1 + 1e-12), "round 0: every triangle within the area bound 0.01")
check_mesh(mesh, "round 0")
verify(mesh, corners, [(k, (k + 1) % 4) for k in range(4)], "round 0")

indicator, near, far = solve_and_estimate(mesh)
history = [(mesh.GetNumberOfCells(), near, far, max(indicator), 0)]
print("round 0: %d triangles, near %d, far %d, largest indicator %.4g" % (mesh.GetNumberOfCells(), near, far, max(indicator)))

# ---------------------------------------------------------------- rounds 1..4
for r in range(1, ROUNDS + 1):
    areas = cell_values(mesh, "Area")
    mesh_triangles = triangles_of(mesh)
    bound = vtkDoubleArray()
    bound.SetName("Bound")
    marked = 0
    marked_far = 0
    for c, e in enumerate(indicator):
        if e > THRESHOLD:
            bound.InsertNextValue(areas[c] / 4.0)
            marked += 1
            p = [mesh.GetPoint(v) for v in mesh_triangles[c]]
            marked_far += abs(front(sum(q[0] for q in p) / 3, sum(q[1] for q in p) / 3)) > NEAR
        else:
            bound.InsertNextValue(0.0)
    check(marked > 0 and marked_far == 0, "round %d: %d triangles marked, none far from the front (%d)" % (
        r, marked, marked_far))
    mesh.GetCellData().AddArray(bound)
    bounds = [bound.GetValue(c) for c in range(bound.GetNumberOfTuples())]
    previous = mesh
    mesh = through_filter(previous, MeshInput="Refine", MinimumAngle=30.0, AreaArrayName="Bound")
    what = "round %d" % r
    check(mesh.GetNumberOfCells() > previous.GetNumberOfCells(), "%s: %d marked, %d -> %d triangles" % (
        what, marked, previous.GetNumberOfCells(), mesh.GetNumberOfCells()))
    check_mesh(mesh, what)
    source = cell_values(mesh, "InputCellId")
    out_areas = cell_values(mesh, "Area")
    met = all(bounds[int(source[c])] <= 0 or out_areas[c] <= bounds[int(source[c])] * (1 + 1e-12)
              for c in range(mesh.GetNumberOfCells()))
    check(met, "%s: every triangle within the bound of its InputCellId cell" % what)
    verify(mesh, [previous.GetPoint(i) for i in range(previous.GetNumberOfPoints())],
           constraints(previous, bounds), what)
    indicator, near, far = solve_and_estimate(mesh)
    history.append((mesh.GetNumberOfCells(), near, far, max(indicator), marked))
    print("%s: %d triangles, near %d, far %d, largest indicator %.4g" % (what, mesh.GetNumberOfCells(), near, far, max(indicator)))
    check(history[r][3] < history[r - 1][3], "%s: the largest indicator decreases (%.4g -> %.4g)" % (
        what, history[r - 1][3], history[r][3]))

n0, near0, far0 = history[0][:3]
nl, nearl, farl = history[-1][:3]
check(nearl >= 2 * near0, "near the front: %d -> %d triangles, at least doubled" % (near0, nearl))
check(farl <= 1.5 * far0, "far from the front: %d -> %d triangles, within 1.5x" % (far0, farl))
print("ROUNDS round triangles near far max-indicator marked")
for r, (n, ne, fa, mx, mk) in enumerate(history):
    print("ROUND %d %d %d %d %.4g %d" % (r, n, ne, fa, mx, mk))
print("loop: %.1f s" % (time.time() - started))

if png:
    producer = simple.TrivialProducer()
    producer.GetClientSideObject().SetOutput(mesh)
    view = simple.GetActiveViewOrCreate("RenderView")
    view.ViewSize = [1000, 1000]
    view.OrientationAxesVisibility = 0
    display = simple.Show(producer, view)
    display.SetRepresentationType("Surface With Edges")
    display.EdgeColor = [0.1, 0.1, 0.1]
    simple.ColorBy(display, ("POINTS", "u"))
    lut = simple.GetColorTransferFunction("u")
    lut.ApplyPreset("Cool to Warm", True)
    lut.RescaleTransferFunction(-1.0, 1.0)
    display.SetScalarBarVisibility(view, True)
    view.InteractionMode = "2D"
    simple.ResetCamera(view)
    simple.SaveScreenshot(png, view, ImageResolution=[1000, 1000])
    check(os.path.getsize(png) > 0, "picture written to %s" % png)
    # pvpython aborts with an X error when it exits with a render view alive
    # (as Testing/Rendering/RenderRuppertMesh.py says): delete it first.
    simple.Delete(display)
    simple.Delete(view)
    simple.Delete(producer)

print("%d check(s) failed" % len(failures))
sys.exit(1 if failures else 0)
