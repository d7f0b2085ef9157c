"""pvpython: the Ruppert Mesh filter on inputs the way ParaView users have them.

1. A Programmable Source polygon in the XZ plane (y = 1.5): a 4 x 4 square
   around an off-centre rectangular hole, and a separate 1 x 1 square, with a
   point array f = 2x + 3z + 1. Plane Auto and XZ mesh it in its own plane
   (every point keeps y = 1.5, normal -y); f is reproduced at every output
   point; Plane XY is an error with an empty output.
2. The same input tilted by ParaView's Transform filter: the same number of
   triangles and the same smallest angle, every point on the tilted plane, f
   still reproduced (now an affine function of the moved coordinates).
3. A Seeds input (a second Programmable Source, tilted by the same
   Transform): without arrays its points are holes; with Region and MaxArea
   arrays they are region seeds (or holes where Region is NaN), checked with
   the output's Region and Area arrays.
Areas and angles are recomputed in 3D from the triangles' corners.
"""

import builtins
import math

from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING

from paraview.simple import Delete, ProgrammableSource, Transform

import plugin_test_support as support

plugin, data = support.plugin_and_data_from_arguments()
support.load_plugin(plugin, globals())
failures = support.Failures()

LEVEL = 1.5  # the input's y
HOLE = (1.3, 1.1, 2.45, 2.9)  # x0, z0, x1, z1: no four points cocircular
HOLE_AREA = (HOLE[2] - HOLE[0]) * (HOLE[3] - HOLE[1])
RING_AREA = 16.0 - HOLE_AREA
SMALL_SQUARE_AREA = 1.0

# A Programmable Source runs its script in __main__ after importing
# numpy_interface.algorithms there, whose abs, all, min, max, sum, cross, dot
# ... then hide this script's names: hence builtins.* and the vec_* helpers.
polygons = ProgrammableSource(OutputDataSetType="vtkPolyData", Script="""
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray

x0, z0, x1, z1 = %r
loops_xz = [[(0, 0), (4, 0), (4, 4), (0, 4)],
            [(x0, z0), (x1, z0), (x1, z1), (x0, z1)],
            [(5, 0), (6, 0), (6, 1), (5, 1)]]
points = vtkPoints()
points.SetDataTypeToDouble()
f = vtkDoubleArray()
f.SetName("f")
loops = vtkCellArray()
for loop in loops_xz:
    ids = []
    for x, z in loop:
        ids.append(points.InsertNextPoint(x, %r, z))
        f.InsertNextValue(2.0 * x + 3.0 * z + 1.0)
    loops.InsertNextCell(len(ids), ids)
output = self.GetPolyDataOutput()
output.SetPoints(points)
output.SetPolys(loops)
output.GetPointData().AddArray(f)
""" % (HOLE, LEVEL))


def seed_source(points_xz, region=None, max_area=None):
    """Seed points in the plane y = LEVEL, with optional Region / MaxArea."""
    return ProgrammableSource(OutputDataSetType="vtkPolyData", Script="""
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
points = vtkPoints()
for x, z in %r:
    points.InsertNextPoint(x, %r, z)
output = self.GetPolyDataOutput()
output.SetPoints(points)
for name, values in (("Region", %r), ("MaxArea", %r)):
    if values is not None:
        array = vtkDoubleArray()
        array.SetName(name)
        for value in values:
            array.InsertNextValue(float(value))
        output.GetPointData().AddArray(array)
""" % (points_xz, LEVEL, region, max_area))


def tilted(source):
    moved = Transform(Input=source)
    moved.Transform = "Transform"
    moved.Transform.Rotate = [30.0, 40.0, 10.0]
    moved.Transform.Translate = [1.0, -2.0, 3.0]
    return moved


def vec_sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def vec_cross(u, v):
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def vec_dot(u, v):
    return math.fsum(u[i] * v[i] for i in range(3))


def triangles_3d(mesh):
    """(area, smallest angle in degrees, normal) of every triangle, in 3D."""
    result = []
    for c in range(mesh.GetNumberOfCells()):
        p = [mesh.GetPoint(mesh.GetCell(c).GetPointId(k)) for k in range(3)]
        normal = vec_cross(vec_sub(p[1], p[0]), vec_sub(p[2], p[0]))
        angles = []
        for k in range(3):
            u, v = vec_sub(p[(k + 1) % 3], p[k]), vec_sub(p[(k + 2) % 3], p[k])
            w = vec_cross(u, v)
            angles.append(math.degrees(math.atan2(math.sqrt(vec_dot(w, w)), vec_dot(u, v))))
        result.append((0.5 * math.sqrt(vec_dot(normal, normal)), builtins.min(angles), normal))
    return result


def field_vector(mesh, name):
    array = mesh.GetFieldData().GetArray(name)
    return None if array is None else list(array.GetTuple3(0))


errors = []


@calldata_type(VTK_STRING)
def collect_error(caller, event, message):
    errors.append(message)


def mesh_of(mesher, what, expected_errors=0):
    del errors[:]
    mesh = support.fetch(mesher)
    failures.check(len(errors) == expected_errors,
                   "%s: %d error(s) expected, got %s" % (what, expected_errors, errors))
    return mesh


def check_mesh(mesh, what, area, bound):
    """The mesh covers `area`, meets the angle bound in 3D, and its MinAngle
    and Area arrays agree with the 3D geometry. Returns the triangles."""
    if not failures.check(mesh is not None and mesh.GetNumberOfCells() > 0,
                          "%s: the mesh has triangles" % what):
        return []
    geometry = triangles_3d(mesh)
    total = math.fsum(a for a, _, _ in geometry)
    failures.check(builtins.abs(total - area) <= 1e-9 * area,
                   "%s: 3D area %.15g, expected %.15g" % (what, total, area))
    smallest = builtins.min(angle for _, angle, _ in geometry)
    failures.check(smallest >= bound - 1e-9,
                   "%s: smallest 3D angle %.12g >= %g" % (what, smallest, bound))
    min_angle, area_array = (mesh.GetCellData().GetArray(n) for n in ("MinAngle", "Area"))
    mismatches = builtins.sum(1 for c, (a, angle, _) in enumerate(geometry)
                     if builtins.abs(min_angle.GetValue(c) - angle) > 1e-7 or
                     builtins.abs(area_array.GetValue(c) - a) > 1e-9 * builtins.max(1.0, a))
    failures.check(mismatches == 0,
                   "%s: MinAngle and Area are the 3D triangles' (%d differ)" % (what, mismatches))
    normal = field_vector(mesh, "PlaneNormal")
    against = builtins.sum(1 for _, _, n in geometry if vec_dot(n, normal) <= 0.0)
    failures.check(against == 0, "%s: triangles counter-clockwise about PlaneNormal %s "
                   "(%d are not)" % (what, normal, against))
    return geometry


def check_field_carried(mesh, source_data, what):
    """f is an affine function of the input's coordinates; it must come out
    as the same function of the output's coordinates at every point. The
    function is fitted to the input points (exactly, they are coplanar)."""
    import numpy
    xyz = numpy.array([source_data.GetPoint(i) for i in range(source_data.GetNumberOfPoints())])
    f_in = source_data.GetPointData().GetArray("f")
    values = numpy.array([f_in.GetValue(i) for i in range(f_in.GetNumberOfTuples())])
    design = numpy.hstack([xyz, numpy.ones((len(xyz), 1))])
    coefficients = numpy.linalg.lstsq(design, values, rcond=None)[0]
    f_out = mesh.GetPointData().GetArray("f")
    if not failures.check(f_out is not None and
                          f_out.GetNumberOfTuples() == mesh.GetNumberOfPoints(),
                          "%s: the point array f is carried to every output point" % what):
        return
    def fitted(p):
        return float(numpy.dot(coefficients[:3], p) + coefficients[3])

    worst = builtins.max(builtins.abs(f_out.GetValue(v) - fitted(mesh.GetPoint(v)))
                         for v in range(mesh.GetNumberOfPoints()))
    failures.check(worst <= 1e-9, "%s: f reproduced at every point (worst %.3g)" % (what, worst))
    input_ids = mesh.GetPointData().GetArray("InputPointId")
    exact = builtins.all(f_out.GetValue(v) == f_in.GetValue(input_ids.GetValue(v)) and
                         mesh.GetPoint(v) == source_data.GetPoint(input_ids.GetValue(v))
                         for v in range(mesh.GetNumberOfPoints()) if input_ids.GetValue(v) >= 0)
    failures.check(exact, "%s: input vertices keep their coordinates and f exactly" % what)


BOUND = 25.0
mesher = RuppertMesh(Input=polygons, MinimumAngle=BOUND)
mesher.GetClientSideObject().AddObserver("ErrorEvent", collect_error)
all_area = RING_AREA + SMALL_SQUARE_AREA

# --- 1. The XZ plane ---------------------------------------------------------
polygon_data = support.fetch(polygons)
flat = {}
for plane in ("Auto", "XZ"):
    mesher.Plane = plane
    mesh = mesh_of(mesher, "XZ input, Plane %s" % plane)
    what = "XZ input, Plane %s" % plane
    if check_mesh(mesh, what, all_area, BOUND):
        failures.check(builtins.all(mesh.GetPoint(v)[1] == LEVEL
                                    for v in range(mesh.GetNumberOfPoints())),
                       "%s: every point has y = %g exactly" % (what, LEVEL))
        failures.check(field_vector(mesh, "PlaneNormal") == [0.0, -1.0, 0.0],
                       "%s: PlaneNormal is -y (got %s)" % (what, field_vector(mesh, "PlaneNormal")))
        check_field_carried(mesh, polygon_data, what)
        flat[plane] = (mesh.GetNumberOfCells(), support.field_value(mesh, "MinAngleReached"))
failures.check(len(flat) == 2 and flat["Auto"] == flat["XZ"],
               "Plane Auto and XZ give the same mesh of the XZ input (%s)" % flat)

mesher.Plane = "XY"
mesh = mesh_of(mesher, "XZ input, Plane XY", expected_errors=1)
failures.check(mesh.GetNumberOfCells() == 0 and mesh.GetNumberOfPoints() == 0,
               "Plane XY on the XZ input: empty output")
failures.check(errors and "not planar" in errors[0] and "from the plane z = " in errors[0],
               "Plane XY on the XZ input: the error says how far from z = const (%s)" % errors)
mesher.Plane = "Auto"

# --- 2. Tilted by the Transform filter ---------------------------------------
moved = tilted(polygons)
moved_data = support.fetch(moved)
mesher.Input = moved
mesh = mesh_of(mesher, "tilted input")
what = "tilted input"
if check_mesh(mesh, what, all_area, BOUND):
    smallest = support.field_value(mesh, "MinAngleReached")
    failures.check("XZ" in flat and mesh.GetNumberOfCells() == flat["XZ"][0] and
                   builtins.abs(smallest - flat["XZ"][1]) <= 1e-9,
                   "%s: %d triangles, min angle %.12g, as in the XZ plane (%s)" %
                   (what, mesh.GetNumberOfCells(), smallest, flat.get("XZ")))
    normal, origin = field_vector(mesh, "PlaneNormal"), moved_data.GetPoint(0)
    off_plane = builtins.max(builtins.abs(vec_dot(vec_sub(mesh.GetPoint(v), origin), normal))
                    for v in range(mesh.GetNumberOfPoints()))
    failures.check(off_plane <= 1e-12 * 8.0,
                   "%s: every output point on the plane (farthest %.3g)" % (what, off_plane))
    check_field_carried(mesh, moved_data, what)

# --- 3. Seeds, tilted with the input -----------------------------------------
ring_point, hole_point, small_square_point = (0.5, 0.5), (2.0, 2.0), (5.5, 0.5)

holes = seed_source([small_square_point])
moved_holes = tilted(holes)
mesher.Seeds = moved_holes
mesh = mesh_of(mesher, "seeds without arrays")
if check_mesh(mesh, "seeds without arrays", RING_AREA, BOUND):
    failures.check(support.field_value(mesh, "HolesFromSeeds") == 1,
                   "seeds without arrays: the small square is a hole")

regions = seed_source([hole_point, small_square_point, ring_point],
                      region=[5.0, float("nan"), 2.0], max_area=[0.02, 0.0, 0.0])
moved_regions = tilted(regions)
mesher.Seeds = moved_regions
mesh = mesh_of(mesher, "region seeds")
geometry = check_mesh(mesh, "region seeds", 16.0, BOUND)
if geometry:
    region = mesh.GetCellData().GetArray("Region")
    by_region = {}
    for c, (a, _, _) in enumerate(geometry):
        by_region.setdefault(region.GetValue(c), []).append(a)
    failures.check(sorted(by_region) == [2.0, 5.0],
                   "region seeds: the regions are 2 (ring) and 5 (the hole rectangle), "
                   "the small square is a hole (got %s)" % sorted(by_region))
    if 5.0 in by_region and 2.0 in by_region:
        failures.check(builtins.abs(math.fsum(by_region[5.0]) - HOLE_AREA) <= 1e-9 and
                       builtins.abs(math.fsum(by_region[2.0]) - RING_AREA) <= 1e-9,
                       "region seeds: region 5 covers the rectangle, region 2 the ring")
        failures.check(builtins.max(by_region[5.0]) <= 0.02 * (1 + 1e-9),
                       "region seeds: MaxArea 0.02 holds in region 5 (largest %.6g)" %
                       builtins.max(by_region[5.0]))
        failures.check(builtins.max(by_region[2.0]) > 0.02,
                       "region seeds: the ring has no such bound (largest %.6g)" %
                       builtins.max(by_region[2.0]))

mesher.Seeds = None
mesh = mesh_of(mesher, "seeds removed")
check_mesh(mesh, "seeds removed", all_area, BOUND)

Delete(mesher)
for proxy in (moved_regions, regions, moved_holes, holes, moved, polygons):
    Delete(proxy)
failures.exit()
