"""pvpython: what the server-manager XML (Plugin/RuppertMesh.xml) declares.

* The filter proxy: label, menu category, vtkPolyData-only input, one
  <Documentation> per property, the MinimumAngle range and the Domain
  enumeration.
* Every property reaches the VTK object (its Set<Name> command) and has the
  effect it documents on the mesh of Data/letter-a.poly.
* The reader proxy: the reader factory offers it for .poly and .node files,
  under the "Triangle PSLG files" description.
"""

import math
import os

from paraview import servermanager
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING
from paraview.simple import Delete, OpenDataFile, PolyLineSource, Sphere, Wavelet

import plugin_test_support as support

plugin, data = support.plugin_and_data_from_arguments()
support.load_plugin(plugin, globals())
failures = support.Failures()

letter_a = os.path.join(data, "letter-a.poly")
reader = OpenDataFile(letter_a)
mesher = RuppertMesh(Input=reader)
proxy = mesher.SMProxy

# --- The filter proxy's declaration -----------------------------------------
failures.check(proxy.GetXMLLabel() == "Ruppert Mesh", "the filter's label is 'Ruppert Mesh'")
menu = proxy.GetHints().FindNestedElementByName("ShowInMenu") if proxy.GetHints() else None
failures.check(menu is not None and menu.GetAttribute("category") == "Mesh Generation",
               "the filter is in the 'Mesh Generation' menu category")

properties = ["MinimumAngle", "MaximumArea", "MaximumEdgeLength", "MaximumSteinerPoints",
              "Domain", "HoleDetection", "ConformingSegments", "SteinerPlacement", "OffCenters",
              "RelocateSteinerPoints", "Coarsen",
              "MaximumAngle", "TraceFile", "SegmentSplitting", "Refine",
              "QuadraticTriangles", "SmoothingIterations", "NumberOfThreads", "SizeArrayName", "Plane",
              "PlanarityTolerance", "MaximumMemory", "MeshInput", "RegionArrayName", "AreaArrayName"]
inputs = ["Input", "Seeds", "SizeField"]
failures.check(sorted(mesher.ListProperties()) == sorted(properties + inputs),
               "the filter has exactly the properties %s (got %s)" %
               (properties + inputs, mesher.ListProperties()))
for name in properties + inputs:
    documentation = proxy.GetProperty(name).GetDocumentation()
    text = documentation.GetDescription() if documentation else ""
    failures.check(text and len(text.split()) >= 8,
                   "%s has a <Documentation> of a sentence or more" % name)
angle_doc = proxy.GetProperty("MinimumAngle").GetDocumentation().GetDescription()
failures.check("33" in angle_doc and "internal limit" in angle_doc,
               "the MinimumAngle documentation warns about bounds above ~33 degrees")

angle_range = proxy.GetProperty("MinimumAngle").GetDomain("range")
failures.check(angle_range is not None and angle_range.GetMinimumExists(0) and
               angle_range.GetMaximumExists(0) and angle_range.GetMinimum(0) == 0.0 and
               angle_range.GetMaximum(0) == 45.0,
               "MinimumAngle has a DoubleRangeDomain 0..45 (min and max: a slider)")
failures.check(mesher.GetProperty("Domain").Available ==
               ["Interior", "Convex hull", "Bounding box"],
               "Domain enumerates Interior, Convex hull, Bounding box")
failures.check(mesher.GetProperty("HoleDetection").Available == ["Auto", "Nesting", "Seeds"],
               "HoleDetection enumerates Auto, Nesting, Seeds")
failures.check(mesher.HoleDetection == "Auto", "HoleDetection defaults to Auto")
failures.check(mesher.GetProperty("SteinerPlacement").Available == ["Off-center", "Circumcenter", "Locally optimal"],
               "SteinerPlacement enumerates Off-center, Circumcenter, Locally optimal")
failures.check(mesher.SteinerPlacement == "Locally optimal", "SteinerPlacement defaults to Locally optimal")
failures.check(proxy.GetProperty("OffCenters").GetPanelVisibility() == "never",
               "OffCenters (kept for old scripts) is hidden from the panel")
max_angle_range = proxy.GetProperty("MaximumAngle").GetDomain("range")
failures.check(max_angle_range is not None and max_angle_range.GetMinimum(0) == 0.0 and
               max_angle_range.GetMaximum(0) == 180.0,
               "MaximumAngle has a DoubleRangeDomain 0..180")
failures.check(proxy.GetProperty("MaximumSteinerPoints").IsA("vtkSMIdTypeVectorProperty"),
               "MaximumSteinerPoints is an IdTypeVectorProperty")
smoothing_range = proxy.GetProperty("SmoothingIterations").GetDomain("range")
failures.check(smoothing_range is not None and smoothing_range.GetMinimumExists(0) and
               smoothing_range.GetMaximumExists(0) and smoothing_range.GetMinimum(0) == 0 and
               smoothing_range.GetMaximum(0) == 100,
               "SmoothingIterations has an IntRangeDomain 0..100")
for name in ("ConformingSegments", "OffCenters", "Refine", "QuadraticTriangles"):
    failures.check(proxy.GetProperty(name).GetDomain("bool") is not None,
                   "%s is a checkbox (BooleanDomain)" % name)
failures.check(proxy.GetProperty("QuadraticTriangles").GetPanelVisibility() == "advanced",
               "QuadraticTriangles is an advanced property")

input_types = proxy.GetProperty("Input").GetDomain("input_type")
wavelet, sphere = Wavelet(), Sphere()
failures.check(input_types is not None and
               input_types.IsInDomain(sphere.SMProxy, 0) and
               not input_types.IsInDomain(wavelet.SMProxy, 0),
               "the input accepts polydata (Sphere) and refuses image data (Wavelet)")
Delete(wavelet)
Delete(sphere)

# --- Every property reaches the VTK filter ----------------------------------
# The module is not Python-wrapped, so Python sees the filter object as a
# vtkUnstructuredGridAlgorithm without its getters; its PrintSelf (what str() of the
# object prints) still runs, and lists every setting as "Name: value".
def vtk_settings():
    settings = {}
    for line in str(mesher.GetClientSideObject()).splitlines():
        name, _, value = line.strip().partition(": ")
        settings[name] = value
    return settings


values = {"MinimumAngle": (27.5, "27.5"), "MaximumArea": (0.25, "0.25"),
          "MaximumEdgeLength": (0.75, "0.75"), "MaximumSteinerPoints": (123, "123"),
          "Domain": (2, "box"), "ConformingSegments": (1, "On"), "OffCenters": (0, "Off"),
          "SteinerPlacement": (0, "off-center"), "Coarsen": (1, "On"), "MaximumAngle": (120, "120"),
          "TraceFile": ("trace.csv", "trace.csv"),
          "SegmentSplitting": (1, "NoBoundary"), "Refine": (0, "Off"),
          "QuadraticTriangles": (1, "On"), "SmoothingIterations": (7, "7"), "SizeArrayName": ("size", "size"),
          "Plane": (3, "XZ"), "PlanarityTolerance": (0.001, "0.001"), "MaximumMemory": (512, "512 MB"),
          "MeshInput": (2, "remesh"), "RegionArrayName": ("Zone", "Zone"), "AreaArrayName": ("Bound", "Bound")}
before = vtk_settings()
for name, (value, _) in values.items():
    proxy.GetProperty(name).SetElement(0, value)
proxy.UpdateVTKObjects()
after = vtk_settings()
for name, (value, printed) in values.items():
    failures.check(after.get(name) == printed and after[name] != before.get(name),
                   "%s = %s reaches the VTK filter (printed %s, was %s)" %
                   (name, value, after.get(name), before.get(name)))
for name in values:
    proxy.GetProperty(name).ResetToXMLDefaults()
proxy.UpdateVTKObjects()
documented = {"MinimumAngle": "20", "MaximumArea": "0", "MaximumEdgeLength": "0",
              "MaximumSteinerPoints": "-1", "Domain": "interior", "ConformingSegments": "Off",
              "OffCenters": "On", "SteinerPlacement": "locally-optimal", "Coarsen": "Off", "MaximumAngle": "0",
              "TraceFile": "(none)",
              "SegmentSplitting": "Allowed", "Refine": "On", "QuadraticTriangles": "Off",
              "SmoothingIterations": "0", "SizeArrayName": "(none)",
              "Plane": "Auto", "PlanarityTolerance": "1e-06", "MaximumMemory": "0 (the available memory)",
              "MeshInput": "auto", "RegionArrayName": "(none)", "AreaArrayName": "(none)"}
reset = {name: value for name, value in vtk_settings().items() if name in values}
failures.check(reset == documented,
               "the XML defaults are the documented VTK defaults %s (got %s)" % (documented, reset))
defaults = {"MinimumAngle": 20.0, "MaximumArea": 0.0, "MaximumEdgeLength": 0.0,
            "MaximumSteinerPoints": -1, "Domain": "Interior", "ConformingSegments": 0,
            "OffCenters": 1, "SteinerPlacement": "Locally optimal", "RelocateSteinerPoints": 1, "Coarsen": 0,
            "MaximumAngle": 0.0, "TraceFile": "",
            "SegmentSplitting": "Allowed", "Refine": 1, "QuadraticTriangles": 0,
            "SmoothingIterations": 0}

# --- What each property does to the mesh of letter-a.poly --------------------
pslg = support.fetch(reader)
# The reader's points: the file's vertices, then its hole points (SeedKind 1).
kinds_in = pslg.GetPointData().GetArray("SeedKind")
input_points = sum(1 for i in range(pslg.GetNumberOfPoints()) if kinds_in.GetValue(i) == 0)
domain_area = support.area_from_poly_header(letter_a)


def mesh_with(**settings):
    for name, value in defaults.items():
        setattr(mesher, name, settings.get(name, value))
    mesh = support.fetch(mesher)
    return mesh, support.check_triangle_mesh(failures, mesh, "letter-a %s" % settings)


def total_area(geometry):
    return math.fsum(area for area, _ in geometry)


def convex_hull_area(xy):
    """Andrew's monotone chain, then the shoelace formula."""
    xy = sorted(set(xy))

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def half(points):
        chain = []
        for p in points:
            while len(chain) >= 2 and cross(chain[-2], chain[-1], p) <= 0:
                chain.pop()
            chain.append(p)
        return chain[:-1]

    hull = half(xy) + half(list(reversed(xy)))
    return 0.5 * abs(math.fsum(hull[k][0] * hull[(k + 1) % len(hull)][1] -
                               hull[(k + 1) % len(hull)][0] * hull[k][1]
                               for k in range(len(hull))))


reference, geometry = mesh_with()
triangles = reference.GetNumberOfCells()

_, geometry = mesh_with(MaximumArea=0.05)
failures.check(geometry and max(area for area, _ in geometry) <= 0.05 * (1 + 1e-9),
               "MaximumArea 0.05: no triangle is larger")
failures.check(len(geometry) > triangles, "MaximumArea 0.05: more triangles than without")

mesh, geometry = mesh_with(MaximumEdgeLength=0.4)
if geometry:
    points = mesh.GetPoints()
    longest = max(support.longest_edge(points, [mesh.GetCell(c).GetPointId(k) for k in range(3)])
                  for c in range(mesh.GetNumberOfCells()))
    failures.check(longest <= 0.4 * (1 + 1e-9),
                   "MaximumEdgeLength 0.4: longest edge %.12g is within it" % longest)

mesh, geometry = mesh_with(MinimumAngle=33, MaximumArea=0.01, MaximumSteinerPoints=10)
failures.check(support.field_value(mesh, "SteinerPoints") == 10 and
               support.field_value(mesh, "Converged") == 0,
               "MaximumSteinerPoints 10: exactly 10 Steiner points, not converged (got %s, %s)" %
               (support.field_value(mesh, "SteinerPoints"), support.field_value(mesh, "Converged")))

# letter-a's counter stays a hole in the hull (its hole point still applies),
# so the hull is checked on a hole-free, non-convex polyline instead.
outline = [(0.0, 0.0), (5.0, 0.0), (5.5, 2.5), (3.0, 1.2), (2.2, 3.5), (0.3, 2.8)]
polyline = PolyLineSource(Points=[c for x, y in outline for c in (x, y, 0.0)], Closed=1)
mesher.Input = polyline
_, geometry = mesh_with(Domain="Convex hull")
hull_area = convex_hull_area(outline)
failures.check(abs(total_area(geometry) - hull_area) <= 1e-9 * hull_area,
               "Domain 'Convex hull': the mesh of a non-convex hexagon covers its hull, "
               "area %.15g (got %.15g)" % (hull_area, total_area(geometry)))
mesher.Input = reader
Delete(polyline)

mesh, geometry = mesh_with(Domain="Bounding box")
box, bounds = mesh.GetBounds(), pslg.GetBounds()
failures.check(box[0] < bounds[0] and box[1] > bounds[1] and box[2] < bounds[2] and
               box[3] > bounds[3] and total_area(geometry) > 9.0 * 10.0,
               "Domain 'Bounding box': the mesh reaches beyond the input's bounds")

mesh, geometry = mesh_with(Refine=0)
kinds = mesh.GetPointData().GetArray("VertexKind")
failures.check(support.field_value(mesh, "SteinerPoints") == 0 and
               support.array_range(kinds) == (0, 0) and
               mesh.GetNumberOfPoints() == input_points and
               abs(total_area(geometry) - domain_area) <= 1e-9 * domain_area,
               "Refine off: the constrained Delaunay triangulation of the input points only")

mesh, geometry = mesh_with(ConformingSegments=1, MinimumAngle=25)
failures.check(geometry and min(min(angles) for _, angles in geometry) >= 25 - 1e-9 and
               abs(total_area(geometry) - domain_area) <= 1e-9 * domain_area,
               "ConformingSegments on: the bound still holds over the same domain")

mesh_off, geometry_off = mesh_with(SteinerPlacement="Off-center", MinimumAngle=30)
mesh_circ, geometry_circ = mesh_with(OffCenters=0, MinimumAngle=30)
failures.check(geometry_circ and min(min(angles) for _, angles in geometry_circ) >= 30 - 1e-9 and
               abs(total_area(geometry_circ) - domain_area) <= 1e-9 * domain_area and
               mesh_circ.GetNumberOfCells() != mesh_off.GetNumberOfCells(),
               "OffCenters off: circumcenters give another mesh (%d triangles, off-centers %d) "
               "meeting the same bound over the same domain" %
               (mesh_circ.GetNumberOfCells(), mesh_off.GetNumberOfCells()))

# SteinerPlacement Circumcenter is what OffCenters off always was (the same
# mesh); the placement applied is in the field data, and OffCenters off gives
# circumcenters whatever SteinerPlacement says (old scripts keep their mesh).
mesh_placed, _ = mesh_with(SteinerPlacement="Circumcenter", MinimumAngle=30)
failures.check(mesh_placed.GetNumberOfCells() == mesh_circ.GetNumberOfCells() and
               support.field_string(mesh_placed, "SteinerPlacement") == "circumcenter" and
               support.field_string(mesh_off, "SteinerPlacement") == "off-center",
               "SteinerPlacement Circumcenter: the mesh of OffCenters off (%d triangles, %d), applied "
               "placements %s and %s" %
               (mesh_placed.GetNumberOfCells(), mesh_circ.GetNumberOfCells(),
                support.field_string(mesh_placed, "SteinerPlacement"),
                support.field_string(mesh_off, "SteinerPlacement")))
# The placements compared under plain insertion (relocation makes them alike).
mesh_optimal, geometry_optimal = mesh_with(SteinerPlacement="Locally optimal", MinimumAngle=30,
                                           RelocateSteinerPoints=0)
mesh_off_inserted, _ = mesh_with(SteinerPlacement="Off-center", MinimumAngle=30, RelocateSteinerPoints=0)
failures.check(support.field_string(mesh_optimal, "SteinerPlacement") == "locally-optimal" and
               abs(total_area(geometry_optimal) - domain_area) <= 1e-9 * domain_area and
               mesh_optimal.GetNumberOfCells() < mesh_off_inserted.GetNumberOfCells(),
               "SteinerPlacement Locally optimal reaches the mesher (applied %s) with fewer triangles than "
               "off-centers (%d, %d)" % (support.field_string(mesh_optimal, "SteinerPlacement"),
                                         mesh_optimal.GetNumberOfCells(), mesh_off_inserted.GetNumberOfCells()))

# RelocateSteinerPoints reaches the mesher: at 38 degrees letter-a's Steiner
# points move (field data Relocations) and the mesh differs from insertion's.
mesh_moved, geometry_moved = mesh_with(MinimumAngle=38)
mesh_inserted, _ = mesh_with(MinimumAngle=38, RelocateSteinerPoints=0)
failures.check(support.field_value(mesh_moved, "Relocations") > 0 and
               support.field_value(mesh_inserted, "Relocations") == 0 and
               mesh_moved.GetNumberOfCells() != mesh_inserted.GetNumberOfCells() and
               min(min(angles) for _, angles in geometry_moved) >= 38 - 1e-9 and
               abs(total_area(geometry_moved) - domain_area) <= 1e-9 * domain_area,
               "RelocateSteinerPoints: Relocations %s with it, %s without; %d and %d triangles" %
               (support.field_value(mesh_moved, "Relocations"), support.field_value(mesh_inserted, "Relocations"),
                mesh_moved.GetNumberOfCells(), mesh_inserted.GetNumberOfCells()))
# Coarsen reaches the mesher: at 30 degrees with an area bound free Steiner
# points of letter-a are merged away (field data RemovedSteinerPoints; the
# tool measured 958 -> 894 triangles, 35 removed); off by default, none.
mesh_plain, _ = mesh_with(MinimumAngle=30, MaximumArea=0.05)
mesh_coarse, geometry_coarse = mesh_with(MinimumAngle=30, MaximumArea=0.05, Coarsen=1)
failures.check(support.field_value(mesh_coarse, "RemovedSteinerPoints") > 0 and
               support.field_value(mesh_plain, "RemovedSteinerPoints") == 0 and
               mesh_coarse.GetNumberOfCells() < mesh_plain.GetNumberOfCells() and
               min(min(angles) for _, angles in geometry_coarse) >= 30 - 1e-9 and
               max(area for area, _ in geometry_coarse) <= 0.05 * (1 + 1e-9) and
               abs(total_area(geometry_coarse) - domain_area) <= 1e-9 * domain_area,
               "Coarsen: RemovedSteinerPoints %s with it, %s without; %d and %d triangles" %
               (support.field_value(mesh_coarse, "RemovedSteinerPoints"),
                support.field_value(mesh_plain, "RemovedSteinerPoints"),
                mesh_coarse.GetNumberOfCells(), mesh_plain.GetNumberOfCells()))
mesh_old, _ = mesh_with(SteinerPlacement="Locally optimal", OffCenters=0, MinimumAngle=30)
failures.check(support.field_string(mesh_old, "SteinerPlacement") == "circumcenter" and
               mesh_old.GetNumberOfCells() == mesh_circ.GetNumberOfCells(),
               "OffCenters off means circumcenters whatever SteinerPlacement says (applied %s)" %
               support.field_string(mesh_old, "SteinerPlacement"))

# MaximumAngle reaches the mesher (MaximumAngleBound); 50 degrees is the
# mesher's one error and an empty output.
mesh_bounded, geometry_bounded = mesh_with(MaximumAngle=120)
failures.check(support.field_value(mesh_bounded, "MaximumAngleBound") == 120 and
               support.field_value(mesh_bounded, "TrianglesAboveMaxAngleAtInputAngles") is not None and
               abs(total_area(geometry_bounded) - domain_area) <= 1e-9 * domain_area,
               "MaximumAngle 120 reaches the mesher (MaximumAngleBound %s)" %
               support.field_value(mesh_bounded, "MaximumAngleBound"))
for name, value in defaults.items():
    setattr(mesher, name, value)
mesher.MaximumAngle = 50
errors = []


# VTK passes the message text to a Python observer declared to take a string.
@calldata_type(VTK_STRING)
def collect_error(caller, event, message):
    errors.append(message)


tag = mesher.GetClientSideObject().AddObserver("ErrorEvent", collect_error)
bad = support.fetch(mesher)
mesher.GetClientSideObject().RemoveObserver(tag)
failures.check(bad.GetNumberOfCells() == 0 and len(errors) == 1 and
               "maximum angle must be above 60 degrees" in errors[0],
               "MaximumAngle 50: the mesher's one error and an empty output (%d cells, errors %s)" %
               (bad.GetNumberOfCells(), errors))
mesher.MaximumAngle = 0

# TraceFile: the CSV header, written where asked.
trace_path = os.path.abspath("proxies-trace.csv")
if os.path.exists(trace_path):
    os.remove(trace_path)
mesh_traced, _ = mesh_with(TraceFile=trace_path, MinimumAngle=30)
header = open(trace_path).readline().strip() if os.path.exists(trace_path) else None
failures.check(header == "steiner_points,triangles,min_angle_deg,encroached_queue,bad_queue",
               "TraceFile writes the CSV header (got %r)" % header)

mesh_plain, geometry_plain = mesh_with(MinimumAngle=30)
mesh_smooth, geometry_smooth = mesh_with(MinimumAngle=30, SmoothingIterations=5)
moved = support.field_value(mesh_smooth, "SmoothedVertices") or 0
mean_before = support.field_value(mesh_smooth, "MeanMinAngleBeforeSmoothing") or 0.0
mean_after = support.field_value(mesh_smooth, "MeanMinAngleAfterSmoothing") or 0.0
failures.check(geometry_smooth and mesh_smooth.GetNumberOfCells() == mesh_plain.GetNumberOfCells() and
               min(min(angles) for _, angles in geometry_smooth) >=
               min(min(angles) for _, angles in geometry_plain) - 1e-9 and
               abs(total_area(geometry_smooth) - domain_area) <= 1e-9 * domain_area and
               moved > 0 and mean_after > mean_before,
               "SmoothingIterations 5: same triangle count, minimum angle not lower, vertices moved, "
               "mean minimum angle up (moved %s, mean %s -> %s)" %
               (moved, mean_before, mean_after))
failures.check(mesher.GetProperty("SegmentSplitting").Available ==
               ["Allowed", "No Steiner points on the boundary", "No Steiner points on segments"],
               "SegmentSplitting enumerates Allowed and the two bans")
# Off-centers: letter-a is a thin glyph, and the default locally optimal
# points all lie behind or in the lens of the protected outline (no interior
# point; TestRefinement.cxx); the off-centers find the one it allows.
mesh_kept, geometry_kept = mesh_with(SegmentSplitting="No Steiner points on the boundary", MinimumAngle=30,
                                     SteinerPlacement="Off-center")
failures.check(geometry_kept and mesh_kept.GetNumberOfPoints() > input_points and
               support.field_value(mesh_kept, "SegmentSplitVertices") == 0 and
               abs(total_area(geometry_kept) - domain_area) <= 1e-9 * domain_area,
               "SegmentSplitting 'No Steiner points on the boundary': refined inside, no segment split, same domain "
               "(%d points, %d segment splits)" %
               (mesh_kept.GetNumberOfPoints(), support.field_value(mesh_kept, "SegmentSplitVertices")))
# QuadraticTriangles on: the default mesh again, as VTK_QUADRATIC_TRIANGLE
# cells with one shared node per edge of the linear mesh.
VTK_QUADRATIC_TRIANGLE = 22
for name, value in defaults.items():
    setattr(mesher, name, value)
mesher.QuadraticTriangles = 1
quadratic = support.fetch(mesher)
mesher.QuadraticTriangles = 0
linear_edges = set()
for c in range(reference.GetNumberOfCells()):
    ids = [reference.GetCell(c).GetPointId(k) for k in range(3)]
    linear_edges.update(tuple(sorted((ids[k], ids[(k + 1) % 3]))) for k in range(3))
kinds = quadratic.GetPointData().GetArray("VertexKind")
corners = reference.GetNumberOfPoints()
failures.check(quadratic.GetNumberOfCells() == reference.GetNumberOfCells() and
               all(quadratic.GetCellType(c) == VTK_QUADRATIC_TRIANGLE
                   for c in range(quadratic.GetNumberOfCells())) and
               quadratic.GetNumberOfPoints() == corners + len(linear_edges) and
               kinds is not None and
               all(kinds.GetValue(p) == 5 for p in range(corners, quadratic.GetNumberOfPoints())),
               "QuadraticTriangles on: %d quadratic triangles (linear %d) on %d nodes "
               "(linear %d vertices + %d edges), mid-edge VertexKind 5" %
               (quadratic.GetNumberOfCells(), reference.GetNumberOfCells(),
                quadratic.GetNumberOfPoints(), corners, len(linear_edges)))

Delete(mesher)
Delete(reader)

# --- The reader factory ---------------------------------------------------
session = servermanager.ActiveConnection.Session
factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
file_types = factory.GetSupportedFileTypes(session)
failures.check("Triangle PSLG files" in file_types and "*.poly" in file_types and
               "*.node" in file_types,
               "the File > Open filter lists 'Triangle PSLG files' with *.poly and *.node")

node_file = os.path.join(os.getcwd(), "four-points.node")
with open(node_file, "w") as stream:
    stream.write("# four points, one inside the triangle of the other three\n"
                 "4 2 0 0\n1 0 0\n2 6 0\n3 3 4\n4 3 1\n")
failures.check(factory.CanReadFile(node_file, session) and
               factory.GetReaderName() == "TrianglePolyReader",
               "the reader factory picks TrianglePolyReader for a .node file")
points_only = OpenDataFile(node_file)
mesher = RuppertMesh(Input=points_only, Domain="Convex hull", MinimumAngle=25)
mesh = support.fetch(mesher)
geometry = support.check_triangle_mesh(failures, mesh, "four-points.node")
failures.check(abs(total_area(geometry) - 12.0) <= 1e-9 * 12.0 and
               min(min(angles) for _, angles in geometry) >= 25 - 1e-9,
               "four-points.node: its hull (area 12) meshed at 25 degrees")
Delete(mesher)
Delete(points_only)

failures.exit()
