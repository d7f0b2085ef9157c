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

from . import _core, _engine, _refine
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


def _markers(tri, key, count):
    """tri[key] (one marker a row) as a contiguous int64 vector; empty when not given."""
    if tri.get(key) is None:
        return _NO_MARKERS
    return np.ascontiguousarray(_column(tri[key], key, count, np.int64)[:, 0])


# Parsed switch strings (parse_switches is a pure function of the string;
# triangulate only reads the dict): most programs use a handful.
_PARSED = {}
_NO_MARKERS = np.zeros(0, dtype=np.int64)
_NO_TABLE = np.zeros((0, 0))
_NO_SEGMENTS = np.zeros((0, 2), dtype=np.uint32)


def _switches(opts):
    sw = _PARSED.get(opts) if isinstance(opts, str) else None
    if sw is None:
        sw = parse_switches(opts)
        if len(_PARSED) < 256:
            _PARSED[opts] = sw
    return sw


def triangulate(tri, opts=""):
    """Triangulate the dictionary `tri` as PyPI triangle's
    triangle.triangulate(tri, opts) does (module docstring: keys, switches,
    differences). Returns a new dictionary of numpy arrays."""
    sw = _switches(opts)
    if "vertices" not in tri:
        raise ValueError("tri: the key 'vertices' is required")
    vertices = _engine.points_array(tri["vertices"], "vertices", allow_empty=False)
    n_in = len(vertices)
    attributes = None
    if tri.get("vertex_attributes") is not None:
        attributes = np.ascontiguousarray(_column(tri["vertex_attributes"], "vertex_attributes", n_in, np.float64))
    vertex_markers = _markers(tri, "vertex_markers", n_in)

    segments, holes, segment_markers = _NO_SEGMENTS, None, _NO_MARKERS
    if sw["r"]:
        raw, prepared = _refine_mesh(tri, sw, vertices)
        segments = np.ascontiguousarray(prepared.segments, dtype=np.uint32)
        output_count = prepared.output_count
        if sw["p"]:
            holes = _engine.points_array(tri.get("holes"), "holes")
            segment_markers = np.zeros(len(segments), dtype=np.int64)
            if tri.get("segment_markers") is not None:
                segment_markers[:prepared.segment_count] = _markers(tri, "segment_markers", prepared.segment_count)
        mesh_attributes = None if attributes is None else \
            _refine.vertex_attributes(vertices, prepared.triangles, attributes, raw)
        triangle_attributes = None if prepared.attributes is None else \
            prepared.attributes[prepared.first[raw["component"]]]  # each new triangle lies in one set
    else:
        raw, segments, holes, regions = _mesh_pslg(tri, sw, vertices)
        output_count = len(segments)
        if sw["p"]:
            segment_markers = _markers(tri, "segment_markers", len(segments))
        mesh_attributes = None if attributes is None else \
            interpolate_vertex_attributes(vertices, segments, attributes, raw, arrays_checked=True)
        triangle_attributes = raw["region"].reshape(-1, 1) if sw["A"] and regions is not None and len(regions) \
            else None

    # Triangle's numbering, edges, segments, markers, neighbours and o2
    # nodes in one pass in C++ (TriangleOutput.h).
    hull = sw["c"] and not sw["r"]
    out = _core.triangle_output(
        vertices, segments, vertex_markers, segment_markers,
        _NO_TABLE if attributes is None else attributes, _NO_TABLE if attributes is None else mesh_attributes,
        raw["points"], raw["triangles"], raw["segment_edges"], raw["segment_edge_input"],
        raw["input_point_to_vertex"], output_count, sw["p"] or hull, hull, sw["e"], sw["o2"], sw["n"],
        triangle_attributes)
    if sw["p"] and tri.get("holes") is not None and len(holes):
        out["holes"] = holes.copy()
    if sw["p"] and tri.get("regions") is not None:
        out["regions"] = np.array(tri["regions"], dtype=np.float64, ndmin=2)
    return out


def _mesh_pslg(tri, sw, vertices):
    """The engine's raw output for tri as a PSLG (no r), and the segments,
    holes and regions it was given."""
    segments, holes, regions = _NO_SEGMENTS, None, None
    if sw["p"]:
        segments = _engine.index_array(tri.get("segments"), "segments", len(vertices))
        holes = _engine.points_array(tri.get("holes"), "holes")
        if tri.get("regions") is not None and (sw["A"] or sw["a_regions"]):
            regions = _engine.regions_array(tri["regions"])
            if not sw["A"]:
                regions[:, 2] = 0.0
            if not sw["a_regions"]:
                regions[:, 3] = 0.0
    domain = "hull" if (sw["c"] or not sw["p"]) else "interior"
    refine = sw["q"] is not None or sw["a"] is not None or (regions is not None and (regions[:, 3] > 0).any())
    raw = _engine.run(vertices, segments, holes, regions, min_angle=sw["q"] or 0.0, max_area=sw["a"],
                      max_steiner=sw["S"], domain=domain, hole_rule="seeds", conforming=sw["D"],
                      refine=refine, segment_splitting=_SPLITTING[sw["Y"]], stats=False, arrays_checked=True,
                      input_triangulation=tri.get("vertex_attributes") is not None)
    return raw, segments, holes, regions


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
    """The Delaunay triangulation of points: (m, 3) int32 vertex indices (triangle.delaunay);
    triangulate({'vertices': points}, '')['triangles'] without the rest of its dictionary."""
    vertices = _engine.points_array(points, "vertices", allow_empty=False)
    raw = _engine.run(vertices, None, None, None, min_angle=0.0, domain="hull", hole_rule="seeds", refine=False,
                      stats=False, arrays_checked=True)
    return _core.delaunay_triangles(raw["input_point_to_vertex"], raw["points"], raw["triangles"])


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
    _, side_edge, uses, across = _core.mesh_edges(triangles.astype(np.uint32), len(points))
    across = across.ravel().astype(np.int64)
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
