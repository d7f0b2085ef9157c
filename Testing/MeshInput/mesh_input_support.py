"""What the pvpython tests of Testing/MeshInput share: a check list, the
cells of a grid, and the independent verifier (verify-mesh) on a mesh with
the input's points (every one must be a mesh vertex) and its constraint
segments."""

import os
import subprocess

from vtkmodules.vtkCommonCore import vtkIdList


class Checks:
    """Prints every check; failures keeps the ones that failed."""

    def __init__(self):
        self.failures = []

    def __call__(self, condition, message):
        print(("ok    " if condition else "FAIL  ") + message)
        if not condition:
            self.failures.append(message)
        return condition


def triangles_of(mesh):
    """Every cell of mesh as a tuple of its point ids."""
    ids = vtkIdList()
    result = []
    for c in range(mesh.GetNumberOfCells()):
        mesh.GetCellPoints(c, ids)
        result.append(tuple(ids.GetId(k) for k in range(ids.GetNumberOfIds())))
    return result


def verify(check, verifier, work, mesh, input_points, input_segments, what, min_angle=0.0, max_area=0.0,
           expected_area=None):
    """verify-mesh on mesh (z = 0): a valid triangulation holding every input
    point as a vertex and every input segment as a chain of edges, the angle
    and area bounds met, the area expected_area (when given)."""
    lines = ["points %d" % mesh.GetNumberOfPoints()]
    lines += ["%r %r" % mesh.GetPoint(i)[:2] for i in range(mesh.GetNumberOfPoints())]
    tris = triangles_of(mesh)
    lines.append("triangles %d" % len(tris))
    lines += ["%d %d %d" % t for t in tris]
    lines.append("input-points %d" % len(input_points))
    lines += ["%r %r" % tuple(p[:2]) for p in input_points]
    lines.append("input-segments %d" % len(input_segments))
    lines += ["%d %d" % s for s in input_segments]
    lines.append("min-angle %r" % min_angle)
    lines.append("max-area %r" % max_area)
    if expected_area is not None:
        lines.append("expected-area %r" % expected_area)
    name = os.path.join(work, what.replace(" ", "_").replace("/", "_") + ".verify.txt")
    with open(name, "w") as stream:
        stream.write("\n".join(lines) + "\n")
    result = subprocess.run([verifier, name], capture_output=True, text=True)
    check(result.returncode == 0, "%s: verify-mesh passes: %s" % (what, result.stdout.strip().replace("\n", " | ")[:400]))
