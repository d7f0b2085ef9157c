"""pvpython_both_packages.py - the two Python packages of RuppertMesh in one
interpreter (ctest Python.BothPackages, issue 20): the build's VTK wrapping
`vtkruppertmesh` (cmake/RuppertMeshPython.cmake) and the pip package
`ruppertmesh` (python/, from the venv of python_venv.py).

    pvpython pvpython_both_packages.py BUILD_SITE_PACKAGES VENV_SITE_PACKAGES DATA_DIR

BUILD_SITE_PACKAGES is put first on sys.path (as PYTHONPATH would), the venv's
site-packages last (as pvpython_adapter.py does, so that ParaView's vtkmodules
and numpy are the ones used): the order in which the old package of the same
name `ruppertmesh` in the build tree hid the pip package. Checks:
  - `ruppertmesh` comes from the venv and is the pip package (mesh,
    triangulate, read_poly, the vtk adapter); `vtkruppertmesh` comes from the
    build tree and is the VTK wrapping (vtkRuppertMeshFilter,
    vtkTrianglePolyReader);
  - neither folder holds a package of the other's name, so no order of the two
    on sys.path hides one;
  - both mesh Data/letter-a.poly (vtkTrianglePolyReader -> vtkRuppertMeshFilter
    at 20 degrees; ruppertmesh.mesh on read_poly's arrays with the file's hole
    points under the seeds rule): the same number of triangles, and areas
    adding up to the file's `# area:` header.

Exit 0 when every check passes, 1 otherwise, 77 ("SKIPPED: ...") when the venv
is not there or its ruppertmesh cannot load in pvpython.
"""

import importlib.machinery
import os
import sys


def under(path, folder):
    return os.path.realpath(path).startswith(os.path.realpath(folder) + os.sep)


def main():
    build_site, venv_site, data = sys.argv[1:4]
    if not os.path.isdir(venv_site):
        print("SKIPPED: no venv site-packages at %s" % venv_site)
        return 77
    sys.path.insert(0, build_site)
    sys.path.append(venv_site)
    failures = []

    def check(condition, message):
        if not condition:
            failures.append(message)
            print("FAIL: " + message)

    for name, folder, other in (("ruppertmesh", build_site, "the VTK wrapping's folder"),
                                ("vtkruppertmesh", venv_site, "the pip package's venv")):
        spec = importlib.machinery.PathFinder.find_spec(name, [folder])
        check(spec is None, "%s holds a package %s (%s): %s" % (other, name, spec and spec.origin, folder))

    try:
        import ruppertmesh
    except ImportError as error:
        print("SKIPPED: pvpython (Python %d.%d) cannot import the venv's ruppertmesh: %s"
              % (sys.version_info[0], sys.version_info[1], error))
        return 77
    import vtkruppertmesh

    check(under(ruppertmesh.__file__, venv_site),
          "ruppertmesh imported from %s, not from the venv %s" % (ruppertmesh.__file__, venv_site))
    check(under(vtkruppertmesh.__file__, build_site),
          "vtkruppertmesh imported from %s, not from the build tree %s" % (vtkruppertmesh.__file__, build_site))
    for name in ("mesh", "triangulate", "read_poly", "MeshResult"):
        check(hasattr(ruppertmesh, name), "ruppertmesh has no %s: not the pip package" % name)
    check(not hasattr(ruppertmesh, "vtkRuppertMeshFilter"), "ruppertmesh has vtkRuppertMeshFilter")
    for name in ("vtkRuppertMeshFilter", "vtkTrianglePolyReader"):
        check(hasattr(vtkruppertmesh, name), "vtkruppertmesh has no %s: not the VTK wrapping" % name)
    check(not hasattr(vtkruppertmesh, "mesh"), "vtkruppertmesh has the pip package's mesh()")
    import ruppertmesh.vtk  # the pip package's adapter, on ParaView's vtkmodules
    check(callable(getattr(ruppertmesh.vtk, "mesh", None)), "ruppertmesh.vtk.mesh is missing")

    path = os.path.join(data, "letter-a.poly")
    reader = vtkruppertmesh.vtkTrianglePolyReader()
    reader.SetFileName(path)
    mesher = vtkruppertmesh.vtkRuppertMeshFilter()
    mesher.SetInputConnection(reader.GetOutputPort())
    mesher.SetMinimumAngle(20.0)
    mesher.Update()
    grid = mesher.GetOutput()
    tri = ruppertmesh.read_poly(path)
    result = ruppertmesh.mesh(tri["vertices"], tri.get("segments"), tri.get("holes"), min_angle=20.0,
                              hole_rule="seeds")
    expected = None
    with open(path) as f:
        for line in f:
            if line.startswith("# area:"):
                expected = float(line.split(":", 1)[1])
    area_filter = sum(grid.GetCellData().GetArray("Area").GetValue(i) for i in range(grid.GetNumberOfCells()))
    area_pip = float(result.area.sum())
    check(grid.GetNumberOfCells() > 0, "vtkRuppertMeshFilter made no triangles")
    check(grid.GetNumberOfCells() == len(result.triangles),
          "vtkRuppertMeshFilter made %d triangles, ruppertmesh.mesh %d" % (grid.GetNumberOfCells(),
                                                                           len(result.triangles)))
    for face, area in (("vtkRuppertMeshFilter", area_filter), ("ruppertmesh.mesh", area_pip)):
        check(expected is not None and abs(area - expected) <= 1e-9 * expected,
              "%s: area %.17g, the file says %r" % (face, area, expected))
    print("ruppertmesh %s from %s\nvtkruppertmesh %s from %s\nletter-a.poly: %d and %d triangles"
          % (getattr(ruppertmesh, "__version__", "?"), ruppertmesh.__file__, vtkruppertmesh.__version__,
             vtkruppertmesh.__file__, grid.GetNumberOfCells(), len(result.triangles)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
