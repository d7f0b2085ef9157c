"""ruppertmesh.mesh: the engine's options as keywords, the mesh as a MeshResult."""

from . import _engine
from ._engine import default
from ._quality import triangle_quality


def _renamed(placement, steiner, segment_splitting, split_segments):
    """placement and segment_splitting, or their older names steiner= and
    split_segments= when those are given."""
    return (placement if steiner is None else steiner,
            segment_splitting if split_segments is None else split_segments)


class MeshResult:
    """A quality mesh and what the engine says about it.

    points        (n, 2) float64: the input points first (exactly as given,
                  in input order, less merged duplicates and points outside
                  the domain: input_point_to_vertex says which is which), then
                  the Steiner points
    triangles     (m, 3) int32 vertex indices, counter-clockwise
    segments      (k, 2) int32: the mesh edges lying on input segments
    segment_input (k,) int32: the input segment each of those edges is on
    min_angle     (m,) float64: each triangle's smallest angle, degrees
    vertex_kinds  (n,) uint8: ruppertmesh.VERTEX_KINDS[kind] says where the
                  vertex came from (input, segment-split, triangle-split,
                  segment-intersection, bounding-box-corner)
    region        (m,) float64: the region attribute of each triangle (0 outside seeds)
    input_point_to_vertex (len(input points),) int32: the vertex each input
                  point became, -1 for points outside the domain
    stats         dict of the engine's MeshStats (keys as ruppert-mesh --stats)
    warnings      list of str
    """

    def __init__(self, raw):
        self.points = raw["points"]
        vertices = len(self.points)  # every vertex index is below it
        self.triangles = _engine.indices_out(raw["triangles"], vertices)
        self.segments = _engine.indices_out(raw["segment_edges"], vertices)
        self.segment_input = _engine.indices_out(raw["segment_edge_input"])
        self.vertex_kinds = raw["vertex_kinds"]
        self.region = raw["region"]
        self.input_point_to_vertex = _engine.indices_out(raw["input_point_to_vertex"], vertices)
        self.stats = raw["stats"]
        self.warnings = list(raw["warnings"])
        self._quality = None

    def quality(self):
        """Per-triangle min_angle, max_angle, area, radius_edge_ratio (a dict of arrays)."""
        if self._quality is None:
            self._quality = triangle_quality(self.points, self.triangles)
        return self._quality

    @property
    def min_angle(self):
        return self.quality()["min_angle"]

    @property
    def area(self):
        return self.quality()["area"]

    def __repr__(self):
        return "<ruppertmesh.MeshResult: %d points, %d triangles, min angle %.3g deg%s>" % (
            len(self.points), len(self.triangles), self.stats["min_angle"],
            "" if self.stats["converged"] else ", not converged")


def mesh(points, segments=None, holes=None, regions=None, min_angle=default("min_angle"),
         max_area=default("max_area"), max_edge=default("max_edge"), max_steiner=default("max_steiner"),
         domain=default("domain"), hole_rule=default("hole_rule"), conforming=default("conforming"),
         placement=default("placement"), refine=default("refine"), smooth=default("smooth"),
         segment_splitting=default("segment_splitting"), threads=default("threads"),
         max_memory=default("max_memory"), max_angle=default("max_angle"), relocate=default("relocate"),
         coarsen=default("coarsen"), steiner=None, split_segments=None):
    """Mesh a planar straight-line graph with Ruppert's Delaunay refinement.

    points      (n, 2) coordinates
    segments    (k, 2) point indices: edges the mesh must contain (split as needed)
    holes       (h, 2) hole points: the face of the PSLG each lies in is not meshed
    regions     (r, 4) rows x, y, attribute, max_area (<= 0 or NaN: none), or
                (r, 3) without the area: the face each seed lies in is meshed
                with that attribute (MeshResult.region) and area bound
    min_angle   smallest angle wanted, degrees (default 20; 0 to 45, converges up to
                about 40; 0: no angle bound)
    max_area    largest triangle area (None: no bound)
    max_edge    longest triangle edge (None: no bound)
    max_steiner at most this many Steiner points (None: no limit); the stats
                then say converged False if the bounds were not all met
    domain      'interior' (inside closed loops of segments, minus holes),
                'hull' (the convex hull of the points) or 'box' (the bounding
                square, 3x the input's span)
    hole_rule   'auto' (default: nesting, as arrays come from no file),
                'nesting' (a loop inside a meshed region is a hole, an island
                in it meshed again) or 'seeds' (Triangle's -p: only hole
                points make holes); hole points make holes under all
    conforming  split segments until every piece is a Delaunay edge
                (conforming Delaunay) instead of inserting them as constraints
    placement   where skinny triangles are split: 'locally-optimal' (default:
                the fewest triangles, converges up to ~40 degrees),
                'off-center' (faster, up to ~34) or 'circumcenter' (the paper)
    refine      False: stop after the constrained Delaunay triangulation
    smooth      sweeps of smoothing of the free Steiner points (0 to 100; 0: off)
    segment_splitting 'allowed', 'not-on-boundary' (Triangle's -Y) or
                'not-on-segments' (-YY); 'no-boundary' and 'none' still work
    threads     refine in parts on this many threads (large meshes; 1 to 256)
    max_memory  refuse requests whose mesh needs more bytes than this
                (0: the memory available; None: no check)
    max_angle   largest angle wanted, degrees (above 60; None: no bound)
    relocate    before splitting a skinny triangle, move one of its corners
                instead when that is a Steiner point and every triangle
                around it then meets the bounds (False: insertion only)
    coarsen     after refinement, merge pairs of free Steiner points into
                one where every bound still holds (default False; stats
                removed_steiner_points): 1-2% fewer triangles under an angle
                bound, ~11% under an area bound, for ~1.8x the time

    The defaults, ranges and names are MeshOptionTable.h's, the same as
    the tool's, the filter's and the plugin's (ruppertmesh.OPTIONS lists
    them); a value out of range raises ValueError naming the keyword.
    steiner= and split_segments= are the older names of placement= and
    segment_splitting=.

    Returns a MeshResult. Bad input raises ValueError with a one-line message.
    The GIL is released while meshing.
    """
    placement, segment_splitting = _renamed(placement, steiner, segment_splitting, split_segments)
    raw = _engine.run(points, segments, holes, regions, min_angle=min_angle, max_area=max_area,
                      max_edge=max_edge, max_steiner=max_steiner, domain=domain, hole_rule=hole_rule,
                      conforming=conforming, placement=placement, refine=refine, smooth=smooth,
                      segment_splitting=segment_splitting, threads=threads, max_memory=max_memory,
                      max_angle=max_angle, relocate=relocate, coarsen=coarsen)
    return MeshResult(raw)


def refine(points, triangles, min_angle=default("min_angle"), max_area=default("max_area"),
           triangle_max_area=None, segments=None, triangle_attributes=None, max_edge=default("max_edge"),
           max_steiner=default("max_steiner"), conforming=default("conforming"), placement=default("placement"),
           refine=default("refine"), smooth=default("smooth"), segment_splitting=default("segment_splitting"),
           threads=default("threads"), max_memory=default("max_memory"), max_angle=default("max_angle"),
           relocate=default("relocate"), coarsen=default("coarsen"), steiner=None, split_segments=None):
    """Refine a triangle mesh to the bounds (Triangle's -r).

    points      (n, 2) the mesh's vertices
    triangles   (m, 3) vertex indices: the starting mesh; the domain is the
                union of the triangles (a hole where there are none). A
                clockwise triangle is turned (the output is counter-clockwise)
    triangle_max_area (m,) an area bound per triangle (<= 0 or NaN: none): a
                new triangle meets the bound of the old triangle holding its
                centroid (Triangle's convention)
    segments    (k, 2) edges of the mesh that must stay (split as needed)
    triangle_attributes (m,) a number per triangle: MeshResult.region of
                each new triangle is that of the old ones it lies in

    The mesh's boundary edges, the segments and the edges between triangles
    of different attributes are constraints (split, never
    flipped); every other edge may flip or split; every input vertex stays a
    vertex (MeshResult.input_point_to_vertex; -1 for a vertex no triangle
    uses). The other keywords are mesh()'s (min_angle, max_area, ... with
    the same defaults and ranges; the domain and hole rule are the mesh's).
    MeshResult.segment_input is the index into `segments` of each
    constrained edge, -1 on the mesh's boundary and interfaces.
    Bad meshes (degenerate or overlapping triangles, indices out of range,
    per-triangle arrays of the wrong length) raise ValueError.
    """
    import numpy as np

    from . import _refine
    placement, segment_splitting = _renamed(placement, steiner, segment_splitting, split_segments)
    vertices = _engine.points_array(points, "points", allow_empty=False)
    if triangle_attributes is not None:
        triangle_attributes = np.asarray(triangle_attributes, dtype=np.float64)
        if triangle_attributes.ndim == 2 and triangle_attributes.shape[1] == 1:
            triangle_attributes = triangle_attributes[:, 0]
        if triangle_attributes.ndim != 1:
            raise ValueError("triangle_attributes: expected one number per triangle, got shape %s"
                             % (triangle_attributes.shape,))
    prepared = _refine.prepare(vertices, triangles, segments, triangle_attributes, triangle_max_area)
    raw = _refine.run(vertices, prepared, min_angle=min_angle, max_area=max_area, max_edge=max_edge,
                      max_steiner=max_steiner, conforming=conforming, placement=placement, refine=refine,
                      smooth=smooth, segment_splitting=segment_splitting, threads=threads,
                      max_memory=max_memory, max_angle=max_angle, relocate=relocate, coarsen=coarsen)
    edge_input = raw["segment_edge_input"].astype(np.int64)
    raw["segment_edge_input"] = np.where(edge_input < prepared.segment_count, edge_input,
                                         _engine.NO_VERTEX).astype(np.uint32)
    raw["region"] = (np.zeros(len(raw["component"])) if prepared.attributes is None
                     else prepared.attributes[prepared.first[raw["component"]], 0].copy())
    return MeshResult(raw)
