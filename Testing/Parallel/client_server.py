"""pvpython: the Ruppert Mesh filter the way ParaView users run it in
parallel: a server `mpiexec -np 2 pvserver --server-port=P` on localhost, this
client connected to it (what the GUI's File > Connect does), the plugin loaded
on the server, Sphere -> Slice -> Ruppert Mesh, the mesh fetched back.

    pvpython client_server.py PLUGIN MPIEXEC PVSERVER WORKDIR

Checks: the fetched mesh has the triangles of the same pipeline run in this
client's own builtin session (one process), its points carry GlobalIds that
join the two ranks' pieces into one mesh the independent verifier passes
(RUPPERT_VERIFY_MESH), both ranks hold triangles (ProcessId), and the
parallel writer's .pvtu (binary inline data: Debian's expat cannot read raw
appended data) reads back with all the triangles.
"""

import os
import socket
import subprocess
import sys
import time

from paraview import servermanager
from paraview.simple import (Connect, Disconnect, LoadPlugin, OpenDataFile, ProcessIdScalars, SaveData, Slice,
                             Sphere)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Plugin"))
import plugin_test_support as support  # noqa: E402

from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import VTK_TRIANGLE, vtkUnstructuredGrid  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkAppendFilter, vtkAppendPolyData  # noqa: E402

plugin, mpiexec, pvserver, workdir = sys.argv[1:5]
os.makedirs(workdir, exist_ok=True)
failures = support.Failures()


def pipeline():
    source = Slice(Input=Sphere(ThetaResolution=64, PhiResolution=64))
    source.SliceType.Normal = [0, 0, 1]
    return source, RuppertMesh(Input=source, MinimumAngle=25)


# The reference: the same pipeline in this process.
LoadPlugin(plugin, remote=False, ns=globals())
_, reference_mesh = pipeline()
reference = support.fetch(reference_mesh)
reference_cells = reference.GetNumberOfCells()

with socket.socket() as probe:
    probe.bind(("localhost", 0))
    port = probe.getsockname()[1]
# pvpython is an MPI singleton itself: its Open MPI variables would make the
# child mpiexec think it runs inside this job.
clean = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_"))}
server = subprocess.Popen([mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", "2", pvserver,
                           "--server-port=%d" % port], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                          env=clean)
try:
    connection = None
    for attempt in range(60):
        time.sleep(1.0)
        if server.poll() is not None:
            break
        try:
            connection = Connect("localhost", port)
            if connection:
                break
        except Exception:  # the server is not listening yet
            connection = None
    if not failures.check(connection is not None, "connected to mpiexec -np 2 pvserver on port %d" % port):
        print("the server %s" % ("exited with %s" % server.poll() if server.poll() is not None else "does not answer"))
        failures.exit()
    LoadPlugin(plugin, remote=True, ns=globals())
    source, mesh = pipeline()
    ids = ProcessIdScalars(Input=mesh)
    ids.UpdatePipeline()
    # servermanager.Fetch(proxy) of an unstructured grid brings rank 0's
    # piece only with Debian's ParaView 5.11 (seen with Tetrahedralize too),
    # so each rank's piece is fetched on its own and appended here.
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    failures.check(ranks == 2, "the server has 2 ranks (got %d)" % ranks)
    append = vtkAppendFilter()
    for rank in range(ranks):
        append.AddInputData(servermanager.Fetch(ids, rank))
    append.Update()
    fetched = append.GetOutput()
    slice_input = vtkAppendPolyData()
    for rank in range(ranks):
        slice_input.AddInputData(servermanager.Fetch(source, rank))
    slice_input.Update()
    slice_input = slice_input.GetOutput()

    # The two ranks' pieces, joined by GlobalIds (interface points come twice).
    global_ids = fetched.GetPointData().GetArray("GlobalIds")
    ghosts = fetched.GetCellData().GetArray("vtkGhostType")
    process = fetched.GetPointData().GetArray("ProcessId")
    if failures.check(global_ids is not None, "the fetched mesh has GlobalIds"):
        points = vtkPoints()
        points.SetDataTypeToDouble()
        points.SetNumberOfPoints(int(max(global_ids.GetValue(i) for i in range(global_ids.GetNumberOfTuples())) + 1))
        for p in range(fetched.GetNumberOfPoints()):
            points.SetPoint(global_ids.GetValue(p), fetched.GetPoint(p))
        union = vtkUnstructuredGrid()
        union.SetPoints(points)
        for c in range(fetched.GetNumberOfCells()):
            if ghosts is not None and ghosts.GetValue(c) != 0:
                continue
            cell = fetched.GetCell(c)
            union.InsertNextCell(VTK_TRIANGLE, 3, [global_ids.GetValue(cell.GetPointId(k)) for k in range(3)])
        union.GetFieldData().ShallowCopy(fetched.GetFieldData())
        failures.check(union.GetNumberOfCells() == reference_cells,
                       "the server's mesh has the builtin session's %d triangles (got %d)" %
                       (reference_cells, union.GetNumberOfCells()))
        support.verify(failures, union, slice_input, "the mesh from mpiexec -np 2 pvserver", float("nan"), 25.0)
    if process is not None:
        holders = {process.GetValue(p) for p in range(process.GetNumberOfTuples())}
        failures.check(holders == {0, 1}, "both ranks hold part of the mesh (ProcessId %s)" % sorted(holders))

    # The parallel XML writer, in a mode Debian's ParaView reads back.
    pvtu = os.path.join(workdir, "mesh.pvtu")
    SaveData(pvtu, proxy=mesh, DataMode="Binary")
    reader = OpenDataFile(pvtu)
    reader.UpdatePipeline()
    append = vtkAppendFilter()
    for rank in range(ranks):
        append.AddInputData(servermanager.Fetch(reader, rank))
    append.Update()
    back = append.GetOutput()
    written_ghosts = back.GetCellData().GetArray("vtkGhostType")
    own = sum(1 for c in range(back.GetNumberOfCells()) if written_ghosts is None or written_ghosts.GetValue(c) == 0)
    failures.check(own == reference_cells, "%s reads back with the %d triangles (got %d)" % (pvtu, reference_cells, own))
    Disconnect()
finally:
    server.terminate()
    try:
        server.wait(timeout=20)
    except subprocess.TimeoutExpired:
        server.kill()
failures.exit()
