"""ruppertmesh.vtk: vtkPolyData in, vtkUnstructuredGrid of triangles out, in
pure Python over `vtkmodules` (so PyPI's vtk 9.x and ParaView's pvpython both
serve; nothing of VTK is compiled into ruppertmesh).

    grid = ruppertmesh.vtk.mesh(polydata, min_angle=30, max_area=0.01)

The input is read as vtkRuppertMeshFilter reads it: lines and polylines are
segments, polygon edges (the closing one too) are segments, vertices are
isolated points, points in no cell are left out; a Triangle file's hole
points and region seeds (vtkTrianglePolyReader's field data) are used. Its
points must lie in one plane, as the filter's Plane Auto chooses it: an axis
plane when a coordinate is constant (meshed exactly as they are), otherwise
their best-fit plane, the Steiner points lifted back into it, within the
filter's PlanarityTolerance (MeshOptionTable.h). The options, their defaults
and ranges are those of the filter and the tool. The grid has the
filter's arrays (Filters/vtkRuppertOutputGrid.cxx): cell data MinAngle,
MaxAngle (degrees), Area, RadiusEdgeRatio, Region; point data VertexKind,
InputPointId (the first input point a vertex is, -1 for Steiner points;
VertexKind as ruppertmesh.VERTEX_KINDS names them) and the input's numeric
point arrays as float64 (interpolated as ruppertmesh._attributes explains); field data every statistic of
MeshStatisticTable.h under the filter's array name (InputVertices,
Triangles, MinAngleReached, Converged, ...) and SegmentEdges.
"""

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray, vtkIntArray, vtkPoints, vtkStringArray
from vtkmodules.vtkCommonDataModel import VTK_TRIANGLE, vtkCellArray, vtkUnstructuredGrid

from ._attributes import interpolate_vertex_attributes
from ._mesh import mesh as _mesh

from . import _engine

# The planarity tolerance, as a fraction of the points' bounding box
# diagonal: the filter's PlanarityTolerance default (MeshOptionTable.h).
PLANARITY_TOLERANCE = _engine.OPTIONS["planarity_tolerance"]["default"]


def _cells(cell_array):
    """A vtkCellArray as a list of numpy id arrays, one per cell."""
    if cell_array is None or cell_array.GetNumberOfCells() == 0:
        return []
    offsets = numpy_support.vtk_to_numpy(cell_array.GetOffsetsArray()).astype(np.int64)
    connectivity = numpy_support.vtk_to_numpy(cell_array.GetConnectivityArray()).astype(np.int64)
    return [connectivity[offsets[i]:offsets[i + 1]] for i in range(len(offsets) - 1)]


def planar_graph(polydata):
    """(points3d (n, 3), segments (k, 2), used (n,)) of a vtkPolyData, as the
    filter reads it: vertex cells are isolated points, lines and polylines
    segments, polygon edges (the closing one too) segments; points in no
    cell are left out. points3d are the used points, in input order; used
    their ids in the polydata."""
    if polydata.GetPoints() is None or polydata.GetNumberOfPoints() == 0:
        raise ValueError("the input polydata has no points")
    points = numpy_support.vtk_to_numpy(polydata.GetPoints().GetData()).astype(np.float64).reshape(-1, 3)
    pairs = []
    for line in _cells(polydata.GetLines()):
        pairs.extend(zip(line[:-1], line[1:]))
    for poly in _cells(polydata.GetPolys()):
        if len(poly) >= 2:
            pairs.extend(zip(poly, np.roll(poly, -1)))
    segments = np.array(pairs, dtype=np.int64).reshape(-1, 2)
    isolated = [vertex for cell in _cells(polydata.GetVerts()) for vertex in cell]
    used = np.unique(np.concatenate([segments.ravel(), np.array(isolated, dtype=np.int64)]))
    if len(used) == 0:
        raise ValueError("the input polydata has no vertices, lines or polygons")
    renumber = np.full(len(points), -1, dtype=np.int64)
    renumber[used] = np.arange(len(used))
    return points[used], renumber[segments], used


class _Frame:
    """The plane the points lie in, chosen as the filter's Plane Auto does:
    an axis plane when a coordinate is the same everywhere (z, then x, then
    y: (u, v) = (x, y), (y, z) or (x, z), exact), else the best fit (SVD).
    A point farther from it than PLANARITY_TOLERANCE times the bounding box
    diagonal is an error."""

    _AXES = ((2, (0, 1)), (0, (1, 2)), (1, (0, 2)))  # (the constant axis, the kept ones)

    def __init__(self, points, tolerance=PLANARITY_TOLERANCE):
        self.kept = None
        for axis, kept in self._AXES:
            if np.all(points[:, axis] == points[0, axis]):
                self.kept, self.axis, self.value = kept, axis, points[0, axis]
                return
        self.origin = points.mean(axis=0)
        _, _, axes = np.linalg.svd(points - self.origin, full_matrices=False)
        diagonal = np.linalg.norm(np.ptp(points, axis=0))
        distance = np.abs((points - self.origin) @ axes[2])
        if distance.max() > tolerance * diagonal:
            worst = int(np.argmax(distance))
            raise ValueError("the input points do not lie in one plane: point %d is %.3g from the best-fit plane, "
                             "more than %g of the bounding box diagonal" % (worst, distance[worst], tolerance))
        self.axes = axes[:2]

    def flatten(self, points):
        if self.kept is not None:
            return np.ascontiguousarray(points[:, list(self.kept)])
        return (points - self.origin) @ self.axes.T

    def lift(self, uv):
        if self.kept is not None:
            xyz = np.empty((len(uv), 3))
            xyz[:, list(self.kept)] = uv
            xyz[:, self.axis] = self.value
            return xyz
        return self.origin + uv @ self.axes


def _seeds_from_field_data(polydata):
    """The hole points and region seeds a vtkTrianglePolyReader leaves in
    its output's field data (HolePoints: x, y[, z]; RegionSeeds: x, y,
    attribute, maximum area), and whether the input came from a Triangle
    file (InputFormat 'triangle-...'), which makes the hole rule 'auto'
    mean seeds, as in the filter."""
    fields = polydata.GetFieldData()
    holes = regions = None
    if fields.GetArray("HolePoints") is not None:
        holes = numpy_support.vtk_to_numpy(fields.GetArray("HolePoints")).reshape(
            -1, fields.GetArray("HolePoints").GetNumberOfComponents())[:, :2]
    if fields.GetArray("RegionSeeds") is not None:
        regions = numpy_support.vtk_to_numpy(fields.GetArray("RegionSeeds")).reshape(-1, 4)
    format_names = fields.GetAbstractArray("InputFormat")
    from_triangle = (format_names is not None and format_names.GetNumberOfValues() > 0 and
                     str(format_names.GetValue(0)).startswith("triangle-"))
    return holes, regions, from_triangle


def _double_array(name, values):
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64), deep=1)
    array.SetName(name)
    return array


def mesh(polydata, planarity_tolerance=PLANARITY_TOLERANCE, **options):
    """Mesh a vtkPolyData (keywords: those of ruppertmesh.mesh, and the
    filter's planarity_tolerance); a vtkUnstructuredGrid of triangles with
    the filter's arrays. The hole points and region seeds of a Triangle
    file's reader output are used, and hole_rule 'auto' (the default) means
    seeds for such input, nesting otherwise, as in the filter."""
    points3d, segments, used = planar_graph(polydata)
    frame = _Frame(points3d, planarity_tolerance)
    plane = frame.flatten(points3d)
    holes, regions, from_triangle = _seeds_from_field_data(polydata)
    if options.get("hole_rule", "auto") == "auto":
        options["hole_rule"] = "seeds" if from_triangle else "nesting"
    result = _mesh(plane, segments, holes if "holes" not in options else options.pop("holes"),
                   regions if "regions" not in options else options.pop("regions"), **options)

    # Input points come through exactly: take their 3D coordinates as given.
    xyz = frame.lift(result.points)
    to_vertex = result.input_point_to_vertex
    inside = np.flatnonzero(to_vertex >= 0)
    input_id = np.full(len(result.points), -1, dtype=np.int64)
    vertex, first = np.unique(to_vertex[inside], return_index=True)
    input_id[vertex] = inside[first]
    xyz[vertex] = points3d[input_id[vertex]]
    input_id[vertex] = used[input_id[vertex]]  # the polydata's point ids

    grid = vtkUnstructuredGrid()
    vtk_points = vtkPoints()
    vtk_points.SetData(_double_array("Points", xyz))
    grid.SetPoints(vtk_points)
    triangles = result.triangles.astype(np.int64)
    offsets = numpy_support.numpy_to_vtkIdTypeArray(np.arange(0, 3 * len(triangles) + 1, 3, dtype=np.int64), deep=1)
    connectivity = numpy_support.numpy_to_vtkIdTypeArray(np.ascontiguousarray(triangles.ravel()), deep=1)
    cells = vtkCellArray()
    cells.SetData(offsets, connectivity)
    grid.SetCells(VTK_TRIANGLE, cells)

    quality = result.quality()
    cell_data = grid.GetCellData()
    for name, key in (("MinAngle", "min_angle"), ("MaxAngle", "max_angle"), ("Area", "area"),
                      ("RadiusEdgeRatio", "radius_edge_ratio")):
        cell_data.AddArray(_double_array(name, quality[key]))
    cell_data.AddArray(_double_array("Region", result.region))

    # The input's numeric point arrays first: the mesher's own win a clash.
    point_data = grid.GetPointData()
    source = polydata.GetPointData()
    for i in range(source.GetNumberOfArrays()):
        array = source.GetArray(i)
        if array is None or not array.GetName():
            continue
        values = numpy_support.vtk_to_numpy(array).astype(np.float64).reshape(polydata.GetNumberOfPoints(), -1)[used]
        mapped = interpolate_vertex_attributes(
            plane, segments, values, {"points": result.points, "input_point_to_vertex": _raw_map(to_vertex)})
        point_data.AddArray(_double_array(array.GetName(), mapped))
    kinds = numpy_support.numpy_to_vtk(np.ascontiguousarray(result.vertex_kinds, dtype=np.uint8), deep=1)
    kinds.SetName("VertexKind")
    point_data.AddArray(kinds)
    ids = numpy_support.numpy_to_vtkIdTypeArray(input_id, deep=1)
    ids.SetName("InputPointId")
    point_data.AddArray(ids)

    field_data = grid.GetFieldData()
    _add_statistics(field_data, result.stats, frame)
    edges = numpy_support.numpy_to_vtkIdTypeArray(np.ascontiguousarray(result.segments.astype(np.int64)), deep=1)
    edges.SetName("SegmentEdges")
    field_data.AddArray(edges)
    return grid


def _statistic(stats, key):
    """stats at a table path ("smoothing.before.min_angle"); None if absent."""
    node = stats
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def _add_statistics(field_data, stats, frame):
    """Every statistic of MeshStatisticTable.h as the filter's field data
    array of its name and type (vtkRuppertOutputGrid.cxx), the first
    refusals' places lifted into 3D."""
    for row in _engine.STATISTICS:
        value = _statistic(stats, row["key"])
        if value is None:
            continue  # the smoothing rows without smoothing
        kind = row["kind"]
        if kind == "places":
            places = vtkDoubleArray()
            places.SetName(row["vtk_array"])
            places.SetNumberOfComponents(3)
            causes = vtkStringArray()
            causes.SetName("FirstRefusalCauses")
            for x, y, cause in value:
                places.InsertNextTuple(frame.lift(np.array([[x, y]]))[0])
                causes.InsertNextValue(cause)
            field_data.AddArray(places)
            field_data.AddArray(causes)
            continue
        if kind == "text":
            array = vtkStringArray()
            array.InsertNextValue(value)
        elif kind == "flag":
            array = vtkIntArray()
            array.InsertNextValue(int(value))
        elif kind == "real":
            array = vtkDoubleArray()
            array.InsertNextValue(value)
        else:  # count, histogram
            array = vtkIdTypeArray()
            for count in (value if kind == "histogram" else [value]):
                array.InsertNextValue(int(count))
        array.SetName(row["vtk_array"])
        field_data.AddArray(array)


def _raw_map(to_vertex):
    """MeshResult's input_point_to_vertex (-1: none) back in the engine's form."""
    raw = to_vertex.astype(np.int64).astype(np.uint32)
    raw[to_vertex < 0] = 0xFFFFFFFF
    return raw
