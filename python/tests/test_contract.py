"""The Python faces against the one table of options and of statistics
(MeshOptionTable.h, MeshStatisticTable.h; issue 20), as Testing/Contract
holds the tool, the filter and the plugin XML to it.

The reference is the tool's `ruppert-mesh --describe` (the ctest hands its
path in RUPPERT_MESH_TOOL): a different build of the same tables, so a
binding that reads them differently shows. Without the tool those tests are
skipped; the others use ruppertmesh.OPTIONS (the binding's table), which
the first test holds to the tool's.
"""

import inspect
import json
import math
import os
import re
import subprocess

import numpy as np
import pytest

import ruppertmesh
from ruppertmesh import _core, _engine
from conftest import read_poly

TOOL = os.environ.get("RUPPERT_MESH_TOOL")
LARGEST_COUNT = 2 ** 53
# The options whose "no bound" default mesh() spells None, and the table's
# value for it.
NO_BOUND = {"max_area": 0.0, "max_edge": 0.0, "max_angle": 0.0, "max_steiner": -1.0}
# mesh()'s keywords that are not options: the input, and the older names of
# placement= and segment_splitting=.
NOT_OPTIONS = {"points", "segments", "holes", "regions", "steiner", "split_segments"}
SQUARE = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)
LOOP = np.array([[0, 1], [1, 2], [2, 3], [3, 0]])


@pytest.fixture(scope="module")
def described():
    """The tool's --describe JSON; the test is skipped without the tool."""
    if not TOOL or not os.path.exists(TOOL):
        pytest.skip("RUPPERT_MESH_TOOL does not name the ruppert-mesh tool (the ctest Python.Tests sets it)")
    done = subprocess.run([TOOL, "--describe"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


@pytest.fixture(scope="module")
def letter_a():
    tri, _ = read_poly("letter-a.poly")
    return tri


def as_json(row):
    """A binding row as the tool's JSON writes it: an infinite bound is null."""
    return {k: (None if isinstance(v, float) and math.isinf(v) else v) for k, v in row.items()}


def test_option_table_is_the_tools(described):
    binding = [as_json(row) for row in _core.option_table()]
    tool = described["options"]
    mine, theirs = [r["key"] for r in binding], [r["key"] for r in tool]
    assert mine == theirs, "options only in the binding: %s, only in the tool: %s" % (
        sorted(set(mine) - set(theirs)), sorted(set(theirs) - set(mine)))
    for row, other in zip(binding, tool):
        assert row == other, "option %s: the binding's row differs from the tool's --describe in %s" % (
            row["key"], sorted(k for k in set(row) | set(other) if row.get(k) != other.get(k)))
    assert [as_json(row) for row in ruppertmesh.OPTIONS.values()] == tool


def test_statistic_table_is_the_tools(described):
    for rows in (list(_core.statistic_table()), list(ruppertmesh.STATISTICS)):
        mine = [(r["key"], r["vtk_array"]) for r in rows]
        theirs = [(r["key"], r["vtk_array"]) for r in described["statistics"]]
        assert mine == theirs, "statistics only in the binding: %s, only in the tool: %s" % (
            sorted(set(mine) - set(theirs)), sorted(set(theirs) - set(mine)))
        assert rows == described["statistics"]


def test_vertex_kinds(described):
    assert ruppertmesh.VERTEX_KINDS == tuple(_core.vertex_kinds()) == tuple(described["vertex_kinds"])
    r = ruppertmesh.mesh(SQUARE, LOOP, max_area=0.05)
    assert 0 < r.vertex_kinds.max() < len(ruppertmesh.VERTEX_KINDS)


def table_default(row):
    """The table's default in mesh()'s spelling (NO_BOUND's as None)."""
    if row["kind"] == "choice":
        return next(c["name"] for c in row["choices"] if c["value"] == row["default"])
    if row["kind"] == "flag":
        return bool(row["default"])
    if row["key"] in NO_BOUND:
        assert row["default"] == NO_BOUND[row["key"]], "%s: the table's default is no longer 'no bound'" % row["key"]
        return None
    return int(row["default"]) if row["kind"] == "integer" else row["default"]


def keyword_defaults(function):
    return {name: p.default for name, p in inspect.signature(function).parameters.items()
            if p.default is not inspect.Parameter.empty}


def test_mesh_keyword_defaults_are_the_tables():
    parameters = inspect.signature(ruppertmesh.mesh).parameters
    defaults = keyword_defaults(ruppertmesh.mesh)
    keywords = [key for key in ruppertmesh.OPTIONS if key in parameters]
    assert len(keywords) >= 14
    # Every keyword of mesh() is an option of the table (or the input, or an old name).
    assert set(parameters) - set(ruppertmesh.OPTIONS) == NOT_OPTIONS
    for key in keywords:
        row = ruppertmesh.OPTIONS[key]
        assert _engine.default(key) == table_default(row), key
        assert defaults[key] == _engine.default(key), "mesh(%s=%r), the table's default is %r" % (
            key, defaults[key], _engine.default(key))
        assert type(defaults[key]) is type(table_default(row)), key
    # _engine.run, behind mesh() and triangulate(), has the same defaults.
    run_defaults = keyword_defaults(_engine.run)
    for key in keywords:
        assert run_defaults[key] == defaults[key], "_engine.run(%s=%r), mesh() says %r" % (
            key, run_defaults[key], defaults[key])


def test_vtk_adapter_defaults_are_the_tables():
    pytest.importorskip("vtkmodules")
    import ruppertmesh.vtk
    assert keyword_defaults(ruppertmesh.vtk.mesh)["planarity_tolerance"] == \
        ruppertmesh.OPTIONS["planarity_tolerance"]["default"]


def out_of_range(row):
    """Values just outside the table's range of a real or integer option."""
    values = [row["minimum"] - 1]
    if row["kind"] == "integer" and row["maximum"] >= LARGEST_COUNT:
        values.append(LARGEST_COUNT + 2)  # 2^53 + 1 is 2^53 as a double
    elif not math.isinf(row["maximum"]):
        values.append(row["maximum"] + 1)
    return values


def mesh_keywords(kinds):
    parameters = inspect.signature(ruppertmesh.mesh).parameters
    return [key for key, row in ruppertmesh.OPTIONS.items() if key in parameters and row["kind"] in kinds]


@pytest.mark.parametrize("key", mesh_keywords(("real", "integer")))
def test_out_of_range_raises_naming_the_keyword(key):
    row = ruppertmesh.OPTIONS[key]
    for value in out_of_range(row):
        if row["kind"] == "integer":
            value = int(value)
        with pytest.raises(ValueError, match=r"^%s\b.*out of range" % key):
            ruppertmesh.mesh(SQUARE, LOOP, **{key: value})
    # The bounds themselves are accepted (the engine's checks, too): the ones
    # that make a mesh of the square at once.
    low = dict(min_angle=0, max_angle=0, max_area=0, max_edge=0, max_steiner=-1, smooth=0, threads=1)
    if key in low:
        assert ruppertmesh.mesh(SQUARE, LOOP, **{key: low[key]}).triangles.shape[0] >= 2


@pytest.mark.parametrize("key", mesh_keywords(("choice",)))
def test_choices_by_name_and_alias(key):
    row = ruppertmesh.OPTIONS[key]
    for choice in row["choices"]:
        for name in filter(None, (choice["name"], choice["alias"])):
            assert _engine.checked(key, name) == choice["name"]
            assert ruppertmesh.mesh(SQUARE, LOOP, **{key: name}).triangles.shape[0] >= 2, (key, name)
    with pytest.raises(ValueError, match="^" + re.escape("%s must be one of %s" % (
            key, ", ".join(repr(c["name"]) for c in row["choices"])))):
        ruppertmesh.mesh(SQUARE, LOOP, **{key: "bogus-choice"})


def statistic(stats, key):
    node = stats
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            raise KeyError("the stats dict has no %s" % key)
        node = node[part]
    return node


def fits(kind, value):
    """Whether a stats dict value is of the Python type its kind says."""
    if kind in ("count", "real"):
        wanted = int if kind == "count" else (int, float)
        return isinstance(value, wanted) and not isinstance(value, bool)
    if kind == "flag":
        return isinstance(value, bool)
    if kind == "text":
        return isinstance(value, str)
    if kind == "histogram":
        return isinstance(value, list) and len(value) == 12 and all(isinstance(n, int) for n in value)
    if kind == "places":
        return isinstance(value, list) and all(isinstance(p, tuple) and len(p) == 3 for p in value)
    return False


def statistic_rows(described=None):
    return described["statistics"] if described else list(ruppertmesh.STATISTICS)


@pytest.mark.parametrize("smooth", [0, 2])
def test_stats_dict_has_every_statistic(letter_a, smooth, request):
    rows = statistic_rows(request.getfixturevalue("described") if TOOL else None)
    r = ruppertmesh.mesh(letter_a["vertices"], letter_a["segments"], letter_a["holes"], smooth=smooth)
    for row in rows:
        if row["only_with_smoothing"] and not smooth:
            with pytest.raises(KeyError):
                statistic(r.stats, row["key"])
            continue
        value = statistic(r.stats, row["key"])
        assert fits(row["kind"], value), "stats %s = %r is not a %s" % (row["key"], value, row["kind"])
    # Nothing but the table's rows (a path's first part for the nested ones).
    assert set(r.stats) == {row["key"].split(".")[0] for row in rows if smooth or not row["only_with_smoothing"]}
    if smooth:
        assert 0 < r.stats["smoothing"]["sweeps"] <= smooth


VTK_CLASS = {"count": "vtkIdTypeArray", "real": "vtkDoubleArray", "flag": "vtkIntArray", "text": "vtkStringArray",
             "histogram": "vtkIdTypeArray"}


@pytest.mark.parametrize("smooth", [0, 2])
def test_vtk_adapter_field_data_has_every_statistic(smooth, request):
    pytest.importorskip("vtkmodules")
    import ruppertmesh.vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    rows = statistic_rows(request.getfixturevalue("described") if TOOL else None)
    polydata = vtkPolyData()
    points = vtkPoints()
    for x, y in SQUARE:
        points.InsertNextPoint(x, y, 0.0)
    lines = vtkCellArray()
    for a, b in LOOP:
        lines.InsertNextCell(2)
        lines.InsertCellPoint(int(a))
        lines.InsertCellPoint(int(b))
    polydata.SetPoints(points)
    polydata.SetLines(lines)
    grid = ruppertmesh.vtk.mesh(polydata, max_area=0.02, smooth=smooth)
    field = grid.GetFieldData()
    for row in rows:
        array = field.GetAbstractArray(row["vtk_array"])
        if row["only_with_smoothing"] and not smooth:
            assert array is None, "%s without smoothing" % row["vtk_array"]
            continue
        assert array is not None, "the vtk adapter's grid has no %s (statistic %s)" % (row["vtk_array"], row["key"])
        if row["kind"] == "places":
            causes = field.GetAbstractArray("FirstRefusalCauses")
            assert array.GetClassName() == "vtkDoubleArray" and array.GetNumberOfComponents() == 3, \
                "%s is a %s of %d components, want a vtkDoubleArray of 3" % (
                    row["vtk_array"], array.GetClassName(), array.GetNumberOfComponents())
            assert causes is not None and causes.GetClassName() == "vtkStringArray", \
                "no vtkStringArray FirstRefusalCauses next to %s" % row["vtk_array"]
            assert causes.GetNumberOfValues() == array.GetNumberOfTuples()
            continue
        assert array.GetClassName() == VTK_CLASS[row["kind"]], "%s is a %s, want %s" % (
            row["vtk_array"], array.GetClassName(), VTK_CLASS[row["kind"]])
        assert array.GetNumberOfTuples() == (12 if row["kind"] == "histogram" else 1), row["vtk_array"]


def test_triangulate_q_is_the_tables_min_angle(letter_a, monkeypatch):
    row = ruppertmesh.OPTIONS["min_angle"]
    assert row["triangle_switch"] == "q"
    assert row["default"] == 20.0  # Triangle's q without a number is 20 degrees
    seen = []
    run = _engine.run

    def spy(*args, **kwargs):
        seen.append(kwargs.get("min_angle"))
        return run(*args, **kwargs)

    monkeypatch.setattr(_engine, "run", spy)
    t = ruppertmesh.triangulate(letter_a, "pq")
    assert seen == [row["default"]]
    t25 = ruppertmesh.triangulate(letter_a, "pq25")
    assert seen == [row["default"], 25.0]
    monkeypatch.undo()
    # The same mesh as mesh() at the table's default bound (under Triangle's hole rule).
    r = ruppertmesh.mesh(letter_a["vertices"], letter_a["segments"], letter_a["holes"], hole_rule="seeds")
    assert len(t["triangles"]) == len(r.triangles) and len(t["vertices"]) == len(r.points)
    assert len(t25["triangles"]) > len(t["triangles"])
