"""pvpython: open .poly files from Data/ with OpenDataFile (the plugin's reader
factory), mesh them with the "Ruppert Mesh" filter and check the mesh.

For each file and angle bound: the output is a vtkUnstructuredGrid of
triangles carrying MinAngle, MaxAngle, Area, Region and VertexKind; no angle
is below the bound; the areas add up to the domain area written on the
file's '# area: ' line; and the mesh covers exactly the input's bounds.
"""

import math
import os

from paraview.simple import Delete, OpenDataFile

import plugin_test_support as support

plugin, data = support.plugin_and_data_from_arguments()
support.load_plugin(plugin, globals())
failures = support.Failures()

# Inputs whose domains have no input angle below the bounds asked for: the
# bound must then hold for every triangle.
cases = [
    ("letter-a.poly", 30.0),
    ("letter-a.poly", 33.0),
    ("square-with-holes.poly", 20.0),
    ("square-with-holes.poly", 30.0),
]

for name, bound in cases:
    path = os.path.join(data, name)
    what = "%s at %g degrees" % (name, bound)
    reader = OpenDataFile(path)
    if not failures.check(reader is not None and
                          reader.GetXMLName() == "TrianglePolyReader",
                          "%s: OpenDataFile picks the Triangle PSLG reader" % name):
        continue
    pslg = support.fetch(reader)
    failures.check(pslg.IsA("vtkPolyData") and pslg.GetNumberOfLines() > 0,
                   "%s: the reader gives polydata with segments" % name)

    mesher = RuppertMesh(Input=reader, MinimumAngle=bound)
    mesh = support.fetch(mesher)
    geometry = support.check_triangle_mesh(failures, mesh, what)
    if not geometry:
        continue

    low, high = support.array_range(mesh.GetCellData().GetArray("MinAngle"))
    failures.check(low >= bound - 1e-9,
                   "%s: smallest MinAngle %.12g >= the bound" % (what, low))
    low_max, high_max = support.array_range(mesh.GetCellData().GetArray("MaxAngle"))
    # The three angles add up to 180, so the largest is at most 180 - 2 * bound.
    failures.check(high_max <= 180.0 - 2.0 * bound + 1e-9,
                   "%s: largest MaxAngle %.12g <= 180 - 2 * bound" % (what, high_max))

    expected_area = support.area_from_poly_header(path)
    area_array = mesh.GetCellData().GetArray("Area")
    total = math.fsum(area_array.GetValue(c) for c in range(area_array.GetNumberOfTuples()))
    failures.check(abs(total - expected_area) <= 1e-9 * expected_area,
                   "%s: triangle areas add up to %.15g (got %.15g)" %
                   (what, expected_area, total))

    failures.check(tuple(mesh.GetBounds()) == tuple(pslg.GetBounds()),
                   "%s: mesh bounds %s equal the input's %s" %
                   (what, mesh.GetBounds(), pslg.GetBounds()))
    failures.check(support.field_value(mesh, "Converged") == 1,
                   "%s: the Converged statistic is 1" % what)
    print("%s: %d triangles, min angle %.4f" % (what, mesh.GetNumberOfCells(), low))

    Delete(mesher)
    Delete(reader)

failures.exit()
