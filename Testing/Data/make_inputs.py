#!/usr/bin/env python3
"""make_inputs.py - writes the RuppertMesh test inputs Data/*.poly, Data/grid-3x3.vtp
and Data/README.md.

Every input is a planar straight-line graph (PSLG) written in Shewchuk's Triangle
.poly format, numbered from 0:

    # <what it is; made by Testing/Data/make_inputs.py>
    # area: <exact area of the domain meshed in DomainMode::Interior>
    [# area-nesting: <the area under HoleRule::Nesting, where it differs>]
    # closed: yes|no
    [# seeded: every face]
    <#vertices> 2 0 0
    <id> <x> <y>
    <#segments> 0
    <id> <a> <b>
    <#holes>
    <id> <x> <y>
    [<#regions>
     <id> <x> <y> <attribute> <max area>]

The area is what a correct mesh of the default "interior" domain must cover, and
it is the same under both domain rules of Filters/Engine/Domain.h: HoleRule::Seeds
(Triangle's -p: every face enclosed by segments, minus the faces holding a hole
point) and HoleRule::Nesting (the faces of one connected component of the segments
share one depth, 1 + the depth of the face holding the component's outer boundary;
odd depths are meshed), under both plus faces holding a region seed and minus
faces holding a hole point. So every face meant as a hole has a hole point, and
every face meant as domain at an even depth a region seed. The one exception,
on purpose, is two-surfaces.poly: there `# area:` is Triangle's and
`# area-nesting:` the nesting rule's. For an input without closed loops the area
is that of the convex hull of the points. Faces are computed exactly
(exact_geometry.Arrangement: the boundary cycles of the segment graph, its
connected components and the face each lies in); coordinates are doubles, a
double is a rational number, and the shoelace formula over fractions.Fraction is
exact; the value written is the double nearest to that rational.

Each PSLG is checked before it is written (see `validate`): every segment index
is in range, no two segments meet except at a shared endpoint (except in
crossing-segments.poly, whose purpose is crossings; its faces are computed after
splitting them), no vertex lies inside a segment, every hole point and region
seed lies strictly inside a bounded face and off every segment, no face holds
two seeds, the areas under the two rules agree (differ for two-surfaces.poly),
and in a map (`# seeded: every face`) every face holds a seed. All predicates
are exact. Testing/Data/check_with_triangle.py checks the written files against
Triangle itself.

Python 3 standard library only, deterministic: running it twice writes the same
bytes. Generated coordinates are rounded to 9 decimals so that a last-bit
difference in a platform's sin/cos cannot change the files.

Usage: python3 Testing/Data/make_inputs.py [output directory, default Data/]
"""

import bisect
import math
import os
import random
import sys
from fractions import Fraction

from exact_geometry import Arrangement, closed_segments_meet, fmt, on_closed_segment, orient, vtp_text

PROVENANCE = "made by Testing/Data/make_inputs.py, public domain / CC0, RuppertMesh project"


def r9(value):
    """A generated coordinate, rounded to 9 decimals (see the module comment)."""
    return float(round(value, 9))


# ---------------------------------------------------------------------------
# Exact geometry on doubles. Fraction(x) of a double is its exact value, so the
# sign of every determinant below is the true sign, never a rounding artefact.

def exact(point):
    return (Fraction(point[0]), Fraction(point[1]))


def properly_cross(a, b, c, d):
    """ab and cd cross at one point interior to both (no endpoint involved)."""
    o1, o2 = orient(a, b, c), orient(a, b, d)
    o3, o4 = orient(c, d, a), orient(c, d, b)
    return o1 * o2 < 0 and o3 * o4 < 0


def shoelace(points):
    """Exact signed area of the polygon through `points` (> 0 when counter-clockwise)."""
    total = Fraction(0)
    n = len(points)
    for i in range(n):
        x0, y0 = points[i]
        x1, y1 = points[(i + 1) % n]
        total += x0 * y1 - x1 * y0
    return total / 2


def convex_hull(points):
    """Andrew's monotone chain with exact orientation; counter-clockwise, no collinear points."""
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts

    def half(sequence):
        chain = []
        for p in sequence:
            while len(chain) >= 2 and orient(chain[-2], chain[-1], p) <= 0:
                chain.pop()
            chain.append(p)
        return chain

    lower, upper = half(pts), half(reversed(pts))
    return lower[:-1] + upper[:-1]


# ---------------------------------------------------------------------------
# The PSLG being built, with the bookkeeping the checker and the area need.

class Pslg:
    def __init__(self, name, summary, notes=()):
        self.name = name          # file name without .poly
        self.summary = summary    # one line: what it is
        self.notes = list(notes)  # extra lines for the file header and README
        self.points = []          # (x, y) doubles
        self.segments = []        # (a, b) indices
        self.holes = []           # (x, y)
        self.regions = []         # (x, y, attribute, max area)
        self.loops = []           # closed loops: lists of point indices
        self.allow_defects = False  # crossings, duplicates, zero-length and repeated segments allowed
        self.rules_differ = False   # the area under nesting differs from Triangle's (two-surfaces.poly)
        self.vtp_polygons = None    # loops to write as Data/<name>.vtp too, as VTK polygons
        self.seeded_every_face = False  # a map: every face holds a region seed or a hole point

    def point(self, x, y):
        self.points.append((float(x), float(y)))
        return len(self.points) - 1

    def point_at(self, x, y):
        """The point at (x, y): an earlier one there, or a new one (for loops that
        share borders)."""
        p = (float(x), float(y))
        if p in self.points:
            return self.points.index(p)
        return self.point(*p)

    def segment(self, a, b):
        self.segments.append((a, b))

    def path(self, coordinates):
        """An open chain of segments through new points; returns their indices."""
        ids = [self.point(x, y) for x, y in coordinates]
        for a, b in zip(ids, ids[1:]):
            self.segment(a, b)
        return ids

    def loop(self, coordinates):
        """A closed loop of segments through new points; returns their indices."""
        ids = [self.point(x, y) for x, y in coordinates]
        return self.loop_of(ids)

    def loop_of(self, ids):
        """A closed loop of segments through existing points; an edge that is
        already a segment (a border shared with an earlier loop) is not repeated."""
        present = {frozenset(s) for s in self.segments}
        for i, a in enumerate(ids):
            b = ids[(i + 1) % len(ids)]
            if frozenset((a, b)) not in present:
                self.segment(a, b)
        self.loops.append(list(ids))
        return ids

    def hole(self, x, y):
        self.holes.append((float(x), float(y)))

    def region(self, x, y, attribute, max_area):
        self.regions.append((float(x), float(y), float(attribute), float(max_area)))

    def loop_polygon(self, loop):
        return [exact(self.points[i]) for i in loop]


# ---------------------------------------------------------------------------
# Faces, the domain area under both rules, and validation.

def repaired_graph(pslg):
    """Exact points and segments of the PSLG once crossings are split: equal points
    merged, zero-length segments dropped, each segment cut at every vertex and
    every crossing on it, repeated pieces kept once. (Only crossing-segments.poly
    needs this; the others are checked to need none of it.)"""
    ids = {}
    points = []
    for p in pslg.points:
        q = exact(p)
        if q not in ids:
            ids[q] = len(points)
            points.append(q)
    segs = []
    for a, b in pslg.segments:
        pa, pb = exact(pslg.points[a]), exact(pslg.points[b])
        if pa != pb:
            segs.append((pa, pb))
    cuts = [set([pa, pb]) for pa, pb in segs]
    for i, (pa, pb) in enumerate(segs):
        for q in points:
            if on_closed_segment(q, pa, pb):
                cuts[i].add(q)
        for j in range(i + 1, len(segs)):
            pc, pd = segs[j]
            if properly_cross(pa, pb, pc, pd):
                t = orient(pc, pd, pa) / (orient(pc, pd, pa) - orient(pc, pd, pb))
                x = (pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]))
                cuts[i].add(x)
                cuts[j].add(x)
    pieces = set()
    for (pa, pb), on in zip(segs, cuts):
        along = sorted(on, key=lambda q: (q[0] - pa[0]) * (pb[0] - pa[0]) + (q[1] - pa[1]) * (pb[1] - pa[1]))
        for q, r in zip(along, along[1:]):
            for p in (q, r):
                if p not in ids:
                    ids[p] = len(points)
                    points.append(p)
            pieces.add((min(ids[q], ids[r]), max(ids[q], ids[r])))
    return points, sorted(pieces)


def arrangement(pslg):
    """The faces of the PSLG (exact_geometry.Arrangement)."""
    if pslg.allow_defects:
        points, segments = repaired_graph(pslg)
    else:
        points = [exact(p) for p in pslg.points]
        segments = pslg.segments
    return Arrangement(points, segments)


def domain_areas(pslg):
    """Exact area of the domain under (HoleRule::Seeds, HoleRule::Nesting): every
    bounded face, or the faces of odd nesting depth; minus faces with a hole
    point, plus faces with a region seed (Filters/Engine/Domain.h). Without a
    closed loop: the convex hull, under both."""
    if not pslg.loops:
        hull = shoelace(convex_hull([exact(p) for p in pslg.points]))
        return hull, hull
    faces = arrangement(pslg)
    seeds2, nesting2 = faces.rule_areas([exact(h) for h in pslg.holes], [exact(r[:2]) for r in pslg.regions])
    return Fraction(seeds2) / 2, Fraction(nesting2) / 2


def intersecting_pairs(pslg):
    """All pairs (i, j) of segments whose closed segments share a point they are
    not allowed to share: anything but a common endpoint (by index), and a common
    endpoint only if the segments do not overlap along a line. A sweep over x:
    segments sorted by their left end; only pairs overlapping in x are tested."""
    pts = [exact(p) for p in pslg.points]
    items = []
    for k, (a, b) in enumerate(pslg.segments):
        pa, pb = pts[a], pts[b]
        items.append((min(pa[0], pb[0]), max(pa[0], pb[0]), k))
    items.sort()
    bad = []
    active = []
    for xmin, xmax, k in items:
        active = [item for item in active if item[1] >= xmin]
        a, b = pslg.segments[k]
        pa, pb = pts[a], pts[b]
        ylo, yhi = min(pa[1], pb[1]), max(pa[1], pb[1])
        for _, _, m in active:
            c, d = pslg.segments[m]
            pc, pd = pts[c], pts[d]
            if max(pc[1], pd[1]) < ylo or min(pc[1], pd[1]) > yhi:
                continue
            shared = {a, b} & {c, d}
            if len(shared) == 2:
                bad.append((m, k))  # the same segment twice
            elif len(shared) == 1:
                s = shared.pop()
                far_k = pb if a == s else pa
                far_m = pd if c == s else pc
                # Sharing an endpoint is fine unless one segment runs along the other.
                if on_closed_segment(far_k, pc, pd) or on_closed_segment(far_m, pa, pb):
                    bad.append((m, k))
            elif closed_segments_meet(pa, pb, pc, pd):
                bad.append((m, k))
        active.append((xmin, xmax, k))
    return bad


def points_on_segments(pslg):
    """(point, segment) pairs where a point that is not an endpoint of the segment
    lies on it (also catches a point coinciding with an endpoint)."""
    pts = [exact(p) for p in pslg.points]
    order = sorted(range(len(pts)), key=lambda i: pts[i][0])
    xs = [pts[i][0] for i in order]
    found = []
    for k, (a, b) in enumerate(pslg.segments):
        pa, pb = pts[a], pts[b]
        lo = bisect.bisect_left(xs, min(pa[0], pb[0]))
        hi = bisect.bisect_right(xs, max(pa[0], pb[0]))
        for i in order[lo:hi]:
            if i in (a, b):
                continue
            p = pts[i]
            if pa == pb:
                if p == pa:
                    found.append((i, k))
            elif on_closed_segment(p, pa, pb):
                found.append((i, k))
    return found


def validate(pslg):
    """Raise ValueError describing the first thing wrong with `pslg`."""
    n = len(pslg.points)
    for x, y in pslg.points:
        if not (math.isfinite(x) and math.isfinite(y)):
            raise ValueError(f"{pslg.name}: non-finite coordinate")
    for k, (a, b) in enumerate(pslg.segments):
        if not (0 <= a < n and 0 <= b < n):
            raise ValueError(f"{pslg.name}: segment {k} has an index out of range")
    if not pslg.allow_defects:
        if len(set(pslg.points)) != n:
            raise ValueError(f"{pslg.name}: duplicate points")
        for k, (a, b) in enumerate(pslg.segments):
            if a == b:
                raise ValueError(f"{pslg.name}: segment {k} is degenerate")
        bad = intersecting_pairs(pslg)
        if bad:
            raise ValueError(f"{pslg.name}: segments {bad[0]} meet away from a shared endpoint")
        on = points_on_segments(pslg)
        if on:
            raise ValueError(f"{pslg.name}: point {on[0][0]} lies on segment {on[0][1]}")
    # Loops: segments exist for each edge; no loop repeats a vertex.
    segment_set = {frozenset(s) for s in pslg.segments}
    for loop in pslg.loops:
        if len(set(loop)) != len(loop) or len(loop) < 3:
            raise ValueError(f"{pslg.name}: loop repeats a vertex or is too short")
        for i, a in enumerate(loop):
            if frozenset((a, loop[(i + 1) % len(loop)])) not in segment_set:
                raise ValueError(f"{pslg.name}: loop edge is not a segment")
        if shoelace(pslg.loop_polygon(loop)) == 0:
            raise ValueError(f"{pslg.name}: loop has zero area")
    # Seeds: each strictly inside a bounded face, one seed to a face (rule_areas
    # checks both), and off every segment (below).
    if pslg.loops:
        seeds, nesting = domain_areas(pslg)
        if seeds != nesting and not pslg.rules_differ:
            raise ValueError(f"{pslg.name}: the area under the seeds rule ({float(seeds)}) is not the area "
                             f"under nesting ({float(nesting)}): a face meant as a hole lacks a hole point")
        if seeds == nesting and pslg.rules_differ:
            raise ValueError(f"{pslg.name}: the rules were meant to differ")
        if pslg.seeded_every_face:
            faces = arrangement(pslg)
            holed, seeded = faces.seeded_faces([exact(h) for h in pslg.holes], [exact(r[:2]) for r in pslg.regions])
            if len(holed) + len(seeded) != len(faces.faces):
                raise ValueError(f"{pslg.name}: {len(faces.faces) - len(holed) - len(seeded)} faces hold no seed")
    pts = [exact(p) for p in pslg.points]
    for h in pslg.holes + [r[:2] for r in pslg.regions]:
        if any(pts[a] != pts[b] and on_closed_segment(exact(h), pts[a], pts[b]) for a, b in pslg.segments):
            raise ValueError(f"{pslg.name}: seed {h} lies on a segment")


# ---------------------------------------------------------------------------
# Writing.


def poly_text(pslg, area, area_nesting):
    lines = [f"# {pslg.name}.poly: {pslg.summary}; {PROVENANCE}"]
    lines.append(f"# area: {fmt(area)}")
    if area_nesting != area:
        lines.append(f"# area-nesting: {fmt(area_nesting)}")
    lines.append(f"# closed: {'yes' if pslg.loops else 'no'}")
    if pslg.seeded_every_face:
        lines.append("# seeded: every face")
    for note in pslg.notes:
        lines.append(f"# {note}")
    lines.append(f"{len(pslg.points)} 2 0 0")
    for i, (x, y) in enumerate(pslg.points):
        lines.append(f"{i} {fmt(x)} {fmt(y)}")
    lines.append(f"{len(pslg.segments)} 0")
    for i, (a, b) in enumerate(pslg.segments):
        lines.append(f"{i} {a} {b}")
    lines.append(f"{len(pslg.holes)}")
    for i, (x, y) in enumerate(pslg.holes):
        lines.append(f"{i} {fmt(x)} {fmt(y)}")
    if pslg.regions:
        lines.append(f"{len(pslg.regions)}")
        for i, (x, y, attribute, max_area) in enumerate(pslg.regions):
            lines.append(f"{i} {fmt(x)} {fmt(y)} {fmt(attribute)} {fmt(max_area)}")
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------
# Shapes used by several inputs.

def regular_polygon(cx, cy, radius, count, phase=0.0):
    return [(r9(cx + radius * math.cos(phase + 2 * math.pi * i / count)),
             r9(cy + radius * math.sin(phase + 2 * math.pi * i / count))) for i in range(count)]


def square(x0, y0, x1, y1):
    """Counter-clockwise rectangle."""
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def arc(cx, cy, radius, start_degrees, end_degrees, steps):
    """steps + 1 points from start to end angle (both included)."""
    out = []
    for i in range(steps + 1):
        t = math.radians(start_degrees + (end_degrees - start_degrees) * i / steps)
        out.append((r9(cx + radius * math.cos(t)), r9(cy + radius * math.sin(t))))
    return out


def star_polygon(rng, cx, cy, count, rmin, rmax, jitter=0.4):
    """A polygon star-shaped about (cx, cy): angles strictly increasing with gaps
    below pi (jitter < 0.5 keeps each gap under (1 + 2 jitter) 2 pi / count), so it
    is simple and (cx, cy) is strictly inside it."""
    out = []
    for i in range(count):
        t = 2 * math.pi * (i + 0.5 + rng.uniform(-jitter, jitter)) / count
        r = rng.uniform(rmin, rmax)
        out.append((r9(cx + r * math.cos(t)), r9(cy + r * math.sin(t))))
    return out


def fractal_star(rng, cx, cy, radius, base, levels, roughness, rmin, rmax):
    """A coastline by midpoint displacement in polar coordinates: start with
    `base` points around (cx, cy), then `levels` times put a point between each
    pair, at a random angle between theirs, with the mean log-radius displaced by
    an amount that shrinks by `roughness` per level. Angles keep increasing, so the
    loop stays star-shaped about (cx, cy) and cannot cross itself."""
    angles = [2 * math.pi * i / base for i in range(base)]
    logr = [math.log(radius) + rng.uniform(-0.25, 0.25) for _ in range(base)]
    amplitude = 0.25
    for _ in range(levels):
        amplitude *= roughness
        new_angles, new_logr = [], []
        count = len(angles)
        for i in range(count):
            t0, t1 = angles[i], angles[(i + 1) % count] + (2 * math.pi if i == count - 1 else 0.0)
            new_angles.append(angles[i])
            new_logr.append(logr[i])
            new_angles.append(t0 + (t1 - t0) * rng.uniform(0.35, 0.65))
            new_logr.append(0.5 * (logr[i] + logr[(i + 1) % count]) + rng.gauss(0.0, amplitude))
        angles, logr = new_angles, new_logr
    out = []
    for t, lr in zip(angles, logr):
        r = min(rmax, max(rmin, math.exp(lr)))
        out.append((r9(cx + r * math.cos(t)), r9(cy + r * math.sin(t))))
    return out


# ---------------------------------------------------------------------------
# Delaunay facts for fig3 (brute force: 12 points, exact in-circle tests).

def in_circle(a, b, c, d):
    """> 0 when d is strictly inside the circle through counter-clockwise a, b, c."""
    rows = [(p[0] - d[0], p[1] - d[1]) for p in (a, b, c)]
    m = [(x, y, x * x + y * y) for x, y in rows]
    return (m[0][0] * (m[1][1] * m[2][2] - m[2][1] * m[1][2])
            - m[0][1] * (m[1][0] * m[2][2] - m[2][0] * m[1][2])
            + m[0][2] * (m[1][0] * m[2][1] - m[2][0] * m[1][1]))


def delaunay_brute_force(points):
    """Triangles whose circumcircle holds no other point (input in general position)."""
    pts = [exact(p) for p in points]
    n = len(pts)
    triangles = []
    for i in range(n):
        for j in range(i + 1, n):
            for k in range(j + 1, n):
                a, b, c = pts[i], pts[j], pts[k]
                o = orient(a, b, c)
                if o == 0:
                    continue
                tri = (i, j, k) if o > 0 else (i, k, j)
                A, B, C = (pts[t] for t in tri)
                if all(in_circle(A, B, C, pts[m]) < 0 for m in range(n) if m not in tri):
                    triangles.append(tri)
    return triangles


def smallest_angle_degrees(points, triangle):
    p = [points[i] for i in triangle]
    best = 180.0
    for k in range(3):
        a, b, c = p[k], p[(k + 1) % 3], p[(k + 2) % 3]
        u = (b[0] - a[0], b[1] - a[1])
        v = (c[0] - a[0], c[1] - a[1])
        angle = math.degrees(math.atan2(abs(u[0] * v[1] - u[1] * v[0]), u[0] * v[0] + u[1] * v[1]))
        best = min(best, angle)
    return best


def delaunay_min_angle(points, triangles):
    return min(smallest_angle_degrees(points, t) for t in triangles)


# ---------------------------------------------------------------------------
# The inputs.

def fig3_polygon():
    """A U-shaped polygon, open to the right. Segment s is the underside of the
    upper arm; p (a dent in the top of the upper arm) and q (a bump on the lower
    arm) face each other across s, so the empty circle on pq as diameter makes pq
    a Delaunay edge that crosses s."""
    g = Pslg("fig3-polygon", "simple polygon in the spirit of Fig. 3 of Ruppert 1995 "
             "(segment s is not a Delaunay edge; the Delaunay triangulation of the vertices has skinny triangles)")
    ids = g.loop([(0.0, 0.0), (4.5, -0.3), (9.0, 0.0), (9.0, 1.2), (4.0, 1.4), (1.2, 1.1),
                  (1.2, 2.0), (8.5, 2.0), (8.5, 3.0), (4.25, 2.56), (0.0, 3.0), (-0.6, 1.5)])
    s = (ids[6], ids[7])
    p, q = ids[9], ids[4]
    triangles = delaunay_brute_force(g.points)
    edges = {frozenset(e) for t in triangles for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))}
    if frozenset(s) in edges or frozenset((p, q)) not in edges:
        raise ValueError("fig3-polygon: s should be crossed by the Delaunay edge pq")
    if not properly_cross(*(exact(g.points[i]) for i in (s[0], s[1], p, q))):
        raise ValueError("fig3-polygon: pq should cross s")
    # The Delaunay triangulation after splitting s at its midpoint (Fig. 3c).
    mid = tuple((a + b) / 2 for a, b in zip(g.points[s[0]], g.points[s[1]]))
    split_points = g.points + [mid]
    split_triangles = delaunay_brute_force(split_points)
    g.notes.append(f"s = segment {g.segments.index(s)} (vertices {s[0]}-{s[1]}) is crossed by the Delaunay edge "
                   f"pq = vertices {p}-{q}")
    g.notes.append(f"smallest angle of the Delaunay triangulation of the vertices: "
                   f"{delaunay_min_angle(g.points, triangles):.2f} degrees; after splitting s at its midpoint: "
                   f"{delaunay_min_angle(split_points, split_triangles):.2f} degrees")
    return g, {}


def letter_a():
    g = Pslg("letter-a", "outline of a capital letter A with serifs; the triangular counter is a hole with a hole point")
    g.loop([(0.5, 0.0), (3.0, 0.0), (3.0, 0.4), (2.45, 0.4), (2.95, 1.8),
            (7.05, 1.8), (7.55, 0.4), (7.0, 0.4), (7.0, 0.0), (9.5, 0.0), (9.5, 0.4), (9.0, 0.4),
            (5.6, 10.0), (4.4, 10.0), (1.0, 0.4), (0.5, 0.4)])
    g.loop([(3.44, 3.2), (5.0, 7.6), (6.56, 3.2)])  # clockwise: orientation must not matter
    g.hole(5.0, 4.5)
    return g, {}


def letter_r():
    """Capital R: stem, a bowl made of a half-ring (arcs of radius 2.7 and 1.3
    about (5.4, 7.3)), and a diagonal leg; the bowl's counter is the one hole."""
    g = Pslg("letter-r", "outline of a capital letter R whose bowl is approximated by circular arcs; "
             "the counter of the bowl is a hole with a hole point")
    outer = [(1.0, 0.0), (2.6, 0.0), (2.6, 4.4), (3.7, 4.4), (6.6, 0.0), (8.5, 0.0)]
    outer += arc(5.4, 7.3, 2.7, -80.0, 90.0, 34)  # from the top of the leg round to the top of the bowl
    outer += [(1.0, 10.0)]
    g.loop(outer)
    counter = [(2.6, 6.0), (2.6, 8.6)]
    counter += arc(5.4, 7.3, 1.3, 90.0, -90.0, 18)
    g.loop(counter)
    g.hole(3.5, 7.3)
    return g, {}


def square_with_holes():
    g = Pslg("square-with-holes", "10 x 10 square with three holes (a square, a triangle, a circle as a 24-gon), "
             "each with a hole point")
    g.loop(square(0.0, 0.0, 10.0, 10.0))
    g.loop(square(1.5, 6.0, 3.5, 8.0))
    g.hole(2.5, 7.0)
    g.loop([(6.0, 6.0), (9.0, 6.0), (7.5, 9.0)])
    g.hole(7.5, 7.0)
    g.loop(regular_polygon(5.0, 3.0, 2.0, 24))
    g.hole(5.0, 3.0)
    return g, {}


def square_nested_holes():
    g = Pslg("square-nested-holes", "square with a square hole holding a square island: the hole has a hole "
             "point at (3, 5) and is a hole by nesting too (depth 2 = hole, depth 3 = kept)",
             notes=["without the hole point Triangle meshes the whole square (area 100); "
                    "nesting alone still gives 68"])
    g.loop(square(0.0, 0.0, 10.0, 10.0))
    g.loop(square(2.0, 2.0, 8.0, 8.0))
    g.loop(square(4.0, 4.0, 6.0, 6.0))
    g.hole(3.0, 5.0)
    return g, {}


SPOKE_ANGLES = [0.0, 3.0, 7.0, 9.5, 14.0, 30.0, 33.0, 35.0, 60.0, 95.0, 98.0, 100.0,
                104.0, 140.0, 180.0, 183.0, 185.5, 220.0, 250.0, 254.0, 256.0, 290.0, 320.0, 323.0]
SPOKE_REACH = [1.0, 0.6, 1.0, 0.45, 0.8, 1.0, 0.5, 0.75, 0.9, 1.0, 0.35, 0.7,
               0.55, 1.0, 1.0, 0.4, 0.65, 0.85, 1.0, 0.3, 0.6, 0.95, 1.0, 0.5]


def spoke_ends():
    """End points of the spokes from (5, 5). A spoke with reach 1 ends on the
    boundary of the square [0, 10]^2, with the coordinate of that side set exactly
    so the end point is exactly on the side."""
    ends = []
    for degrees, reach in zip(SPOKE_ANGLES, SPOKE_REACH):
        t = math.radians(degrees)
        c, s = math.cos(t), math.sin(t)
        to_side = 5.0 / max(abs(c), abs(s))
        x, y = r9(5.0 + reach * to_side * c), r9(5.0 + reach * to_side * s)
        if reach == 1.0:
            if abs(c) >= abs(s):
                x = 10.0 if c > 0 else 0.0
            else:
                y = 10.0 if s > 0 else 0.0
        ends.append((x, y, reach == 1.0))
    return ends


def perimeter_position(x, y):
    """Position along the counter-clockwise boundary of [0, 10]^2 from (0, 0)."""
    if y == 0.0:
        return x
    if x == 10.0:
        return 10.0 + y
    if y == 10.0:
        return 30.0 - x
    return 40.0 - y


def spokes():
    g = Pslg("spokes", f"Fig. 26 of Ruppert 1995: {len(SPOKE_ANGLES)} spokes from the centre (5, 5) at small "
             "irregular angles (2 to 5 degrees apart in places), some ending on the boundary of the "
             "square [0,10]^2, the others inside it",
             notes=["spokes reaching the boundary cut the square into sectors; every sector touches the "
                    "outer boundary, so all of the square is domain"])
    ends = spoke_ends()
    corners = [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)]
    boundary = sorted(set(corners + [(x, y) for x, y, on_side in ends if on_side]), key=lambda p: perimeter_position(*p))
    boundary_ids = g.loop(boundary)
    centre = g.point(5.0, 5.0)
    for x, y, on_side in ends:
        end = boundary_ids[boundary.index((x, y))] if on_side else g.point(x, y)
        g.segment(centre, end)
    return g, {}


def spokes_open():
    g = Pslg("spokes-open", "the spokes of spokes.poly alone, without the square: no closed loop, "
             "so the default domain is the convex hull")
    centre = g.point(5.0, 5.0)
    for x, y, _ in spoke_ends():
        g.segment(centre, g.point(x, y))
    return g, {}


def fig24(degrees, name):
    """Triangle pqr with the angle at q as given: q = (1, 5), r = q + (8, 0),
    p at distance 6 from q. p lies inside the diametral circle of qr, the
    situation of Fig. 24 that makes midpoint splitting ping-pong forever."""
    t = math.radians(degrees)
    q, r = (1.0, 5.0), (9.0, 5.0)
    p = (r9(1.0 + 6.0 * math.cos(t)), r9(5.0 + 6.0 * math.sin(t)))
    g = Pslg(name, f"Fig. 24 of Ruppert 1995: segments pq and qr meet at q at {degrees:g} degree{'' if degrees == 1 else 's'}; "
             "pr closes the triangle")
    g.notes.append("vertices: 0 = q, 1 = r, 2 = p; p lies inside the diametral circle of qr")
    centre = ((q[0] + r[0]) / 2, (q[1] + r[1]) / 2)
    if (p[0] - centre[0]) ** 2 + (p[1] - centre[1]) ** 2 >= 16.0:
        raise ValueError(f"{name}: p should encroach upon qr")
    g.loop([q, r, p])
    return g, {}


def nested_squares(d, filled=False):
    half = d / 2.0
    name = f"nested-squares-{'filled-' if filled else ''}d{d}"
    if filled:
        summary = (f"Fig. 21 of Ruppert 1995 (grading benchmark): unit square centred in a square of side {d}; "
                   "the unit square is kept by a region seed (attribute 1, no area bound), as the paper meshes both")
    else:
        summary = (f"Fig. 21 of Ruppert 1995 (grading benchmark): unit square centred in a square of side {d}; "
                   "the unit square is a hole (a hole point at its centre; by nesting alone it is one too), "
                   "so the domain is the annulus between them")
    g = Pslg(name, summary)
    g.loop(square(-half, -half, half, half))
    g.loop(square(-0.5, -0.5, 0.5, 0.5))
    if filled:
        g.region(0.0, 0.0, 1, -1)
    else:
        g.hole(0.0, 0.0)
    return g, {}


def dangling_and_isolated():
    g = Pslg("dangling-and-isolated", "square [0,10]^2 with dangling segments inside (a T, a free segment, "
             "a segment hanging from a vertex of the boundary) and isolated points, four inside and one outside",
             notes=["isolated points inside: vertices 5-8; outside: vertex 9 at (11, 11)"])
    # The boundary has a vertex at (10, 5), where the hanging segment starts.
    g.loop([(0.0, 0.0), (10.0, 0.0), (10.0, 5.0), (10.0, 10.0), (0.0, 10.0)])
    for x, y in [(7.0, 8.0), (2.0, 5.0), (5.0, 5.5), (8.0, 2.0)]:
        g.point(x, y)
    g.point(11.0, 11.0)
    left, joint, right = g.point(2.0, 8.0), g.point(4.0, 8.0), g.point(6.0, 8.0)
    g.segment(left, joint)   # the bar of the T, in two segments meeting at the joint
    g.segment(joint, right)
    g.segment(joint, g.point(4.0, 6.0))  # the stem
    g.path([(2.0, 2.0), (5.0, 3.5)])    # a free segment
    g.segment(2, g.point(7.5, 5.0))      # hangs from the boundary vertex (10, 5)
    return g, {}


def crossing_segments():
    """Everything the repair step must handle, inside a square."""
    g = Pslg("crossing-segments", "square [0,10]^2 with crossing segments inside: an X, a # pattern, a pair "
             "crossing at 0.5 degrees; a point exactly on a segment; a duplicate point; a repeated segment "
             "(twice: same and reversed order); a zero-length segment")
    g.allow_defects = True
    g.loop(square(0.0, 0.0, 10.0, 10.0))
    # The X: crossing at (2.5, 2.5).
    a, b = g.path([(1.0, 1.0), (4.0, 4.0)])
    g.path([(1.0, 4.0), (4.0, 1.0)])
    # The #: two horizontals, two verticals, four crossings enclosing the cell
    # [6.5, 8.5] x [6, 8]. A region seed keeps that cell: with loop nesting alone it
    # would be at depth 2 (a hole).
    g.path([(5.5, 6.0), (9.5, 6.0)])
    g.path([(5.5, 8.0), (9.5, 8.0)])
    g.path([(6.5, 5.0), (6.5, 9.0)])
    g.path([(8.5, 5.0), (8.5, 9.0)])
    g.region(7.5, 7.0, 1, -1)
    # Two segments crossing at 0.5 degrees near (2.5, 7).
    g.path([(0.5, 7.0), (4.5, 7.0)])
    t = math.radians(0.5)
    g.path([(r9(2.5 - 2.0 * math.cos(t)), r9(7.0 - 2.0 * math.sin(t))),
            (r9(2.5 + 2.0 * math.cos(t)), r9(7.0 + 2.0 * math.sin(t)))])
    # A point exactly on the axis-aligned segment y = 9.
    top = g.path([(1.0, 9.0), (4.0, 9.0)])
    on_segment = g.point(2.75, 9.0)
    # A duplicate of the X's end point (4, 4), used by a zero-length segment and by
    # a segment going on to (5, 4.5), so merging has to renumber a real segment.
    duplicate = g.point(4.0, 4.0)
    g.segment(b, duplicate)                     # zero-length: coincident end points
    g.segment(duplicate, g.point(5.0, 4.5))
    g.segment(top[0], top[1])                   # repeated segment
    g.segment(top[1], top[0])                   # repeated again, reversed
    facts = {"duplicate points": 1, "zero-length segments": 1, "repeated segments": 2,
             "proper crossings": 0, "points inside segments": 0}
    pts = [exact(p) for p in g.points]
    for i in range(len(g.segments)):
        for j in range(i + 1, len(g.segments)):
            (p, q), (r, s) = g.segments[i], g.segments[j]
            if properly_cross(pts[p], pts[q], pts[r], pts[s]):
                facts["proper crossings"] += 1
    facts["points inside segments"] = len({
        i for i, k in points_on_segments(g)
        if pts[i] not in (pts[g.segments[k][0]], pts[g.segments[k][1]])})
    if facts["proper crossings"] != 6 or facts["points inside segments"] != 1:
        raise ValueError(f"crossing-segments: unexpected facts {facts}")
    g.notes.append("input facts: " + ", ".join(f"{k} {v}" for k, v in facts.items()) +
                   f"; the point on a segment is vertex {on_segment}, the duplicate is vertex {duplicate} "
                   f"(of vertex {b})")
    g.notes.append("region seed at (7.5, 7) keeps the cell enclosed by the # (attribute 1, no area bound)")
    return g, facts


def random_pslg(k):
    rng = random.Random(k)
    g = Pslg(f"random-pslg-{k}", f"random polygon with holes, seed random.Random({k}): star-shaped outer "
             "polygon about (5, 5) and non-overlapping star-shaped holes, each with a hole point at its centre")
    outer_count = rng.randint(30, 300)
    g.loop(star_polygon(rng, 5.0, 5.0, outer_count, 3.7, 4.9))
    # The outer polygon contains the disc of radius 3.7 cos(pi * 1.8 / 30) > 3.3
    # about (5, 5); holes are kept inside radius 3.2, apart from each other.
    discs = []
    wanted = rng.randint(1, 5)
    while len(discs) < wanted:
        radius = rng.uniform(0.35, 1.0)
        distance = rng.uniform(0.0, 3.2 - radius)
        angle = rng.uniform(0.0, 2 * math.pi)
        cx, cy = r9(5.0 + distance * math.cos(angle)), r9(5.0 + distance * math.sin(angle))
        if all(math.hypot(cx - x, cy - y) > radius + r + 0.1 for x, y, r in discs):
            discs.append((cx, cy, radius))
    for cx, cy, radius in discs:
        g.loop(star_polygon(rng, cx, cy, rng.randint(3, 40), 0.4 * radius, radius, jitter=0.2))
        g.hole(cx, cy)
    return g, {}


def comb():
    g = Pslg("comb", "a comb: a spine [0,9.9] x [0,1] with 20 teeth 0.4 wide and 4 to 6 tall, "
             "separated by slots 0.1 wide")
    x = lambda tenths: float(Fraction(tenths, 10))  # exact decimal positions, written shortest
    pts = [(0.0, 0.0), (9.9, 0.0)]
    heights = [4.0 + 0.5 * ((7 * i) % 5) for i in range(20)]
    for i in reversed(range(20)):      # walk back along the top, right to left
        left, right = x(5 * i), x(5 * i + 4)
        pts.append((right, heights[i]))
        pts.append((left, heights[i]))
        if i > 0:
            pts.append((left, 1.0))
            pts.append((x(5 * i - 1), 1.0))
    # The walk ends at (0, h0), which closes to (0, 0).
    g.loop(pts)
    return g, {}


def lake_like():
    rng = random.Random(2024)
    g = Pslg("lake-like", "a lake: fractal coastline by midpoint displacement (seed random.Random(2024)) "
             "with three fractal islands as holes with hole points; the largest input")
    g.loop(fractal_star(rng, 5.0, 5.0, 3.7, 8, 8, 0.6, 2.9, 4.98))
    for cx, cy, radius in [(4.0, 5.9, 0.8), (6.3, 4.5, 0.7), (4.4, 3.6, 0.55)]:
        g.loop(fractal_star(rng, cx, cy, radius, 5, 6, 0.62, 0.3 * radius, 1.15 * radius))
        g.hole(cx, cy)
    return g, {}


def hole_by_point_only():
    g = Pslg("hole-by-point-only", "square [0,10]^2 with a square hole [2,8]^2 (a hole point at (2.5, 5); "
             "a hole by nesting too) holding a triangular island that a hole point removes: the island is at "
             "depth 3, kept by nesting, so only its hole point makes it a hole",
             notes=["without the island's hole point the area would be 64 + 4.5 = 68.5 (under both rules)"])
    g.loop(square(0.0, 0.0, 10.0, 10.0))
    g.loop(square(2.0, 2.0, 8.0, 8.0))
    g.loop([(3.5, 3.5), (6.5, 3.5), (5.0, 6.5)])
    g.hole(2.5, 5.0)
    g.hole(5.0, 4.5)
    return g, {}


def grid_3x3():
    g = Pslg("grid-3x3", "a 3 x 3 grid of unit squares on [0,3]^2, each shared edge one segment (16 vertices, "
             "24 segments), no hole points: every square is domain under both rules (the regression of "
             "issue 12: the centre square touches no outer border, and the old 'fewest loops crossed' depth "
             "made it a hole); Data/grid-3x3.vtp is the same grid as nine VTK polygons",
             notes=["one connected component: all nine faces have nesting depth 1"])
    ids = [[g.point(x, y) for x in range(4)] for y in range(4)]
    g.vtp_polygons = []
    for y in range(3):
        for x in range(3):
            square_ids = [ids[y][x], ids[y][x + 1], ids[y + 1][x + 1], ids[y + 1][x]]
            g.loop_of(square_ids)
            g.vtp_polygons.append(square_ids)
    if (len(g.points), len(g.segments)) != (16, 24):
        raise ValueError("grid-3x3: expected 16 vertices and 24 segments")
    return g, {}


def two_surfaces():
    g = Pslg("two-surfaces", "square [0,10]^2 with a separate square loop [3,7]^2 strictly inside it and no hole "
             "point: the one input where the rules differ (Triangle's -p and --holes seeds mesh the whole "
             "square, area 100; --holes nesting makes the inner square a hole, area-nesting 84)",
             notes=["the '# area:' above is Triangle's (HoleRule::Seeds); '# area-nesting:' is HoleRule::Nesting's"])
    g.rules_differ = True
    g.loop(square(0.0, 0.0, 10.0, 10.0))
    g.loop(square(3.0, 3.0, 7.0, 7.0))
    return g, {}


# The map of map-enclaves.poly: nodes where three borders meet, and borders as
# chains from node to node (a wiggle point in the middle of each).
MAP_BORDERS = {
    ("SW", "B1"): [(0.2, -0.3), (1.9, -0.9), (3.8, -0.5)],
    ("B1", "B2"): [(3.8, -0.5), (6.1, -0.1), (8.3, -0.2)],
    ("B2", "SE"): [(8.3, -0.2), (10.2, -0.8), (12.1, 0.4)],
    ("SE", "R"): [(12.1, 0.4), (12.9, 2.0), (12.4, 3.7)],
    ("R", "NE"): [(12.4, 3.7), (12.2, 6.1), (11.7, 8.2)],
    ("NE", "T2"): [(11.7, 8.2), (9.8, 9.0), (7.9, 8.4)],
    ("T2", "T1"): [(7.9, 8.4), (6.2, 9.1), (4.4, 8.6)],
    ("T1", "NW"): [(4.4, 8.6), (2.1, 8.8), (-0.3, 7.9)],
    ("NW", "L"): [(-0.3, 7.9), (-1.0, 6.0), (-0.6, 4.1)],
    ("L", "SW"): [(-0.6, 4.1), (-0.2, 2.1), (0.2, -0.3)],
    ("B1", "M1"): [(3.8, -0.5), (4.6, 1.7), (4.2, 3.5)],
    ("B2", "M2"): [(8.3, -0.2), (7.4, 2.3), (7.7, 4.6)],
    ("L", "M1"): [(-0.6, 4.1), (2.0, 3.3), (4.2, 3.5)],
    ("M1", "M2"): [(4.2, 3.5), (6.0, 4.4), (7.7, 4.6)],
    ("M2", "R"): [(7.7, 4.6), (10.1, 3.2), (12.4, 3.7)],
    ("M1", "T1"): [(4.2, 3.5), (3.6, 6.0), (4.4, 8.6)],
    ("M2", "T2"): [(7.7, 4.6), (8.6, 6.5), (7.9, 8.4)],
}

# (name, nodes around it, region seed), attributes 1..6 in this order.
MAP_REGIONS = [
    ("A", ["SW", "B1", "M1", "L"], (2.0, 1.5)),
    ("B", ["B1", "B2", "M2", "M1"], (4.9, 0.6)),
    ("C", ["B2", "SE", "R", "M2"], (10.0, 2.0)),
    ("D", ["L", "M1", "T1", "NW"], (1.8, 6.0)),
    ("E", ["M1", "M2", "T2", "T1"], (4.3, 5.0)),
    ("F", ["M2", "R", "NE", "T2"], (10.0, 6.0)),
]


def map_enclaves():
    g = Pslg("map-enclaves", "a made-up map of six regions in a 3 x 2 layout of irregular polygons sharing borders, "
             "an enclave (region 7, a loop inside region 2 touching no other border), a lake in region 5 (water: "
             "a hole point) holding an island (region 8); a region seed in every region (attributes 1 to 8, no "
             "area bound), so every region is kept under both rules and the Region array tells them apart",
             notes=["regions 1-6: A bottom-left, B bottom-middle, C bottom-right, D top-left, E top-middle, "
                    "F top-right; 7 the enclave in B; 8 the island in the lake in E",
                    "by nesting the enclave and the lake are at depth 2 (holes), the island at depth 3: the "
                    "enclave is kept by its region seed, the lake is a hole by its hole point under both rules"])
    for name, nodes, seed in MAP_REGIONS:
        coordinates = []
        for a, b in zip(nodes, nodes[1:] + nodes[:1]):
            chain = MAP_BORDERS[(a, b)] if (a, b) in MAP_BORDERS else MAP_BORDERS[(b, a)][::-1]
            coordinates.extend(chain[:-1])
        g.loop_of([g.point_at(x, y) for x, y in coordinates])
    enclave = [(5.2, 1.5), (6.0, 0.9), (6.8, 1.4), (6.9, 2.3), (6.1, 3.0), (5.3, 2.5)]
    lake = [(4.7, 6.2), (5.3, 5.3), (6.5, 5.2), (7.4, 6.0), (7.3, 7.3), (6.2, 7.9), (5.0, 7.4)]
    island = [(5.6, 6.3), (6.4, 6.0), (6.7, 6.8), (5.9, 7.1)]
    for loop in (enclave, lake, island):
        g.loop(loop)
    for attribute, (_, _, (x, y)) in enumerate(MAP_REGIONS, start=1):
        g.region(x, y, attribute, -1)
    g.region(6.0, 2.0, 7, -1)   # the enclave
    g.region(6.1, 6.6, 8, -1)   # the island
    g.hole(5.2, 6.6)            # the lake, between its shore and the island
    g.seeded_every_face = True
    return g, {}


def near_duplicate_outline():
    """Issue 23's resolution limit: the points of a wavy closed outline about
    (700, 680), no segments (the convex hull is meshed), and one more point
    1e-11 from one of them, about 88 units in the last place at 700. The
    double grid has room between the two: Triangle meshes it at 30 degrees."""
    g = Pslg("near-duplicate-points", "1551 points of a wavy outline about (700, 680) and no segments "
             "(the convex hull is meshed), plus one point 1e-11 from one of them (about 88 ulps of "
             "the coordinates): near-duplicate input points with room between them")
    count = 1551
    for k in range(count):
        t = 2 * math.pi * k / count
        radius = 60.0 + 14.0 * math.sin(5 * t) + 4.0 * math.cos(11 * t)
        g.point(r9(700.0 + radius * math.cos(t)), r9(680.0 + radius * math.sin(t)))
    # Beside a point of a concave stretch of the outline (inside the hull).
    x, y = g.points[90]
    g.point(x + 1e-11, y)
    g.notes.append("vertex 1551 is vertex 90 moved by 1e-11 in x")
    return g, {}


INPUTS = [
    fig3_polygon,
    letter_a,
    letter_r,
    square_with_holes,
    square_nested_holes,
    spokes,
    spokes_open,
    lambda: fig24(10.0, "fig24-small-angle"),
    lambda: fig24(1.0, "fig24-1deg"),
    *[(lambda d=d: nested_squares(d)) for d in (10, 100, 1000, 10000, 1000000)],
    lambda: nested_squares(100, filled=True),
    dangling_and_isolated,
    crossing_segments,
    *[(lambda k=k: random_pslg(k)) for k in (1, 2, 3, 4)],
    comb,
    lake_like,
    hole_by_point_only,
    grid_3x3,
    two_surfaces,
    map_enclaves,
    near_duplicate_outline,
]


def readme_text(rows, vtp_rows):
    lines = [
        "# Data: test inputs for RuppertMesh",
        "",
        "The made-up inputs below are generated by `python3 Testing/Data/make_inputs.py` (Python 3 standard",
        "library, deterministic) and are public domain / CC0, made for the RuppertMesh project; the real",
        "outlines (`real-*.poly`, section \"Real inputs\" at the end) are converted from open data by",
        "`Testing/Data/make_real_inputs.py`, each with its source and licence. Do not edit the .poly files",
        "by hand: change the script and run it again. This README is generated too.",
        "",
        "Format: Triangle's .poly, vertices numbered from 0, no attributes or boundary markers; region",
        "seeds (`<id> <x> <y> <attribute> <max area>`, max area -1: none) where a file has them. The first",
        "comment lines of each file are read by tests:",
        "",
        "- `# area: <value>` - the exact area of the domain meshed in the default interior mode, which is",
        "  the same under both domain rules (see the notes) for every file but two-surfaces.poly: the",
        "  faces enclosed by segments, minus the faces holding a hole point (and, by nesting, minus the",
        "  faces at even depth that hold no region seed; no file but two-surfaces.poly has one).",
        "  Computed exactly from the double coordinates and rounded once to a double. For inputs without",
        "  closed loops: the area of the convex hull.",
        "- `# area-nesting: <value>` - only where the rules differ (two-surfaces.poly): the area under",
        "  nesting; `# area:` is then Triangle's (`-p`, our `--holes seeds`).",
        "- `# closed: yes|no` - whether the input has closed loops of segments.",
        "- `# seeded: every face` - a map: every face holds a region seed (or, for water, a hole point).",
        "",
        "The script checks every input before writing it: segment indices in range, no two segments",
        "meeting except at a shared end point, no point inside a segment, no duplicate points (all of",
        "these except in crossing-segments.poly, whose faces are computed after splitting its crossings),",
        "every hole point and region seed strictly inside a bounded face and off every segment, at most",
        "one seed in a face, and the area the same under both rules (except in two-surfaces.poly, where",
        "they must differ). `Testing/Data/check_with_triangle.py DATA_DIR` checks the areas against",
        "Triangle itself (`pip install triangle`): every file's `# area:` is Triangle's `-p` area.",
        "",
        "| file | what it is | provenance | vertices | segments | holes | regions | area |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name, summary, vertices, segments, holes, regions, area in rows:
        lines.append(f"| {name}.poly | {summary} | made by Testing/Data/make_inputs.py, public domain / CC0, "
                     f"RuppertMesh project | {vertices} | {segments} | {holes} | {regions} | {area} |")
    lines += [
        "",
        "VTK inputs (VTK XML PolyData, ASCII, written by the same script without VTK: Float64 points with",
        "z = 0, Int64 polygon connectivity and offsets; neighbouring polygons share point ids):",
        "",
        "| file | what it is | provenance | points | polygons | area |",
        "|---|---|---|---|---|---|",
    ]
    for name, summary, count, polygons, area in vtp_rows:
        lines.append(f"| {name}.vtp | {summary} | made by Testing/Data/make_inputs.py, public domain / CC0, "
                     f"RuppertMesh project | {count} | {polygons} | {area} |")
    lines += [
        "",
        "## Notes",
        "",
        "- **Domain rule assumed by the areas** (Filters/Engine/Domain.h, issue 12). *Seeds*",
        "  (Triangle's meaning of a .poly with `-p`; `--holes seeds`, the default for .poly/.node):",
        "  every face enclosed by segments is meshed and only hole points make holes. *Nesting*",
        "  (`--holes nesting`, the default for VTK input): the faces of one connected component of the",
        "  segments share one depth, 1 + the depth of the face holding the component's outer boundary",
        "  (outside: 0); odd depths are meshed, even depths are holes. Under both rules a region seed",
        "  keeps its face and a hole point removes it. So every face meant as a hole has a hole point",
        "  strictly inside it, and every face meant as domain that nesting would drop has a region seed;",
        "  then the file means the same to Triangle and to both rules. What the files rely on:",
        "  - hole points for every hole (letter-a, letter-r, square-with-holes, square-nested-holes,",
        "    nested-squares-d<d>, random-pslg-<k>, lake-like, hole-by-point-only, map-enclaves' lake);",
        "    by nesting these faces are at depth 2 and holes anyway, except hole-by-point-only's island",
        "    (depth 3), which only its hole point removes;",
        "  - region seeds for faces at even depth that are domain (nested-squares-filled-d100's unit",
        "    square, the cell of crossing-segments' #, map-enclaves' enclave);",
        "  - one connected component, all faces at depth 1 (spokes, dangling-and-isolated, grid-3x3,",
        "    the six regions of map-enclaves): nothing needed; the old rule (depth = fewest loops crossed",
        "    from outside) made grid-3x3's centre square a hole;",
        "  - a separate loop inside a hole is at depth 3 and kept (square-nested-holes' island,",
        "    map-enclaves' island, which also has a region seed);",
        "  - two-surfaces.poly is the one file where the rules differ, on purpose: no hole point, so",
        "    Triangle and `--holes seeds` mesh the whole square (`# area:` 100) and `--holes nesting`",
        "    makes the inner square a hole (`# area-nesting:` 84).",
        "- **grid-3x3.poly** / **grid-3x3.vtp**: the regression of issue 12. Nine unit squares sharing",
        "  edges, one component: all nine are domain (18 triangles with `--no-refine`); the old engine",
        "  dropped the centre (16). The .vtp has the same 16 points (same order) and the nine squares as",
        "  polygons, counter-clockwise.",
        "- **map-enclaves.poly**: regions 1-6 in a 3 x 2 layout (A, B, C bottom row, D, E, F top row,",
        "  left to right), region 7 an enclave inside B whose border touches no other border, region 8",
        "  an island in a lake inside E; the lake is water (a hole point). Every region has a region seed",
        "  with its number as attribute and no area bound, so the Region cell array tells them apart and",
        "  the enclave (depth 2 by nesting) is kept under both rules.",
        "- **nested-squares-d<d>.poly** (Fig. 21, d = 10, 100, 1000, 10^4, 10^6): the paper meshes both",
        "  the unit square and the region between the squares. Here the unit square is a hole (a hole",
        "  point at its centre), so the domain is the annulus (area d^2 - 1). nested-squares-filled-d100.poly",
        "  keeps the unit square with a region seed at (0, 0), attribute 1, max area -1 (area d^2 = 10000):",
        "  that is the paper's input. Coordinates are centred on the origin.",
        "- **crossing-segments.poly**: 6 proper crossings (X: 1, #: 4, the 0.5 degree pair: 1), 1 point",
        "  exactly inside a segment ((2.75, 9) on y = 9), 1 duplicate point (of (4, 4)), 1 zero-length",
        "  segment (between the duplicate and its original), 2 repeated segments (the segment",
        "  (1, 9)-(4, 9) given three times: once as is, then again in the same and in reversed order).",
        "  The # encloses the cell [6.5, 8.5] x [6, 8] once crossings are split; the # is a component of",
        "  its own inside the square, so by nesting the cell is at depth 2, a hole: a region seed (7.5, 7),",
        "  attribute 1, max area -1 keeps it and the domain is the whole square (area 100) under both",
        "  rules. Triangle meshes it too (it splits the crossings and ignores the duplicate point).",
        "- **fig3-polygon.poly**: the file's comments name s and p, q and give the smallest angle of",
        "  the Delaunay triangulation of the vertices, before and after splitting s at its midpoint",
        "  (5.91 degrees, chosen to echo the 5.9 degrees of the paper's figure; the polygon is ours,",
        "  of the same kind, not a copy of the figure).",
        "- **fig24-small-angle.poly** (10 degrees) and **fig24-1deg.poly** (1 degree): vertex 0 is q,",
        "  1 is r, 2 is p; |qr| = 8, |qp| = 6, so p encroaches upon qr.",
        "- **hole-by-point-only.poly**: the square hole [2,8]^2 has a hole point (2.5, 5); the triangular",
        "  island in it sits at depth 3 and would be kept by nesting; only its hole point removes it",
        "  (area 64; 68.5 without the island's hole point, under both rules).",
        "- **dangling-and-isolated.poly**: isolated points are vertices 5-8 (inside) and 9 at (11, 11)",
        "  (outside; it is not part of the interior domain, but widens the convex hull).",
        "- **spokes-open.poly**: no closed loop; the area given is the convex hull's.",
        "- **lake-like.poly**, **random-pslg-<k>.poly**: star-shaped loops (angles strictly increasing",
        "  about a centre), so each loop is simple by construction; the script checks anyway that no",
        "  two segments meet.",
        "",
    ]
    return "\n".join(lines)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "Data")
    out_dir = os.path.normpath(out_dir)
    os.makedirs(out_dir, exist_ok=True)
    rows = []
    vtp_rows = []
    for make in INPUTS:
        pslg, facts = make()
        validate(pslg)
        area, area_nesting = domain_areas(pslg)
        with open(os.path.join(out_dir, pslg.name + ".poly"), "w", encoding="ascii", newline="\n") as f:
            f.write(poly_text(pslg, area, area_nesting))
        rows.append((pslg.name, pslg.summary, len(pslg.points), len(pslg.segments), len(pslg.holes),
                     len(pslg.regions), fmt(area)))
        if pslg.vtp_polygons:
            comment = f"{pslg.name}.vtp: the polygons of {pslg.name}.poly; {PROVENANCE}"
            with open(os.path.join(out_dir, pslg.name + ".vtp"), "w", encoding="ascii", newline="\n") as f:
                f.write(vtp_text(pslg.points, pslg.vtp_polygons, comment))
            vtp_rows.append((pslg.name, f"the polygons of {pslg.name}.poly", len(pslg.points),
                             len(pslg.vtp_polygons), fmt(area_nesting)))
        print(f"{pslg.name}.poly: {len(pslg.points)} vertices, {len(pslg.segments)} segments, "
              f"{len(pslg.holes)} holes, area {fmt(area)}")
    # Keep the section make_real_inputs.py writes (it starts at this heading).
    readme = os.path.join(out_dir, "README.md")
    kept = ""
    if os.path.exists(readme):
        with open(readme, encoding="utf-8") as f:
            previous = f.read()
        marker = previous.find("## Real inputs")
        if marker >= 0:
            kept = "\n" + previous[marker:]
    with open(readme, "w", encoding="utf-8", newline="\n") as f:
        f.write(readme_text(rows, vtp_rows) + kept)


if __name__ == "__main__":
    main()
