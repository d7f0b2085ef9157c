"""pvpython: bad inputs through the plugin give an error and an empty output,
never a crash, and the pipeline recovers once the input is fixed.

The filter reports bad input with vtkErrorMacro; in pvpython's builtin
session the filter object lives in this process, so an ErrorEvent observer
on it sees each message (and keeps it off stderr).
"""

import math

from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING

from paraview.simple import Delete, PolyLineSource

import plugin_test_support as support

plugin, data = support.plugin_and_data_from_arguments()
support.load_plugin(plugin, globals())
failures = support.Failures()


def flat(xy):
    return [c for x, y in xy for c in (x, y, 0.0)]


bad_inputs = [
    ("all points on one line", flat([(0.0, 0.0), (1.0, 1.0), (2.0, 2.0), (5.0, 5.0)]), 0),
    ("all points at one place", flat([(1.0, 2.0), (1.0, 2.0), (1.0, 2.0)]), 1),
    ("a NaN coordinate", flat([(0.0, 0.0), (1.0, 0.0), (math.nan, 1.0)]), 1),
]
triangle = flat([(0.0, 0.0), (2.0, 0.0), (1.0, 1.5)])

source = PolyLineSource(Points=triangle, Closed=1)
mesher = RuppertMesh(Input=source, MinimumAngle=25)
errors = []


# VTK passes the message text to a Python observer declared to take a string.
@calldata_type(VTK_STRING)
def collect_error(caller, event, message):
    errors.append(message)


mesher.GetClientSideObject().AddObserver("ErrorEvent", collect_error)
support.fetch(mesher)  # a good input first: errors must stay empty
failures.check(not errors, "the good triangle gives no error (got %s)" % errors)

for what, points, closed in bad_inputs:
    del errors[:]
    source.Points = points
    source.Closed = closed
    mesh = support.fetch(mesher)
    failures.check(mesh is not None and mesh.IsA("vtkUnstructuredGrid"),
                   "%s: the output is still a vtkUnstructuredGrid" % what)
    if mesh is not None:
        failures.check(mesh.GetNumberOfCells() == 0 and mesh.GetNumberOfPoints() == 0,
                       "%s: the output is empty (got %d points, %d cells)" %
                       (what, mesh.GetNumberOfPoints(), mesh.GetNumberOfCells()))
    failures.check(len(errors) == 1,
                   "%s: exactly one error is reported (got %d: %s)" % (what, len(errors), errors))
    print("%s: %s" % (what, errors))

    # Fixing the input brings the mesh back: the pipeline kept running.
    del errors[:]
    source.Points = triangle
    source.Closed = 1
    mesh = support.fetch(mesher)
    failures.check(mesh is not None and mesh.GetNumberOfCells() > 0 and not errors,
                   "after %s: the fixed input gives a mesh without errors" % what)

Delete(mesher)
Delete(source)
failures.exit()
