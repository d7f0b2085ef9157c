"""paraview_faces.py - the parity suite's faces that live in pvpython (run by
run_parity.py, not by ctest directly):

  plugin  the ParaView plugin: LoadPlugin, OpenDataFile (the plugin's
          TrianglePSLGReader for .poly, ParaView's XML reader for .vtp),
          paraview.simple.RuppertMesh with the case's properties,
          servermanager.Fetch;
  vtk     the pip package's ruppertmesh.vtk.mesh(polydata) on ParaView's own
          VTK (the venv's site-packages appended to sys.path, as
          Testing/Python/pvpython_adapter.py does). Its polydata is what the
          file holds: for .poly the points (z = 0) and one line per segment,
          from ruppertmesh.read_poly, with the file's hole points and region
          seeds as keywords; for .vtp the file as ParaView's reader gives it.
  graph   for .vtp inputs, ruppertmesh.vtk.planar_graph of the polydata (the
          points and segments the array faces mesh() and triangulate() get).

    pvpython paraview_faces.py PLUGIN VENV_SITE_PACKAGES JOBS.json

JOBS.json is a list of {"face", "input", "output", "options"}: options are
plugin properties for "plugin", ruppertmesh.mesh() keywords for "vtk". Each
output is an .npz with points (n, 3) float64 and triangles (m, 3) int64 (for
"graph": points (n, 2), segments (k, 2)). A job that fails writes an .npz
with the key error (its message); the script exits 0 unless it cannot start.
"""

import json
import os
import sys
import time


def fail(path, message, np):
    np.savez(path, error=np.array(message))


def main():
    plugin, venv_site, jobs_path = sys.argv[1:4]
    sys.path.append(venv_site)
    import numpy as np
    from paraview import servermanager
    from paraview import simple
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

    import ruppertmesh
    import ruppertmesh.vtk

    with open(jobs_path) as f:
        jobs = json.load(f)
    # (LoadPlugin fills ns only when it is truthy: an empty dict is not.)
    namespace = {"__name__": "parity"}
    simple.LoadPlugin(plugin, remote=False, ns=namespace)
    timings = {}

    def grid_arrays(grid):
        points = numpy_support.vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64).reshape(-1, 3)
        cells = grid.GetCells()
        offsets = numpy_support.vtk_to_numpy(cells.GetOffsetsArray())
        if np.any(np.diff(offsets) != 3):
            raise ValueError("a cell that is not a triangle")
        triangles = numpy_support.vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64).reshape(-1, 3)
        return points, triangles

    def read_vtp(path):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(path)
        reader.Update()
        return reader.GetOutput()

    def poly_polydata(path):
        tri = ruppertmesh.read_poly(path)
        xy = np.asarray(tri["vertices"], dtype=np.float64)
        polydata = vtkPolyData()
        points = vtkPoints()
        points.SetData(numpy_support.numpy_to_vtk(np.column_stack([xy, np.zeros(len(xy))]), deep=1))
        polydata.SetPoints(points)
        lines = vtkCellArray()
        for a, b in np.asarray(tri.get("segments", np.zeros((0, 2))), dtype=np.int64).reshape(-1, 2):
            lines.InsertNextCell(2)
            lines.InsertCellPoint(int(a))
            lines.InsertCellPoint(int(b))
        polydata.SetLines(lines)
        # Every vertex of the file is a point of the PSLG (as
        # vtkTrianglePolyReader makes them: vertex cells), isolated or not.
        verts = vtkCellArray()
        for i in range(len(xy)):
            verts.InsertNextCell(1)
            verts.InsertCellPoint(i)
        polydata.SetVerts(verts)
        return polydata, tri

    for job in jobs:
        face, source, output, options = job["face"], job["input"], job["output"], job.get("options", {})
        start = time.time()
        try:
            if face == "plugin":
                reader = simple.OpenDataFile(source)
                mesher = namespace["RuppertMesh"](Input=reader)
                for name, value in options.items():
                    setattr(mesher, name, value)
                grid = servermanager.Fetch(mesher)
                points, triangles = grid_arrays(grid)
                simple.Delete(mesher)
                simple.Delete(reader)
                del mesher, reader
            elif face == "vtk":
                kwargs = dict(options)
                if source.endswith(".poly"):
                    polydata, tri = poly_polydata(source)
                    for key in ("holes", "regions"):
                        if tri.get(key) is not None and len(tri[key]):
                            kwargs[key] = tri[key]
                else:
                    polydata = read_vtp(source)
                points, triangles = grid_arrays(ruppertmesh.vtk.mesh(polydata, **kwargs))
            elif face == "graph":
                points3d, segments, _ = ruppertmesh.vtk.planar_graph(read_vtp(source))
                np.savez(output, points=points3d[:, :2].copy(), segments=segments)
                continue
            else:
                raise ValueError("unknown face %r" % face)
            if len(triangles) == 0:
                raise ValueError("no triangles")
            np.savez(output, points=points, triangles=triangles)
        except Exception as error:  # one bad job must not hide the others
            fail(output, "%s: %s" % (type(error).__name__, error), np)
        timings[face] = timings.get(face, 0.0) + time.time() - start
    print("pvpython faces: %s" % ", ".join("%s %.1f s" % item for item in sorted(timings.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
