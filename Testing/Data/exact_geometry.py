"""exact_geometry.py - what make_inputs.py and make_real_inputs.py share: the exact
predicates, the faces of a PSLG and its area under both domain rules
(Arrangement), the number format, and the .vtp writer.

Coordinates are ints, Fractions or doubles (a double is a rational number, and
products and sums of them are exact in Python's ints and Fractions when the
callers pass exact values), so every sign computed here is exact.
"""


def orient(a, b, c):
    """Twice the signed area of triangle abc: > 0 when a, b, c turn counter-clockwise."""
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def on_closed_segment(p, a, b):
    """p lies on the closed segment ab (a != b): collinear and inside its bounding box."""
    return (orient(a, b, p) == 0
            and min(a[0], b[0]) <= p[0] <= max(a[0], b[0])
            and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]))


def closed_segments_meet(a, b, c, d):
    """The closed segments ab and cd share at least one point."""
    o1, o2 = orient(a, b, c), orient(a, b, d)
    o3, o4 = orient(c, d, a), orient(c, d, b)
    if ((o1 > 0 and o2 < 0) or (o1 < 0 and o2 > 0)) and ((o3 > 0 and o4 < 0) or (o3 < 0 and o4 > 0)):
        return True  # a proper crossing: each segment separates the other's endpoints
    return (on_closed_segment(c, a, b) or on_closed_segment(d, a, b)
            or on_closed_segment(a, c, d) or on_closed_segment(b, c, d))


def strictly_inside(p, polygon):
    """p is inside the simple polygon and not on its boundary (crossing-number rule:
    a horizontal ray from p to +x crosses the boundary an odd number of times; an
    edge counts when one endpoint is strictly above p and the other is not)."""
    n = len(polygon)
    inside = False
    for i in range(n):
        a, b = polygon[i], polygon[(i + 1) % n]
        if on_closed_segment(p, a, b):
            return False
        if (a[1] > p[1]) != (b[1] > p[1]):
            # x of the edge at height p.y, compared without dividing.
            lhs = (p[0] - a[0]) * (b[1] - a[1])
            rhs = (b[0] - a[0]) * (p[1] - a[1])
            if (lhs < rhs) == (b[1] > a[1]):
                inside = not inside
    return inside


def fmt(value):
    """Shortest text that reads back as the same double (Python's repr)."""
    return repr(float(value))


# ---------------------------------------------------------------------------
# Faces of a planar straight-line graph, and the two domain rules.
#
# The segments must not meet except at shared endpoints (the callers check
# that first). Walking every segment in both directions with the face on the
# left gives the boundary cycles: a cycle of positive area is the outer
# boundary of a bounded face; each connected component of the segments has
# exactly one cycle of area <= 0, its outside (a tree has only that one, of
# area 0). The component's container is the face its outside lies in: the
# smallest positive cycle of another component around one of its vertices (or
# the unbounded face). A face's area is its outer cycle's less the outsides of
# the components it contains. This is the rule of Filters/Engine/Domain.h:
#     depth(unbounded face) = 0,
#     depth(face) = 1 + depth(container of the component of its outer cycle);
# HoleRule::Nesting meshes odd depths, HoleRule::Seeds (Triangle's -p) every
# bounded face; under both a hole point removes its face and a region seed
# keeps it.


def _bbox(points, ids):
    xs = [points[i][0] for i in ids]
    ys = [points[i][1] for i in ids]
    return min(xs), min(ys), max(xs), max(ys)


class Arrangement:
    """The faces of the PSLG (points: exact coordinates; segments: index pairs,
    each undirected segment once)."""

    def __init__(self, points, segments):
        from functools import cmp_to_key

        self.points = points
        n = len(points)
        neighbours = [[] for _ in range(n)]
        for a, b in segments:
            neighbours[a].append(b)
            neighbours[b].append(a)

        def around(v):
            ox, oy = points[v]

            def half(d):  # 0 for angles in [0, pi), 1 for [pi, 2 pi)
                return 0 if d[1] > 0 or (d[1] == 0 and d[0] > 0) else 1

            def compare(u, w):
                du = (points[u][0] - ox, points[u][1] - oy)
                dw = (points[w][0] - ox, points[w][1] - oy)
                if half(du) != half(dw):
                    return half(du) - half(dw)
                cross = du[0] * dw[1] - du[1] * dw[0]
                return -1 if cross > 0 else (1 if cross < 0 else 0)
            return cmp_to_key(compare)

        for v in range(n):
            if len(neighbours[v]) > 1:
                neighbours[v].sort(key=around(v))
        position = {}
        for v in range(n):
            for i, u in enumerate(neighbours[v]):
                position[(v, u)] = i
        # Components (union-find on the segments' endpoints).
        parent = list(range(n))

        def find(v):
            while parent[v] != v:
                parent[v] = parent[parent[v]]
                v = parent[v]
            return v
        for a, b in segments:
            ra, rb = find(a), find(b)
            if ra != rb:
                parent[ra] = rb
        # Boundary cycles: from half-edge u->v, the next is v->w with w the
        # neighbour of v just clockwise of u (the face stays on the left).
        seen = set()
        self.cycles = []    # vertex ids in order
        self.area2 = []     # twice the signed area
        self.component = []
        for a, b in segments:
            for start in ((a, b), (b, a)):
                if start in seen:
                    continue
                cycle = []
                u, v = start
                while (u, v) not in seen:
                    seen.add((u, v))
                    cycle.append(u)
                    around_v = neighbours[v]
                    w = around_v[(position[(v, u)] - 1) % len(around_v)]
                    u, v = v, w
                total = 0
                for i in range(len(cycle)):
                    x0, y0 = points[cycle[i]]
                    x1, y1 = points[cycle[(i + 1) % len(cycle)]]
                    total += x0 * y1 - x1 * y0
                self.cycles.append(cycle)
                self.area2.append(total)
                self.component.append(find(cycle[0]))
        self.boxes = [_bbox(points, c) for c in self.cycles]
        self.faces = [k for k in range(len(self.cycles)) if self.area2[k] > 0]
        outsides = {}
        for k in range(len(self.cycles)):
            if self.area2[k] <= 0:
                if self.component[k] in outsides:
                    raise ValueError("a component with two outside cycles: segments cross or touch")
                outsides[self.component[k]] = k
        self.outside_of = outsides
        # Container of each component (a face index into self.cycles, or None).
        self.container = {}
        for comp, k in outsides.items():
            v = min(self.cycles[k], key=lambda i: (points[i][1], points[i][0]))
            self.container[comp] = self.locate(points[v], exclude=comp)
        self.face_area2 = {f: self.area2[f] for f in self.faces}
        for comp, k in outsides.items():
            c = self.container[comp]
            if c is not None:
                self.face_area2[c] += self.area2[k]  # area2[k] <= 0
        self.depth = {}
        for f in self.faces:
            self._depth(f)

    def _depth(self, f):
        if f not in self.depth:
            chain = []
            g = f
            while g is not None and g not in self.depth:
                chain.append(g)
                g = self.container[self.component[g]]
            base = 0 if g is None else self.depth[g]
            for h in reversed(chain):
                base += 1
                self.depth[h] = base
        return self.depth[f]

    def polygon(self, k):
        return [self.points[i] for i in self.cycles[k]]

    def locate(self, p, exclude=None):
        """The face holding p (p off every segment): the smallest positive cycle
        strictly around it, or None for the unbounded face."""
        best = None
        for f in self.faces:
            if self.component[f] == exclude:
                continue
            x0, y0, x1, y1 = self.boxes[f]
            if not (x0 < p[0] < x1 and y0 < p[1] < y1):
                continue
            if best is not None and self.area2[f] >= self.area2[best]:
                continue
            if strictly_inside(p, self.polygon(f)):
                best = f
        return best

    def inner_cycles(self, f):
        """Outside cycles of the components lying directly in face f."""
        return [k for comp, k in self.outside_of.items() if self.container[comp] == f]

    def seeded_faces(self, holes, regions):
        """(faces holding a hole point, faces holding a region seed); each seed
        strictly inside a bounded face, at most one seed of either kind per face."""
        holed, seeded = set(), set()
        for kind, seeds, bucket in (("hole point", holes, holed), ("region seed", regions, seeded)):
            for s in seeds:
                f = self.locate(s)
                if f is None:
                    raise ValueError(f"{kind} {s} is in the unbounded face")
                if f in holed or f in seeded:
                    raise ValueError(f"{kind} {s} shares its face with another seed")
                bucket.add(f)
        return holed, seeded

    def rule_areas(self, holes, regions):
        """Twice the domain's area under (HoleRule::Seeds, HoleRule::Nesting) for
        these hole points and region seeds."""
        holed, seeded = self.seeded_faces(holes, regions)
        seeds_area = sum(self.face_area2[f] for f in self.faces if f not in holed)
        nesting_area = sum(self.face_area2[f] for f in self.faces
                           if f in seeded or (f not in holed and self.depth[f] % 2 == 1))
        return seeds_area, nesting_area


def vtp_text(points, polygons, comment=None):
    """VTK XML PolyData (ASCII) of polygon cells: points (x, y) become Float64
    points with z = 0 (written by fmt, so they read back as the same doubles),
    polygons are lists of point ids (Int64 connectivity and offsets). Written
    without VTK."""
    lines = ['<?xml version="1.0"?>']
    if comment:
        lines.append(f"<!-- {comment.replace('--', '-')} -->")
    lines += ['<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">',
              "  <PolyData>",
              f'    <Piece NumberOfPoints="{len(points)}" NumberOfVerts="0" NumberOfLines="0" '
              f'NumberOfStrips="0" NumberOfPolys="{len(polygons)}">',
              "      <Points>",
              '        <DataArray type="Float64" NumberOfComponents="3" format="ascii">']
    lines += [f"          {fmt(x)} {fmt(y)} 0" for x, y in points]
    lines += ["        </DataArray>",
              "      </Points>",
              "      <Polys>",
              '        <DataArray type="Int64" Name="connectivity" format="ascii">']
    lines += ["          " + " ".join(str(i) for i in polygon) for polygon in polygons]
    lines += ["        </DataArray>",
              '        <DataArray type="Int64" Name="offsets" format="ascii">']
    offsets, total = [], 0
    for polygon in polygons:
        total += len(polygon)
        offsets.append(str(total))
    for k in range(0, len(offsets), 16):
        lines.append("          " + " ".join(offsets[k:k + 16]))
    lines += ["        </DataArray>",
              "      </Polys>",
              "    </Piece>",
              "  </PolyData>",
              "</VTKFile>"]
    return "\n".join(lines) + "\n"
