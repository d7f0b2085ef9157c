"""The Python package vtkruppertmesh (the VTK wrapping of the filter module),
used from outside the project.

Run as
    <python> TestPythonPackage.py <folder that must hold vtkruppertmesh> <Data directory>
with that folder (and, for a plain Python, ParaView's site-packages) on
PYTHONPATH: pvpython, or the Python ParaView was built for. Checks:
  - `vtkruppertmesh` is imported from the given folder, not from anywhere else,
    and that folder holds no package `ruppertmesh` (the pip package's name);
  - vtkRuppertMeshFilter on a 4 x 4 square with a 1 x 1 square hole, built
    here as vtkPolyData: triangles only, each angle between the bound and
    180 - 2 * bound (from the points, and the filter's MinAngle array agrees),
    each area within the bound, areas adding up to 16 - 1, nothing in the hole;
  - vtkTrianglePolyReader -> vtkRuppertMeshFilter on Data/letter-a.poly: the
    mesh covers the area the file's `# area:` line states;
  - bad input (collinear points) gives an empty output, not a crash.
Exits non-zero when a check fails.
"""

import importlib.machinery
import math
import os
import sys

import vtkruppertmesh
from vtkruppertmesh import vtkRuppertMeshFilter, vtkTrianglePolyReader

from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import (
    VTK_TRIANGLE,
    vtkCellArray,
    vtkPolyData,
    vtkUnstructuredGrid,
)

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED:", message)


def triangle_corners(mesh, cell):
    ids = vtkIdList()
    mesh.GetCellPoints(cell, ids)
    return [mesh.GetPoint(ids.GetId(i))[:2] for i in range(3)]


def angles_degrees(corners):
    """The three angles of a triangle, from its corners."""
    result = []
    for i in range(3):
        p, q, r = corners[i], corners[(i + 1) % 3], corners[(i + 2) % 3]
        u = (q[0] - p[0], q[1] - p[1])
        v = (r[0] - p[0], r[1] - p[1])
        cross = u[0] * v[1] - u[1] * v[0]
        dot = u[0] * v[0] + u[1] * v[1]
        result.append(math.degrees(math.atan2(abs(cross), dot)))
    return result


def area(corners):
    (ax, ay), (bx, by), (cx, cy) = corners
    return 0.5 * abs((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))


def polygons(loops):
    """vtkPolyData with one polygon per loop of (x, y) corners."""
    points = vtkPoints()
    cells = vtkCellArray()
    for loop in loops:
        ids = vtkIdList()
        for x, y in loop:
            ids.InsertNextId(points.InsertNextPoint(x, y, 0.0))
        cells.InsertNextCell(ids)
    data = vtkPolyData()
    data.SetPoints(points)
    data.SetPolys(cells)
    return data


def check_package_location(expected_folder):
    found = os.path.realpath(os.path.dirname(os.path.dirname(vtkruppertmesh.__file__)))
    check(found == os.path.realpath(expected_folder),
          "vtkruppertmesh imported from %s, expected %s" % (found, expected_folder))
    clash = importlib.machinery.PathFinder.find_spec("ruppertmesh", [expected_folder])
    check(clash is None, "%s also holds a package ruppertmesh (%s), which would hide the pip package"
          % (expected_folder, clash and clash.origin))
    print("vtkruppertmesh %s from %s" % (vtkruppertmesh.__version__, vtkruppertmesh.__file__))


def check_square_with_hole():
    bound, max_area = 30.0, 0.05
    hole = (1.5, 2.5)
    mesher = vtkRuppertMeshFilter()
    mesher.SetInputData(polygons([
        [(0, 0), (4, 0), (4, 4), (0, 4)],
        [(hole[0], hole[0]), (hole[1], hole[0]), (hole[1], hole[1]), (hole[0], hole[1])],
    ]))
    mesher.SetMinimumAngle(bound)
    mesher.SetMaximumArea(max_area)
    mesher.Update()
    mesh = mesher.GetOutput()
    check(isinstance(mesh, vtkUnstructuredGrid), "GetOutput() is %r, not a vtkUnstructuredGrid" % mesh)
    cells = mesh.GetNumberOfCells()
    domain_area = 16.0 - 1.0
    check(cells >= domain_area / max_area, "%d triangles, fewer than area / maximum area" % cells)

    total_area, smallest, largest, in_hole, not_triangles = 0.0, 180.0, 0.0, 0, 0
    for cell in range(cells):
        if mesh.GetCellType(cell) != VTK_TRIANGLE:
            not_triangles += 1
            continue
        corners = triangle_corners(mesh, cell)
        angles = angles_degrees(corners)
        smallest, largest = min(smallest, *angles), max(largest, *angles)
        total_area += area(corners)
        check(area(corners) <= max_area * (1 + 1e-12), "triangle %d has area %g" % (cell, area(corners)))
        cx = sum(c[0] for c in corners) / 3.0
        cy = sum(c[1] for c in corners) / 3.0
        if hole[0] < cx < hole[1] and hole[0] < cy < hole[1]:
            in_hole += 1
    check(not_triangles == 0, "%d cells are not triangles" % not_triangles)
    check(smallest >= bound - 1e-9, "smallest angle %.6f below the bound %g" % (smallest, bound))
    check(largest <= 180.0 - 2.0 * bound + 1e-9, "largest angle %.6f above 180 - 2 * bound" % largest)
    check(abs(total_area - domain_area) <= 1e-9 * domain_area,
          "triangle areas add up to %.12g, not %g" % (total_area, domain_area))
    check(in_hole == 0, "%d triangles in the hole" % in_hole)

    min_angle = mesh.GetCellData().GetArray("MinAngle")
    check(min_angle is not None, "no MinAngle cell array")
    if min_angle is not None:
        low, high = min_angle.GetRange()
        check(abs(low - smallest) <= 1e-6, "MinAngle starts at %.6f, the corners say %.6f" % (low, smallest))
        check(high <= 60.0 + 1e-9, "MinAngle reaches %.6f, above 60 degrees" % high)
        print("square with a hole: %d triangles, MinAngle %.3f to %.3f" % (cells, low, high))


def stated_area(poly_file):
    with open(poly_file) as lines:
        for line in lines:
            if line.startswith("# area:"):
                return float(line.split(":", 1)[1])
    raise SystemExit("%s has no '# area:' line" % poly_file)


def check_reader_pipeline(data_dir):
    poly_file = os.path.join(data_dir, "letter-a.poly")
    reader = vtkTrianglePolyReader()
    reader.SetFileName(poly_file)
    mesher = vtkRuppertMeshFilter()
    mesher.SetInputConnection(reader.GetOutputPort())
    mesher.SetMinimumAngle(25.0)
    mesher.Update()
    check(reader.GetOutput().GetNumberOfLines() > 0, "the reader read no segments from %s" % poly_file)
    mesh = mesher.GetOutput()
    cells = mesh.GetNumberOfCells()
    check(cells > 0, "letter-a.poly gave no triangles")
    total = sum(area(triangle_corners(mesh, cell)) for cell in range(cells))
    expected = stated_area(poly_file)
    check(abs(total - expected) <= 1e-9 * expected,
          "letter-a.poly: triangle areas add up to %.12g, the file says %.12g" % (total, expected))
    print("letter-a.poly: %d triangles, area %.6f" % (cells, total))


def check_bad_input():
    mesher = vtkRuppertMeshFilter()
    mesher.SetInputData(polygons([[(0, 0), (1, 0), (2, 0)]]))
    # An ErrorEvent observer gets the filter's error instead of the terminal.
    errors = []
    mesher.AddObserver("ErrorEvent", lambda caller, event: errors.append(event))
    mesher.Update()
    check(len(errors) == 1, "collinear input: %d errors reported, expected 1" % len(errors))
    check(mesher.GetOutput().GetNumberOfCells() == 0, "collinear input gave cells")


def main():
    if len(sys.argv) != 3:
        raise SystemExit("usage: TestPythonPackage.py <folder holding vtkruppertmesh> <Data directory>")
    check_package_location(sys.argv[1])
    check_square_with_hole()
    check_reader_pipeline(sys.argv[2])
    check_bad_input()
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
