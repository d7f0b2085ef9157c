"""ruppertmesh.triangulate: the dictionary interface and switch string of PyPI
`triangle` (Shewchuk's Triangle), on RuppertMesh's engine.

Input keys: vertices, segments, holes, regions, vertex_attributes,
vertex_markers, segment_markers. Output keys, as triangle returns them:
vertices, vertex_markers, triangles, and with the switches and inputs that
make them vertex_attributes, triangle_attributes, neighbors, segments,
segment_markers, edges, edge_markers, holes, regions. Indices are 0-based
int32, markers (n, 1) int32, coordinates and attributes float64.

Switches: p, r, q[deg], a[area] (a with a number: every triangle; a alone: the
regions' areas, or with r the key triangle_max_area), Y, YY, c, D, o2, S[n],
A, e, n, v, Q, z. Any other raises ValueError naming it. v is accepted and,
as in PyPI triangle's triangulate, adds no key (voronoi() gives the diagram).

r refines the mesh tri['triangles'] (_refine.py): its boundary, with p its
segments, and the borders between different triangle_attributes are
constraints (with a alone, triangle_max_area is an area field: a new
triangle meets the bound of the old triangle holding its centroid); holes and regions are
ignored (kept in the output with p, as Triangle does); triangle_attributes
are output when given.

The meaning follows Triangle's documentation:
- without p only the vertices are read and their convex hull is triangulated
  (segments, holes and regions are ignored);
- with p every face enclosed by segments is meshed and only hole points make
  holes (the engine's HoleRule::Seeds); with c the convex hull is meshed
  (DomainMode::ConvexHull) and its edges are output as segments too;
- markers: an input vertex keeps a nonzero marker; a vertex on a segment with
  a nonzero marker takes it (the first such segment in input order); any
  other vertex on the mesh boundary gets 1, the rest 0. A piece of a segment
  takes its segment's marker, or 1 on the boundary and 0 inside when that is
  0; other edges (e) 1 on the boundary, 0 inside.
Where Triangle and this engine differ: an input without any closed loop of
segments is meshed over its convex hull (Triangle eats every triangle and
returns none); an empty domain raises ValueError; crossing segments are split
at their crossing and coincident vertices merged (Triangle's wrapper can
crash on them); vertex order of Steiner points differs.
"""

import re

import numpy as np

from . import _engine
from . import _refine
from ._attributes import interpolate_vertex_attributes

# One switch: its letter and, for q, a, S and o, the number that may follow.
_SWITCH = re.compile(r"([qaS])(\d*\.?\d*(?:[eE][-+]?\d+)?)|(o2)|(YY)|(.)")


def parse_switches(opts):
    """Triangle's switch string as a dict; ValueError for a switch we do not have."""
    if not isinstance(opts, str):
        raise ValueError("opts must be a string of Triangle switches, got %r" % (opts,))
    s = {"p": False, "r": False, "q": None, "a": None, "a_regions": False, "Y": 0, "c": False, "D": False,
         "o2": False, "S": None, "A": False, "e": False, "n": False, "v": False}
    for m in _SWITCH.finditer(opts):
        letter, number, o2, yy, other = m.groups()
        if letter:
            value = None
            if number:
                try:
                    value = float(number)
                except ValueError:
                    raise ValueError("switch %s: bad number %r" % (letter, number)) from None
            if letter == "q":
                s["q"] = 20.0 if value is None else value  # Triangle's q alone (and the table's default)
            elif letter == "a":
                if value is None:
                    s["a_regions"] = True
                else:
                    s["a"] = value
            else:
                s["S"] = 0 if value is None else int(value)
        elif o2:
            s["o2"] = True
        elif yy:
            s["Y"] = 2
        elif other in "prcDAenv":
            s[other] = True
        elif other == "Y":
            s["Y"] = max(s["Y"], 1)
        elif other in "Qz":
            pass  # quiet, zero-based: what this module always is
        elif other.isspace():
            pass
        else:
            raise ValueError("switch '%s' is not supported by ruppertmesh.triangulate (supported: "
                             "p r q a Y YY c D o2 S A e n v Q z)" % other)
    return s


def _column(values, name, count, dtype):
    """An optional per-vertex or per-segment array as (count, k)."""
    return _engine.rows_array(values, name, count, dtype)


def _edge_table(triangles, vertex_count):
    """The mesh's edges: unique (a < b) pairs, for every triangle side (t, i)
    (the side opposite corner i) its edge id, and per edge the count of
    triangles on it (1: the boundary)."""
    a = triangles[:, [1, 2, 0]].astype(np.int64)
    b = triangles[:, [2, 0, 1]].astype(np.int64)
    keys = np.minimum(a, b) * vertex_count + np.maximum(a, b)
    unique, side_edge, count = np.unique(keys.ravel(), return_inverse=True, return_counts=True)
    edges = np.stack([unique // vertex_count, unique % vertex_count], axis=1)
    return edges, side_edge.reshape(-1, 3), count


def _neighbors(side_edge):
    """neighbors[t, i]: the triangle across the side opposite corner i, -1 at the boundary."""
    flat = side_edge.ravel()
    order = np.argsort(flat, kind="stable")
    neighbors = np.full(flat.shape, -1, dtype=np.int64)
    pair = flat[order[1:]] == flat[order[:-1]]
    first, second = order[:-1][pair], order[1:][pair]
    neighbors[first] = second // 3
    neighbors[second] = first // 3
    return neighbors.reshape(-1, 3).astype(np.int32)


def _keys(pairs, vertex_count):
    pairs = pairs.astype(np.int64)
    return np.minimum(pairs[:, 0], pairs[:, 1]) * vertex_count + np.maximum(pairs[:, 0], pairs[:, 1])


def _first_input_point(to_vertex, vertex_count):
    """For each engine vertex, the first input point that became it (-1: a Steiner point)."""
    first = np.full(vertex_count, -1, dtype=np.int64)
    inside = np.flatnonzero(to_vertex != _engine.NO_VERTEX)
    vertex, at = np.unique(to_vertex[inside], return_index=True)
    first[vertex] = inside[at]
    return first


def _segments_in_input_order(raw, vertices, segments):
    """The pieces of the input segments ordered as Triangle lists them: by
    input segment, along it from its first end, each piece pointing the
    segment's way (an unrefined segment comes out as it went in)."""
    seg = raw["segment_edges"].astype(np.int64).reshape(-1, 2)
    seg_input = raw["segment_edge_input"].astype(np.int64)
    if len(seg) == 0:
        return seg, seg_input
    points = raw["points"]
    ends = segments.astype(np.int64)[seg_input]
    start, direction = vertices[ends[:, 0]], vertices[ends[:, 1]] - vertices[ends[:, 0]]
    along = [((points[seg[:, k]] - start) * direction).sum(axis=1) for k in (0, 1)]
    seg = np.where((along[0] <= along[1])[:, None], seg, seg[:, ::-1])
    order = np.lexsort((np.minimum(along[0], along[1]), seg_input))
    return seg[order], seg_input[order]


def _vertex_markers(vertex_count, input_markers, seg, seg_input, seg_marker, boundary_edges):
    """Triangle's vertex markers: an input vertex's nonzero marker; else the
    nonzero marker of a segment through the vertex (the first such segment in
    input order); else 1 on the mesh's boundary, 0 inside."""
    markers = np.zeros(vertex_count, dtype=np.int64)
    markers[:len(input_markers)] = input_markers
    if len(seg):
        # Hull edges (c) come after every input segment.
        rank = np.concatenate([seg_input, np.full(len(seg) - len(seg_input), len(seg_input))])
        by_input = np.argsort(rank, kind="stable")
        ends = seg[by_input].ravel()
        marks = np.repeat(seg_marker[by_input], 2)
        nonzero = marks != 0
        vertex, first_at = np.unique(ends[nonzero], return_index=True)
        unset = markers[vertex] == 0
        markers[vertex[unset]] = marks[nonzero][first_at[unset]]
    boundary = np.unique(boundary_edges)
    markers[boundary] = np.where(markers[boundary] == 0, 1, markers[boundary])
    return markers


def triangulate(tri, opts=""):
    """Triangulate the dictionary `tri` as PyPI triangle's
    triangle.triangulate(tri, opts) does (module docstring: keys, switches,
    differences). Returns a new dictionary of numpy arrays."""
    sw = parse_switches(opts)
    if "vertices" not in tri:
        raise ValueError("tri: the key 'vertices' is required")
    vertices = _engine.points_array(tri["vertices"], "vertices", allow_empty=False)
    n_in = len(vertices)
    attributes = None
    if tri.get("vertex_attributes") is not None:
        attributes = _column(tri["vertex_attributes"], "vertex_attributes", n_in, np.float64)
    vertex_markers_in = np.zeros(n_in, dtype=np.int64)
    if tri.get("vertex_markers") is not None:
        vertex_markers_in = _column(tri["vertex_markers"], "vertex_markers", n_in, np.int64)[:, 0]

    segments = holes = regions = None
    segment_markers_in = None
    prepared = None
    if sw["r"]:
        raw, prepared = _refine_mesh(tri, sw, vertices)
        segments = prepared.segments
        if sw["p"]:
            holes = _engine.points_array(tri.get("holes"), "holes")
            segment_markers_in = np.zeros(len(segments), dtype=np.int64)
            if tri.get("segment_markers") is not None:
                segment_markers_in[:prepared.segment_count] = _column(
                    tri["segment_markers"], "segment_markers", prepared.segment_count, np.int64)[:, 0]
    elif sw["p"]:
        segments = _engine.index_array(tri.get("segments"), "segments", n_in)
        if tri.get("segment_markers") is not None:
            segment_markers_in = _column(tri["segment_markers"], "segment_markers", len(segments), np.int64)[:, 0]
        holes = _engine.points_array(tri.get("holes"), "holes")
        if tri.get("regions") is not None and (sw["A"] or sw["a_regions"]):
            regions = _engine.regions_array(tri["regions"])
            if not sw["A"]:
                regions[:, 2] = 0.0
            if not sw["a_regions"]:
                regions[:, 3] = 0.0
    if not sw["r"]:
        domain = "hull" if (sw["c"] or not sw["p"]) else "interior"
        refine = sw["q"] is not None or sw["a"] is not None or (regions is not None and (regions[:, 3] > 0).any())
        raw = _engine.run(vertices, segments, holes, regions, min_angle=sw["q"] or 0.0, max_area=sw["a"],
                          max_steiner=sw["S"], domain=domain, hole_rule="seeds", conforming=sw["D"],
                          refine=refine, segment_splitting=_SPLITTING[sw["Y"]])

    # Triangle's numbering: vertex i < len(vertices) is input vertex i (also
    # when it is outside the domain or a duplicate, then in no triangle), the
    # Steiner points follow in the engine's order.
    to_vertex = raw["input_point_to_vertex"].astype(np.int64)
    first = _first_input_point(to_vertex, len(raw["points"]))
    steiner = np.flatnonzero(first < 0)
    renumber = first.copy()
    renumber[steiner] = n_in + np.arange(len(steiner))
    points = np.vstack([vertices, raw["points"][steiner]])
    triangles = renumber[raw["triangles"].astype(np.int64)]
    n = len(points)
    edges, side_edge, edge_count = _edge_table(triangles, n)
    boundary_edge = edge_count == 1

    # Segments: the pieces of input segments, then with c the hull edges
    # that are not on one.
    seg, seg_input = _segments_in_input_order(raw, vertices, segments)
    if prepared is not None:
        # Refining: the given segments and the mesh's boundary are Triangle's
        # segments, the interfaces between attributes are not.
        keep = seg_input < prepared.output_count
        seg, seg_input = seg[keep], seg_input[keep]
    seg = renumber[seg]
    seg_marker = np.zeros(len(seg), dtype=np.int64)
    if segment_markers_in is not None and len(seg):
        seg_marker = segment_markers_in[seg_input]
    edge_key = _keys(edges, n)
    seg_edge = np.searchsorted(edge_key, _keys(seg, n)) if len(seg) else np.zeros(0, dtype=np.int64)
    seg_on_boundary = boundary_edge[seg_edge]
    if sw["c"] and not sw["r"]:
        on_segment = np.zeros(len(edges), dtype=bool)
        on_segment[seg_edge] = True
        hull = np.flatnonzero(boundary_edge & ~on_segment)
        seg = np.vstack([seg.reshape(-1, 2), edges[hull]])
        seg_marker = np.concatenate([seg_marker, np.zeros(len(hull), dtype=np.int64)])
        seg_on_boundary = np.concatenate([seg_on_boundary, np.ones(len(hull), dtype=bool)])
        seg_edge = np.concatenate([seg_edge, hull])
    final_seg_marker = np.where(seg_marker != 0, seg_marker, seg_on_boundary.astype(np.int64))

    vertex_markers = _vertex_markers(n, vertex_markers_in, seg, seg_input, seg_marker, edges[boundary_edge])

    out = {}
    vertex_attributes = None
    if attributes is not None and prepared is not None:
        vertex_attributes = np.vstack(
            [attributes, _refine.vertex_attributes(vertices, prepared.triangles, attributes, raw)[steiner]])
    elif attributes is not None:
        vertex_attributes = np.vstack(
            [attributes, interpolate_vertex_attributes(vertices, segments, attributes, raw)[steiner]])

    edge_markers = None
    if sw["e"] or sw["o2"]:
        edge_markers = boundary_edge.astype(np.int64)
        edge_markers[seg_edge] = final_seg_marker

    if sw["o2"]:
        # One node at the midpoint of every edge, after the corners; a
        # triangle's nodes 3, 4, 5 are on the sides opposite its corners 0,
        # 1, 2 (Triangle's order).
        mid = 0.5 * (points[edges[:, 0]] + points[edges[:, 1]])
        points = np.vstack([points, mid])
        triangles = np.hstack([triangles, (n + side_edge).astype(triangles.dtype)])
        vertex_markers = np.concatenate([vertex_markers, edge_markers])
        if vertex_attributes is not None:
            vertex_attributes = np.vstack(
                [vertex_attributes, 0.5 * (vertex_attributes[edges[:, 0]] + vertex_attributes[edges[:, 1]])])

    out["vertices"] = np.ascontiguousarray(points)
    if vertex_attributes is not None:
        out["vertex_attributes"] = vertex_attributes
    out["vertex_markers"] = vertex_markers.astype(np.int32).reshape(-1, 1)
    out["triangles"] = np.ascontiguousarray(triangles, dtype=np.int32)
    if prepared is not None:
        if prepared.attributes is not None:
            # Each new triangle lies in one set of equal attributes.
            out["triangle_attributes"] = prepared.attributes[prepared.first[raw["component"]]]
    elif sw["A"] and regions is not None and len(regions):
        out["triangle_attributes"] = raw["region"].reshape(-1, 1).copy()
    if sw["n"]:
        out["neighbors"] = _neighbors(side_edge)
    if sw["p"] or (sw["c"] and not sw["r"]):
        out["segments"] = seg.astype(np.int32).reshape(-1, 2)
        out["segment_markers"] = final_seg_marker.astype(np.int32).reshape(-1, 1)
    if sw["e"]:
        out["edges"] = edges.astype(np.int32)
        out["edge_markers"] = edge_markers.astype(np.int32).reshape(-1, 1)
    if sw["p"] and tri.get("holes") is not None and len(holes):
        out["holes"] = holes.copy()
    if sw["p"] and tri.get("regions") is not None:
        out["regions"] = np.array(tri["regions"], dtype=np.float64, ndmin=2)
    return out


_SPLITTING = ("allowed", "not-on-boundary", "not-on-segments")


def _refine_mesh(tri, sw, vertices):
    """Triangle's -r: the engine's raw output for the mesh tri['triangles']
    and the prepared input (_refine.py). With p the segments are constraints
    too; holes and regions are ignored (the mesh has its holes and its
    triangle attributes already); 'a' alone reads triangle_max_area."""
    if tri.get("triangles") is None:
        raise ValueError("switch 'r' refines a mesh: tri needs the key 'triangles'")
    triangles = np.asarray(tri["triangles"])
    if triangles.ndim == 2 and triangles.shape[1] == 6:
        triangles = triangles[:, :3]  # o2's midpoint nodes are not refined (Triangle drops them too)
    bounds = tri.get("triangle_max_area") if sw["a_regions"] else None
    prepared = _refine.prepare(vertices, triangles, tri.get("segments") if sw["p"] else None,
                               tri.get("triangle_attributes"), bounds)
    refine = sw["q"] is not None or sw["a"] is not None or bool((prepared.bounds > 0).any())
    raw = _refine.run(vertices, prepared, min_angle=sw["q"] or 0.0, max_area=sw["a"], max_steiner=sw["S"],
                      conforming=sw["D"], refine=refine, segment_splitting=_SPLITTING[sw["Y"]])
    return raw, prepared


def delaunay(points):
    """The Delaunay triangulation of points: (m, 3) int32 vertex indices (triangle.delaunay)."""
    return triangulate({"vertices": points}, "")["triangles"]


def convex_hull(points):
    """The convex hull's edges: (h, 2) int32 vertex indices (triangle.convex_hull)."""
    return triangulate({"vertices": points}, "c")["segments"]


def voronoi(points):
    """The Voronoi diagram of points, as triangle.voronoi returns it: a tuple
    (vertices (t, 2) float64, edges (e, 2) int32, ray_origins (r,) int32,
    ray_directions (r, 2) float64). From the Delaunay triangulation
    (delaunay(points)): vertex i is the circumcenter of triangle i; an edge
    joins the circumcenters of two triangles sharing an edge; each convex
    hull edge a->b (counter-clockwise) gives a ray from its triangle's
    circumcenter along its outward normal (b - a turned clockwise, as long
    as the edge, as Triangle gives it)."""
    points = _engine.points_array(points, "points", allow_empty=False)
    triangles = delaunay(points).astype(np.int64)
    corners = points[triangles]
    # Circumcenters relative to corner 0 (fewer cancellations).
    b = corners[:, 1] - corners[:, 0]
    c = corners[:, 2] - corners[:, 0]
    d = 2.0 * (b[:, 0] * c[:, 1] - b[:, 1] * c[:, 0])
    bb, cc = (b * b).sum(axis=1), (c * c).sum(axis=1)
    centers = corners[:, 0] + np.stack([(c[:, 1] * bb - b[:, 1] * cc) / d, (b[:, 0] * cc - c[:, 0] * bb) / d], axis=1)

    # The sides (opposite corner i: corner i + 1 to i + 2, counter-clockwise)
    # and the triangles across them, in edge order: an edge joins the
    # circumcenters of its two triangles (the lower first), a hull side
    # gives a ray.
    _, side_edge, uses = _edge_table(triangles, len(points))
    across = _neighbors(side_edge).ravel().astype(np.int64)
    side_edge = side_edge.ravel()
    side_triangle = np.arange(len(side_edge)) // 3
    inner = np.flatnonzero(across > side_triangle)
    inner = inner[np.argsort(side_edge[inner])]
    edges = np.stack([side_triangle[inner], across[inner]], axis=1)
    hull = np.flatnonzero(uses[side_edge] == 1)
    hull = hull[np.argsort(side_edge[hull])]  # hull sides, in edge order
    ray_origins = hull // 3
    step = points[triangles[:, [2, 0, 1]].ravel()[hull]] - points[triangles[:, [1, 2, 0]].ravel()[hull]]
    directions = np.stack([step[:, 1], -step[:, 0]], axis=1)
    return (np.ascontiguousarray(centers), edges.astype(np.int32), ray_origins.astype(np.int32),
            np.ascontiguousarray(directions))
