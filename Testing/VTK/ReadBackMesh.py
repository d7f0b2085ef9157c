# ReadBackMesh.py — the .vtu that ruppert-mesh writes must open in this
# machine's ParaView: read it with VTK's XML reader (as File > Open does) and
# compare with the statistics the tool reported.
#
#   pvpython ReadBackMesh.py RUPPERT_MESH INPUT.poly WORK_DIR
import json
import os
import subprocess
import sys

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

tool, poly, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
mesh = os.path.join(work, "mesh.vtu")
stats = os.path.join(work, "stats.json")
subprocess.run([tool, poly, mesh, "-q", "30", "--stats", stats, "--quiet"], check=True)
with open(stats) as f:
    expected = json.load(f)

reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(mesh)
reader.Update()
grid = reader.GetOutput()
problems = []
if grid.GetNumberOfCells() != expected["triangles"]:
    problems.append("cells read back: %d, triangles reported: %d" % (grid.GetNumberOfCells(), expected["triangles"]))
if grid.GetNumberOfPoints() != expected["output_vertices"]:
    problems.append("points read back: %d, vertices reported: %d" % (grid.GetNumberOfPoints(), expected["output_vertices"]))
min_angle = grid.GetCellData().GetArray("MinAngle")
if min_angle is None:
    problems.append("no MinAngle array")
elif min_angle.GetRange()[0] < 30.0 - 1e-9 and expected["triangles_below_bound_at_small_input_angles"] == 0:
    problems.append("MinAngle below the bound: %g" % min_angle.GetRange()[0])
if problems:
    print("FAIL: " + "; ".join(problems))
    sys.exit(1)
print("read back %d triangles from %s" % (grid.GetNumberOfCells(), mesh))
