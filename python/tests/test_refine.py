"""Refining a mesh (triangulate 'r', ruppertmesh.refine) and the Voronoi
diagram (ruppertmesh.voronoi), differential against PyPI triangle.

Inputs: Delaunay triangulations of random points (triangle.triangulate's)
and Triangle's own quality meshes of PSLGs ('pq30a...'), refined with 'r',
'rq30', 'rpa<A>' and per-triangle area bounds ('ra' + triangle_max_area).
For each: the domain's area kept (1e-12 relative), every input vertex an
output vertex bit for bit (and at the same index, as Triangle numbers
them), the bounds met (check_mesh: verify-mesh with the mesh's boundary and
segments as constraints; per-triangle bounds in numpy), the keys, shapes and
dtypes triangle returns, and a triangle count within 1.1x of Triangle's.
The measured ratios are printed (pytest -s) as "RATIO family opts ours/theirs".
"""

import numpy as np
import pytest

import ruppertmesh
from ruppertmesh import _core

triangle = pytest.importorskip("triangle")

RATIO_LIMIT = 1.1


def area_of(points, triangles):
    p = np.asarray(points)[np.asarray(triangles)[:, :3]]
    u, v = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    return 0.5 * (u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0])


def boundary_edges(triangles, *per_triangle):
    """The mesh's boundary edges and the edges between triangles whose rows
    of any of the per_triangle arrays differ: the constraints of refining."""
    triangles = np.asarray(triangles)
    sides = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    owner = np.tile(np.arange(len(triangles)), 3)
    keys, inverse, uses = np.unique(sides, axis=0, return_inverse=True, return_counts=True)
    inverse = inverse.reshape(-1)
    chosen = uses == 1
    order = np.argsort(inverse, kind="stable")
    pair = inverse[order[1:]] == inverse[order[:-1]]
    t1, t2 = owner[order[:-1][pair]], owner[order[1:][pair]]
    for values in per_triangle:
        values = np.asarray(values).reshape(len(triangles), -1)
        chosen[inverse[order[:-1][pair]][(values[t1] != values[t2]).any(axis=1)]] = True
    return keys[chosen]


def random_delaunay(seed, n=200):
    rng = np.random.default_rng(seed)
    return triangle.triangulate({"vertices": rng.random((n, 2))}, "Q")


def square_with_hole():
    outer = [[0, 0], [3, 0], [3, 2], [0, 2]]
    inner = [[1, 0.6], [2, 0.6], [2, 1.4], [1, 1.4]]
    vertices = np.array(outer + inner, dtype=np.float64)
    segments = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4]])
    markers = np.array([[2], [3], [4], [5], [7], [7], [7], [7]])
    return {"vertices": vertices, "segments": segments, "segment_markers": markers, "holes": np.array([[1.5, 1.0]])}


def triangle_quality_mesh(name):
    """Triangle's own 'pq30a...' meshes: the square with a hole, and a
    comb-shaped polygon."""
    if name == "hole":
        return triangle.triangulate(square_with_hole(), "pq30a0.1")
    teeth = 5
    top = [[i + d, 1.0 + (i % 2)] for i in range(teeth) for d in (0.0, 0.5)]
    vertices = np.array([[0.0, 0.0], [teeth, 0.0], [teeth, 1.0]] + top[::-1], dtype=np.float64)
    k = len(vertices)
    segments = np.array([[i, (i + 1) % k] for i in range(k)])
    return triangle.triangulate({"vertices": vertices, "segments": segments}, "pq30a0.2")


def mesh_input(out, with_segments):
    tri = {"vertices": out["vertices"], "triangles": out["triangles"]}
    for key in ("vertex_markers",) + (("segments", "segment_markers") if with_segments else ()):
        if key in out:
            tri[key] = out[key]
    return tri


def same_keys(ours, theirs):
    assert sorted(ours) == sorted(theirs), (sorted(ours), sorted(theirs))
    for key in theirs:
        assert ours[key].shape[1:] == theirs[key].shape[1:], (key, ours[key].shape, theirs[key].shape)
        assert ours[key].dtype == theirs[key].dtype, (key, ours[key].dtype, theirs[key].dtype)


def containing_bound(tri, bounds, points, triangles):
    """The bound of the input triangle holding each output triangle's centroid."""
    centroids = np.ascontiguousarray(np.asarray(points)[np.asarray(triangles)].mean(axis=1))
    held, _ = _core.locate(np.ascontiguousarray(tri["vertices"], dtype=np.float64),
                           np.ascontiguousarray(tri["triangles"], dtype=np.uint32), centroids)
    assert (held >= 0).all()
    return np.asarray(bounds, dtype=np.float64).reshape(-1)[held]


def refine_and_compare(check, family, tri, opts, min_angle=0.0, max_area=None, bounds=None):
    """ours and theirs for triangulate(tri, opts), checked; returns the ratio."""
    theirs = triangle.triangulate({k: v.copy() for k, v in tri.items()}, opts)
    ours = ruppertmesh.triangulate({k: v.copy() for k, v in tri.items()}, opts)
    same_keys(ours, theirs)

    expected = float(area_of(tri["vertices"], tri["triangles"]).sum())
    got = float(area_of(ours["vertices"], ours["triangles"]).sum())
    assert abs(got - expected) <= 1e-12 * expected, (got, expected)
    # Triangle's refined mesh covers the same ground.
    assert abs(float(area_of(theirs["vertices"], theirs["triangles"]).sum()) - expected) <= 1e-9 * expected

    # Every input vertex is output vertex i, bit for bit, and in the mesh.
    n = len(tri["vertices"])
    assert np.array_equal(ours["vertices"][:n], tri["vertices"])
    used = np.unique(tri["triangles"])
    assert np.isin(used, ours["triangles"]).all()

    # Per-triangle area bounds are an area field, not constraints: only the
    # boundary (and with p the segments) stays.
    constraints = [tuple(e) for e in boundary_edges(tri["triangles"])]
    if "p" in opts and "segments" in tri:
        constraints += [tuple(s) for s in tri["segments"]]
    check(ours["vertices"], ours["triangles"], tri["vertices"], constraints, min_angle=min_angle,
          expected_area=expected, max_area=max_area, tolerance=1e-12)
    if bounds is not None:
        wanted = containing_bound(tri, bounds, ours["vertices"], ours["triangles"])
        areas = area_of(ours["vertices"], ours["triangles"])
        limited = wanted > 0
        assert (areas[limited] <= wanted[limited] * (1 + 1e-9)).all(), \
            "%d triangles above their bound" % (areas[limited] > wanted[limited] * (1 + 1e-9)).sum()
        # Triangle has the same bound to meet: what its mesh does with it
        # is its own business, but it is meshed finer than the input.
        assert len(theirs["triangles"]) > len(tri["triangles"])

    if "p" in opts:
        # Triangle's segments: the given ones and the boundary, in pieces.
        ours_boundary = {tuple(e) for e in boundary_edges(ours["triangles"])}
        ours_segments = {tuple(sorted(s)) for s in ours["segments"]}
        assert ours_boundary <= ours_segments
        assert len(ours["segment_markers"]) == len(ours["segments"])
        assert set(np.unique(ours["segment_markers"])) == set(np.unique(theirs["segment_markers"]))
    ratio = len(ours["triangles"]) / len(theirs["triangles"])
    print("RATIO %-16s %-22s %6d / %6d = %.3f" % (family, opts, len(ours["triangles"]),
                                                  len(theirs["triangles"]), ratio))
    return ratio


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("opts,min_angle", [("r", 0.0), ("rq30", 30.0), ("rpa0.002", 0.0),
                                            ("rpq30a0.0005", 30.0)])
def test_random_delaunay(seed, opts, min_angle, check):
    tri = mesh_input(random_delaunay(seed), with_segments=False)
    max_area = float(opts.split("a")[1]) if "a" in opts else None
    ratio = refine_and_compare(check, "random", tri, opts, min_angle=min_angle, max_area=max_area)
    if opts == "r":
        # Delaunay already: nothing to do, the same triangles.
        assert ratio == 1.0
    assert ratio <= RATIO_LIMIT


@pytest.mark.parametrize("name", ["hole", "comb"])
@pytest.mark.parametrize("opts,min_angle", [("r", 0.0), ("rp", 0.0), ("rpq30", 30.0), ("rpa0.01", 0.0),
                                            ("rpq30a0.002", 30.0), ("rq25a0.01", 25.0)])
def test_triangle_quality_mesh(name, opts, min_angle, check):
    tri = mesh_input(triangle_quality_mesh(name), with_segments=True)
    max_area = float(opts.split("a")[1]) if "a" in opts else None
    ratio = refine_and_compare(check, name, tri, opts, min_angle=min_angle, max_area=max_area)
    if opts in ("r", "rp"):
        assert ratio == 1.0
    assert ratio <= RATIO_LIMIT


def per_triangle_bounds(tri, kind):
    """Area bounds per triangle: 'halves' (two values, x < 1/2 of the span
    and the rest), 'smooth' (a different value on every triangle: small near
    a corner, growing away from it), 'some' (a bound on a third of the
    triangles, none (0) on the others)."""
    points = np.asarray(tri["vertices"])
    centroids = points[np.asarray(tri["triangles"])].mean(axis=1)
    low, high = points.min(axis=0), points.max(axis=0)
    span = float((high - low).max())
    x = (centroids[:, 0] - low[0]) / span
    total = float(area_of(points, tri["triangles"]).sum())
    base = total / 400.0
    if kind == "halves":
        return np.where(x < 0.5, base, 8 * base).reshape(-1, 1)
    if kind == "smooth":
        distance = np.hypot(*((centroids - low) / span).T)
        return (base * (0.5 + 8 * distance ** 2)).reshape(-1, 1)
    return np.where(np.arange(len(x)) % 3 == 0, base, 0.0).reshape(-1, 1)


# Per-triangle bounds are the engine's area field (_refine.py): a new
# triangle meets the bound of the old triangle holding its centroid, and the
# edges between bounds flip and split freely (grouping equal bounds into
# regions with constrained borders cost 1.3x to 14x here). Within 1.1x of
# Triangle (0.82x-0.97x) except on five cases without an angle bound or with
# scattered bounds, where Triangle's own mesh breaks that convention (its
# triangles inherit bounds on splitting: 2 to 47 triangles above the bound
# under their centroid, up to 5.8x) and ours, meeting it everywhere, has
# 1.12x-1.32x its triangles. strict: such a case passing the 1.1x limit
# fails here, so this list is kept honest; none may pass ABOVE_CAP.
ABOVE_LIMIT = {("random", "halves", "ra"), ("random", "smooth", "ra"), ("random", "some", "ra"),
               ("hole", "some", "ra"), ("hole", "some", "rpq30a")}
ABOVE_CAP = 1.4


@pytest.mark.parametrize("kind", ["halves", "smooth", "some"])
@pytest.mark.parametrize("source", ["random", "hole"])
@pytest.mark.parametrize("opts,min_angle", [("ra", 0.0), ("rpq30a", 30.0)])
def test_per_triangle_area(kind, source, opts, min_angle, check):
    out = random_delaunay(7) if source == "random" else triangle_quality_mesh("hole")
    tri = mesh_input(out, with_segments=True)
    tri["triangle_max_area"] = per_triangle_bounds(tri, kind)
    ratio = refine_and_compare(check, "area-" + kind + "-" + source, tri, opts, min_angle=min_angle,
                               bounds=tri["triangle_max_area"])
    if (source, kind, opts) in ABOVE_LIMIT:
        assert RATIO_LIMIT < ratio <= ABOVE_CAP, "%.3f: take it off ABOVE_LIMIT or look at the regression" % ratio
    else:
        assert ratio <= RATIO_LIMIT


def test_refine_in_steps(check):
    """Triangle's documentation: mesh, then refine the result twice."""
    box = {"vertices": np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float64),
           "segments": np.array([[0, 1], [1, 2], [2, 3], [3, 0]])}
    ours, theirs = ruppertmesh.triangulate(dict(box), "pa0.2"), triangle.triangulate(dict(box), "pa0.2")
    for opts in ("rpa0.2", "rpa0.05"):
        ratio = refine_and_compare(check, "steps", ours, opts, max_area=float(opts[3:]))
        assert ratio <= RATIO_LIMIT
        previous = ours
        ours, theirs = ruppertmesh.triangulate(ours, opts), triangle.triangulate(theirs, opts)
        assert np.array_equal(ours["vertices"][:len(previous["vertices"])], previous["vertices"])
    assert area_of(ours["vertices"], ours["triangles"]).max() <= 0.05


def test_attributes_are_kept(check):
    """Triangles of different attributes keep their borders and attributes;
    vertex attributes are interpolated linearly in the input triangles."""
    out = triangle_quality_mesh("hole")
    centroids = out["vertices"][out["triangles"]].mean(axis=1)
    attribute = (centroids[:, 0] > 1.5).astype(np.float64).reshape(-1, 1) + 3.0
    tri = mesh_input(out, with_segments=False)
    tri["triangle_attributes"] = attribute
    tri["vertex_attributes"] = (tri["vertices"] @ np.array([[2.0], [-1.0]])) + 5.0
    ours = ruppertmesh.triangulate(tri, "rq30a0.005")
    theirs = triangle.triangulate(tri, "rq30a0.005")
    same_keys(ours, theirs)
    assert set(np.unique(ours["triangle_attributes"])) == {3.0, 4.0}
    # Each new triangle lies in input triangles of its attribute.
    new_centroids = ours["vertices"][ours["triangles"]].mean(axis=1)
    wanted = containing_bound(tri, attribute, ours["vertices"], ours["triangles"])
    assert np.array_equal(ours["triangle_attributes"][:, 0], wanted)
    assert (new_centroids.shape[0] == len(ours["triangle_attributes"]))
    linear = ours["vertices"] @ np.array([[2.0], [-1.0]]) + 5.0
    assert np.allclose(ours["vertex_attributes"], linear, rtol=0, atol=1e-12)
    check(ours["vertices"], ours["triangles"], tri["vertices"], [tuple(e) for e in boundary_edges(out["triangles"], attribute)],
          min_angle=30.0, expected_area=float(area_of(out["vertices"], out["triangles"]).sum()), max_area=0.005)


def test_refine_function(check):
    """ruppertmesh.refine: the keyword face, a MeshResult, mesh()'s keywords."""
    out = random_delaunay(3)
    points, triangles = out["vertices"], out["triangles"]
    bounds = per_triangle_bounds(out, "halves")[:, 0]
    result = ruppertmesh.refine(points, triangles, min_angle=28, triangle_max_area=bounds,
                                triangle_attributes=np.arange(len(triangles)) % 2 + 1.0, smooth=2,
                                placement="off-center")
    assert isinstance(result, ruppertmesh.MeshResult)
    assert np.array_equal(result.points[result.input_point_to_vertex], points)
    assert result.stats["hole_rule"] == "region-seeds-only"
    assert set(np.unique(result.region)) == {1.0, 2.0}
    wanted = containing_bound(out, bounds, result.points, result.triangles)
    assert (result.area <= wanted * (1 + 1e-9)).all()
    assert result.min_angle.min() >= 28 - 1e-9 or result.stats["triangles_below_bound_at_small_input_angles"] > 0
    check(result.points, result.triangles, points,
          [tuple(e) for e in boundary_edges(triangles, np.arange(len(triangles)) % 2)], min_angle=28.0,
          expected_area=float(area_of(points, triangles).sum()), tolerance=1e-12)
    # segments: kept (split as needed), numbered in segment_input.
    interior = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]]]), axis=1)
    keys, uses = np.unique(interior, axis=0, return_counts=True)
    chosen = keys[:5]
    result = ruppertmesh.refine(points, triangles, segments=chosen, max_area=1e-3)
    assert set(result.segment_input.tolist()) >= set(range(5))
    assert (result.segment_input >= -1).all()


def test_per_triangle_area_in_parts(check):
    """threads > 1: the parts query the area lookup at once (no GIL, no
    Python); every bound is met, and the mesh is about the serial one's size."""
    out = random_delaunay(11)
    points, triangles = out["vertices"], out["triangles"]
    bounds = per_triangle_bounds(out, "smooth")[:, 0] / 300.0
    results = [ruppertmesh.refine(points, triangles, min_angle=30, triangle_max_area=bounds, threads=threads)
               for threads in (1, 2)]
    for result in results:
        wanted = containing_bound(out, bounds, result.points, result.triangles)
        assert (result.area <= wanted * (1 + 1e-9)).all()
    serial, parts = (len(r.triangles) for r in results)
    assert serial > 40000
    assert abs(parts - serial) <= 0.1 * serial, (parts, serial)
    check(results[1].points, results[1].triangles, points, [tuple(e) for e in boundary_edges(triangles)],
          min_angle=30.0, expected_area=float(area_of(points, triangles).sum()), tolerance=1e-12)
    print("area lookup in parts: %d triangles serially, %d on 2 threads" % (serial, parts))


def test_unused_vertex_stays_unused():
    out = random_delaunay(5, n=30)
    vertices = np.vstack([out["vertices"], [[0.5, 0.5]]])  # not used by any triangle
    ours = ruppertmesh.triangulate({"vertices": vertices, "triangles": out["triangles"]}, "rq30")
    assert np.array_equal(ours["vertices"][:len(vertices)], vertices)
    assert len(vertices) - 1 not in ours["triangles"]


def test_holes_stay_holes(check):
    out = triangle_quality_mesh("hole")
    tri = mesh_input(out, with_segments=False)
    ours = ruppertmesh.triangulate(tri, "rq33a0.003")
    centroids = ours["vertices"][ours["triangles"]].mean(axis=1)
    inside_hole = (centroids[:, 0] > 1) & (centroids[:, 0] < 2) & (centroids[:, 1] > 0.6) & (centroids[:, 1] < 1.4)
    assert not inside_hole.any()
    assert abs(area_of(ours["vertices"], ours["triangles"]).sum() - 5.2) < 1e-12


def bad(tri, opts, match):
    with pytest.raises(ValueError, match=match) as error:
        ruppertmesh.triangulate(tri, opts)
    assert "\n" not in str(error.value)


def test_bad_meshes():
    out = random_delaunay(1, n=40)
    v, t = out["vertices"], out["triangles"].copy()
    bad({"vertices": v}, "r", "needs the key 'triangles'")
    wrong = t.copy()
    wrong[3, 1] = len(v)
    bad({"vertices": v, "triangles": wrong}, "rq30", r"triangles\[3\].*out of range")
    flat = t.copy()
    flat[5, 2] = flat[5, 1]
    bad({"vertices": v, "triangles": flat}, "rq30", r"triangles\[5\].*degenerate")
    bad({"vertices": v, "triangles": np.vstack([t, t[:1]])}, "r", "overlap")
    # A second sheet over part of the mesh: edges used consistently, areas
    # adding up to more than the union's.
    shifted = np.vstack([v, v + [0.3, 0.2]])
    sheets = np.vstack([t, t + len(v)])
    bad({"vertices": shifted, "triangles": sheets}, "rq30", "overlap")
    # Three triangles on one edge.
    fan = {"vertices": np.array([[0, 0], [1, 0], [0.5, 1], [0.5, -1], [0.5, 2]], dtype=np.float64),
           "triangles": np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])}
    bad(fan, "r", "overlap")
    bad({"vertices": v, "triangles": t, "triangle_max_area": np.ones(len(t) - 1)}, "ra", "triangle_max_area")
    bad({"vertices": v, "triangles": t, "triangle_attributes": np.ones((len(t) + 2, 1))}, "r", "triangle_attributes")
    bad({"vertices": v, "triangles": t, "segments": np.array([[0, 1]]) if not _is_edge(t, 0, 1) else
         np.array([[0, _not_neighbour(t, 0)]])}, "rp", "not an edge")
    with pytest.raises(ValueError, match="triangle_max_area"):
        ruppertmesh.refine(v, t, triangle_max_area=np.ones(len(t) + 1))


def test_clockwise_triangles_are_turned():
    """A clockwise triangle, or a whole clockwise mesh, refines as its
    counter-clockwise twin (the filter and the tool turn them too; PyPI
    triangle leaves such a mesh unrefined and inverted)."""
    out = random_delaunay(2, n=60)
    v, t = out["vertices"], out["triangles"]
    one = t.copy()
    one[5] = one[5, ::-1]
    every = t[:, ::-1].copy()
    for opts in ("rq30", "rpa0.01"):
        ours = ruppertmesh.triangulate({"vertices": v, "triangles": t}, opts)
        for turned in (one, every):
            theirs = ruppertmesh.triangulate({"vertices": v, "triangles": turned}, opts)
            assert np.array_equal(theirs["vertices"], ours["vertices"]), opts
            assert np.array_equal(theirs["triangles"], ours["triangles"]), opts
            assert (area_of(theirs["vertices"], theirs["triangles"]) > 0).all()
    refined = ruppertmesh.refine(v, every, min_angle=30)
    assert np.array_equal(refined.triangles, ruppertmesh.refine(v, t, min_angle=30).triangles)


def _is_edge(t, a, b):
    sides = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    return bool(((sides[:, 0] == a) & (sides[:, 1] == b) | (sides[:, 0] == b) & (sides[:, 1] == a)).any())


def _not_neighbour(t, a):
    return next(b for b in range(t.max() + 1) if b != a and not _is_edge(t, a, b))


@pytest.mark.parametrize("seed", range(5))
def test_voronoi(seed):
    rng = np.random.default_rng(100 + seed)
    points = rng.random((50 + 40 * seed, 2))
    ours, theirs = ruppertmesh.voronoi(points), triangle.voronoi(points)
    assert isinstance(ours, tuple) and len(ours) == 4
    for a, b in zip(ours, theirs):
        assert a.shape == b.shape and a.dtype == b.dtype, (a.shape, b.shape, a.dtype, b.dtype)
    # Vertices: the same set (matched by sorting), 1e-9 relative.
    order_ours, order_theirs = np.lexsort(ours[0].T[::-1]), np.lexsort(theirs[0].T[::-1])
    scale = np.abs(theirs[0]).max()
    assert np.abs(ours[0][order_ours] - theirs[0][order_theirs]).max() <= 1e-9 * scale
    # Edges and rays: the same, vertex numbers mapped through the matching.
    to_theirs = np.empty(len(order_ours), dtype=np.int64)
    to_theirs[order_ours] = order_theirs
    edges = lambda e: sorted(map(tuple, np.sort(e, axis=1)))
    assert edges(to_theirs[ours[1]]) == edges(theirs[1])
    rays = lambda origin, direction: sorted(zip(origin.tolist(), np.round(direction, 12).tolist()))
    assert rays(to_theirs[ours[2]], ours[3]) == rays(theirs[2], theirs[3])


def test_voronoi_doc_example():
    points, edges, origins, directions = ruppertmesh.voronoi([[0, 0], [0, 1], [0.5, 0.5], [1, 1], [1, 0]])
    assert sorted(map(tuple, points.tolist())) == [(0.0, 0.5), (0.5, 0.0), (0.5, 1.0), (1.0, 0.5)]
    assert len(edges) == 4 and len(origins) == 4
    assert sorted(map(tuple, directions.tolist())) == [(-1.0, 0.0), (0.0, -1.0), (0.0, 1.0), (1.0, 0.0)]


def test_v_switch_is_accepted():
    points = np.random.default_rng(0).random((20, 2))
    ours, theirs = ruppertmesh.triangulate({"vertices": points}, "v"), triangle.triangulate({"vertices": points}, "v")
    same_keys(ours, theirs)
