"""pvbatch (--symmetric under mpiexec, or plain pvbatch for the reference):
one case of the Ruppert Mesh filter on distributed input, each rank writing
its piece of the mesh (and rank 0 the input PSLG) for check_parallel.py.

    [mpiexec -np N] pvbatch [--symmetric] parallel_case.py PLUGIN DATA CASE OUTDIR GHOSTS [THREADS]

CASE:
  slice   Sphere (64 x 64) -> Slice (normal z) -> Ruppert Mesh (25 degrees):
          under MPI every rank's slice is an open arc of the circle
  poly    Data/letter-a.poly (the reader gives everything to rank 0, the
          other ranks have empty input) at 30 degrees, area bound 0.05
  bounded the unit square with a square hole (rank 0's piece) at 30 degrees
          and an area bound for ~70 000 triangles: refinement in parts,
          each rank refining its own (the reference: as many threads)
  error   a Programmable Source whose rank 1 piece has a NaN point: every
          rank must report it and give an empty output, none may hang
Each rank asks for piece rank of N with GHOSTS ghost levels and writes
OUTDIR/piece-<rank>.vtu (binary inline: Debian's expat cannot read raw
appended data) and OUTDIR/status-<rank>.txt (cells, errors).
"""

import os
import sys

import square_hole  # noqa: E402 (this script's folder is on sys.path)
from paraview.simple import LoadPlugin, OpenDataFile, ProgrammableSource, Slice, Sphere

from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter
from vtkmodules.vtkParallelCore import vtkMultiProcessController

plugin, data, case, outdir, ghosts = sys.argv[1:6]
ghosts = int(ghosts)
threads = int(sys.argv[6]) if len(sys.argv) > 6 else 1  # the reference run of "bounded": as many threads as ranks
LoadPlugin(plugin, remote=False, ns=globals())
controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
ranks = controller.GetNumberOfProcesses() if controller else 1
os.makedirs(outdir, exist_ok=True)

if case == "slice":
    pipeline_input = Slice(Input=Sphere(ThetaResolution=64, PhiResolution=64))
    pipeline_input.SliceType.Normal = [0, 0, 1]
    mesh = RuppertMesh(Input=pipeline_input, MinimumAngle=25)
elif case == "poly":
    pipeline_input = OpenDataFile(os.path.join(data, "letter-a.poly"))
    mesh = RuppertMesh(Input=pipeline_input, MinimumAngle=30, MaximumArea=0.05)
elif case == "bounded":
    # A size bound large enough for refinement in parts across the ranks:
    # the unit square with a square hole (a hole point, as a seed vertex),
    # given on rank 0 only.
    pipeline_input = ProgrammableSource(OutputDataSetType="vtkPolyData", Script=square_hole.SCRIPT)
    mesh = RuppertMesh(Input=pipeline_input, MinimumAngle=30, MaximumArea=2e-5, NumberOfThreads=threads)
elif case == "error":
    pipeline_input = ProgrammableSource(OutputDataSetType="vtkPolyData", Script="""
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray
from vtkmodules.vtkParallelCore import vtkMultiProcessController
c = vtkMultiProcessController.GetGlobalController()
r = c.GetLocalProcessId() if c else 0
points = vtkPoints()
lines = vtkCellArray()
x0 = 2.0 * r
corners = [(x0, 0), (x0 + 1, 0), (x0 + 1, 1), (x0, 1)]
if r == 1:
    corners[2] = (float("nan"), 1)
ids = [points.InsertNextPoint(x, y, 0) for x, y in corners]
lines.InsertNextCell(5, ids + ids[:1])
out = self.GetPolyDataOutput()
out.SetPoints(points)
out.SetLines(lines)
""")
    mesh = RuppertMesh(Input=pipeline_input, MinimumAngle=25)
else:
    sys.exit("unknown case " + case)

algorithm = mesh.GetClientSideObject()
errors = []


@calldata_type(VTK_STRING)
def on_error(obj, event, message):
    errors.append(message.strip().splitlines()[-1])


algorithm.AddObserver(vtkCommand.ErrorEvent, on_error)
algorithm.UpdatePiece(rank, ranks, ghosts)
piece = algorithm.GetOutputDataObject(0)

writer = vtkXMLUnstructuredGridWriter()
writer.SetDataModeToBinary()  # inline base64, never raw appended data
writer.SetInputData(piece)
writer.SetFileName(os.path.join(outdir, "piece-%d.vtu" % rank))
writer.Write()
with open(os.path.join(outdir, "status-%d.txt" % rank), "w") as stream:
    stream.write("ranks %d\ncells %d\nerrors %d\n" % (ranks, piece.GetNumberOfCells(), len(errors)))
    for message in errors:
        stream.write("error %s\n" % message)

if case != "error":
    # Each rank's piece of the input too, for the verifier.
    poly = pipeline_input.GetClientSideObject().GetOutputDataObject(0)
    if poly.GetNumberOfPoints() > 0:
        input_writer = vtkXMLPolyDataWriter()
        input_writer.SetDataModeToBinary()
        input_writer.SetInputData(poly)
        input_writer.SetFileName(os.path.join(outdir, "input-%d.vtp" % rank))
        input_writer.Write()
print("rank %d of %d: %d cells, %d errors" % (rank, ranks, piece.GetNumberOfCells(), len(errors)))
