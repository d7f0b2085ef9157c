#!/usr/bin/env python3
"""test_domain_vs_triangle.py - the domain ruppert-mesh meshes, against
Shewchuk's Triangle and against maps whose faces are known (issue 12).

    test_domain_vs_triangle.py --tool ruppert-mesh --verifier verify-mesh
        --venv DIR --work DIR (--data DATA_DIR | --maps) [--only TEXT]

Each input is meshed by the tool twice per rule (`--holes seeds` and
`--holes nesting`): `--no-refine` (the constrained Delaunay triangulation) and
`-q 30`. Every mesh goes through Testing/Verifier's verify-mesh (input
segments as chains of edges, the expected area within 1e-12 relative, the
30 degree bound where -q is used).

--data: every DATA_DIR/*.poly (globbed at run time).
  seeds:   the area equals Triangle's (`triangulate(..., 'p')`, `'pc'` for an
           input without closed loops, the file's hole points and region
           seeds) within 1e-12 relative, and the file's `# area:` header; at
           --no-refine the centroid of every triangle of each mesh is covered
           by the other mesh.
  nesting: the area equals the file's `# area-nesting:` header, else its
           `# area:` (Data/README.md).
  A file that is not a clean PSLG (crossings, duplicate points, points inside
  segments, repeated or zero-length segments: checked exactly here) is not
  given to Triangle, which would mesh another graph than the one our tool
  repairs it into (and whose Python wrapper has crashed on
  crossing-segments.poly); the reason is printed, the header still checked. A clean file for which the
  stats report input repair gets a printed note.
--maps: the maps of domain_maps.py (square and hexagon grids, Voronoi maps,
  enclaves, nested squares, lakes and islands), written as .poly files, each
  plain, with hole points and with region seeds.
  seeds:   the area equals Triangle's `p` area and the generator's exact area;
           each face's sample point is covered by our mesh iff by Triangle's
           iff the face holds no hole point.
  nesting: the area equals the generator's exact area of the faces kept by
           the rule of Filters/Engine/Domain.h (depth computed here from how
           the map was built) and Triangle's `p` area with an extra hole point
           in every face the rule removes; each sample point is covered iff
           its face is kept; the stats closed_loop_faces, holes_from_nesting
           and holes_from_seeds are the counts of kept faces, faces removed
           by nesting and by hole points.
  Both: `hole_rule` in the stats names the rule; grid-3x3 at --no-refine is
  18 triangles. `--holes auto` (--no-refine) on the .poly is seeds, on the
  map written as legacy .vtk lines (maps without seeds) nesting, each with
  the area that rule gives.

One line per mesh, then totals. Exit 0 when every check passes, 1 otherwise,
77 (ctest: skipped) when the venv with triangle and numpy is not there
(Domain.Venv, domain_venv.py, makes it).
"""

import argparse
import glob
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import domain_venv  # noqa: E402
from domain_maps import pslg_defects  # noqa: E402

AREA_TOLERANCE = 1e-12
MIN_ANGLE = 30.0
REPAIR_KEYS = ("merged_duplicate_points", "dropped_zero_length_segments", "dropped_repeated_segments",
               "segment_intersections", "points_splitting_segments")


def rel_diff(a, b):
    return abs(a - b) / abs(b) if b else abs(a)


class _NotGiven(Exception):
    pass


class Problem:
    """One input: its .poly file and what it holds."""

    def __init__(self, name, path, poly, scene=None):
        self.name, self.path, self.poly, self.scene = name, path, poly, scene


class Runner:
    def __init__(self, args, np, triangle, dio):
        self.args, self.np, self.triangle, self.dio = args, np, triangle, dio
        self.failures = []
        self.skips = []
        self.notes = []
        self.meshes = 0
        self.inputs = 0
        self.max_vs_triangle = (0.0, "")
        self.max_vs_expected = (0.0, "")
        self.max_verify = (0.0, "")
        self.face_checks = 0

    # ---- tools ---------------------------------------------------------------------------
    def fail(self, where, what):
        self.failures.append("%s: %s" % (where, what))
        return "FAIL(%s)" % what

    def note_diff(self, attr, value, where):
        if value > getattr(self, attr)[0] or not getattr(self, attr)[1]:
            setattr(self, attr, (value, where))

    def run_ours(self, problem, rule, refine, tag):
        out = os.path.join(self.args.work, tag + ".vtk")
        stats_path = os.path.join(self.args.work, tag + ".json")
        for p in (out, stats_path):
            if os.path.exists(p):
                os.remove(p)
        cmd = [self.args.tool, problem.path, out, "--holes", rule, "--stats", stats_path, "--quiet"]
        cmd += ["-q", "%g" % MIN_ANGLE] if refine else ["--no-refine"]
        try:
            done = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        except subprocess.TimeoutExpired:
            return None, "`%s` took more than 120 s" % " ".join(cmd)
        if done.returncode != 0:
            return None, "`%s` exited %d: %s" % (" ".join(cmd), done.returncode, done.stderr.strip()[:300])
        points, tris = self.dio.read_legacy_vtk(out)
        with open(stats_path) as f:
            stats = json.load(f)
        return (points[:, :2].copy(), tris, stats), None

    def run_triangle(self, poly, switches, extra_holes=()):
        np = self.np
        data = {"vertices": np.array(poly.vertices, dtype=float).reshape(-1, 2)}
        if poly.segments:
            # Triangle's binding reads past an empty segment array (near-duplicate-points has none).
            data["segments"] = np.array(poly.segments, dtype=np.int32).reshape(-1, 2)
        holes = list(poly.holes) + list(extra_holes)
        if holes:
            data["holes"] = np.array(holes, dtype=float)
        if poly.regions:
            data["regions"] = np.array(poly.regions, dtype=float)
            switches += "A"
        out = self.triangle.triangulate(data, switches + "Q")
        tris = out.get("triangles", np.zeros((0, 3), dtype=np.int32))
        return out["vertices"], np.asarray(tris, dtype=np.int64).reshape(-1, 3)

    def area(self, points, tris):
        if len(tris) == 0:
            return 0.0
        a, b, c = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
        cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
        return 0.5 * math.fsum(abs(x) for x in cross.tolist())

    def covered(self, points, tris, queries):
        """For each query point: inside or on (within 1e-12 of the span) a triangle?"""
        np = self.np
        queries = np.asarray(queries, dtype=float).reshape(-1, 2)
        result = np.zeros(len(queries), dtype=bool)
        if len(tris) == 0 or len(queries) == 0:
            return result
        a, b, c = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
        flip = ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])) < 0
        b2, c2 = np.where(flip[:, None], c, b), np.where(flip[:, None], b, c)
        b, c = b2, c2
        lo = np.minimum(np.minimum(a, b), c)
        hi = np.maximum(np.maximum(a, b), c)
        origin = lo.min(axis=0)
        span = float(max((hi.max(axis=0) - origin).max(), 1e-300))
        tol = 1e-12 * span
        n = max(1, int(math.sqrt(len(tris))))
        cell = span / n * (1 + 1e-9)
        i0 = np.clip(((lo - tol - origin) / cell).astype(np.int64), 0, n - 1)
        i1 = np.clip(((hi + tol - origin) / cell).astype(np.int64), 0, n - 1)
        w = i1[:, 0] - i0[:, 0] + 1
        h = i1[:, 1] - i0[:, 1] + 1
        counts = w * h
        tri_of = np.repeat(np.arange(len(tris)), counts)
        starts = np.repeat(np.cumsum(counts) - counts, counts)
        k = np.arange(len(tri_of)) - starts
        cx = i0[tri_of, 0] + k % w[tri_of]
        cy = i0[tri_of, 1] + k // w[tri_of]
        cells = cy * n + cx
        order = np.argsort(cells, kind="stable")
        cells, tri_of = cells[order], tri_of[order]
        first = np.searchsorted(cells, np.arange(n * n), side="left")
        last = np.searchsorted(cells, np.arange(n * n), side="right")
        qi = ((queries - origin) / cell).astype(np.int64)
        inside_box = np.all((queries >= origin - tol) & (queries <= origin + span + tol), axis=1)
        qi = np.clip(qi, 0, n - 1)
        qcell = qi[:, 1] * n + qi[:, 0]
        s, e = first[qcell], last[qcell]
        cnt = np.where(inside_box, e - s, 0)
        q_of = np.repeat(np.arange(len(queries)), cnt)
        offs = np.arange(len(q_of)) - np.repeat(np.cumsum(cnt) - cnt, cnt)
        t_of = tri_of[np.repeat(s, cnt) + offs]
        q = queries[q_of]
        ok = np.ones(len(q_of), dtype=bool)
        for u, v in ((a, b), (b, c), (c, a)):
            pu, pv = u[t_of], v[t_of]
            d = pv - pu
            cross = d[:, 0] * (q[:, 1] - pu[:, 1]) - d[:, 1] * (q[:, 0] - pu[:, 0])
            ok &= cross >= -tol * np.hypot(d[:, 0], d[:, 1])
        result[q_of[ok]] = True
        return result

    def centroids(self, points, tris):
        return (points[tris[:, 0]] + points[tris[:, 1]] + points[tris[:, 2]]) / 3.0

    def verify(self, problem, mesh, tag, refine, expected):
        points, tris, _ = mesh
        path = os.path.join(self.args.work, tag + ".verify.txt")
        self.dio.write_verify_file(path, points, tris, problem.poly.vertices, problem.poly.segments,
                                   problem.poly.holes, min_angle=MIN_ANGLE if refine else 0.0,
                                   expected_area=expected, area_tolerance=AREA_TOLERANCE)
        done = subprocess.run([self.args.verifier, path], capture_output=True, text=True, timeout=120)
        summary, area, rel, failures = self.dio.parse_verify_output(done.stdout)
        if done.returncode not in (0, 1):
            return False, "verify-mesh exited %d: %s" % (done.returncode, done.stderr.strip()), None
        if done.returncode == 0:
            os.remove(path)
        # (the summary already names the first failure)
        return done.returncode == 0, summary if done.returncode == 0 else "; ".join([summary] + failures[1:3]), rel

    def check_stats_common(self, where, stats, rule):
        notes = []
        if stats.get("hole_rule") != rule:
            notes.append(self.fail(where, "stats hole_rule %r, expected %r" % (stats.get("hole_rule"), rule)))
        if rule == "seeds" and stats.get("holes_from_nesting", 0) != 0:
            notes.append(self.fail(where, "stats holes_from_nesting %r under seeds" % stats.get("holes_from_nesting")))
        return notes

    # ---- one input -----------------------------------------------------------------------
    def run_problem(self, problem):
        self.inputs += 1
        poly = problem.poly
        scene = problem.scene

        # Triangle's -p domain (and the -pc hull for an input without loops).
        closed = has_cycle(len(poly.vertices), poly.segments)
        switches = "p" if closed else "pc"
        triangle_skip = None
        tri_seeds = tri_nesting = None
        defects = {} if scene is not None else pslg_defects(poly.vertices, poly.segments)
        if problem.scene is None and not closed and poly.header.get("closed") not in (None, "no"):
            self.fail(problem.name, "header says closed: %s, the segments have no cycle" % poly.header.get("closed"))
        try:
            if defects:
                raise _NotGiven()  # Triangle's wrapper has crashed on such input
            tri_seeds = self.run_triangle(poly, switches)
            if scene is not None:
                removed = [scene.samples[k] for k in range(len(scene.faces))
                           if scene.depth(k) % 2 == 0 and scene.faces[k].regions == 0]
                tri_nesting = self.run_triangle(poly, switches, removed)
        except _NotGiven:
            pass
        except Exception as error:  # Triangle's failure on this input
            triangle_skip = "Triangle failed: %s" % error

        for rule in ("seeds", "nesting"):
            for refine in (False, True):
                mode = "q%g" % MIN_ANGLE if refine else "no-refine"
                where = "%s %s %s" % (problem.name, rule, mode)
                tag = "%s.%s.%s" % (problem.name, rule, mode)
                self.meshes += 1
                mesh, error = self.run_ours(problem, rule, refine, tag)
                if mesh is None:
                    print("%-40s %s" % (where, self.fail(where, error)), flush=True)
                    continue
                points, tris, stats = mesh
                notes = self.check_stats_common(where, stats, rule)
                ours = self.area(points, tris)
                shown = ["%d triangles, area %.17g" % (len(tris), ours)]
                skip_here = triangle_skip
                if defects:
                    skip_here = "the input is not a clean PSLG (%s; exact check here): ruppert-mesh repairs it, " \
                        "Triangle would mesh another graph" % ", ".join("%d %s" % (v, k) for k, v in defects.items())
                    if rule == "seeds" and not refine:
                        self.skips.append("%s: Triangle comparison skipped: %s" % (problem.name, skip_here))
                elif triangle_skip and rule == "seeds" and not refine:
                    # Triangle failed on a clean input: that is not expected.
                    notes.append(self.fail(where, triangle_skip))
                repaired = {k: stats.get(k, 0) for k in REPAIR_KEYS if stats.get(k, 0)}
                if repaired and not defects and rule == "seeds" and not refine:
                    self.notes.append("%s: the stats report input repair (%s) for an input without defects" % (
                        problem.name, ", ".join("%s %d" % kv for kv in repaired.items())))

                # What the area must be.
                expected = None
                reference = None  # Triangle's mesh for this rule
                if scene is not None:
                    expected = float(sum(scene.face_area[k] for k in range(len(scene.faces))
                                         if (scene.kept_by_seeds(k) if rule == "seeds" else scene.kept_by_nesting(k))))
                    reference = tri_seeds if rule == "seeds" else tri_nesting
                elif rule == "seeds":
                    # Triangle's area is the truth; the header's `# area:` (Triangle's
                    # meaning of the file, Data/README.md) must agree with both.
                    if "area" in poly.header:
                        header_area = float(poly.header["area"])
                        d = rel_diff(ours, header_area)
                        self.note_diff("max_vs_expected", d, where)
                        shown.append("header area %.17g (rel %.2g)" % (header_area, d))
                        if d > AREA_TOLERANCE:
                            notes.append(self.fail(where, "area %.17g, the header's %.17g (rel %.3g)" % (
                                ours, header_area, d)))
                        expected = header_area
                    if not skip_here:
                        reference = tri_seeds
                        expected = self.area(*reference)  # compared below as Triangle's area
                else:
                    key = "area-nesting" if "area-nesting" in poly.header else "area"
                    if key in poly.header:
                        expected = float(poly.header[key])
                        shown.append("header %s" % key)
                    else:
                        self.skips.append("%s: no # area: header, nesting area not checked" % problem.name)

                if reference is not None and not skip_here:
                    t_area = self.area(*reference)
                    d = rel_diff(ours, t_area)
                    self.note_diff("max_vs_triangle", d, where)
                    shown.append("Triangle %s %.17g (rel %.2g)" % (
                        switches + ("+nesting holes" if rule == "nesting" else ""), t_area, d))
                    if d > AREA_TOLERANCE:
                        notes.append(self.fail(where, "area %.17g, Triangle's %.17g (rel %.3g)" % (ours, t_area, d)))
                    if not refine:
                        # Each mesh's triangle centroids covered by the other mesh.
                        ours_in_t = self.covered(reference[0], reference[1], self.centroids(points, tris))
                        t_in_ours = self.covered(points, tris, self.centroids(*reference))
                        shown.append("centroids %d/%d in Triangle's, %d/%d in ours" % (
                            ours_in_t.sum(), len(ours_in_t), t_in_ours.sum(), len(t_in_ours)))
                        if not ours_in_t.all() or not t_in_ours.all():
                            bad = self.centroids(points, tris)[~ours_in_t][:3].tolist() + \
                                self.centroids(*reference)[~t_in_ours][:3].tolist()
                            notes.append(self.fail(where, "domains differ from Triangle's: %d of our centroids outside"
                                                   " Triangle's mesh, %d of Triangle's outside ours (e.g. %s)" % (
                                                       (~ours_in_t).sum(), (~t_in_ours).sum(), bad)))
                if expected is not None and not (scene is None and rule == "seeds"):
                    d = rel_diff(ours, expected)
                    self.note_diff("max_vs_expected", d, where)
                    shown.append("expected %.17g (rel %.2g)" % (expected, d))
                    if d > AREA_TOLERANCE:
                        notes.append(self.fail(where, "area %.17g, expected %.17g (rel %.3g)" % (ours, expected, d)))

                if scene is not None:
                    scene_notes, scene_shown = self.check_scene(where, scene, rule, mesh, reference)
                    notes += scene_notes
                    shown.append(scene_shown)
                    if problem.name == "grid-3x3" and not refine and len(tris) != 18:
                        notes.append(self.fail(where, "%d triangles, issue 12 expects 18" % len(tris)))

                ok, summary, vrel = self.verify(problem, mesh, tag, refine, expected)
                if vrel is not None:
                    self.note_diff("max_verify", vrel, where)
                if not ok:
                    notes.append(self.fail(where, "verify-mesh: %s" % summary))
                else:
                    shown.append("verify ok (min angle %s)" % summary.split("angles ")[1].split("..")[0]
                                 if "angles " in summary else "verify ok")
                status = "ok" if not notes else "FAILED"
                print("%-46s %s: %s%s" % (where, status, "; ".join(shown), ("; " + " ".join(notes)) if notes else ""),
                      flush=True)

        if scene is not None:
            # --holes auto on a .poly means seeds; on a .vtk (lines, no seeds) nesting.
            inputs = [(problem.path, "seeds")]
            if not scene.holes and not scene.regions:
                vtk_input = os.path.join(self.args.work, problem.name + ".input.vtk")
                self.dio.write_legacy_vtk_lines(vtk_input, scene.points, scene.segment_list, problem.name)
                inputs.append((vtk_input, "nesting"))
            shown = []
            for path, rule in inputs:
                where = "%s auto %s" % (problem.name, os.path.splitext(path)[1])
                mesh, error = self.run_ours_auto(problem.name, path)
                if mesh is None:
                    shown.append(self.fail(where, error))
                    continue
                if mesh[2].get("hole_rule") != rule:
                    shown.append(self.fail(where, "--holes auto gave hole_rule %r, expected %r" % (
                        mesh[2].get("hole_rule"), rule)))
                    continue
                expected = float(sum(scene.face_area[k] for k in range(len(scene.faces))
                                     if (scene.kept_by_seeds(k) if rule == "seeds" else scene.kept_by_nesting(k))))
                ours = self.area(mesh[0], mesh[1])
                d = rel_diff(ours, expected)
                self.note_diff("max_vs_expected", d, where)
                self.meshes += 1
                ok, summary, _ = self.verify(problem, mesh, "%s.auto%s" % (problem.name, os.path.splitext(path)[1]),
                                             False, expected)
                if d > AREA_TOLERANCE:
                    shown.append(self.fail(where, "area %.17g, expected %.17g" % (ours, expected)))
                elif problem.name == "grid-3x3" and len(mesh[1]) != 18:
                    shown.append(self.fail(where, "%d triangles, issue 12 expects 18" % len(mesh[1])))
                elif not ok:
                    shown.append(self.fail(where, "verify-mesh: %s" % summary))
                else:
                    shown.append("%s: %s, area %.17g (rel %.2g), verify ok" % (
                        os.path.splitext(path)[1], rule, ours, d))
            print("%-46s %s" % ("%s auto no-refine" % problem.name, "; ".join(shown)), flush=True)

    def run_ours_auto(self, name, path):
        tag = "%s.auto%s" % (name, os.path.splitext(path)[1])
        out = os.path.join(self.args.work, tag + ".vtk")
        stats_path = os.path.join(self.args.work, tag + ".json")
        cmd = [self.args.tool, path, out, "--holes", "auto", "--stats", stats_path, "--quiet", "--no-refine"]
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        if done.returncode != 0:
            return None, "`%s` exited %d: %s" % (" ".join(cmd), done.returncode, done.stderr.strip()[:300])
        points, tris = self.dio.read_legacy_vtk(out)
        with open(stats_path) as f:
            return (points[:, :2].copy(), tris, json.load(f)), None

    def check_scene(self, where, scene, rule, mesh, reference):
        points, tris, stats = mesh
        notes = []
        kept = [scene.kept_by_seeds(k) if rule == "seeds" else scene.kept_by_nesting(k) for k in range(len(scene.faces))]
        ours = self.covered(points, tris, scene.samples)
        self.face_checks += len(kept)
        wrong = [k for k in range(len(kept)) if bool(ours[k]) != kept[k]]
        if wrong:
            notes.append(self.fail(where, "faces %s (depth %s) %s in our mesh" % (
                wrong[:8], [scene.depth(k) for k in wrong[:8]],
                ["covered" if ours[k] else "not covered" for k in wrong[:8]])))
        if reference is not None:
            theirs = self.covered(reference[0], reference[1], scene.samples)
            wrong_t = [k for k in range(len(kept)) if bool(theirs[k]) != kept[k]]
            if wrong_t:
                notes.append(self.fail(where, "Triangle's mesh covers faces %s differently from the map's rule"
                                       % wrong_t[:8]))
        expect = scene.expected_counts(rule)
        got = {k: stats.get(k) for k in expect}
        if got != expect:
            notes.append(self.fail(where, "stats %s, expected %s" % (got, expect)))
        shown = "faces kept %d of %d (ours %d), stats %s" % (
            sum(kept), len(kept), int(ours.sum()), "/".join(str(v) for v in got.values()))
        return notes, shown


def has_cycle(n, segments):
    """Whether the segments (deduplicated, zero-length ones dropped) hold a cycle."""
    parent = list(range(n))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    seen = set()
    for a, b in segments:
        key = (min(a, b), max(a, b))
        if a == b or key in seen:
            continue
        seen.add(key)
        ra, rb = find(a), find(b)
        if ra == rb:
            return True
        parent[ra] = rb
    return False


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tool", required=True)
    ap.add_argument("--verifier", required=True)
    ap.add_argument("--venv", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--data")
    ap.add_argument("--maps", action="store_true")
    ap.add_argument("--only", help="only inputs whose name contains this")
    ap.add_argument("--in-venv", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if bool(args.data) == bool(args.maps):
        ap.error("give --data DIR or --maps")

    if not args.in_venv:
        return domain_venv.run_in_venv(args.venv, __file__, "the ctest Domain.Venv makes the venv")

    import numpy
    import triangle
    import domain_io
    for tool in (args.tool, args.verifier):
        if not os.access(tool, os.X_OK):
            print("%s is not an executable" % tool)
            return 1
    os.makedirs(args.work, exist_ok=True)
    runner = Runner(args, numpy, triangle, domain_io)
    print("triangle %s, numpy %s; tool %s" % (getattr(triangle, "__version__", "?"), numpy.__version__, args.tool))

    problems = []
    if args.data:
        files = sorted(glob.glob(os.path.join(args.data, "*.poly")))
        if not files:
            print("no .poly files in %s" % args.data)
            return 1
        for path in files:
            name = os.path.splitext(os.path.basename(path))[0]
            problems.append(Problem(name, path, domain_io.read_poly(path)))
    else:
        import domain_maps
        for scene in domain_maps.scenes():
            path = os.path.join(args.work, scene.name + ".poly")
            domain_io.write_poly(path, scene.points, scene.segment_list, scene.hole_points, scene.region_points,
                                 scene.comments())
            problems.append(Problem(scene.name, path, domain_io.read_poly(path), scene))
    if args.only:
        problems = [p for p in problems if args.only in p.name]

    for problem in problems:
        try:
            runner.run_problem(problem)
        except Exception as error:
            runner.fail(problem.name, "%s: %s" % (type(error).__name__, error))
            print("%-46s FAILED: %s: %s" % (problem.name, type(error).__name__, error), flush=True)

    print()
    for line in runner.skips:
        print("skipped: " + line)
    for line in runner.notes:
        print("note: " + line)
    print("TOTAL: %d inputs, %d meshes, %d face checks, %d failures; max relative area difference: vs Triangle %.3g (%s),"
          " vs expected %.3g (%s), verify-mesh %.3g (%s)" % (
              runner.inputs, runner.meshes, runner.face_checks, len(runner.failures),
              runner.max_vs_triangle[0], runner.max_vs_triangle[1] or "-", runner.max_vs_expected[0],
              runner.max_vs_expected[1] or "-", runner.max_verify[0], runner.max_verify[1] or "-"))
    for line in runner.failures:
        print("FAILURE: " + line)
    return 1 if runner.failures else 0


if __name__ == "__main__":
    sys.exit(main())
