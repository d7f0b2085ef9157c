"""The benchmark's reference input as a ParaView Programmable Source script:
the unit square with a square hole [0.4, 0.6]^2 (area 0.96), the hole point
a vertex marked SeedKind 1, double coordinates, all of it in rank 0's piece
(the other ranks' pieces are empty). Used by parallel_case.py ("bounded")
and Testing/Benchmarks/parallel_bench.py."""

SCRIPT = """
from vtkmodules.vtkCommonCore import vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray
from vtkmodules.vtkParallelCore import vtkMultiProcessController
c = vtkMultiProcessController.GetGlobalController()
out = self.GetPolyDataOutput()
if c is None or c.GetLocalProcessId() == 0:
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for x, y in [(0, 0), (1, 0), (1, 1), (0, 1), (0.4, 0.4), (0.6, 0.4), (0.6, 0.6), (0.4, 0.6), (0.5, 0.5)]:
        points.InsertNextPoint(x, y, 0)
    kind = vtkIntArray()
    kind.SetName("SeedKind")
    for k in [0] * 8 + [1]:
        kind.InsertNextValue(k)
    lines, verts = vtkCellArray(), vtkCellArray()
    lines.InsertNextCell(5, [0, 1, 2, 3, 0])
    lines.InsertNextCell(5, [4, 5, 6, 7, 4])
    verts.InsertNextCell(1, [8])
    out.SetPoints(points)
    out.SetLines(lines)
    out.SetVerts(verts)
    out.GetPointData().AddArray(kind)
"""
