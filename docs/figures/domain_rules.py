"""docs/figures/domain_rules.py - the picture of docs/domain.md and the README:
which faces of a PSLG are meshed, on three inputs users have.

    Testing/xvfb-run-free.sh pvpython docs/figures/domain_rules.py build/lib/paraview-5.11/plugins/RuppertMesh/RuppertMesh.so Data docs/images/domain-rules.png

1. Data/real-africa-countries.poly: 51 countries sharing borders, landlocked
   ones and the enclave Lesotho; a region seed in every country: coloured by
   Region.
2. A coast with a lake holding an island, given as three VTK polylines
   without any seed: nesting makes the lake a hole and the island land.
3. Data/real-glyph-b-serif.poly: the counters of a "B".
Each is meshed at 28 degrees (HoleDetection Auto) and drawn with its edges.
"""

import math
import os
import sys

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, LoadPlugin, OpenDataFile,
                             ProgrammableSource, ResetCamera, SaveScreenshot, Show, Text)

from vtkmodules.vtkFiltersCore import vtkImageAppend
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

plugin, data, png_path = sys.argv[1], sys.argv[2], sys.argv[3]
LoadPlugin(plugin, remote=False, ns=globals())
PANEL = [600, 600]

lake = ProgrammableSource(OutputDataSetType="vtkPolyData", Script="""
import math
import os
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray
points = vtkPoints()
lines = vtkCellArray()
def loop(cx, cy, r, wobble, n):
    ids = []
    for k in range(n):
        t = 2 * math.pi * k / n
        rr = r * (1 + wobble * math.sin(3 * t) + 0.5 * wobble * math.cos(5 * t))
        ids.append(points.InsertNextPoint(cx + rr * math.cos(t), cy + rr * math.sin(t), 0))
    lines.InsertNextCell(n + 1, ids + ids[:1])
loop(0, 0, 10, 0.12, 90)      # the coast
loop(1, 0.5, 5.5, 0.15, 60)   # a lake in the land
loop(2, 1, 2, 0.2, 30)        # an island in the lake
out = self.GetPolyDataOutput()
out.SetPoints(points)
out.SetLines(lines)
""")

panels = [
    (OpenDataFile(data + "/real-africa-countries.poly"), "Region", "a map: 51 countries share borders"),
    (lake, None, "a lake with an island (no seeds)"),
    (OpenDataFile(data + "/real-glyph-b-serif.poly"), None, "a letter's counters"),
]
# The Programmable Source runs its script in __main__ (after a star import of
# numpy_interface.algorithms), so the panels are drawn inside a function whose
# names nothing can overwrite.
def draw_panels():
    files = []
    for index, (source, colour, title) in enumerate(panels):
        view = CreateView("RenderView")
        view.ViewSize = PANEL
        view.OrientationAxesVisibility = 0
        view.Background = [1, 1, 1]
        try:
            view.UseColorPaletteForBackground = 0
        except AttributeError:
            pass
        mesh = RuppertMesh(Input=source, MinimumAngle=28 if colour is None else 20)
        display = Show(mesh, view)
        display.SetRepresentationType("Surface With Edges")
        display.EdgeColor = [0.15, 0.15, 0.15]
        if colour:
            ColorBy(display, ("CELLS", colour))
            lut = GetColorTransferFunction(colour)
            lut.ApplyPreset("Turbo", True)
            lut.AutomaticRescaleRangeMode = "Never"
            lut.RescaleTransferFunction(1.0, 51.0)
            display.SetRepresentationType("Surface")  # 27 000 triangles: edges would hide the colours
            display.SetScalarBarVisibility(view, False)
        else:
            display.ColorArrayName = [None, ""]
            display.AmbientColor = display.DiffuseColor = [0.55, 0.75, 0.55]
        label = Text(Text=title)
        label_display = Show(label, view)
        label_display.Color = [0, 0, 0]
        label_display.FontSize = 22
        label_display.WindowLocation = "Upper Center"
        view.InteractionMode = "2D"
        ResetCamera(view)
        view.CameraParallelScale *= 1.12
        name = "%s.panel%d.png" % (png_path, index)
        SaveScreenshot(name, view, ImageResolution=PANEL)
        files.append(name)
    return files


files = draw_panels()

append = vtkImageAppend()
append.SetAppendAxis(0)
readers = []
for name in files:
    reader = vtkPNGReader()
    reader.SetFileName(name)
    reader.Update()
    readers.append(reader)
    append.AddInputConnection(reader.GetOutputPort())
writer = vtkPNGWriter()
writer.SetFileName(png_path)
writer.SetInputConnection(append.GetOutputPort())
writer.Write()
import os
for name in files:
    os.remove(name)
print("picture written to " + png_path)
