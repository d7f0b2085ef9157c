"""The filter's Update on a mesh input of about 1 M triangles (docs/filter.md,
"Meshes in"): a jittered 708 x 708 grid of squares cut in two, with a point
array F (linear) and a cell array G, refined at 25 degrees.

    pvpython Testing/Benchmarks/mesh_input_grid.py BUILD/lib/python3/dist-packages [RUNS]

Prints the input and output triangle counts and the wall time of each
Update (the grid is built once, outside the timing).
"""
import sys
import time

import numpy as np

sys.path.insert(0, sys.argv[1])
import vtkruppertmesh  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray  # noqa: E402
from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import VTK_TRIANGLE, vtkCellArray, vtkUnstructuredGrid  # noqa: E402

SIDE = 708


def jittered_grid(side, seed=5, jitter=0.2):
    """The grid as a vtkUnstructuredGrid of triangles, its boundary straight."""
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.arange(side + 1, dtype=float), np.arange(side + 1, dtype=float))
    shift = rng.uniform(-jitter, jitter, (2,) + x.shape)
    shift[:, [0, -1], :] = 0.0
    shift[:, :, [0, -1]] = 0.0
    xyz = np.column_stack([(x + shift[0]).ravel(), (y + shift[1]).ravel(), np.zeros(x.size)])
    i, j = np.meshgrid(np.arange(side), np.arange(side))
    a = (j * (side + 1) + i).ravel()
    triangles = np.vstack([np.column_stack([a, a + 1, a + side + 2]), np.column_stack([a, a + side + 2, a + side + 1])])
    points = vtkPoints()
    points.SetData(numpy_to_vtk(xyz, deep=True))
    legacy = np.column_stack([np.full(len(triangles), 3), triangles]).ravel().astype(np.int64)
    cells = vtkCellArray()
    cells.ImportLegacyFormat(numpy_to_vtkIdTypeArray(legacy, deep=True))
    grid = vtkUnstructuredGrid()
    grid.SetPoints(points)
    grid.SetCells(VTK_TRIANGLE, cells)
    for data, values, name in ((grid.GetPointData(), 0.5 * xyz[:, 0] + xyz[:, 1], "F"),
                               (grid.GetCellData(), np.arange(len(triangles), dtype=float), "G")):
        array = numpy_to_vtk(values, deep=True)
        array.SetName(name)
        data.AddArray(array)
    return grid


grid = jittered_grid(SIDE)
for run in range(int(sys.argv[2]) if len(sys.argv) > 2 else 1):
    mesher = vtkruppertmesh.vtkRuppertMeshFilter()
    mesher.SetController(None)
    mesher.SetInputData(grid)
    mesher.SetMinimumAngle(25.0)
    start = time.perf_counter()
    mesher.Update()
    seconds = time.perf_counter() - start
    print("triangles in %d out %d update %.2f s" % (grid.GetNumberOfCells(), mesher.GetOutput().GetNumberOfCells(),
                                                  seconds))
