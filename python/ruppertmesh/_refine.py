"""Refining a given triangle mesh (Triangle's -r): triangulate(tri, 'r...') and
ruppertmesh.refine().

The engine takes planar straight-line graphs, not meshes, so a mesh is
handed over as one:

- the points: the vertices the triangles use (an unused vertex is not
  inserted; it stays in Triangle's output numbering, in no triangle);
- the segments, the mesh's constraint edges: the given segments (which must
  be edges of the mesh), the boundary edges of the union of the triangles,
  and the edges between triangles of different attributes;
- one region seed per connected set of triangles (connected across edges
  that are not constraints): the centroid of one of its triangles, the
  set's number as attribute, no area bound of its own, under the hole
  rule HoleRule::RegionSeedsOnly (only the faces holding a seed are meshed,
  so a hole of the mesh, a face with no triangle, stays a hole).

The constrained Delaunay triangulation of those points with those segments
covers exactly the union of the triangles and is the input mesh with its
free edges flipped to Delaunay, which is what refinement does anyway; every
input vertex is a vertex of it. The engine then refines it to the bounds.

Per-triangle area bounds (Triangle's .area file, -ra) are the engine's
area field (MeshOptions::areaField): a new triangle's bound is that of the
old triangle containing its centroid, as in Triangle, looked up in C++
(Binding.cxx, Filters/Engine/TriangleValueLookup.h; a centroid on an edge
between old triangles takes the smaller bound). The edges between different
bounds are not constraints: they flip and split like any other. A bound <= 0
(or NaN, or infinite) means none.

Triangles may come either way round: a clockwise one is turned (corners 1
and 2 swapped), as the filter and the tool take it; PyPI triangle's -r
leaves such a mesh unrefined and its triangles inverted.

Bad meshes raise ValueError with one line: an index out of range, a
degenerate triangle, an edge on more than two triangles or on
two triangles on the same side of it (folded, overlapping), triangles
covering the same ground (their areas add up to more than the union's), a
segment that is not an edge of the mesh, or per-triangle arrays of the
wrong length.
"""

import numpy as np

from . import _core, _engine


class MeshInputForEngine:
    """A mesh prepared for the engine (prepare()).

    used           indices of the vertices some triangle uses
    segments       (k, 2) constraint edges, in the caller's vertex indices:
                   the given segments first, then the boundary edges that are
                   not among them, then the interfaces
    segment_count  how many of them are the given segments
    output_count   how many are segments of Triangle's output (given + boundary)
    regions        (c, 4) region seeds x, y, set number, area bound
    component      (m,) the set of each input triangle
    first          (c,) a triangle of each set
    area           the input's total area
    """


def _per_triangle(values, name, count):
    return _engine.rows_array(values, name, count, np.float64, "rows (one per triangle)")


def _components(count, pairs):
    """Connected components of `count` nodes joined by `pairs` (p, 2): the
    component of each node, numbered 0.. in the order of their smallest node.
    Union-find in whole arrays: every root is hooked to the smallest label
    across its edges (labels only go down, so there is no cycle), then the
    paths are compressed by pointer jumping, until every edge is inside one
    component."""
    label = np.arange(count, dtype=np.int64)
    if len(pairs):
        a, b = pairs[:, 0], pairs[:, 1]
        while True:
            la, lb = label[a], label[b]
            if np.array_equal(la, lb):
                break
            low = np.minimum(la, lb)
            np.minimum.at(label, la, low)
            np.minimum.at(label, lb, low)
            while True:
                jumped = label[label]
                if np.array_equal(jumped, label):
                    break
                label = jumped
    _, dense = np.unique(label, return_inverse=True)
    return dense.reshape(-1)


def prepare(vertices, triangles, segments=None, triangle_attributes=None, triangle_max_area=None):
    """Check the mesh and make the engine's input (MeshInputForEngine).
    vertices: a checked (n, 2) float64 array; the rest array-likes."""
    n = len(vertices)
    if triangles is None or np.size(triangles) == 0:
        raise ValueError("triangles: refining needs the mesh's triangles (key 'triangles', shape (m, 3))")
    tris = _engine.index_array(triangles, "triangles", n, columns=3).astype(np.int64)
    m = len(tris)

    p = vertices[tris]
    scale = max(float(np.abs(vertices).max()), np.finfo(float).tiny)
    q = p / scale
    u, v = q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]
    twice = u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]
    bad = np.flatnonzero(twice == 0)
    if len(bad):
        t = int(bad[0])
        raise ValueError("triangles[%d] = %s is degenerate (zero area; %d such triangles)"
                         % (t, tris[t].tolist(), len(bad)))
    # A clockwise triangle (a mesh written the other way round, or seen from
    # below) is turned, as the filter and the tool take it: its corners 1
    # and 2 swapped.
    clockwise = twice < 0
    tris[clockwise] = tris[clockwise][:, [0, 2, 1]]
    p[clockwise] = p[clockwise][:, [0, 2, 1]]
    twice = np.abs(twice)

    # Edges: directed sides (a, b) of counter-clockwise triangles (side k
    # from corner k to k + 1: _triangle's side opposite corner k + 2); a mesh
    # has each directed side at most once and each undirected edge on at
    # most two triangles.
    a = tris[:, [0, 1, 2]].ravel()
    b = tris[:, [1, 2, 0]].ravel()
    edge_pairs, side_edge, uses, across = _core.mesh_edges(tris.astype(np.uint32), n)
    keys = edge_pairs[:, 0] * n + edge_pairs[:, 1]
    inverse = side_edge[:, [2, 0, 1]].ravel()
    if uses.max() > 2:
        e = int(np.flatnonzero(uses > 2)[0])
        on = np.flatnonzero(inverse == e) // 3
        raise ValueError("the edge (%d, %d) is on %d triangles (%s): triangles overlap"
                         % (keys[e] // n, keys[e] % n, uses[e], ", ".join(str(t) for t in on)))
    directed = a * n + b
    d_sorted = np.sort(directed)
    same = np.flatnonzero(d_sorted[1:] == d_sorted[:-1])
    if len(same):
        key = d_sorted[same[0]]
        on = np.flatnonzero(directed == key) // 3
        raise ValueError("triangles %d and %d are on the same side of their edge (%d, %d): triangles overlap"
                         % (on[0], on[1], key // n, key % n))

    # Interior edges, in edge order: the side of the lower triangle (t1) and
    # the triangle across it (t2).
    across = across[:, [2, 0, 1]].ravel().astype(np.int64)
    own = np.arange(len(across)) // 3
    first_side = np.flatnonzero(across > own)
    first_side = first_side[np.argsort(inverse[first_side])]
    inner_edges = inverse[first_side]  # edge id of each interior edge
    t1, t2 = own[first_side], across[first_side]
    boundary = uses == 1

    constraint = boundary.copy()
    seg_given = np.zeros((0, 2), dtype=np.int64)
    if segments is not None and np.size(segments):
        seg_given = _engine.index_array(segments, "segments", n).astype(np.int64)
        seg_keys = np.minimum(seg_given[:, 0], seg_given[:, 1]) * n + np.maximum(seg_given[:, 0], seg_given[:, 1])
        at = np.minimum(np.searchsorted(keys, seg_keys), len(keys) - 1)
        missing = np.flatnonzero(keys[at] != seg_keys)
        if len(missing):
            s = int(missing[0])
            raise ValueError("segments[%d] = %s is not an edge of the triangles (%d such segments): ruppertmesh "
                             "refines a mesh only along its own edges" % (s, seg_given[s].tolist(), len(missing)))
        on_segment = np.zeros(len(keys), dtype=bool)
        on_segment[at] = True
        constraint |= on_segment
    else:
        on_segment = np.zeros(len(keys), dtype=bool)

    interface = np.zeros(len(keys), dtype=bool)
    attributes = None
    if triangle_attributes is not None:
        attributes = _per_triangle(triangle_attributes, "triangle_attributes", m)
        if not np.isfinite(attributes).all():
            raise ValueError("triangle_attributes: not finite in row %d"
                             % int(np.flatnonzero(~np.isfinite(attributes).all(axis=1))[0]))
        differ = (attributes[t1] != attributes[t2]).any(axis=1)
        interface[inner_edges[differ]] = True
    bounds = np.zeros(m)
    if triangle_max_area is not None:
        bounds = _per_triangle(triangle_max_area, "triangle_max_area", m)
        if bounds.shape[1] != 1:
            raise ValueError("triangle_max_area: expected one number per triangle, got shape %s" % (bounds.shape,))
        bounds = bounds[:, 0].copy()
        bounds[~np.isfinite(bounds) | (bounds <= 0)] = 0.0  # NaN, infinite or <= 0: no bound
    constraint |= interface

    free = ~constraint[inner_edges]
    component = _components(m, np.stack([t1[free], t2[free]], axis=1))
    count = int(component.max()) + 1
    first = np.full(count, m, dtype=np.int64)
    np.minimum.at(first, component, np.arange(m))
    seeds = p[first].mean(axis=1)
    regions = np.column_stack([seeds, np.arange(count, dtype=np.float64), np.zeros(count)])

    # Constraint edges: the given segments (their own order and direction),
    # the boundary edges as the triangles run along them, the interfaces.
    boundary_side = boundary[inverse]
    sides = np.stack([a, b], axis=1)
    extra_boundary = np.flatnonzero(boundary_side & ~on_segment[inverse])
    extra_interface = first_side[interface[inner_edges] & ~on_segment[inner_edges]]
    constraints = np.vstack([seg_given, sides[extra_boundary], sides[extra_interface]])

    prepared = MeshInputForEngine()
    prepared.triangles = tris
    prepared.used = np.unique(tris)
    prepared.segments = constraints
    prepared.segment_count = len(seg_given)
    prepared.output_count = len(seg_given) + len(extra_boundary)
    prepared.regions = regions
    prepared.component = component
    prepared.first = first
    prepared.attributes = attributes
    prepared.bounds = bounds
    prepared.area = float(twice.sum()) * 0.5 * scale * scale
    return prepared


def run(vertices, prepared, **options):
    """The engine's raw output for the prepared mesh, in the caller's vertex
    numbering: input_point_to_vertex has a row per vertex (kNoVertex for the
    unused ones) and segment_edge_input indexes prepared.segments. Raises
    ValueError when the result does not cover the triangles' area (they
    overlap)."""
    used = prepared.used
    local = np.full(len(vertices), -1, dtype=np.int64)
    local[used] = np.arange(len(used))
    area_lookup = None
    if (prepared.bounds > 0).any():
        area_lookup = (vertices, prepared.triangles, prepared.bounds)  # _engine.run makes the uint32 copy
    raw = _engine.run(vertices[used], local[prepared.segments], None, prepared.regions,
                      domain="interior", hole_rule=_engine.REGION_SEEDS_ONLY, area_lookup=area_lookup,
                      **options)
    to_vertex = np.full(len(vertices), _engine.NO_VERTEX, dtype=np.uint32)
    to_vertex[used] = raw["input_point_to_vertex"]
    raw["input_point_to_vertex"] = to_vertex
    if (to_vertex[used] == _engine.NO_VERTEX).any():
        v = int(used[np.flatnonzero(to_vertex[used] == _engine.NO_VERTEX)[0]])
        raise ValueError("vertex %d of the triangles was lost (merged or outside the union): triangles overlap" % v)

    points, tris = raw["points"], raw["triangles"].astype(np.int64)
    scale = max(float(np.abs(points).max()), np.finfo(float).tiny)
    q = points[tris] / scale
    u, v = q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]
    area = float((u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]).sum()) * 0.5 * scale * scale
    if abs(area - prepared.area) > 1e-9 * prepared.area:
        raise ValueError("the triangles' areas add up to %.17g but their union's is %.17g: triangles overlap"
                         % (prepared.area, area))
    region = raw["region"]
    component = region.astype(np.int64)
    if len(component) and (component.min() < 0 or component.max() >= len(prepared.first)
                           or (component != region).any()):
        raise ValueError("the engine's regions do not match the triangles' sets")
    raw["component"] = component
    return raw


def vertex_attributes(vertices, triangles, attributes, raw):
    """Triangle's vertex attributes after refinement: an input vertex keeps
    its own, every new vertex takes the linear interpolation in the input
    triangle holding it."""
    points = raw["points"]
    result = np.zeros((len(points), attributes.shape[1]))
    to_vertex = raw["input_point_to_vertex"].astype(np.int64)
    inside = np.flatnonzero(to_vertex != _engine.NO_VERTEX)
    result[to_vertex[inside]] = attributes[inside]
    known = np.zeros(len(points), dtype=bool)
    known[to_vertex[inside]] = True
    if known.all():
        return result
    queries = np.ascontiguousarray(points[~known])
    tris = np.ascontiguousarray(triangles, dtype=np.uint32)
    triangle, weights = _core.locate(np.ascontiguousarray(vertices), tris, queries)
    result[~known] = np.einsum("qk,qkj->qj", weights, attributes[triangles[triangle]])
    return result
