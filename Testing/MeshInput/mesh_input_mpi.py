"""Mesh input under MPI: an unstructured grid read in pieces is gathered and
refined as one, the same mesh as one process makes; so is a multiblock of
two adjoining squares (GroupDatasets of two Delaunay2D Planes, a region a
block), and so is the filter's own output refined again; a 3D cell on one rank, or a block of another type, is an error on
every rank, no rank left waiting.

    [mpiexec -n N] pvbatch mesh_input_mpi.py PLUGIN MESH.vtu BAD.vtu COUNT_FILE
With one process the meshes' triangle counts are written to COUNT_FILE; with
more they must be the same (the field data Triangles, the whole mesh's count,
on every rank; rank 0 keeps a piece of it). pvbatch runs the script on
rank 0, the other ranks serve its proxies.
Exits 1 when a check fails.
"""
import os
import sys

from paraview.simple import *  # noqa: F403
from vtkmodules.vtkParallelCore import vtkMultiProcessController

plugin, good, bad, count_file = sys.argv[1:5]
LoadPlugin(plugin, ns=globals())  # noqa: F405
controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
ranks = controller.GetNumberOfProcesses() if controller else 1
failures = []


def check(condition, message):
    print(("ok    " if condition else "FAIL  ") + "rank %d: %s" % (rank, message), flush=True)
    if not condition:
        failures.append(message)


def mesh_of(source):
    mesh = RuppertMesh(Input=source)  # noqa: F405
    mesh.MinimumAngle = 30.0
    mesh.MaximumArea = 0.002
    mesh.UpdatePipeline()
    out = mesh.GetClientSideObject().GetOutput()
    field = out.GetFieldData().GetArray("Triangles")
    ghosts = out.GetCellData().GetArray("vtkGhostType")
    own = sum(1 for c in range(out.GetNumberOfCells()) if not ghosts or ghosts.GetValue(c) == 0)
    return out, (int(field.GetValue(0)) if field else 0), own


squares = [Delaunay2D(Input=Plane(Origin=[x0, 0, 0], Point1=[x0 + 1, 0, 0], Point2=[x0, 1, 0],  # noqa: F405
                                   XResolution=4, YResolution=4)) for x0 in (0.0, 1.0)]
counts = []
# The filter's own output (a part on each rank, ghost cells and the points on
# the parts' borders repeated) refined again with a quarter of its area bound.
# A Plane (all on rank 0) triangulated: 800 triangles.
coarse = RuppertMesh(Input=Triangulate(Input=Plane(XResolution=20, YResolution=20)),  # noqa: F405
                     MinimumAngle=30.0)
coarse.UpdatePipeline()  # as a user who looked at it first: its parts then carry a layer of ghost cells
for what, source in (("the grid", XMLUnstructuredGridReader(FileName=[good])),  # noqa: F405
                     ("two grouped squares", GroupDatasets(Input=squares)),  # noqa: F405
                     ("the filter's own output", coarse)):
    out, whole, own = mesh_of(source)
    check(whole > 0 and own > 0, "%d ranks: %s meshed, %d triangles, %d of them this rank's" % (ranks, what, whole, own))
    counts.append(whole)
    if ranks > 1:
        check(own < whole, "%s: rank 0 keeps its piece only (%d of %d)" % (what, own, whole))
if ranks == 1:
    with open(count_file, "w") as stream:
        stream.write(" ".join("%d" % n for n in counts) + "\n")
else:
    expected = [int(n) for n in open(count_file).read().split()] if os.path.exists(count_file) else []
    check(counts == expected, "the same meshes as one process (%s triangles, one process %s)" % (counts, expected))

out, whole, own = mesh_of(XMLUnstructuredGridReader(FileName=[bad]))  # noqa: F405
check(out.GetNumberOfCells() == 0, "a 3D cell: an empty output, no rank left waiting")
image = Wavelet(WholeExtent=[0, 4, 0, 4, 0, 0])  # noqa: F405
out, whole, own = mesh_of(GroupDatasets(Input=[squares[0], image]))  # noqa: F405
check(out.GetNumberOfCells() == 0, "an image block: an empty output, no rank left waiting")
if failures:
    sys.exit(1)
