"""pvpython, started with PV_PLUGIN_PATH set and without LoadPlugin: the
plugin is loaded at start-up, paraview.simple has its functions, and
OpenDataFile + RuppertMesh work.

    PV_PLUGIN_PATH=<dir holding RuppertMesh/> pvpython TestPluginPath.py FILE.poly
"""

import sys

import paraview.simple as simple
from paraview import servermanager

missing = [name for name in ("RuppertMesh", "TrianglePSLGReader") if not hasattr(simple, name)]
if missing:
    sys.exit("FAILED: paraview.simple lacks %s: the plugin was not loaded from "
             "PV_PLUGIN_PATH" % missing)

reader = simple.OpenDataFile(sys.argv[1])
if reader is None or reader.GetXMLName() != "TrianglePolyReader":
    sys.exit("FAILED: OpenDataFile did not pick the Triangle PSLG reader")
mesh = servermanager.Fetch(simple.RuppertMesh(Input=reader, MinimumAngle=25))
if not mesh.IsA("vtkUnstructuredGrid") or mesh.GetNumberOfCells() == 0:
    sys.exit("FAILED: RuppertMesh gave no triangles")
print("loaded from PV_PLUGIN_PATH: %d triangles" % mesh.GetNumberOfCells())
