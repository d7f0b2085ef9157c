"""quality_triangle.py - Shewchuk's Triangle (PyPI `triangle`) as the
reference of Testing/Quality, and whether its mesh met the angle bound.

run(case, numpy, triangle) meshes one case in-process with the switches
Triangle is given for a .poly file: `p` (the PSLG; every face enclosed by
segments is meshed, hole points make holes), `c` as well when the input has
no closed loop (our engine then meshes the convex hull too), `q<angle>`,
`a<area>` when the case has an area bound, `Q`. It returns a Reference: the
triangle count, the area, the smallest angle and the convergence verdict.

Triangle converged when every triangle meets the angle bound except the
triangles at input angles below the bound: the rule Testing/Verifier applies
to our mesh (Criteria::smallInputAngleDegrees set to the bound), computed
here from Triangle's own output: its output segments are the subsegments of
the input segments, each with the marker of its input segment (we number
them). Two different segments leaving a vertex less than the bound apart
meet at a small input angle there (an input point, or where they cross): a
triangle with a corner at that vertex, or with an edge from one of those
segments to the other, is exempt.
"""

import math

# Angles within this many degrees below the bound meet it (the verifier's
# tolerance): rounding in the angle computation, not a worse triangle.
ANGLE_TOLERANCE = 1e-9


class Reference:
    def __init__(self):
        self.triangles = 0
        self.area = 0.0
        self.min_angle = 0.0
        self.converged = False
        self.bad = 0       # triangles below the bound
        self.exempt = 0    # of those, at input angles below the bound
        self.worst = ""    # the worst triangle not exempt, when there is one


def switches(case):
    """Triangle's switches for the case (it reads no exponents in numbers)."""
    s = "p" + ("" if case.closed else "c") + "q%r" % case.angle
    if case.max_area > 0:
        s += "a" + fixed(case.max_area)
    return s + "Q"


def fixed(value):
    """value written without an exponent, with 12 significant digits."""
    digits = max(0, 11 - int(math.floor(math.log10(value))))
    return ("%.*f" % (digits, value)).rstrip("0").rstrip(".")


def min_angles(np, points, tris):
    """Each triangle's smallest angle in degrees (atan2(|cross|, dot))."""
    corners = [points[tris[:, k]] for k in range(3)]
    smallest = np.full(len(tris), 180.0)
    for k in range(3):
        p, q, r = corners[k], corners[(k + 1) % 3], corners[(k + 2) % 3]
        u, v = q - p, r - p
        angle = np.degrees(np.arctan2(np.abs(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]), (u * v).sum(axis=1)))
        smallest = np.minimum(smallest, angle)
    return smallest


def small_input_angles(np, points, subsegments, segment_of_subsegment, bound):
    """(sites, pairs, segments_at): the vertices where two different input
    segments leave less than `bound` degrees apart, those pairs of segments,
    and for each vertex on a segment the set of segments it lies on.

    Each subsegment leaves both its ends in one direction; at a vertex, sorted
    by direction, two different segments less than the bound apart have two
    neighbouring directions of different segments at most that far apart, so
    only neighbours (and the last with the first) are compared."""
    a, b = subsegments[:, 0], subsegments[:, 1]
    d = points[b] - points[a]
    vertex = np.concatenate([a, b])
    direction = np.concatenate([np.arctan2(d[:, 1], d[:, 0]), np.arctan2(-d[:, 1], -d[:, 0])])
    segment = np.concatenate([segment_of_subsegment, segment_of_subsegment])
    order = np.lexsort((direction, vertex))
    vertex, direction, segment = vertex[order], direction[order], segment[order]
    n = len(vertex)
    starts = np.flatnonzero(np.r_[True, vertex[1:] != vertex[:-1]])
    group_start = np.repeat(starts, np.diff(np.r_[starts, n]))
    following = np.arange(1, n + 1)
    last = np.r_[vertex[1:] != vertex[:-1], True]
    following[last] = group_start[last]  # the last direction at a vertex wraps round to its first
    gap = np.mod(direction[following] - direction, 2 * math.pi)
    gap = np.minimum(gap, 2 * math.pi - gap)
    small = (segment[following] != segment) & (gap < math.radians(bound)) & (following != np.arange(n))
    sites = set(vertex[small].tolist())
    pairs = {(min(p, q), max(p, q)) for p, q in zip(segment[small].tolist(), segment[following][small].tolist())}
    segments_at = {}
    for v, s in set(zip(vertex.tolist(), segment.tolist())):
        segments_at.setdefault(v, set()).add(s)
    return sites, pairs, segments_at


def judge(np, ref, points, tris, subsegments, segment_of_subsegment, bound):
    """Fills ref.min_angle, bad, exempt, converged and worst."""
    if len(tris) == 0:
        ref.min_angle = 0.0
        return
    smallest = min_angles(np, points, tris)
    ref.min_angle = float(smallest.min())
    bad = np.nonzero(smallest < bound - ANGLE_TOLERANCE)[0]
    ref.bad = len(bad)
    if not len(bad):
        ref.converged = True
        return
    sites, pairs, segments_at = small_input_angles(np, points, subsegments, segment_of_subsegment, bound)

    def exempt(t):
        corners = [int(v) for v in tris[t]]
        if any(v in sites for v in corners):
            return True
        for k in range(3):
            for p in segments_at.get(corners[k], ()):
                for q in segments_at.get(corners[(k + 1) % 3], ()):
                    if p != q and (min(p, q), max(p, q)) in pairs:
                        return True
        return False

    worst = None
    for t in bad.tolist():
        if exempt(t):
            ref.exempt += 1
        elif worst is None or smallest[t] < smallest[worst]:
            worst = t
    ref.converged = worst is None
    if worst is not None:
        corners = points[tris[worst]]
        ref.worst = "%d of %d triangles below %g degrees not at small input angles; the worst %.4g degrees at %s" % (
            ref.bad - ref.exempt, len(tris), bound, smallest[worst],
            ", ".join("(%.6g, %.6g)" % (x, y) for x, y in corners.tolist()))


def run(case, np, triangle, keep=False):
    """Triangle's mesh of the case, judged; a Reference (with the mesh in
    points, tris and subsegments when keep)."""
    data = {"vertices": np.array(case.vertices, dtype=float).reshape(-1, 2)}
    if case.segments:
        # (Without segments, none are passed: the binding fails on empty
        # arrays; Triangle then meshes the convex hull, as the engine does.)
        data["segments"] = np.array(case.segments, dtype=np.int32).reshape(-1, 2)
        # Each segment's number (+ 2: Triangle gives markers 0 and 1 meanings
        # of its own) comes back on each of its subsegments, crossings and
        # splits too.
        data["segment_markers"] = np.arange(2, len(case.segments) + 2, dtype=np.int32).reshape(-1, 1)
    if case.holes:
        data["holes"] = np.array(case.holes, dtype=float).reshape(-1, 2)
    out = triangle.triangulate(data, switches(case))
    points = np.asarray(out["vertices"], dtype=float).reshape(-1, 2)
    tris = np.asarray(out.get("triangles", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
    subsegments = np.asarray(out.get("segments", np.zeros((0, 2))), dtype=np.int64).reshape(-1, 2)
    markers = np.asarray(out.get("segment_markers", np.zeros((0, 1))), dtype=np.int64).reshape(-1)
    ref = Reference()
    ref.triangles = len(tris)
    if len(tris):
        a, b, c = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
        cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
        ref.area = 0.5 * math.fsum(np.abs(cross).tolist())
    judge(np, ref, points, tris, subsegments, markers - 2, case.angle)
    if keep:
        ref.points, ref.tris, ref.subsegments = points, tris, subsegments
    return ref
