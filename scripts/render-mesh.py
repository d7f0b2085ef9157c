# render-mesh.py — draw a RuppertMesh output coloured by MinAngle into a PNG.
#
#   xvfb-run -a -s "-screen 0 1280x1024x24" pvpython scripts/render-mesh.py MESH.vtu OUT.png
#
# Debian's ParaView renders through X only, hence Xvfb on a headless machine.
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, OpenDataFile,
                             ResetCamera, SaveScreenshot, Show)

mesh_path, png_path = sys.argv[1], sys.argv[2]
mesh = OpenDataFile(mesh_path)
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 900]
view.OrientationAxesVisibility = 0
display = Show(mesh, view)
display.SetRepresentationType("Surface With Edges")
display.EdgeColor = [0.1, 0.1, 0.1]
ColorBy(display, ("CELLS", "MinAngle"))
lut = GetColorTransferFunction("MinAngle")
lut.ApplyPreset("Viridis (matplotlib)", True)
lut.RescaleTransferFunction(0.0, 60.0)
display.SetScalarBarVisibility(view, True)
view.InteractionMode = "2D"
ResetCamera(view)
SaveScreenshot(png_path, view, ImageResolution=[1200, 900])
print("picture written to " + png_path)
