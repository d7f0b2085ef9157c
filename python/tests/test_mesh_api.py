"""ruppertmesh.mesh, the inputs that crash `triangle`, and bad input."""

import os
import threading

import numpy as np
import pytest

import ruppertmesh
from conftest import DATA, read_poly

SQUARE = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.25, 0.25], [0.75, 0.25], [0.75, 0.75], [0.25, 0.75]])
LOOPS = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4]])


def test_mesh_result(check):
    r = ruppertmesh.mesh(SQUARE, LOOPS, min_angle=30, max_area=0.002)
    # Nesting: the inner loop is a hole without any hole point.
    check(r.points, r.triangles, SQUARE, LOOPS, min_angle=30, expected_area=0.75, max_area=0.002)
    m = len(r.triangles)
    assert r.triangles.shape == (m, 3) and r.min_angle.shape == (m,) and r.region.shape == (m,)
    assert r.vertex_kinds.shape == (len(r.points),) and r.vertex_kinds.max() < len(ruppertmesh.VERTEX_KINDS)
    assert r.min_angle.min() >= 30 - 1e-9
    assert r.stats["triangles"] == m and r.stats["holes_from_nesting"] == 1 and r.stats["converged"]
    assert abs(r.stats["min_angle"] - r.min_angle.min()) < 1e-9
    assert np.array_equal(r.points[r.input_point_to_vertex], SQUARE)
    # Every segment piece lies on its input segment.
    a, b = SQUARE[LOOPS[r.segment_input, 0]], SQUARE[LOOPS[r.segment_input, 1]]
    for end in (0, 1):
        p = r.points[r.segments[:, end]]
        assert np.abs((b - a)[:, 0] * (p - a)[:, 1] - (b - a)[:, 1] * (p - a)[:, 0]).max() < 1e-15


def test_mesh_options(check):
    seeds = ruppertmesh.mesh(SQUARE, LOOPS, hole_rule="seeds", min_angle=25)
    check(seeds.points, seeds.triangles, SQUARE, LOOPS, min_angle=25, expected_area=1.0)
    regions = [[0.1, 0.1, 3.0, 0.001], [0.5, 0.5, 5.0, np.nan]]
    r = ruppertmesh.mesh(SQUARE, LOOPS, regions=regions, min_angle=20)
    check(r.points, r.triangles, SQUARE, LOOPS, min_angle=20, expected_area=1.0)
    assert set(np.unique(r.region)) == {3.0, 5.0}
    assert r.area[r.region == 3.0].max() <= 0.001
    edge = ruppertmesh.mesh(SQUARE, LOOPS, max_edge=0.05, min_angle=0)
    lengths = np.linalg.norm(edge.points[edge.triangles] - edge.points[np.roll(edge.triangles, 1, axis=1)], axis=2)
    assert lengths.max() <= 0.05 * (1 + 1e-12)
    hull = ruppertmesh.mesh(SQUARE[:3], None, domain="hull", min_angle=30)
    check(hull.points, hull.triangles, SQUARE[:3], [], min_angle=30, expected_area=0.5)
    budget = ruppertmesh.mesh(SQUARE, LOOPS, max_area=1e-5, max_steiner=10)
    assert not budget.stats["converged"] and budget.stats["steiner_points"] <= 10
    conforming = ruppertmesh.mesh(SQUARE, LOOPS, conforming=True, refine=False)
    check(conforming.points, conforming.triangles, SQUARE, LOOPS, expected_area=0.75)


def test_coarsen_reaches_the_engine(check):
    """coarsen=True (off by default) merges free Steiner points after
    refinement (stats removed_steiner_points), with or without relocation:
    fewer triangles, the same bounds. (Measured at 30 degrees: 836 -> 822
    triangles with relocation, 968 -> 912 without; SQUARE's regular mesh
    has no pair to merge.)"""
    tri, header = read_poly("curved-blob-s1-h8-256.poly")
    points, segments = tri["vertices"], tri["segments"]
    for relocate in (True, False):
        plain = ruppertmesh.mesh(points, segments, min_angle=30, relocate=relocate)
        coarse = ruppertmesh.mesh(points, segments, min_angle=30, relocate=relocate, coarsen=True)
        assert plain.stats["removed_steiner_points"] == 0
        assert coarse.stats["removed_steiner_points"] > 0 and coarse.stats["converged"]
        assert len(coarse.triangles) < len(plain.triangles)
        check(coarse.points, coarse.triangles, points, segments, min_angle=30, expected_area=float(header["area"]))


@pytest.mark.parametrize("exponent", [150, -150])
def test_extreme_coordinates(exponent, check):
    """Triangle's wrapper crashes on coordinates near 1e+-150 (squared
    lengths overflow or underflow); the engine scales them."""
    s = 10.0 ** exponent
    points, segments = SQUARE * s, LOOPS
    r = ruppertmesh.mesh(points, segments, min_angle=30, max_area=0.01 * s * s)
    area = check(r.points, r.triangles, points, segments, min_angle=30, expected_area=0.75 * s * s)
    assert area > 0 and r.min_angle.min() >= 30 - 1e-9
    out = ruppertmesh.triangulate({"vertices": points, "segments": segments, "holes": [[0.5 * s, 0.5 * s]]}, "pq30")
    check(out["vertices"], out["triangles"], points, segments, [[0.5 * s, 0.5 * s]], min_angle=30,
          expected_area=0.75 * s * s)


def test_crossing_segments(check):
    """Data/crossing-segments.poly (crossings, a duplicate point, repeated
    and zero-length segments) crashes Triangle's wrapper; here it is
    repaired and meshed."""
    tri, header = read_poly("crossing-segments.poly")
    out = ruppertmesh.triangulate(dict(tri), "pq30")
    check(out["vertices"], out["triangles"], tri["vertices"], tri["segments"], tri.get("holes", []),
          min_angle=30, expected_area=float(header["area"]))
    r = ruppertmesh.mesh(tri["vertices"], tri["segments"], min_angle=30)
    assert r.stats["segment_intersections"] > 0 and r.stats["merged_duplicate_points"] == 1
    assert any("crossing" in w for w in r.warnings)


@pytest.mark.parametrize("call, message", [
    (lambda: ruppertmesh.mesh([[0, 0], [1, np.nan], [0, 1]]), r"points\[1\] is not finite"),
    (lambda: ruppertmesh.mesh(np.zeros((3, 3))), r"points: expected shape \(n, 2\)"),
    (lambda: ruppertmesh.mesh(SQUARE, [[0, 8]]), r"segments\[0\] = \[0, 8\]: index out of range for 8 points"),
    (lambda: ruppertmesh.mesh(SQUARE, [[0, -1]]), r"index out of range"),
    (lambda: ruppertmesh.mesh(SQUARE, [[0.5, 1]]), r"indices must be integers"),
    (lambda: ruppertmesh.mesh([[0, 0], [1, 1], [2, 2]]), r"^all 3 input points are collinear; there is nothing to triangulate$"),
    (lambda: ruppertmesh.mesh(SQUARE, LOOPS, max_angle=50), r"^maximum angle must be above 60 degrees"),
    (lambda: ruppertmesh.mesh(SQUARE, LOOPS, domain="outside"), r"domain must be one of 'interior', 'hull', 'box'"),
    (lambda: ruppertmesh.mesh(SQUARE, LOOPS, min_angle=50), r"^min_angle: 50 is out of range \[0, 45\]$"),
    (lambda: ruppertmesh.mesh(SQUARE, LOOPS, smooth=500), r"^smooth: 500 is out of range \[0, 100\]$"),
    (lambda: ruppertmesh.mesh(SQUARE, LOOPS, threads=0), r"^threads: 0 is out of range \[1, 256\]$"),
    (lambda: ruppertmesh.mesh(SQUARE, LOOPS, smooth=1.5), r"^smooth: 1.5 is not an integer$"),
    (lambda: ruppertmesh.mesh(SQUARE, LOOPS, placement="centroid"),
     r"^placement must be one of 'off-center', 'circumcenter', 'locally-optimal', got 'centroid'$"),
    (lambda: ruppertmesh.triangulate({"vertices": SQUARE}, "pr"), r"switch 'r' refines a mesh: tri needs the key"),
    (lambda: ruppertmesh.triangulate({"vertices": SQUARE}, "pqV"), r"switch 'V' is not supported"),
    (lambda: ruppertmesh.triangulate({"segments": LOOPS}, "p"), r"'vertices' is required"),
    (lambda: ruppertmesh.triangulate({"vertices": SQUARE, "segments": LOOPS, "holes": [[0.5, 0.5], [0.1, 0.1]]}, "p"),
     r"^the domain is empty"),
])
def test_bad_input(call, message):
    with pytest.raises(ValueError, match=message) as error:
        call()
    assert "\n" not in str(error.value)


def test_threads_mesh_at_once():
    """The GIL is released while meshing: meshes made on threads at once are
    the serial ones, bit for bit (the engine is deterministic)."""
    tri, _ = read_poly("letter-a.poly")
    serial = ruppertmesh.mesh(tri["vertices"], tri["segments"], min_angle=30, max_area=1e-4)
    results = [None] * 4

    def work(k):
        results[k] = ruppertmesh.mesh(tri["vertices"], tri["segments"], min_angle=30, max_area=1e-4)
    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert np.array_equal(r.points, serial.points) and np.array_equal(r.triangles, serial.triangles)


def test_ctrl_c_aborts_a_long_run():
    """SIGINT during meshing (the GIL released) stops the engine at its next
    progress call and raises KeyboardInterrupt; a mesh of ~1.4 M triangles
    would otherwise run for seconds."""
    import _thread
    timer = threading.Timer(0.1, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            ruppertmesh.mesh(SQUARE[:4], LOOPS[:4], min_angle=20, max_area=1e-6)
    finally:
        timer.cancel()
    # The module is usable afterwards.
    assert len(ruppertmesh.mesh(SQUARE, LOOPS).triangles) > 0


@pytest.mark.parametrize("name", ["letter-a.poly", "crossing-segments.poly", "square-with-holes.poly",
                                  "real-africa-countries.poly"])
def test_read_poly(name, tmp_path):
    """The engine's .poly reader gives the dictionary Testing/Domain's Python reader does."""
    ours = ruppertmesh.read_poly(os.path.join(DATA, name))
    theirs, _ = read_poly(name)
    for key in theirs:
        assert np.array_equal(ours[key], theirs[key]), key
    assert ours["segments"].dtype == np.int32
    assert ruppertmesh.load(DATA, name[:-5]).keys() == ours.keys()


def test_read_poly_errors(tmp_path):
    bad = tmp_path / "bad.poly"
    bad.write_text("3 2 0 0\n0 0 0\n1 1 zero\n2 0 1\n0 0\n0\n")
    with pytest.raises(ValueError, match=r"bad.poly:3: .*expected a number"):
        ruppertmesh.read_poly(bad)
    with pytest.raises(ValueError):
        ruppertmesh.read_poly(tmp_path / "missing.poly")
