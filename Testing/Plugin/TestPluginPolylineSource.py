"""pvpython: mesh inputs built inside ParaView, not read from a file.

1. A closed hexagonal polyline from ParaView's Poly Line Source (one polyline
   cell; its closing segment comes from Closed=1).
2. A Programmable Source writing a vtkPolyData: a square polygon with a
   square hole, the hole marked by a HolePoints field array, the way
   vtkTrianglePolyReader marks holes.
Both are meshed at MinimumAngle 30; the bound must hold for every triangle,
the areas must add up to the polygon's area (the shoelace formula) and the
mesh must cover the input's bounds.
"""

import math

from paraview.simple import Delete, PolyLineSource, ProgrammableSource

import plugin_test_support as support

plugin, data = support.plugin_and_data_from_arguments()
support.load_plugin(plugin, globals())
failures = support.Failures()

BOUND = 30.0


def shoelace_area(xy):
    return 0.5 * math.fsum(xy[k][0] * xy[(k + 1) % len(xy)][1] - xy[(k + 1) % len(xy)][0] * xy[k][1]
                     for k in range(len(xy)))


def check_mesh(source, expected_area, what):
    pslg = support.fetch(source)
    mesher = RuppertMesh(Input=source, MinimumAngle=BOUND)
    mesh = support.fetch(mesher)
    if support.check_triangle_mesh(failures, mesh, what):
        low, _ = support.array_range(mesh.GetCellData().GetArray("MinAngle"))
        failures.check(low >= BOUND - 1e-9,
                       "%s: smallest MinAngle %.12g >= %g" % (what, low, BOUND))
        area = mesh.GetCellData().GetArray("Area")
        total = math.fsum(area.GetValue(c) for c in range(area.GetNumberOfTuples()))
        failures.check(abs(total - expected_area) <= 1e-9 * expected_area,
                       "%s: areas add up to %.15g (got %.15g)" % (what, expected_area, total))
        failures.check(tuple(mesh.GetBounds()) == tuple(pslg.GetBounds()),
                       "%s: mesh bounds %s equal the input's %s" %
                       (what, mesh.GetBounds(), pslg.GetBounds()))
        print("%s: %d triangles, min angle %.4f" % (what, mesh.GetNumberOfCells(), low))
    Delete(mesher)


# 1. An irregular hexagon with a 51 degree corner at (5.5, 2.5) and a reflex
# corner at (3, 1.2): refinement has to work near both.
outline = [(0.0, 0.0), (5.0, 0.0), (5.5, 2.5), (3.0, 1.2), (2.2, 3.5), (0.3, 2.8)]
polyline = PolyLineSource(Points=[c for x, y in outline for c in (x, y, 0.0)], Closed=1)
check_mesh(polyline, shoelace_area(outline), "closed polyline (Poly Line Source)")
Delete(polyline)

# 2. A 4 x 4 square polygon at z = 2 around a 2 x 1 rectangular hole. (A
# Programmable Source runs its script in __main__ after importing
# numpy_interface.algorithms there, whose sum() then hides the builtin one:
# hence math.fsum in this file.)
square_with_hole = ProgrammableSource(OutputDataSetType="vtkPolyData", Script="""
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray

points = vtkPoints()
points.SetDataTypeToDouble()
for x, y in [(0, 0), (4, 0), (4, 4), (0, 4), (1, 1.5), (3, 1.5), (3, 2.5), (1, 2.5)]:
    points.InsertNextPoint(x, y, 2.0)
loops = vtkCellArray()
for loop in ([0, 1, 2, 3], [4, 5, 6, 7]):
    loops.InsertNextCell(len(loop), loop)
holes = vtkDoubleArray()
holes.SetName("HolePoints")
holes.SetNumberOfComponents(2)
holes.InsertNextTuple2(2.0, 2.0)

output = self.GetPolyDataOutput()
output.SetPoints(points)
output.SetPolys(loops)
output.GetFieldData().AddArray(holes)
""")
check_mesh(square_with_hole, 16.0 - 2.0, "square polygon with a hole (Programmable Source)")
Delete(square_with_hole)

failures.exit()
