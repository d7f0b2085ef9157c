"""check_filter.py - the C++ vtkRuppertMeshFilter, through its VTK Python
wrapping `vtkruppertmesh` in pvpython, against the option and statistic
tables (ctest Contract.Filter, issue 20).

    pvpython check_filter.py BUILD_SITE_PACKAGES RUPPERT_MESH DATA_DIR

The tables are `RUPPERT_MESH --describe`'s (MeshOptionTable.h,
MeshStatisticTable.h). Checks, for every option with a vtk_property:
  - a new filter's Get<Property>() is the table's default (a Text option's
    is empty or None, a choice's is its value, a flag's 0 or 1);
  - Real, Integer and Choice: Set<Property>(minimum - 1) gives the minimum,
    Set<Property>(maximum + 1) the maximum (for an integer without a bound
    of its own, 2^53 + 2 gives 2^53; a real without one keeps 1e300); a
    double property set to NaN takes the table's default;
and, for the statistics, after Update() of vtkTrianglePolyReader(letter-a.poly)
-> vtkRuppertMeshFilter, with SmoothingIterations 0 and then 2: the output's
field data has every statistic's vtk_array, one tuple, of the class its kind
says (count: vtkIdTypeArray, real: vtkDoubleArray, flag: vtkIntArray, text:
vtkStringArray, histogram: vtkIdTypeArray with 12 tuples, places:
FirstRefusals, a 3-component vtkDoubleArray, and FirstRefusalCauses, a
vtkStringArray of as many values), the smoothing rows exactly when
SmoothingIterations > 0.

Exit 0 when all agree, 1 otherwise.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import contract_table  # noqa: E402

ARRAY_CLASS = {"count": "vtkIdTypeArray", "real": "vtkDoubleArray", "flag": "vtkIntArray",
               "text": "vtkStringArray", "histogram": "vtkIdTypeArray"}
HISTOGRAM_BINS = 12


def check_defaults_and_clamps(checks, filter_class, rows):
    fresh = filter_class()
    for row in rows:
        name, kind = row["vtk_property"], row["kind"]
        getter, setter = getattr(fresh, "Get" + name, None), getattr(fresh, "Set" + name, None)
        if not checks.check(getter is not None and setter is not None,
                            "vtkRuppertMeshFilter has no Get%s/Set%s (option %s)" % (name, name, row["key"])):
            continue
        value = getter()
        if kind == "text":
            checks.check(value in (None, ""), "a new filter's Get%s() is %r, the table's default is ''" % (name, value))
            continue
        checks.check(value == row["default"] and not isinstance(value, str),
                     "a new filter's Get%s() is %r, the table's default is %r" % (name, value, row["default"]))
        if kind == "flag":
            continue
        probe = filter_class()
        is_double = isinstance(value, float)
        cases = [(row["minimum"] - 1, row["minimum"])]
        if row["maximum"] is None:
            cases.append((1e300, 1e300))
        elif contract_table.unbounded_maximum(row):
            cases.append((int(row["maximum"]) + 2, row["maximum"]))
        else:
            cases.append((row["maximum"] + 1, row["maximum"]))
        for given, wanted in cases:
            getattr(probe, "Set" + name)(given if is_double else int(given))
            got = getattr(probe, "Get" + name)()
            checks.check(got == wanted, "Set%s(%r) then Get%s() is %r, want %r (the table's range [%s, %s])"
                         % (name, given, name, got, wanted, row["minimum"], row["maximum"]))
        if is_double:
            getattr(probe, "Set" + name)(float("nan"))
            got = getattr(probe, "Get" + name)()
            checks.check(got == row["default"], "Set%s(nan) then Get%s() is %r, want the table's default %r"
                         % (name, name, got, row["default"]))


def check_field_data(checks, reader_class, filter_class, statistics, poly):
    reader = reader_class()
    reader.SetFileName(poly)
    for sweeps in (0, 2):
        mesher = filter_class()
        mesher.SetInputConnection(reader.GetOutputPort())
        mesher.SetSmoothingIterations(sweeps)
        mesher.Update()
        output = mesher.GetOutput()
        label = "letter-a, SmoothingIterations %d" % sweeps
        if not checks.check(output.GetNumberOfCells() > 0, "%s: no triangles" % label):
            continue
        field = output.GetFieldData()
        for row in statistics:
            name, kind = row["vtk_array"], row["kind"]
            array = field.GetAbstractArray(name)
            if row["only_with_smoothing"] and sweeps == 0:
                checks.check(array is None, "%s: field data has %s, a smoothing statistic" % (label, name))
                continue
            if not checks.check(array is not None, "%s: field data has no %s (statistic %s)"
                                % (label, name, row["key"])):
                continue
            if kind == "places":
                checks.check(array.GetClassName() == "vtkDoubleArray" and array.GetNumberOfComponents() == 3,
                             "%s: %s is a %s of %d components, want a vtkDoubleArray of 3"
                             % (label, name, array.GetClassName(), array.GetNumberOfComponents()))
                causes = field.GetAbstractArray("FirstRefusalCauses")
                if checks.check(causes is not None and causes.GetClassName() == "vtkStringArray",
                                "%s: no vtkStringArray FirstRefusalCauses next to %s (%r)"
                                % (label, name, causes and causes.GetClassName())):
                    checks.check(causes.GetNumberOfValues() == array.GetNumberOfTuples(),
                                 "%s: %d FirstRefusalCauses for %d FirstRefusals"
                                 % (label, causes.GetNumberOfValues(), array.GetNumberOfTuples()))
                continue
            checks.check(array.GetClassName() == ARRAY_CLASS[kind], "%s: %s is a %s, a %s statistic wants a %s"
                         % (label, name, array.GetClassName(), kind, ARRAY_CLASS[kind]))
            tuples = HISTOGRAM_BINS if kind == "histogram" else 1
            checks.check(array.GetNumberOfTuples() == tuples and array.GetNumberOfComponents() == 1,
                         "%s: %s has %d tuples of %d components, want %d of 1"
                         % (label, name, array.GetNumberOfTuples(), array.GetNumberOfComponents(), tuples))
        if sweeps:
            sweeps_array = field.GetAbstractArray("SmoothingSweeps")
            checks.check(sweeps_array is not None and 0 < sweeps_array.GetValue(0) <= sweeps,
                         "%s: SmoothingSweeps %r" % (label, sweeps_array and sweeps_array.GetValue(0)))


def main():
    if len(sys.argv) != 4:
        print(__doc__.strip().splitlines()[4], file=sys.stderr)
        return 2
    build_site, tool, data = sys.argv[1:4]
    sys.path.insert(0, build_site)
    from vtkruppertmesh import vtkRuppertMeshFilter, vtkTrianglePolyReader

    table = contract_table.describe(tool)
    checks = contract_table.Checks("Contract.Filter")
    rows = [row for row in table["options"] if row["vtk_property"]]
    checks.check(len(rows) > 10, "only %d options have a vtk_property" % len(rows))
    check_defaults_and_clamps(checks, vtkRuppertMeshFilter, rows)
    check_field_data(checks, vtkTrianglePolyReader, vtkRuppertMeshFilter, table["statistics"],
                     os.path.join(data, "letter-a.poly"))
    return checks.finish()


if __name__ == "__main__":
    contract_table.main_guard(main)
