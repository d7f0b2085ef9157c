"""Triangle-style vertex attributes on the mesh's vertices.

Triangle gives a new vertex the attributes interpolated linearly in the
triangle (or along the subsegment) it is inserted into, at insertion time.
Here the mesh comes back whole, so every vertex is interpolated at once from
the input's own triangulation, the piecewise linear field the input's
attributes define:

- an input vertex keeps its attributes (the first input point of merged
  duplicates gives them);
- the coarse triangulation is the engine's constrained Delaunay
  triangulation of the input (no refinement): the one the mesh's own engine
  call built before carving and refining (raw['input_triangulation'], asked
  for with _engine.run(input_triangulation=True)), or else a second engine
  call's over the convex hull of the points (domain 'hull', refine False:
  the same triangles wherever the mesh is, the same points inserted in the
  same order and the same segments). Its vertices are the input points and
  the crossings of input segments, a crossing taking the value linearly
  along the first of its segments between that segment's ends (the second
  call's segment edges give that order, so crossings take that path);
- every other mesh vertex takes the barycentric combination of the corners
  of the coarse triangle holding it (TriangleValueLookup::locate: the first
  of the triangles of its grid cell holding it, so a vertex on a coarse edge
  may take either side's triangle; the two differ in the last bits). A vertex on a segment
  lies on a coarse edge, so that is linear along the segment between the
  input points (or crossings) next to it, as in Triangle; inside, Triangle's
  values depend on the insertion order and ours do not (both are linear
  interpolations of the same corner values where the mesh is not refined).
"""

import numpy as np

from . import _core, _engine


def interpolate_vertex_attributes(input_points, input_segments, attributes, raw, arrays_checked=False):
    """attributes (n_in, k) float64 of the input points, interpolated to the
    vertices of the engine output `raw`; (n, k) float64. arrays_checked:
    input_points and input_segments are what _engine.points_array and
    index_array made of them (triangulate's), not to be checked again."""
    points = raw["points"]
    first = _core.first_input_points(raw["input_point_to_vertex"], len(points))
    if not first.size or first.min() >= 0:  # one reduction: no Steiner point
        return attributes[first]
    known = first >= 0

    kept = raw.get("input_triangulation")
    # kNoVertex is uint32's largest value: below it everywhere when the largest is.
    if kept is not None and (not kept[2].size or kept[2].max() != _engine.NO_VERTEX):
        # No crossings: the lookups and sums in one pass in C++ (AttributeInterpolation.h).
        return _core.interpolate_attributes(np.ascontiguousarray(attributes, dtype=np.float64), first, points,
                                            kept[0], kept[1], kept[2])
    coarse = _engine.run(input_points, input_segments, None, None, min_angle=0.0, domain="hull",
                         hole_rule="seeds", refine=False, stats=False, arrays_checked=arrays_checked)
    coarse_points = coarse["points"]
    coarse_first = _core.first_input_points(coarse["input_point_to_vertex"], len(coarse_points))
    have = coarse_first >= 0
    if have.all():
        return _core.interpolate_attributes(np.ascontiguousarray(attributes, dtype=np.float64), first, points,
                                            coarse_points, coarse["triangles"],
                                            coarse_first.astype(np.uint32))
    coarse_values = attributes[coarse_first]  # crossings (first -1) are set below
    coarse_values[~have] = 0.0
    # Crossings: linear along an input segment through them.
    segments = np.asarray(input_segments, dtype=np.int64).reshape(-1, 2)
    edges = coarse["segment_edges"].astype(np.int64)
    on = coarse["segment_edge_input"].astype(np.int64)
    for v in np.flatnonzero(~have):
        touching = np.flatnonzero((edges == v).any(axis=1))
        if len(touching) == 0:
            continue
        a, b = segments[on[touching[0]]]
        d = input_points[b] - input_points[a]
        t = float(np.dot(coarse_points[v] - input_points[a], d) / np.dot(d, d))
        t = min(max(t, 0.0), 1.0)
        coarse_values[v] = (1.0 - t) * attributes[a] + t * attributes[b]

    result = attributes[first]  # the rows of Steiner points (first -1) are set here
    queries = np.ascontiguousarray(points[~known])
    triangle, weights = _core.locate(coarse_points, coarse["triangles"], queries)
    corners = coarse["triangles"][triangle]
    result[~known] = np.einsum("qk,qkj->qj", weights, coarse_values[corners])
    return result
