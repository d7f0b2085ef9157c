"""domain_maps.py - multi-region maps with known faces, for Testing/Domain.

A Scene is a planar straight-line graph built from components. A component
is a connected map of faces that share borders (a square grid, a patch of
hexagons, Voronoi cells clipped to a box, a single square); it lies in the
outside or inside one face of another component (in that face's free slot,
away from the face's sample point). So the scene knows, without asking the
engine:

- every bounded face: its outer polygon, the components directly inside it
  (so its area = polygon area - the areas of those components' outlines),
  and a sample point strictly inside the face;
- the nesting depth of each face by the rule of issue 12 (Filters/Engine/
  Domain.h): depth(outside) = 0, every face of a component has depth
  1 + depth(the face the component lies in); odd depths meshed;
- the hole points and region seeds it was given and the face each lies in.

Coordinates are built exactly (fractions), rounded once to doubles, and the
rounded graph is checked exactly before use: no two segments cross or
overlap, no vertex inside a segment, every face polygon counter-clockwise,
every sample point strictly inside its face and outside the components in
it. Areas are then exact sums over the doubles, rounded once.

Everything is deterministic: the Voronoi sites come from random.Random(seed).
"""

import random
from fractions import Fraction as F


class Face:
    def __init__(self, component, polygon, sample, slot):
        self.component = component  # index of its component
        self.polygon = polygon      # vertex indices, counter-clockwise
        self.sample = sample        # exact point strictly inside
        self.slot = slot            # ((x0, y0), (x1, y1)) free box strictly inside, or None
        self.children = []          # components lying directly in this face
        self.holes = 0              # hole points in it
        self.regions = 0            # region seeds in it


class Scene:
    def __init__(self, name, what):
        self.name, self.what = name, what
        self.exact_points = []   # (Fraction, Fraction)
        self.index = {}
        self.segments = set()
        self.faces = []
        self.components = []     # each: {"container": face index or None, "faces": [...], "kind": str}
        self.holes = []          # exact points
        self.regions = []        # (exact x, exact y, attribute, max_area)
        self.hole_faces = []
        self.region_faces = []

    # -- building -------------------------------------------------------------------------
    def _vertex(self, p):
        if p not in self.index:
            self.index[p] = len(self.exact_points)
            self.exact_points.append(p)
        return self.index[p]

    def add_component(self, kind, container, faces, attached=False):
        """faces: list of (polygon as exact points ccw, sample, slot). An
        attached component touches its container's border (it is part of the
        same connected component of segments), so its faces have the
        container's depth."""
        c = len(self.components)
        ids = []
        for polygon, sample, slot in faces:
            vs = [self._vertex(p) for p in polygon]
            for a, b in zip(vs, vs[1:] + vs[:1]):
                self.segments.add((min(a, b), max(a, b)))
            ids.append(len(self.faces))
            self.faces.append(Face(c, vs, sample, slot))
        self.components.append({"container": container, "faces": ids, "kind": kind, "attached": attached})
        if container is not None:
            self.faces[container].children.append(c)
        return ids

    def add_hole(self, face, offset=(F(0), F(0))):
        f = self.faces[face]
        self.holes.append((f.sample[0] + offset[0], f.sample[1] + offset[1]))
        self.hole_faces.append(face)
        f.holes += 1

    def add_region(self, face, attribute=1.0, max_area=-1.0):
        f = self.faces[face]
        self.regions.append((f.sample[0], f.sample[1], attribute, max_area))
        self.region_faces.append(face)
        f.regions += 1

    # -- what the scene means -------------------------------------------------------------
    def depth(self, face):
        c = self.components[self.faces[face].component]
        if c["attached"]:
            return self.depth(c["container"])
        return 1 + (0 if c["container"] is None else self.depth(c["container"]))

    def split_edge(self, a, b, m):
        """Put the new vertex m inside the segment a-b (vertex indices) and
        into the polygons of the faces on either side of it."""
        self.segments.remove((min(a, b), max(a, b)))
        self.segments.add((min(a, m), max(a, m)))
        self.segments.add((min(m, b), max(m, b)))
        for f in self.faces:
            n = len(f.polygon)
            for i in range(n):
                u, v = f.polygon[i], f.polygon[(i + 1) % n]
                if {u, v} == {a, b}:
                    f.polygon.insert(i + 1, m)
                    break

    def kept_by_nesting(self, face):
        f = self.faces[face]
        return (self.depth(face) % 2 == 1 or f.regions > 0) and f.holes == 0

    def kept_by_seeds(self, face):
        return self.faces[face].holes == 0

    def expected_counts(self, rule):
        """The stats the tool should report: closed_loop_faces (faces kept),
        holes_from_nesting, holes_from_seeds (Domain.cxx's counting: a face
        removed by nesting counts there even with a hole point in it; a hole
        point counts once per face it removes)."""
        kept = nesting = seeds = 0
        for k, f in enumerate(self.faces):
            if rule == "nesting":
                if self.depth(k) % 2 == 0 and f.regions == 0:
                    nesting += 1
                elif f.holes:
                    seeds += 1
                else:
                    kept += 1
            else:
                if f.holes:
                    seeds += 1
                else:
                    kept += 1
        return {"closed_loop_faces": kept, "holes_from_nesting": nesting, "holes_from_seeds": seeds}

    # -- rounding and exact checks --------------------------------------------------------
    def finish(self):
        """Round to doubles, check the rounded graph exactly, compute areas."""
        self.points = [(float(x), float(y)) for x, y in self.exact_points]
        if len(set(self.points)) != len(self.points):
            raise AssertionError("%s: two vertices round to one double" % self.name)
        self.q = [(F(x), F(y)) for x, y in self.points]  # the doubles, exactly
        self.segment_list = sorted(self.segments)
        self.samples = [(float(f.sample[0]), float(f.sample[1])) for f in self.faces]
        self.hole_points = [(float(x), float(y)) for x, y in self.holes]
        self.region_points = [(float(x), float(y), a, m) for x, y, a, m in self.regions]
        self._check_graph()
        self.polygon_area = [shoelace([self.q[v] for v in f.polygon]) for f in self.faces]
        for k, a in enumerate(self.polygon_area):
            if a <= 0:
                raise AssertionError("%s: face %d is not counter-clockwise" % (self.name, k))
        outline = [sum(self.polygon_area[k] for k in c["faces"]) for c in self.components]
        self.face_area = [self.polygon_area[k] - sum(outline[c] for c in f.children) for k, f in enumerate(self.faces)]
        for k, f in enumerate(self.faces):
            s = (F(self.samples[k][0]), F(self.samples[k][1]))
            if inside_polygon(s, [self.q[v] for v in f.polygon]) != 1:
                raise AssertionError("%s: sample of face %d not strictly inside it" % (self.name, k))
            for c in f.children:
                for g in self.components[c]["faces"]:
                    if inside_polygon(s, [self.q[v] for v in self.faces[g].polygon]) != -1:
                        raise AssertionError("%s: sample of face %d inside child face %d" % (self.name, k, g))
        for points, faces, what in ((self.hole_points, self.hole_faces, "hole"),
                                    ([(x, y) for x, y, _, _ in self.region_points], self.region_faces, "region")):
            for (x, y), k in zip(points, faces):
                if self.samples[k] != (x, y):  # offsets: check the point is still in its face
                    s = (F(x), F(y))
                    if inside_polygon(s, [self.q[v] for v in self.faces[k].polygon]) != 1 or any(
                            inside_polygon(s, [self.q[v] for v in self.faces[g].polygon]) != -1
                            for c in self.faces[k].children for g in self.components[c]["faces"]):
                        raise AssertionError("%s: %s point not strictly inside face %d" % (self.name, what, k))
        return self

    def _check_graph(self):
        q = self.q
        segs = self.segment_list
        boxes = [(min(q[a][0], q[b][0]), max(q[a][0], q[b][0]), min(q[a][1], q[b][1]), max(q[a][1], q[b][1]))
                 for a, b in segs]
        order = sorted(range(len(segs)), key=lambda k: boxes[k][0])
        for ii, i in enumerate(order):
            a, b = segs[i]
            for j in order[ii + 1:]:
                if boxes[j][0] > boxes[i][1]:
                    break
                if boxes[j][2] > boxes[i][3] or boxes[j][3] < boxes[i][2]:
                    continue
                c, d = segs[j]
                shared = {a, b} & {c, d}
                if len(shared) == 2:
                    raise AssertionError("%s: repeated segment" % self.name)
                o1, o2 = orient(q[a], q[b], q[c]), orient(q[a], q[b], q[d])
                o3, o4 = orient(q[c], q[d], q[a]), orient(q[c], q[d], q[b])
                if shared:
                    # Sharing an end: they may only overlap if collinear and pointing the same way.
                    if o1 == 0 and o2 == 0:
                        s = shared.pop()
                        u = (q[b][0] - q[a][0], q[b][1] - q[a][1]) if s == a else (q[a][0] - q[b][0], q[a][1] - q[b][1])
                        v = (q[d][0] - q[c][0], q[d][1] - q[c][1]) if s == c else (q[c][0] - q[d][0], q[c][1] - q[d][1])
                        if u[0] * v[0] + u[1] * v[1] > 0:
                            raise AssertionError("%s: overlapping segments" % self.name)
                    continue
                if o1 * o2 < 0 and o3 * o4 < 0:
                    raise AssertionError("%s: crossing segments %s %s" % (self.name, segs[i], segs[j]))
                for p, (u, w), o in ((c, (a, b), o1), (d, (a, b), o2), (a, (c, d), o3), (b, (c, d), o4)):
                    if o == 0 and between(q[u], q[w], q[p]):
                        raise AssertionError("%s: vertex %d on segment %s" % (self.name, p, (u, w)))

    # -- output ---------------------------------------------------------------------------
    def comments(self):
        return ["%s: %s; made by Testing/Domain/domain_maps.py" % (self.name, self.what),
                "faces: %d bounded, components: %d" % (len(self.faces), len(self.components))]


# ---- exact geometry -------------------------------------------------------------------------

def orient(a, b, c):
    d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (d > 0) - (d < 0)


def between(a, b, p):
    """p collinear with a-b: strictly between a and b?"""
    return min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]) \
        and p != a and p != b


def shoelace(poly):
    s = F(0)
    for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1]):
        s += x0 * y1 - x1 * y0
    return s / 2


def inside_polygon(p, poly):
    """1 strictly inside, 0 on the boundary, -1 outside (exact, crossing number)."""
    inside = False
    for a, b in zip(poly, poly[1:] + poly[:1]):
        if orient(a, b, p) == 0 and (between(a, b, p) or p == a or p == b):
            return 0
        if (a[1] > p[1]) != (b[1] > p[1]):
            # x of the edge at p's height compared with p's x, exactly
            t = (p[1] - a[1]) / (b[1] - a[1])
            if a[0] + t * (b[0] - a[0]) > p[0]:
                inside = not inside
    return 1 if inside else -1


# ---- components, in their own coordinates, then placed into a box ---------------------------

def _box_map(src, dst):
    (sx0, sy0), (sx1, sy1) = src
    (dx0, dy0), (dx1, dy1) = dst
    kx, ky = (dx1 - dx0) / (sx1 - sx0), (dy1 - dy0) / (sy1 - sy0)
    return lambda p: (dx0 + (p[0] - sx0) * kx, dy0 + (p[1] - sy0) * ky)


def _place(faces, src_box, dst_box):
    m = _box_map(src_box, dst_box)
    return [([m(p) for p in poly], m(sample), None if slot is None else (m(slot[0]), m(slot[1])))
            for poly, sample, slot in faces]


def grid_faces(nx, ny):
    """Unit squares [i, i+1] x [j, j+1]; box [0, nx] x [0, ny]."""
    faces = []
    for j in range(ny):
        for i in range(nx):
            x, y = F(i), F(j)
            poly = [(x, y), (x + 1, y), (x + 1, y + 1), (x, y + 1)]
            sample = (x + F(1, 5), y + F(1, 5))
            slot = ((x + F(2, 5), y + F(2, 5)), (x + F(9, 10), y + F(9, 10)))
            faces.append((poly, sample, slot))
    return faces, ((F(0), F(0)), (F(nx), F(ny)))


# sqrt(3)/2 as an exact fraction near it: the hexagons only need to be the
# same on both sides of each shared edge, which lattice coordinates give.
_S = F(866025403784439, 10 ** 15)


def hex_faces(radius):
    """Regular hexagons (circumradius 1, vertices at lattice sites i + j/2,
    j*sqrt(3)/2) centred on a sublattice: all within hex distance `radius`
    of the central one, a patch without holes."""
    def site(i, j):
        return (F(i) + F(j, 2), j * _S)
    neighbours = [(1, 0), (0, 1), (-1, 1), (-1, 0), (0, -1), (1, -1)]  # counter-clockwise
    # Centres: (i, j) = a*(1, 1) + b*(2, -1), a hexagonal lattice of the sublattice.
    faces = []
    for a in range(-radius, radius + 1):
        for b in range(-radius, radius + 1):
            if max(abs(a), abs(b), abs(a + b)) > radius:
                continue
            ci, cj = a + 2 * b, a - b
            poly = [site(ci + di, cj + dj) for di, dj in neighbours]
            cx, cy = site(ci, cj)
            sample = (cx - F(1, 2), cy)
            slot = ((cx, cy - F(3, 10)), (cx + F(1, 2), cy + F(3, 10)))
            faces.append((poly, sample, slot))
    xs = [p[0] for f in faces for p in f[0]]
    ys = [p[1] for f in faces for p in f[0]]
    return faces, ((min(xs), min(ys)), (max(xs), max(ys)))


def voronoi_faces(n, seed, size=1000):
    """Voronoi cells of n distinct random integer sites in [1, size-1]^2,
    clipped to [0, size]^2, computed exactly (each cell: the box clipped by
    the bisector half-planes of every other site)."""
    rng = random.Random(seed)
    sites = set()
    while len(sites) < n:
        sites.add((rng.randint(1, size - 1), rng.randint(1, size - 1)))
    sites = sorted(sites)
    box = [(F(0), F(0)), (F(size), F(0)), (F(size), F(size)), (F(0), F(size))]
    faces = []
    for p in sites:
        cell = box
        for q in sites:
            if q == p:
                continue
            # keep x with (x - m) . (q - p) <= 0, m the midpoint
            nx, ny = q[0] - p[0], q[1] - p[1]
            c = F(q[0] ** 2 + q[1] ** 2 - p[0] ** 2 - p[1] ** 2, 2)
            cell = _clip(cell, nx, ny, c)
        # distance from the site to the nearest cell edge line, as a safe fraction
        d = min(_line_distance((F(p[0]), F(p[1])), a, b) for a, b in zip(cell, cell[1:] + cell[:1]))
        d = F(d * 0.99)
        sample = (F(p[0]), F(p[1]))
        slot = ((sample[0] + d / 4, sample[1] - d / 4), (sample[0] + 3 * d / 4, sample[1] + d / 4))
        faces.append((cell, sample, slot))
    return faces, ((F(0), F(0)), (F(size), F(size)))


def _clip(poly, nx, ny, c):
    """poly intersected with nx*x + ny*y <= c (exact; no repeated points)."""
    out = []
    for a, b in zip(poly, poly[1:] + poly[:1]):
        fa, fb = nx * a[0] + ny * a[1] - c, nx * b[0] + ny * b[1] - c
        if fa <= 0:
            out.append(a)
        if (fa < 0 < fb) or (fb < 0 < fa):
            t = fa / (fa - fb)
            out.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
    cleaned = []
    for p in out:
        if not cleaned or cleaned[-1] != p:
            cleaned.append(p)
    if len(cleaned) > 1 and cleaned[0] == cleaned[-1]:
        cleaned.pop()
    return cleaned


def _line_distance(p, a, b):
    ax, ay, bx, by, px, py = map(float, (a[0], a[1], b[0], b[1], p[0], p[1]))
    return abs((bx - ax) * (py - ay) - (by - ay) * (px - ax)) / ((bx - ax) ** 2 + (by - ay) ** 2) ** 0.5


def square_faces():
    poly = [(F(0), F(0)), (F(1), F(0)), (F(1), F(1)), (F(0), F(1))]
    return [(poly, (F(3, 20), F(3, 20)), ((F(3, 10), F(3, 10)), (F(9, 10), F(9, 10))))], \
        ((F(0), F(0)), (F(1), F(1)))


def attach_diamond(scene, face):
    """A diamond hanging inside `face` from the midpoint of the face's first
    edge (a loop touching the face's border at one vertex): the edge is split
    there, and the diamond is part of the border's component."""
    f = scene.faces[face]
    a, b = f.polygon[0], f.polygon[1]
    pa, pb = scene.exact_points[a], scene.exact_points[b]
    m = ((pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2)
    ex, ey = (pb[0] - pa[0]) * F(3, 20), (pb[1] - pa[1]) * F(3, 20)  # along the edge
    nx, ny = -ey, ex                                                  # to its left: into the face
    mi = scene._vertex(m)
    scene.split_edge(a, b, mi)
    poly = [m, (m[0] + ex + nx, m[1] + ey + ny), (m[0] + 2 * nx, m[1] + 2 * ny), (m[0] - ex + nx, m[1] - ey + ny)]
    sample = (m[0] + nx, m[1] + ny)
    return scene.add_component("diamond", face, [(poly, sample, None)], attached=True)


def put(scene, kind, made, container=None, box=None):
    """Add a component (faces, own box) into `box` (default: its own box) in
    the face `container` (default: the outside); box defaults to that face's slot."""
    faces, own = made
    if box is None:
        box = own if container is None else scene.faces[container].slot
    return scene.add_component(kind, container, _place(faces, own, box))


# ---- the scenes -----------------------------------------------------------------------------

def _box(x0, y0, x1, y1):
    return ((F(x0), F(y0)), (F(x1), F(y1)))


def base_scenes():
    """(name, description, builder) for every map, before hole points."""
    def grid3(s):
        put(s, "grid", grid_faces(3, 3))

    def grid54(s):
        put(s, "grid", grid_faces(5, 4), box=_box(-2.5, 1, 2.5, 5))

    def hex2(s):
        put(s, "hex", hex_faces(2))

    def vor12(s):
        put(s, "voronoi", voronoi_faces(12, 1))

    def vor40(s):
        put(s, "voronoi", voronoi_faces(40, 2), box=_box(0, 0, 4, 3))

    def enclave_grid(s):
        cells = put(s, "grid", grid_faces(3, 3))
        put(s, "square", square_faces(), container=cells[4])

    def enclave_voronoi(s):
        cells = put(s, "voronoi", voronoi_faces(15, 3))
        inner = put(s, "square", square_faces(), container=cells[2])
        put(s, "square", square_faces(), container=cells[9])
        put(s, "square", square_faces(), container=inner[0])  # an island in that enclave

    def enclave_map(s):
        cells = put(s, "grid", grid_faces(3, 2))
        put(s, "hex", hex_faces(1), container=cells[1])      # a map of 7 regions as one enclave

    def nested6(s):
        faces = put(s, "square", square_faces(), box=_box(0, 0, 64, 64))
        for _ in range(5):
            faces = put(s, "square", square_faces(), container=faces[0])

    def lakes_islands(s):
        cells = put(s, "grid", grid_faces(3, 3), box=_box(0, 0, 30, 30))
        lake = put(s, "square", square_faces(), container=cells[0])
        island = put(s, "grid", grid_faces(2, 2), container=lake[0])
        lake2 = put(s, "square", square_faces(), container=island[3])
        put(s, "hex", hex_faces(1), container=lake2[0])
        lake3 = put(s, "square", square_faces(), container=cells[8])
        put(s, "voronoi", voronoi_faces(6, 4), container=lake3[0])

    def archipelago(s):
        put(s, "grid", grid_faces(2, 2), box=_box(0, 0, 2, 2))
        hexes = put(s, "hex", hex_faces(1), box=_box(3, 0, 6, 2.5))
        put(s, "square", square_faces(), box=_box(7, 0, 8, 1))
        put(s, "voronoi", voronoi_faces(8, 5), box=_box(0, 3, 3, 6))
        lake = put(s, "square", square_faces(), container=hexes[3])
        put(s, "grid", grid_faces(1, 2), container=lake[0])

    def touching(s):
        cells = put(s, "grid", grid_faces(3, 3))
        attach_diamond(s, cells[4])   # hangs from the border shared with cell 1
        attach_diamond(s, cells[0])   # hangs from the map's outer border
        lake = put(s, "square", square_faces(), container=cells[8])
        attach_diamond(s, lake[0])    # an island touching its lake's shore: part of the lake's component

    def corner(s):
        # [0,1]^2 and [1,2]x[-1,0], sharing only the corner (1, 0); a lake in the first
        faces, _ = grid_faces(1, 1)
        other = [([(x + 1, y - 1) for x, y in poly], (sx + 1, sy - 1), None) for poly, (sx, sy), _ in faces]
        cells = s.add_component("corner squares", None, faces + other)
        put(s, "square", square_faces(), container=cells[0])

    def random_map(seed):
        def build(s):
            rng = random.Random(1000 + seed)
            cells = put(s, "voronoi", voronoi_faces(rng.randint(6, 18), 100 + seed))
            free = list(cells)  # faces with a free slot
            for _ in range(rng.randint(2, 5)):
                candidates = [k for k in free if s.faces[k].slot is not None]
                if not candidates:
                    break
                k = rng.choice(candidates)
                free.remove(k)
                what = rng.choice(["square", "grid", "hex", "voronoi", "diamond"])
                if what == "square":
                    free += put(s, "square", square_faces(), container=k)
                elif what == "grid":
                    free += put(s, "grid", grid_faces(rng.randint(1, 3), rng.randint(1, 2)), container=k)
                elif what == "hex":
                    free += put(s, "hex", hex_faces(1), container=k)
                elif what == "voronoi":
                    free += put(s, "voronoi", voronoi_faces(rng.randint(3, 6), 200 + seed), container=k)
                elif s.components[s.faces[k].component]["kind"] in ("square", "grid"):
                    attach_diamond(s, k)  # only where the first edge is straight and long enough
                else:
                    free.append(k)
        return build

    randoms = [("random-map-%d" % k, "random Voronoi map (seed %d) with random lakes, islands, enclave maps and "
                "loops touching a border" % k, random_map(k)) for k in range(1, 9)]

    return randoms + [
        ("corner-touch", "two squares touching at one corner, a lake in one of them", corner),
        ("touching-loops", "3 x 3 squares; loops touching a border at one vertex (from a shared border, from the outer "
         "border, and an island touching the shore of a lake): one depth with that border", touching),
        ("grid-3x3", "3 x 3 squares sharing borders (issue 12: 18 triangles at --no-refine)", grid3),
        ("grid-5x4", "5 x 4 rectangles sharing borders", grid54),
        ("hex-r2", "19 regular hexagons sharing borders", hex2),
        ("voronoi-12", "Voronoi cells of 12 random sites clipped to a square", vor12),
        ("voronoi-40", "Voronoi cells of 40 random sites clipped to a rectangle", vor40),
        ("enclave-grid", "3 x 3 squares, a square enclave inside the centre one", enclave_grid),
        ("enclave-voronoi", "Voronoi map of 15 cells with two square enclaves, an island in one", enclave_voronoi),
        ("enclave-map", "3 x 2 squares, a 7-hexagon map as one enclave in a square", enclave_map),
        ("nested-squares-6", "6 squares each inside the previous one", nested6),
        ("lakes-islands", "3 x 3 map; lakes holding a 2 x 2 island map (with a lake holding a hexagon map) and a Voronoi island",
         lakes_islands),
        ("archipelago", "four separate maps side by side, one with a lake holding a 1 x 2 island map", archipelago),
    ]


def scenes():
    """Every scene with its variants: plain; hole points (every fourth face,
    two in the first of them); region seeds in the even-depth faces; both."""
    out = []
    for name, what, build in base_scenes():
        probe = Scene(name, what)
        build(probe)
        even = [k for k in range(len(probe.faces)) if probe.depth(k) % 2 == 0]
        variants = [("", None), ("-holes", "holes")]
        if even:
            variants += [("-regions", "regions"), ("-holes-regions", "both")]
        for suffix, kind in variants:
            s = Scene(name + suffix, what + {None: "", "holes": "; hole points in every fourth face",
                                             "regions": "; region seeds in every even-depth face",
                                             "both": "; hole points in every fourth face and region seeds in "
                                                     "every even-depth face"}[kind])
            build(s)
            if kind in ("holes", "both"):
                picked = list(range(1, len(s.faces), 4)) or [0]
                for k in picked:
                    s.add_hole(k)
                # a second hole point in the first picked face, a little off the sample point
                s.add_hole(picked[0], (F(1, 1000) * _scale(s, picked[0]), F(0)))
            if kind in ("regions", "both"):
                for k in even:
                    s.add_region(k)
            out.append(s.finish())
    return out


def _scale(scene, face):
    xs = [scene.exact_points[v][0] for v in scene.faces[face].polygon]
    return max(xs) - min(xs)


# ---- what Triangle would not take as given ---------------------------------------------------

def pslg_defects(vertices, segments):
    """The defects of an input that ruppert-mesh repairs and Triangle does not
    (or does otherwise): duplicate points, zero-length and repeated segments,
    segments crossing or touching other than at a shared end, points inside a
    segment. Exact (integers scaled from the doubles). A dict of counts; empty
    when the input is a clean PSLG."""
    import math as _math
    fr = [(F(x), F(y)) for x, y in vertices]
    scale = 1
    for x, y in fr:
        scale = max(scale, x.denominator, y.denominator)  # all powers of two: the largest is their lcm
    pts = [(int(x * scale), int(y * scale)) for x, y in fr]
    defects = {}

    def count(kind):
        defects[kind] = defects.get(kind, 0) + 1

    first = {}
    same = list(range(len(pts)))
    for k, p in enumerate(pts):
        if p in first:
            count("duplicate points")
            same[k] = first[p]
        else:
            first[p] = k
    segs = []
    seen = set()
    for a, b in segments:
        a, b = same[a], same[b]
        if a == b:
            count("zero-length segments")
            continue
        key = (min(a, b), max(a, b))
        if key in seen:
            count("repeated segments")
            continue
        seen.add(key)
        segs.append(key)
    # Items: every segment, and every point as a segment of length zero (a point
    # inside a segment is a defect whether or not a segment uses it).
    items = segs + [(k, k) for k in sorted(set(same))]
    if not items:
        return defects
    xs = [p[0] for p in pts]
    ys = [p[1] for p in pts]
    x0, y0 = min(xs), min(ys)
    span = max(max(xs) - x0, max(ys) - y0, 1)
    n = max(1, int(_math.sqrt(len(items))))
    cells = {}
    for idx, (a, b) in enumerate(items):
        (ax, ay), (bx, by) = pts[a], pts[b]
        i0, i1 = (min(ax, bx) - x0) * n // span, (max(ax, bx) - x0) * n // span
        j0, j1 = (min(ay, by) - y0) * n // span, (max(ay, by) - y0) * n // span
        for i in range(i0, i1 + 1):
            for j in range(j0, j1 + 1):
                cells.setdefault((i, j), []).append(idx)
    checked = set()

    def orient_i(p, q, r):
        d = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
        return (d > 0) - (d < 0)

    def on_open(p, q, r):  # r collinear with p-q: strictly between?
        return r != p and r != q and min(p[0], q[0]) <= r[0] <= max(p[0], q[0]) and \
            min(p[1], q[1]) <= r[1] <= max(p[1], q[1])

    for members in cells.values():
        for u in range(len(members)):
            for v in range(u + 1, len(members)):
                s, t = members[u], members[v]
                if (s, t) in checked:
                    continue
                checked.add((s, t))
                a, b = items[s]
                c, d = items[t]
                P, Q, R, S = pts[a], pts[b], pts[c], pts[d]
                if a == b and c == d:
                    continue
                if a == b or c == d:
                    (p, q), r = ((R, S), P) if a == b else ((P, Q), R)
                    if orient_i(p, q, r) == 0 and on_open(p, q, r):
                        count("points inside segments")
                    continue
                shared = {a, b} & {c, d}
                o1, o2, o3, o4 = orient_i(P, Q, R), orient_i(P, Q, S), orient_i(R, S, P), orient_i(R, S, Q)
                if shared:
                    if o1 == 0 and o2 == 0:
                        o = shared.pop()
                        u1 = (Q[0] - P[0], Q[1] - P[1]) if o == a else (P[0] - Q[0], P[1] - Q[1])
                        u2 = (S[0] - R[0], S[1] - R[1]) if o == c else (R[0] - S[0], R[1] - S[1])
                        if u1[0] * u2[0] + u1[1] * u2[1] > 0:
                            count("overlapping segments")
                    continue
                if o1 * o2 < 0 and o3 * o4 < 0:
                    count("crossings")
                elif (o1 == 0 and on_open(P, Q, R)) or (o2 == 0 and on_open(P, Q, S)) or \
                        (o3 == 0 and on_open(R, S, P)) or (o4 == 0 and on_open(R, S, Q)):
                    pass  # a segment's end inside another segment: counted with the point items
    return defects
