#!/usr/bin/env python3
"""quality_vs_peers.py - how many triangles ruppert-mesh spends against
Shewchuk's Triangle for the same quality, per class of input (issue 14).

    python3 Testing/Benchmarks/quality_vs_peers.py --tool build/bin/ruppert-mesh \\
        --venv build/domain-venv [--verifier build/bin/verify-mesh] [--data Data] \\
        [--placements off-center,locally-optimal] [--angles 20,30,33] \\
        [--convergence 34,36,38,40] [--only TEXT,...] [--work DIR] [--per-input]

Inputs: every DATA/*.poly, in classes by name (see `input_class`): glyphs
(letter-*, real-glyph-*, curved-glyphs-*), coastlines (real-* maps, coasts and
lakes, lake-like), curved (curved-airfoil-*, curved-gear-*, curved-blob-*,
real-fan-plate), synthetic (the rest: fig*, spokes, comb, random-pslg-*,
nested squares, ...); plus the class squares: unit squares with holes refined
to an area bound (made here, see SQUARES).

For every input and every angle of --angles, in this one run: our tool
(`-q ANGLE`, `-a AREA` for the squares, `--placement P` for each placement of
--placements) and Triangle (PyPI `triangle`, Triangle 1.6: switches
`pq<ANGLE>`, `c` for an input without closed loops, `a<AREA>` for the squares,
the file's hole points). Every mesh of ours goes through verify-mesh (every
input segment a chain of edges, the file's `# area:` within 1e-9 relative, the
angle bound (triangles at input angles below 60 degrees exempt, the
verifier's rule) when the run says converged, the area bound); Triangle's
smallest angle and largest area are measured here.

Printed (Markdown): per class and overall, the geometric mean over the class's
inputs of triangles ours / Triangle's at each angle (one column per placement);
the worst inputs with their ratios and the two meshers' Steiner points on
segments and inside; then, for ours alone, convergence at each bound of
--convergence on every input whose smallest input angle facing the domain
(measured here, see `domain_input_angle`) is above the bound: converged flag
(from --stats), smallest angle reached; a run may insert at most
STEINER_CAP_FACTOR x the Steiner points of the input's mesh at the largest of
--angles (`-S`), past that it counts as not converged. With --per-input, every
input's ratios too. For an input without closed loops (the convex hull is
meshed) verify-mesh gets the hull edges as segments too (Triangle's `pc`
triangulation), as the engine treats them.

A placement the tool does not know: `circumcenter` falls back to the tool's
`--circumcenters` and `off-center` to its default (said at the top); any other
is reported as not available. A bound the tool refuses (it took at most 34
degrees before issue 14) is reported as refused.

Inputs that are not clean PSLGs (crossing-segments.poly: crossings, duplicate
points; Triangle's Python wrapper has crashed on it) are meshed by ours only.

Deterministic (the tool and Triangle are; inputs in sorted order); a full run
takes about 1 minute of CPU per placement (the meshes of ours are read back and
verified in Python). Exit 0 when every mesh of ours verified and
every run succeeded, 1 otherwise, 77 (ctest: skipped) without the venv.
"""

import argparse
import glob
import hashlib
import math
import os
import re
import shlex
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Domain"))
import domain_venv  # noqa: E402

domain_io = None  # Testing/Domain/domain_io.py, imported in the venv (it needs numpy)

CLASSES = ["glyphs", "coastlines", "curved", "synthetic", "squares"]

# Convergence runs (--convergence) stop after this many times the Steiner points
# of the input's mesh at the largest of --angles (at least STEINER_CAP_MIN), and
# then count as not converged: an engine that cannot reach a bound would
# otherwise run to its internal limit (hundreds of thousands of triangles).
STEINER_CAP_FACTOR = 8
STEINER_CAP_MIN = 20000

# Unit squares with holes, refined to an area bound: (name, vertices, segments, holes, areas).
def _square_with_square_hole():
    v = [(0, 0), (1, 0), (1, 1), (0, 1), (0.4, 0.4), (0.6, 0.4), (0.6, 0.6), (0.4, 0.6)]
    s = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4)]
    return v, s, [(0.5, 0.5)]


def _square_with_round_holes():
    """A unit square with a 32-gon hole of radius 0.2 at (0.35, 0.5) and two
    small square holes of side 0.1 near the right side."""
    v = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    s = [(0, 1), (1, 2), (2, 3), (3, 0)]
    base = len(v)
    for k in range(32):
        a = 2 * math.pi * k / 32
        v.append((round(0.35 + 0.2 * math.cos(a), 12), round(0.5 + 0.2 * math.sin(a), 12)))
        s.append((base + k, base + (k + 1) % 32))
    holes = [(0.35, 0.5)]
    for cx, cy in ((0.75, 0.3), (0.75, 0.7)):
        b = len(v)
        v += [(cx - 0.05, cy - 0.05), (cx + 0.05, cy - 0.05), (cx + 0.05, cy + 0.05), (cx - 0.05, cy + 0.05)]
        s += [(b, b + 1), (b + 1, b + 2), (b + 2, b + 3), (b + 3, b)]
        holes.append((cx, cy))
    return v, s, holes


def _polygon_area(points):
    return abs(sum(points[i][0] * points[(i + 1) % len(points)][1] - points[(i + 1) % len(points)][0] * points[i][1]
                   for i in range(len(points)))) / 2


SQUARES = [
    ("square-hole", _square_with_square_hole, 1 - 0.04, (1e-3, 1e-4, 1e-5)),
    ("square-round-holes", _square_with_round_holes,
     1 - _polygon_area([(0.35 + 0.2 * math.cos(2 * math.pi * k / 32), 0.5 + 0.2 * math.sin(2 * math.pi * k / 32))
                        for k in range(32)]) - 0.02, (1e-3, 1e-4)),
]


def input_class(name):
    if name.startswith(("letter-", "real-glyph-", "curved-glyphs-")):
        return "glyphs"
    if name.startswith(("curved-", "real-fan-plate")):
        return "curved"
    if name.startswith("real-") or name.startswith("lake-like"):
        return "coastlines"
    return "synthetic"


def gmean(values):
    values = [v for v in values if v and v > 0]
    return math.exp(sum(math.log(v) for v in values) / len(values)) if values else None


# ---------------------------------------------------------------------------
# Geometry measured here.

def angles_deg(points, triangles):
    """(smallest angle, largest area) over the triangles (numpy arrays)."""
    import numpy as np
    if len(triangles) == 0:
        return float("nan"), float("nan")
    p = np.asarray(points, dtype=float)[:, :2]
    t = np.asarray(triangles)
    a, b, c = p[t[:, 0]], p[t[:, 1]], p[t[:, 2]]

    def corner(o, q, r):
        u, w = q - o, r - o
        return np.degrees(np.arctan2(np.abs(u[:, 0] * w[:, 1] - u[:, 1] * w[:, 0]), (u * w).sum(1)))
    smallest = min(corner(a, b, c).min(), corner(b, c, a).min(), corner(c, a, b).min())
    area = np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])) / 2
    return float(smallest), float(area.max())


def domain_input_angle(cdt_points, cdt_segments, cdt_triangles):
    """The smallest angle between two input segments consecutive around a vertex,
    counting only angles that face the domain (a reflex corner's outside, or the
    inside of a hole, limits nothing). From Triangle's constrained triangulation
    of the domain (`p`, no refinement: its vertices are the input's plus the
    crossings, its segments the input's split there): around each vertex the
    segment directions cut the plane into wedges; a wedge is domain when a
    triangle's corner at that vertex lies in it. None when no two segments meet
    at a vertex with domain between them."""
    import numpy as np
    pts = np.asarray(cdt_points, dtype=float)
    directions = {}
    for a, b in cdt_segments:
        for u, w in ((a, b), (b, a)):
            d = pts[w] - pts[u]
            directions.setdefault(int(u), []).append(math.atan2(d[1], d[0]))
    wedges = {}
    for v, angs in directions.items():
        if len(angs) >= 2:
            wedges[v] = sorted(angs)
    smallest = None
    seen = set()
    for tri in cdt_triangles:
        for k in range(3):
            v = int(tri[k])
            if v not in wedges:
                continue
            p, q = pts[tri[(k + 1) % 3]] - pts[v], pts[tri[(k + 2) % 3]] - pts[v]
            mid = math.atan2(p[1] + q[1], p[0] + q[0])
            angs = wedges[v]
            # the wedge holding direction `mid`: between the last direction below it and the next
            below = [x for x in angs if x <= mid]
            lo = below[-1] if below else angs[-1] - 2 * math.pi
            above = [x for x in angs if x > mid]
            hi = above[0] if above else angs[0] + 2 * math.pi
            key = (v, round(lo, 12))
            if key in seen:
                continue
            seen.add(key)
            width = math.degrees(hi - lo)
            if smallest is None or width < smallest:
                smallest = width
    return smallest


# ---------------------------------------------------------------------------
# The two meshers.

class Case:
    """One input: a Data file or a size-bounded square."""

    def __init__(self, name, klass, path, poly, area_bound=None):
        self.name = name
        self.klass = klass
        self.path = path          # .poly file our tool reads
        self.poly = poly          # domain_io.PolyFile
        self.area_bound = area_bound
        self.closed = poly.header.get("closed", "yes") == "yes"
        self.expected_area = float(poly.header["area"]) if "area" in poly.header else None
        self.clean = True
        # What verify-mesh gets as the input: the file's points and segments, or
        # for an input without closed loops (its convex hull meshed) Triangle's
        # `pc` triangulation's, whose segments include the hull edges, the
        # domain's boundary: the engine treats them as segments too (it splits
        # them, and exempts the small angles they make with input segments).
        self.verify_points = poly.vertices
        self.verify_segments = poly.segments
        self.input_angle = None   # smallest input angle facing the domain, degrees
        self.triangle = {}        # angle -> dict
        self.ours = {}            # (placement, angle) -> dict


class Ours:
    def __init__(self, tool, verifier, work):
        self.tool, self.verifier, self.work = tool, verifier, work
        helptext = subprocess.run([tool, "--help"], capture_output=True, text=True).stdout
        self.knows_placement = "--placement" in helptext
        self.knows_circumcenters = "--circumcenters" in helptext
        self.knows_relocation = "--no-relocation" in helptext
        self.max_angle_refused = None
        self.failures = []

    def placement_args(self, placement):
        """Tool arguments for a placement, or None when the tool cannot do it. A
        placement name ending in `+insertion` (`locally-optimal+insertion`) is that
        placement without relocation (`--no-relocation`)."""
        if placement is None:
            return []
        if placement.endswith("+insertion"):
            base = self.placement_args(placement[:-len("+insertion")])
            if base is None or not self.knows_relocation:
                return None
            return base + ["--no-relocation"]
        if self.knows_placement:
            return ["--placement", placement]
        if placement == "off-center":
            return []
        if placement == "circumcenter" and self.knows_circumcenters:
            return ["--circumcenters"]
        return None

    def run(self, case, angle, placement, verify=True, max_steiner=None):
        extra = self.placement_args(placement)
        if extra is None:
            return {"status": "n/a"}
        tag = re.sub(r"[^\w.-]", "_", f"{case.name}-q{angle}-{placement or 'default'}")
        out = os.path.join(self.work, tag + ".vtk")
        stats = os.path.join(self.work, tag + ".json")
        cmd = [self.tool, case.path, out, "-q", repr(float(angle)), "--stats", stats, "--quiet"] + extra
        if case.area_bound:
            cmd += ["-a", repr(case.area_bound)]
        if max_steiner:
            cmd += ["-S", str(max_steiner)]
        try:
            done = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
        except subprocess.TimeoutExpired:
            self.failures.append(f"{tag}: timed out after 300 s")
            return {"status": "timeout"}
        if done.returncode != 0:
            message = done.stderr.strip().splitlines()[-1] if done.stderr.strip() else f"exit {done.returncode}"
            if done.returncode == 2 and "out of range" in message:
                self.max_angle_refused = message
                return {"status": "refused", "message": message}
            self.failures.append(f"{tag}: {message}")
            return {"status": "error", "message": message}
        import json
        with open(stats) as f:
            s = json.load(f)
        result = {"status": "ok", "triangles": s["triangles"], "min_angle": s["min_angle"],
                  "converged": bool(s["converged"]), "segment_split": s["segment_split_vertices"],
                  "inside": s["triangle_split_vertices"], "seconds": s["seconds"]}
        if verify:
            result["verified"] = self.verify(case, out, angle if s["converged"] else 0.0, tag)
        os.remove(out)
        os.remove(stats)
        return result

    def verify(self, case, mesh, angle, tag):
        points, triangles = domain_io.read_legacy_vtk(mesh)
        vfile = os.path.join(self.work, tag + ".verify")
        p = case.poly
        domain_io.write_verify_file(vfile, points[:, :2], triangles, case.verify_points, case.verify_segments, p.holes,
                                    min_angle=angle, expected_area=case.expected_area, area_tolerance=1e-9)
        if case.area_bound:
            with open(vfile, "a") as f:
                f.write("max-area %r\n" % case.area_bound)
        done = subprocess.run([self.verifier, vfile], capture_output=True, text=True)
        os.remove(vfile)
        if done.returncode != 0:
            summary, _, _, failures = domain_io.parse_verify_output(done.stdout)
            self.failures.append(f"{tag}: verify-mesh: {summary} {'; '.join(failures[:3])} {done.stderr.strip()}")
            return False
        return True


def triangle_data(case):
    import numpy as np
    p = case.poly
    data = {"vertices": np.array(p.vertices, dtype=float)}
    if p.segments:  # Triangle's wrapper fails on an empty segment array (near-duplicate-points: none)
        data["segments"] = np.array(p.segments, dtype=np.int32)
    if p.holes:
        data["holes"] = np.array(p.holes, dtype=float)
    return data


def triangle_switches(case, angle=None):
    switches = "p" + ("" if case.closed else "c")
    if angle is not None:
        switches += "q%g" % angle
    if case.area_bound:
        switches += "a" + format(case.area_bound, ".12f").rstrip("0")  # Triangle reads no exponents
    return switches + "Q"


def run_triangle(case, angle):
    import triangle
    out = triangle.triangulate(triangle_data(case), triangle_switches(case, angle))
    smallest, largest = angles_deg(out["vertices"], out["triangles"])
    segments_added = len(out.get("segments", [])) - len(case.poly.segments)
    added = len(out["vertices"]) - len(case.poly.vertices)
    return {"status": "ok", "triangles": len(out["triangles"]), "min_angle": smallest, "max_area": largest,
            "segment_split": max(0, segments_added), "inside": added - max(0, segments_added)}


def measure_input_angle(case):
    """Also sets the verifier's input of a hull-domain case (see Case)."""
    import triangle
    out = triangle.triangulate(triangle_data(case), "p" + ("" if case.closed else "c") + "Q")
    if not case.closed:
        case.verify_points = [tuple(map(float, v)) for v in out["vertices"]]
        case.verify_segments = [tuple(map(int, e)) for e in out["segments"]]
    return domain_input_angle(out["vertices"], out.get("segments", []), out["triangles"])


# ---------------------------------------------------------------------------

def steiner_cap(case, placement, top_angle):
    """A convergence run may insert at most STEINER_CAP_FACTOR x the Steiner points of
    the same input's mesh at top_angle, the largest of --angles (at least
    STEINER_CAP_MIN): past that it counts as not converged (the tool then says
    converged: false)."""
    base = case.ours.get((placement, top_angle), {})
    points = (base.get("segment_split", 0) + base.get("inside", 0)) if base.get("status") == "ok" else 0
    return max(STEINER_CAP_MIN, STEINER_CAP_FACTOR * points)


def load_cases(data_dir, only, work):
    from domain_maps import pslg_defects
    cases = []
    for path in sorted(glob.glob(os.path.join(data_dir, "*.poly"))):
        name = os.path.basename(path)[:-5]
        if only and not any(part in name for part in only):
            continue
        poly = domain_io.read_poly(path)
        case = Case(name, input_class(name), path, poly)
        case.clean = not pslg_defects(poly.vertices, poly.segments)
        cases.append(case)
    for name, make, area, bounds in SQUARES:
        vertices, segments, holes = make()
        path = os.path.join(work, name + ".poly")
        domain_io.write_poly(path, vertices, segments, holes, comments=[f"area: {area!r}", "closed: yes"])
        for bound in bounds:
            label = f"{name}-a{bound:g}"
            if only and not any(part in label for part in only):
                continue
            case = Case(label, "squares", path, domain_io.read_poly(path), area_bound=bound)
            case.expected_area = area
            cases.append(case)
    return cases


def versions(tool):
    import triangle
    import numpy
    lines = []
    digest = hashlib.sha256(open(tool, "rb").read()).hexdigest()[:12]
    stamp = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime(os.path.getmtime(tool)))
    source = ""
    cache = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(tool))), "CMakeCache.txt")
    if os.path.exists(cache):
        for line in open(cache, errors="replace"):
            if line.startswith("CMAKE_HOME_DIRECTORY:"):
                home = line.split("=", 1)[1].strip()
                head = subprocess.run(["git", "-C", home, "log", "-1", "--format=%h %s"], capture_output=True,
                                      text=True).stdout.strip()
                if head:
                    source = f"; source tree {home} at {head[:100]}"
    lines.append(f"- ruppert-mesh: {tool} (sha256 {digest}, built {stamp}{source})")
    lines.append(f"- Triangle: PyPI triangle {getattr(triangle, '__version__', '?')} (Triangle 1.6), numpy "
                 f"{numpy.__version__}")
    return lines


def fmt_ratio(x):
    return "-" if x is None else "%.3f" % x


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--tool", required=True)
    ap.add_argument("--venv", required=True, help="a venv with triangle and numpy (Testing/Domain/domain_venv.py)")
    ap.add_argument("--verifier", help="verify-mesh (default: beside the tool)")
    ap.add_argument("--data", default=os.path.join(HERE, "..", "..", "Data"))
    ap.add_argument("--placements", help="comma-separated: off-center, circumcenter, locally-optimal; any of them "
                    "with +insertion: without relocation (--no-relocation)")
    ap.add_argument("--placement", help="one placement (same as --placements with one)")
    ap.add_argument("--angles", default="20,30,33")
    ap.add_argument("--convergence", default="34,36,38,40")
    ap.add_argument("--only", help="only inputs whose name contains one of these (comma-separated)")
    ap.add_argument("--work", help="scratch folder (default: a temporary one)")
    ap.add_argument("--per-input", action="store_true", help="also print every input's ratios")
    ap.add_argument("--in-venv", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if not args.in_venv:
        return domain_venv.run_in_venv(args.venv, __file__, "make the venv with Testing/Domain/domain_venv.py VENV")
    global domain_io
    import domain_io
    tool = os.path.abspath(args.tool)
    verifier = os.path.abspath(args.verifier) if args.verifier else os.path.join(os.path.dirname(tool), "verify-mesh")
    angles = [float(a) for a in args.angles.split(",") if a]
    bounds = [float(a) for a in args.convergence.split(",") if a]
    placements = [None]
    if args.placements or args.placement:
        placements = [p.strip() for p in (args.placements or args.placement).split(",") if p.strip()]
    started = time.time()
    work = args.work or tempfile.mkdtemp(prefix="quality-vs-peers-")
    os.makedirs(work, exist_ok=True)

    shown = [a for a in sys.argv[1:] if a != "--in-venv"]
    print("# Triangles for the same quality: ruppert-mesh against Triangle (issue 14)\n")
    print("`" + " ".join(shlex.quote(a) for a in ["python3", "Testing/Benchmarks/quality_vs_peers.py"] + shown) + "`\n")
    for line in versions(tool):
        print(line)
    ours = Ours(tool, verifier, work)
    label = {p: (p or "default") for p in placements}
    if placements != [None] and not ours.knows_placement:
        notes = []
        for p in placements:
            args_p = ours.placement_args(p)
            if args_p is None:
                notes.append(f"`{p}`: not available (reported as n/a)")
            else:
                notes.append(f"`{p}`: measured as `{' '.join(args_p) or 'the default'}`")
        print("- this tool does not know `--placement`: " + "; ".join(notes))
    cases = load_cases(args.data, [part for part in (args.only or "").split(",") if part], work)
    print(f"- {len(cases)} inputs: " + ", ".join(f"{k} {sum(c.klass == k for c in cases)}" for k in CLASSES))
    print()

    for case in cases:
        if case.clean:
            case.input_angle = measure_input_angle(case)
            for angle in angles:
                case.triangle[angle] = run_triangle(case, angle)
        for p in placements:
            for angle in angles:
                case.ours[(p, angle)] = ours.run(case, angle, p)
        if case.area_bound is None:
            for p in placements:
                for bound in bounds:
                    if case.input_angle is not None and case.input_angle <= bound:
                        case.ours[(p, "c", bound)] = {"status": "input angle"}
                    elif not case.clean:
                        case.ours[(p, "c", bound)] = {"status": "not clean"}
                    else:
                        case.ours[(p, "c", bound)] = ours.run(case, bound, p, max_steiner=steiner_cap(case, p, max(angles)))

    def ratio(case, p, angle):
        o, t = case.ours.get((p, angle)), case.triangle.get(angle)
        if not o or not t or o.get("status") != "ok" or t.get("status") != "ok" or not t["triangles"]:
            return None
        return o["triangles"] / t["triangles"]

    def split_ratio(case, p, angle, key):
        o, t = case.ours.get((p, angle)), case.triangle.get(angle)
        if not o or not t or o.get("status") != "ok" or t.get("status") != "ok":
            return None
        return (o[key] / t[key]) if t[key] else None

    cols = [(p, a) for a in angles for p in placements]
    head = " | ".join(f"q{a:g} {label[p]}" if len(placements) > 1 else f"q{a:g}" for p, a in cols)
    print("## Triangles ours / Triangle's: geometric mean per class\n")
    print("Targets (issue 14): at most 0.85 overall and 1.0 per class at 30 and 33 degrees.\n")
    mid = 30.0 if 30.0 in angles else angles[-1]
    print(f"| class | inputs | {head} | worst at q{mid:g} | on segments / inside at q{mid:g} |")
    print("|---|---|" + "---|" * len(cols) + "---|---|")
    for klass in CLASSES + ["overall"]:
        members = [c for c in cases if c.klass == klass or klass == "overall"]
        members = [c for c in members if c.clean]
        if not members:
            continue
        cells = [fmt_ratio(gmean([ratio(c, p, a) for c in members])) for p, a in cols]
        worst = ""
        scored = [(ratio(c, placements[0], mid), c.name) for c in members if ratio(c, placements[0], mid)]
        if scored:
            r, n = max(scored)
            worst = f"{n} {r:.3f}"
        # Where the extra points are: Steiner points on segments and inside, ours / Triangle's (geometric means).
        where = (fmt_ratio(gmean([split_ratio(c, placements[0], mid, "segment_split") for c in members])) + " / "
                 + fmt_ratio(gmean([split_ratio(c, placements[0], mid, "inside") for c in members])))
        print(f"| {klass} | {len(members)} | " + " | ".join(cells) + f" | {worst} | {where} |")
    print()

    print("## The worst inputs\n")
    print("At the largest angle of --angles, first placement: triangles, Steiner points on segments and inside, "
          "ours / Triangle's.\n")
    top = max(angles)
    p0 = placements[0]
    scored = sorted(((ratio(c, p0, top), c) for c in cases if ratio(c, p0, top)), key=lambda rc: -rc[0])
    print(f"| input | class | triangles ours / Triangle's (q{top:g}) | on segments ours / Triangle's | "
          f"inside ours / Triangle's | ratios at " + ", ".join(f"q{a:g}" for a in angles) + " |")
    print("|---|---|---|---|---|---|")
    for r, c in scored[:15]:
        o, t = c.ours[(p0, top)], c.triangle[top]
        print(f"| {c.name} | {c.klass} | {o['triangles']} / {t['triangles']} = {r:.3f} | "
              f"{o['segment_split']} / {t['segment_split']} = {fmt_ratio(split_ratio(c, p0, top, 'segment_split'))} | "
              f"{o['inside']} / {t['inside']} = {fmt_ratio(split_ratio(c, p0, top, 'inside'))} | "
              + ", ".join(fmt_ratio(ratio(c, p0, a)) for a in angles) + " |")
    print()

    if args.per_input:
        print("## Every input\n")
        print(f"| input | class | smallest input angle | {head} | Triangle's min angle at q{top:g} |")
        print("|---|---|---|" + "---|" * len(cols) + "---|")
        for c in cases:
            t = c.triangle.get(top, {})
            ia = "-" if c.input_angle is None else "%.1f" % c.input_angle
            print(f"| {c.name} | {c.klass} | {ia} | " + " | ".join(fmt_ratio(ratio(c, p, a)) for p, a in cols)
                  + f" | {t.get('min_angle', float('nan')):.2f} |")
        print()

    print("## Convergence of ours at high bounds\n")
    print("On every input (not the squares) whose smallest input angle facing the domain is above the bound: "
          "how many runs say converged (`--stats`), verify-mesh checked the bound on those, and the smallest angle "
          f"reached over the runs that finished. A run may insert at most {STEINER_CAP_FACTOR}x the Steiner points "
          f"of its q{max(angles):g} mesh (at least {STEINER_CAP_MIN}), else it counts as not converged.\n")
    if ours.max_angle_refused:
        print(f"The tool refused some bounds: `{ours.max_angle_refused}`.\n")
    for p in placements:
        if len(placements) > 1:
            print(f"Placement `{label[p]}`:\n")
        print("| bound | inputs eligible | converged | not converged | refused by the tool / n/a / failed | "
              "smallest angle reached (worst input) |")
        print("|---|---|---|---|---|---|")
        for bound in bounds:
            runs = [(c, c.ours[(p, "c", bound)]) for c in cases if (p, "c", bound) in c.ours]
            eligible = [(c, r) for c, r in runs if r["status"] not in ("input angle", "not clean")]
            ok = [(c, r) for c, r in eligible if r["status"] == "ok"]
            conv = sum(1 for _, r in ok if r["converged"])
            refused = sum(1 for _, r in eligible if r["status"] == "refused")
            unavailable = sum(1 for _, r in eligible if r["status"] == "n/a")
            failed = len(eligible) - len(ok) - refused - unavailable
            worst = min(ok, key=lambda cr: cr[1]["min_angle"]) if ok else None
            worst_text = f"{worst[1]['min_angle']:.2f} ({worst[0].name})" if worst else "-"
            print(f"| {bound:g} | {len(eligible)} | {conv} | {len(ok) - conv} | {refused} / {unavailable} / {failed} | "
                  f"{worst_text} |")
        print()
        not_converged = [(c, bound, c.ours[(p, "c", bound)]) for bound in bounds for c in cases
                         if c.ours.get((p, "c", bound), {}).get("status") == "ok"
                         and not c.ours[(p, "c", bound)]["converged"]]
        if not_converged:
            print("Not converged: " + "; ".join(f"{c.name} at {b:g} (min {r['min_angle']:.2f}, {r['triangles']} "
                                                f"triangles)" for c, b, r in not_converged[:30]) + "\n")

    verified = sum(1 for c in cases for r in c.ours.values() if r.get("verified"))
    print(f"## Checks\n\n- verify-mesh: {verified} meshes of ours passed, {len(ours.failures)} runs failed")
    for line in ours.failures[:40]:
        print(f"  - {line}")
    # Triangle, like verify-mesh, leaves skinny triangles where segments meet at less than 60 degrees
    # (its own exemption), so only inputs without such angles are counted here.
    below = [(c.name, a, c.triangle[a]["min_angle"]) for c in cases for a in c.triangle
             if c.triangle[a]["min_angle"] < a - 1e-9 and (c.input_angle is None or c.input_angle >= 60)]
    print(f"- Triangle below its bound on inputs whose smallest input angle is 60 degrees or more: {len(below)}"
          + (": " + ", ".join(f"{n} q{a:g} {m:.2f}" for n, a, m in below[:10]) if below else ""))
    over = [(c.name, a) for c in cases if c.area_bound for a in c.triangle
            if c.triangle[a]["max_area"] > c.area_bound * (1 + 1e-12)]
    print(f"- Triangle above the area bound: {len(over)}")
    skipped = [c.name for c in cases if not c.clean]
    if skipped:
        print(f"- not given to Triangle (not a clean PSLG): {', '.join(skipped)}")
    print(f"- {time.time() - started:.0f} s")
    return 1 if ours.failures else 0


if __name__ == "__main__":
    sys.exit(main())
