"""ruppertmesh.triangulate against PyPI triangle (Shewchuk's Triangle) on the
same dictionaries: Data/*.poly and small random PSLGs.

For each: the same domain area (1e-9 relative), every key triangle returns
returned with the same number of columns and dtype kind, the bounds met
(verify-mesh), and for 'p' (no Steiner points) the same vertices, triangle
count and markers.
"""

import numpy as np
import pytest

import ruppertmesh
from conftest import is_clean, poly_files, read_poly

triangle = pytest.importorskip("triangle")

# Files Triangle's 'p' meshes as we do: clean PSLGs with a closed loop (an
# open one is all eaten by Triangle, meshed over its hull here).
LARGE = {"real-indonesia.poly", "real-chile.poly", "real-norway.poly", "real-africa-countries.poly",
         "real-greece.poly"}


def area(out):
    return float(ruppertmesh.triangle_quality(out["vertices"], out["triangles"])["area"].sum())


def same_keys(ours, theirs):
    assert sorted(ours) == sorted(theirs), (sorted(ours), sorted(theirs))
    for key in theirs:
        assert ours[key].ndim == theirs[key].ndim, key
        assert ours[key].shape[1:] == theirs[key].shape[1:], (key, ours[key].shape, theirs[key].shape)
        assert ours[key].dtype.kind == theirs[key].dtype.kind, (key, ours[key].dtype, theirs[key].dtype)


def compare(tri, opts, check, min_angle=0.0, max_area=None):
    theirs = triangle.triangulate(dict(tri), opts)
    ours = ruppertmesh.triangulate(dict(tri), opts)
    same_keys(ours, theirs)
    expected = area(theirs)
    points, segments = tri["vertices"], tri.get("segments", []) if "p" in opts else []
    if "c" in opts:
        # The hull edges are segments too (the verifier then exempts the
        # small angles they make with the input's segments).
        points, segments = ours["vertices"], ours["segments"]
        # The hull's edges meet the polygon at angles far below the bound,
        # whose neighbourhoods stay skinny: the bound is not checked here.
        min_angle = 0.0
    check(ours["vertices"], ours["triangles"], points, segments, tri.get("holes", []) if "p" in opts else [],
          min_angle=min_angle, expected_area=expected, max_area=max_area)
    return ours, theirs


def data_inputs():
    for name in poly_files():
        tri, _ = read_poly(name)
        if name in LARGE or "segments" not in tri or not is_clean(tri):
            continue
        yield name


@pytest.mark.parametrize("name", list(data_inputs()))
def test_data_file(name, check):
    tri, header = read_poly(name)
    theirs = triangle.triangulate(dict(tri), "p")
    if "triangles" not in theirs:
        pytest.skip("Triangle eats all of %s (no closed loop)" % name)
    ours, theirs = compare(tri, "p", check)
    # No Steiner points: the input's vertices, as many triangles, the same markers.
    assert np.array_equal(ours["vertices"], theirs["vertices"])
    assert len(ours["triangles"]) == len(theirs["triangles"])
    # Markers of the vertices in the mesh (Triangle's for vertices outside it
    # follow its eating of triangles, not a rule we can state).
    used = np.unique(theirs["triangles"])
    assert np.array_equal(ours["vertex_markers"][used], theirs["vertex_markers"][used])
    key = lambda out: sorted((min(a, b), max(a, b), m) for (a, b), (m,) in zip(out["segments"], out["segment_markers"]))
    assert key(ours) == key(theirs)
    ours, _ = compare(tri, "pq30", check, min_angle=30.0)
    bound = area(ours) / 300.0
    compare(tri, "pq25a%.17g" % bound, check, min_angle=25.0, max_area=bound)


def random_pslg(seed):
    """A star-shaped polygon around a star-shaped hole (with its hole point)
    and a region seed between them; vertex attributes 1 + 2x - 3y. Jittered
    even angles keep the outer polygon's edges at least 2 from the centre
    (radii 3 to 5, gaps under 1.7 rad) and the hole's within 1 of it."""
    rng = np.random.default_rng(seed)
    n, m = int(rng.integers(6, 20)), int(rng.integers(4, 8))

    def star(count, low, high):
        angles = (np.arange(count) + rng.uniform(-0.3, 0.3, count)) * 2 * np.pi / count
        return np.column_stack([np.cos(angles), np.sin(angles)]) * rng.uniform(low, high, (count, 1))

    centre = rng.uniform(-10, 10, 2)
    vertices = np.vstack([star(n, 3, 5), star(m, 0.5, 1)]) + centre
    ring = lambda first, count: [[first + i, first + (i + 1) % count] for i in range(count)]
    segments = np.array(ring(0, n) + ring(n, m), dtype=np.int32)
    seed_point = centre + np.array([1.5, 0.0])
    return {"vertices": vertices, "segments": segments, "holes": centre.reshape(1, 2),
            "regions": np.array([[seed_point[0], seed_point[1], 7.0, 0.2]]),
            "vertex_attributes": (1 + 2 * vertices[:, 0] - 3 * vertices[:, 1]).reshape(-1, 1)}


@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize("opts", ["pq30", "pq20a0.5", "pqD", "pAq", "pqaA", "pYq25", "pcq"])
def test_random_pslg(seed, opts, check):
    tri = random_pslg(seed)
    assert is_clean(tri)
    theirs = triangle.triangulate(dict(tri), opts)
    if "triangles" not in theirs:
        pytest.skip("Triangle returned no triangles")
    max_area = 0.5 if "a0.5" in opts else None
    ours, _ = compare(tri, opts, check, min_angle=0.0 if "Y" in opts else 20.0, max_area=max_area)
    # The attributes of a linear field interpolate to the field itself.
    x, y = ours["vertices"].T
    assert np.allclose(ours["vertex_attributes"][:, 0], 1 + 2 * x - 3 * y, rtol=0, atol=1e-9)
    if "A" in opts:
        assert set(np.unique(ours["triangle_attributes"])) <= {0.0, 7.0}
        assert (ours["triangle_attributes"] == 7.0).any()
    if opts == "pqaA":
        # Bare 'a': the region's own area bound (0.2) holds in its face.
        areas = ruppertmesh.triangle_quality(ours["vertices"], ours["triangles"])["area"]
        assert areas[ours["triangle_attributes"][:, 0] == 7.0].max() <= 0.2


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("opts", ["pq30", "pq30a0.5", "pcq", "q30"])
def test_vertex_attributes_on_the_kept_triangulation(seed, opts):
    """The coarse triangulation the attributes are interpolated on is the
    mesh's own engine call's (input_triangulation) and, without it, a second
    call's over the hull: wherever the mesh is they hold the same triangles,
    so a field that is not linear (where the two would differ if the
    triangles did) comes out the same but for the last bits of points on
    coarse edges (either side's triangle)."""
    from ruppertmesh import _attributes, _engine, _triangle

    tri = random_pslg(seed)
    values = np.sin(3 * tri["vertices"]) * 10  # two attributes, not linear
    sw = _triangle.parse_switches(opts)
    vertices = _engine.points_array(tri["vertices"], "vertices")
    raw, segments, _, _ = _triangle._mesh_pslg(dict(tri), sw, vertices)
    assert raw["input_triangulation"] is not None
    kept = _attributes.interpolate_vertex_attributes(vertices, segments, values, raw, arrays_checked=True)
    second = _attributes.interpolate_vertex_attributes(
        vertices, segments, values, {k: v for k, v in raw.items() if k != "input_triangulation"}, arrays_checked=True)
    assert kept.shape == second.shape == (len(raw["points"]), 2)
    assert np.allclose(kept, second, rtol=0, atol=1e-12)
    steiner = _core_first(raw) < 0
    assert steiner.any() and np.array_equal(kept[~steiner], second[~steiner])
    assert (kept[steiner] == second[steiner]).mean() > 0.5  # most are inside a coarse triangle


def _core_first(raw):
    from ruppertmesh import _core
    return _core.first_input_points(raw["input_point_to_vertex"], len(raw["points"]))


def test_quadratic_neighbors_edges(check):
    tri = random_pslg(3)
    ours = ruppertmesh.triangulate(dict(tri), "pq30o2en")
    theirs = triangle.triangulate(dict(tri), "pq30o2en")
    same_keys(ours, theirs)
    corners, mids = ours["triangles"][:, :3], ours["triangles"][:, 3:]
    v = ours["vertices"]
    for k in range(3):
        a, b = corners[:, (k + 1) % 3], corners[:, (k + 2) % 3]
        assert np.allclose(v[mids[:, k]], 0.5 * (v[a] + v[b]), rtol=0, atol=1e-12)
    # A midpoint node is shared by the two triangles on its edge: one node per edge.
    assert len(np.unique(mids)) == len(ours["edges"])
    # Neighbor k of t is across the side opposite corner k.
    n = ours["neighbors"]
    for t in range(len(corners)):
        for k in range(3):
            if n[t, k] >= 0:
                side = {corners[t, (k + 1) % 3], corners[t, (k + 2) % 3]}
                assert side <= set(corners[n[t, k]])
    # Both loops are boundary: the sides without a neighbour are the edges marked 1.
    assert (n < 0).sum() == (ours["edge_markers"][:, 0] != 0).sum() > 0
    check(v, corners, tri["vertices"], tri["segments"], tri["holes"], min_angle=30.0, expected_area=area(theirs))


def test_without_p_meshes_the_hull(check):
    tri = random_pslg(1)
    for opts in ["", "q", "qa1", "c", "ce"]:
        ours, theirs = compare(tri, opts, check)
        if opts == "":
            assert len(ours["triangles"]) == len(theirs["triangles"])


def test_as_triangle_drop_in():
    import ruppertmesh as tr  # the way `import ruppertmesh as triangle` is used
    A = dict(vertices=np.array(((0, 0), (1, 0), (1, 1), (0, 1))))
    B = tr.triangulate(A, "qa0.05")
    assert B["triangles"].shape[1] == 3 and B["vertex_markers"].shape == (len(B["vertices"]), 1)
    assert abs(area(B) - 1.0) < 1e-12
    assert ruppertmesh.triangle_quality(B["vertices"], B["triangles"])["area"].max() <= 0.05


def test_delaunay_convex_hull_plot(tmp_path):
    rng = np.random.default_rng(5)
    points = rng.uniform(0, 1, (40, 2))
    ours, theirs = ruppertmesh.delaunay(points), triangle.delaunay(points)
    assert ours.shape == theirs.shape and ours.dtype.kind == theirs.dtype.kind
    # Random points: the Delaunay triangulation is unique.
    assert sorted(map(sorted, ours.tolist())) == sorted(map(sorted, theirs.tolist()))
    hull_ours, hull_theirs = ruppertmesh.convex_hull(points), triangle.convex_hull(points)
    assert sorted(map(sorted, hull_ours.tolist())) == sorted(map(sorted, hull_theirs.tolist()))
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    tri = random_pslg(2)
    figure = ruppertmesh.compare(plt, tri, ruppertmesh.triangulate(tri, "pq30"))
    figure.savefig(str(tmp_path / "compare.png"))
    assert (tmp_path / "compare.png").stat().st_size > 1000
