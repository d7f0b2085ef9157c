"""The one call into the compiled engine, with the checks of its arrays.

Both interfaces (ruppertmesh.mesh and ruppertmesh.triangulate) come through
run(): it turns whatever array-likes the caller gave into the C-contiguous
float64 / uint32 arrays the binding takes without a copy, and refuses bad
arrays with a ValueError naming the array and the row (wrong shape, a NaN or
infinite coordinate, an index out of range). The engine's own InputError
arrives as ValueError with its one-line message.
"""

import numpy as np

from . import _core

NO_VERTEX = 0xFFFFFFFF  # ruppert::kNoVertex: an input point outside the domain

# ruppert::VertexKind, by value (the engine's names, MeshStatisticTable.h).
VERTEX_KINDS = tuple(_core.vertex_kinds())

# MeshOptionTable.h: every option's key, kind, default, range and names, the
# same table the tool, the filter and the plugin read.
OPTIONS = {row["key"]: row for row in _core.option_table()}

# A hole rule that is not an option of the table (no face offers it):
# HoleRule::RegionSeedsOnly, only the faces holding a region seed are meshed.
# Private to the refinement of a given mesh (_refine.py); the binding
# exports the engine's name of it (Binding.cxx's holeRuleNamed knows it).
REGION_SEEDS_ONLY = _core.REGION_SEEDS_ONLY_HOLE_RULE

# MeshStatisticTable.h: every statistic's key and field data array name.
STATISTICS = tuple(_core.statistic_table())


def default(key):
    """The table's default of an option as ruppertmesh.mesh() takes it: a
    choice by name, a flag as a bool, an integer as an int, and None for the
    numbers whose default means "no bound" (0 for areas, edges and the
    maximum angle, -1 for the Steiner budget)."""
    row = OPTIONS[key]
    value = row["default"]
    if row["kind"] == "choice":
        return next(c["name"] for c in row["choices"] if c["value"] == value)
    if row["kind"] == "flag":
        return bool(value)
    if key in _NONE_MEANS:
        return None if value == _NONE_MEANS[key] else value
    if row["kind"] == "integer":
        return int(value)
    return value


# Options whose "no bound" value Python spells None, and that value.
_NONE_MEANS = {"max_area": 0.0, "max_edge": 0.0, "max_angle": 0.0, "max_steiner": -1.0}


def checked(key, value):
    """value of option key, checked against the table's range or choices
    (ValueError naming the keyword), in the engine's spelling: None as the
    "no bound" value, a choice's old alias as its name."""
    row = OPTIONS[key]
    if row["kind"] == "choice":
        for choice in row["choices"]:
            if value in (choice["name"], choice["alias"] or None):
                return choice["name"]
        raise ValueError("%s must be one of %s, got %r" % (
            key, ", ".join(repr(c["name"]) for c in row["choices"]), value))
    if row["kind"] == "flag":
        return bool(value)
    if value is None and key in _NONE_MEANS:
        value = _NONE_MEANS[key]
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError("%s: %r is not a number" % (key, value)) from None
    if not (row["minimum"] <= number <= row["maximum"]):
        raise ValueError("%s: %r is out of range [%g, %g]" % (key, value, row["minimum"], row["maximum"]))
    if row["kind"] == "integer":
        if number != int(number):
            raise ValueError("%s: %r is not an integer" % (key, value))
        return int(number)
    return number


def points_array(value, name, columns=2, allow_empty=True):
    """value as a C-contiguous float64 array of shape (n, columns), finite."""
    if value is None:
        return np.zeros((0, columns))
    try:
        array = np.ascontiguousarray(value, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise ValueError("%s: not an array of numbers (%s)" % (name, error)) from None
    if array.size == 0:
        if not allow_empty:
            raise ValueError("%s: empty, there is nothing to triangulate" % name)
        return np.zeros((0, columns))
    if array.ndim == 1 and array.size == columns:
        array = array.reshape(1, columns)
    if array.ndim != 2 or array.shape[1] != columns:
        raise ValueError("%s: expected shape (n, %d), got %s" % (name, columns, array.shape))
    if not np.logical_and.reduce(np.isfinite(array), axis=None):  # one reduction; the row only when there is one
        row = int(np.flatnonzero(~np.isfinite(array).all(axis=1))[0])
        raise ValueError("%s[%d] is not finite: %s" % (name, row, array[row].tolist()))
    return array


def index_array(value, name, point_count, columns=2):
    """value as a C-contiguous uint32 array of shape (n, columns) of indices
    below point_count."""
    if value is None:
        return np.zeros((0, columns), dtype=np.uint32)
    array = np.asarray(value)
    if array.size == 0:
        return np.zeros((0, columns), dtype=np.uint32)
    if array.ndim == 1 and array.size == columns:
        array = array.reshape(1, columns)
    if array.ndim != 2 or array.shape[1] != columns:
        raise ValueError("%s: expected shape (n, %d), got %s" % (name, columns, array.shape))
    if array.dtype.kind == "f":
        if not (np.isfinite(array).all() and (array == np.round(array)).all()):
            raise ValueError("%s: indices must be integers" % name)
    elif array.dtype.kind not in "iub":
        raise ValueError("%s: indices must be integers, got dtype %s" % (name, array.dtype))
    if array.dtype == np.int32 and point_count <= 2**31 and \
            np.maximum.reduce(array.view(np.uint32), axis=None) < point_count:
        return array.astype(np.uint32, order="C")  # the usual int32 indices: no int64 copy
    wide = array.astype(np.int64)
    # One reduction: as unsigned, a negative index is above every count.
    if np.maximum.reduce(wide.view(np.uint64), axis=None) >= point_count:
        row = int(np.flatnonzero(((wide < 0) | (wide >= point_count)).any(axis=1))[0])
        raise ValueError("%s[%d] = %s: index out of range for %d points" % (name, row, wide[row].tolist(), point_count))
    return wide.astype(np.uint32, order="C")


def rows_array(values, name, count, dtype, what="rows"):
    """An optional per-vertex, per-segment or per-triangle array as (count, k);
    ValueError naming it when it has not one row per item."""
    array = np.asarray(values, dtype=dtype)
    if array.ndim == 0:
        raise ValueError("%s: expected %d %s, got a scalar" % (name, count, what))
    if array.ndim == 1:
        array = array.reshape(-1, 1)
    if array.ndim != 2 or array.shape[0] != count:
        raise ValueError("%s: expected %d %s, got shape %s" % (name, count, what, array.shape))
    return array


def indices_out(array, below=None):
    """Engine indices (uint32) as int32 when they fit, else int64; kNoVertex
    becomes -1. below: a bound every index other than kNoVertex is under
    (None: look). When they fit, the engine's buffer itself is returned as
    int32 (no copy): an index below 2**31 has the same bits, and kNoVertex's
    are -1's."""
    if below is None:
        used = array[array != NO_VERTEX]
        below = int(used.max()) + 1 if used.size else 0
    if below <= 2**31:
        return array.view(np.int32)
    wide = array.astype(np.int64)
    wide[array == NO_VERTEX] = -1
    if wide.size == 0 or wide.max() < 2**31:
        return wide.astype(np.int32)
    return wide


def run(points, segments=None, holes=None, regions=None, min_angle=default("min_angle"),
        max_area=default("max_area"), max_edge=default("max_edge"), max_steiner=default("max_steiner"),
        domain=default("domain"), hole_rule=default("hole_rule"), conforming=default("conforming"),
        placement=default("placement"), refine=default("refine"), smooth=default("smooth"),
        segment_splitting=default("segment_splitting"), threads=default("threads"), max_memory=default("max_memory"),
        max_angle=default("max_angle"), relocate=default("relocate"), coarsen=default("coarsen"), area_lookup=None,
        stats=True, arrays_checked=False, input_triangulation=False):
    """The engine's raw output (a dict, see Binding.cxx) for checked arrays
    and options (MeshOptionTable.h's ranges and names); stats=False leaves
    the statistics out (raw['stats'] is None). arrays_checked: points,
    segments, holes and regions are already what points_array, index_array
    and regions_array made of them (or None), as in triangulate's calls: they
    are not looked at again. area_lookup: None, or
    (points (n, 2), triangles (m, 3), bounds (m,)) of a triangle mesh: the
    engine's area field is the bound of the triangle holding the point
    (Triangle's -ra; <= 0 or NaN: no bound there). input_triangulation: raw
    also holds the input's constrained Delaunay triangulation before carving
    and refinement, (points, triangles, input_point) (MeshOutput::
    inputTriangulation; None when the engine ran in parts)."""
    if not arrays_checked:
        points = points_array(points, "points", allow_empty=False)
    segments = _NO_PAIRS if segments is None else \
        segments if arrays_checked else index_array(segments, "segments", len(points))
    holes = _NO_POINTS if holes is None else holes if arrays_checked else points_array(holes, "holes")
    regions = _NO_REGIONS if regions is None else regions if arrays_checked else regions_array(regions)
    if area_lookup is None:
        area = (_NO_POINTS, _NO_TRIPLES, _NO_VALUES)
    else:
        area_points = points_array(area_lookup[0], "area_lookup points", allow_empty=False)
        area_triangles = index_array(area_lookup[1], "area_lookup triangles", len(area_points), columns=3)
        area_bounds = np.ascontiguousarray(area_lookup[2], dtype=np.float64).reshape(-1)
        if len(area_bounds) != len(area_triangles):
            raise ValueError("area_lookup: %d bounds for %d triangles" % (len(area_bounds), len(area_triangles)))
        area = (area_points, area_triangles, area_bounds)
    given = (min_angle, max_area, max_edge, max_steiner, domain, hole_rule, conforming, placement, refine, smooth,
             segment_splitting, threads, max_memory, max_angle, relocate, coarsen)
    # Positional, in generate_mesh's order (Binding.cxx).
    return _core.generate_mesh(points, segments, holes, regions, *_checked_options(given), area[0], area[1],
                               area[2], stats, input_triangulation)


def _checked_options(given):
    """run()'s options in generate_mesh's order, checked: one lookup for a
    combination seen before (keyed with the values and their types: 1 and
    True are equal but are not the same option value)."""
    memo = given + tuple(map(type, given))
    try:
        return _CHECKED_RUNS[memo]
    except KeyError:
        pass
    except TypeError:  # an unhashable value
        return _check_options(*given)
    result = _check_options(*given)
    if len(_CHECKED_RUNS) < 1024:
        _CHECKED_RUNS[memo] = result
    return result


def _check_options(min_angle, max_area, max_edge, max_steiner, domain, hole_rule, conforming, placement, refine,
                   smooth, segment_splitting, threads, max_memory, max_angle, relocate, coarsen):
    return (checked("min_angle", 0.0 if min_angle is None else min_angle), checked("max_area", max_area),
            checked("max_edge", max_edge), checked("max_steiner", max_steiner), checked("domain", domain),
            hole_rule if hole_rule == REGION_SEEDS_ONLY else checked("hole_rule", hole_rule),
            checked("conforming", conforming), checked("placement", placement), checked("refine", refine),
            checked("smooth", smooth), checked("segment_splitting", segment_splitting), checked("threads", threads),
            -1 if max_memory is None else checked("max_memory", max_memory), checked("max_angle", max_angle),
            checked("relocate", relocate), checked("coarsen", coarsen))


# _checked_options' answers (a program passes a few combinations of options,
# and checking them is most of a small call's Python time). Bad values raise
# every time (never stored).
_CHECKED_RUNS = {}


# run()'s empty arrays (the binding only reads them).
_NO_POINTS = np.zeros((0, 2))
_NO_PAIRS = np.zeros((0, 2), dtype=np.uint32)
_NO_TRIPLES = np.zeros((0, 3), dtype=np.uint32)
_NO_REGIONS = np.zeros((0, 4))
_NO_VALUES = np.zeros(0)
for _empty in (_NO_POINTS, _NO_PAIRS, _NO_TRIPLES, _NO_REGIONS, _NO_VALUES):
    _empty.flags.writeable = False

def regions_array(regions):
    """Region seeds as (n, 4) rows x, y, attribute, max_area (<= 0: none);
    rows of 3 get no area bound. NaN is allowed for the area (none)."""
    if regions is None:
        return np.zeros((0, 4))
    try:
        array = np.array(regions, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise ValueError("regions: not an array of numbers (%s)" % error) from None
    if array.size == 0:
        return np.zeros((0, 4))
    if array.ndim == 1 and array.size in (3, 4):
        array = array.reshape(1, -1)
    if array.ndim != 2 or array.shape[1] not in (3, 4):
        raise ValueError("regions: expected shape (n, 4) (x, y, attribute, max_area), got %s" % (array.shape,))
    if array.shape[1] == 3:
        array = np.hstack([array, np.zeros((len(array), 1))])
    array[np.isnan(array[:, 3]), 3] = 0.0
    if not np.isfinite(array).all():
        row = int(np.flatnonzero(~np.isfinite(array).all(axis=1))[0])
        raise ValueError("regions[%d] is not finite: %s" % (row, array[row].tolist()))
    return np.ascontiguousarray(array)
