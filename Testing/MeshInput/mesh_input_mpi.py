"""Mesh input under MPI: an unstructured grid read in pieces is gathered and
refined as one, the same mesh as one process makes; a 3D cell on one rank is
an error on every rank, no rank left waiting.

    [mpiexec -n N] pvbatch mesh_input_mpi.py PLUGIN MESH.vtu BAD.vtu COUNT_FILE
With one process the mesh's triangle count is written to COUNT_FILE; with
more it must be the same (the field data Triangles, the whole mesh's count,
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


def mesh_of(path):
    mesh = RuppertMesh(Input=XMLUnstructuredGridReader(FileName=[path]))  # noqa: F405
    mesh.MinimumAngle = 30.0
    mesh.MaximumArea = 0.002
    mesh.UpdatePipeline()
    out = mesh.GetClientSideObject().GetOutput()
    field = out.GetFieldData().GetArray("Triangles")
    ghosts = out.GetCellData().GetArray("vtkGhostType")
    own = sum(1 for c in range(out.GetNumberOfCells()) if not ghosts or ghosts.GetValue(c) == 0)
    return out, (int(field.GetValue(0)) if field else 0), own


out, whole, own = mesh_of(good)
check(whole > 0 and own > 0, "%d ranks: the grid meshed, %d triangles, %d of them this rank's" % (ranks, whole, own))
if ranks == 1:
    with open(count_file, "w") as stream:
        stream.write("%d\n" % whole)
else:
    expected = int(open(count_file).read()) if os.path.exists(count_file) else -1
    check(whole == expected, "the same mesh as one process (%d triangles, one process %d)" % (whole, expected))
    check(own < whole, "rank 0 keeps its piece only (%d of %d)" % (own, whole))

out, whole, own = mesh_of(bad)
check(out.GetNumberOfCells() == 0, "a 3D cell: an empty output, no rank left waiting")
if failures:
    sys.exit(1)
