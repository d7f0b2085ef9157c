#!/usr/bin/env python3
"""The maximum angle bound over the whole Data corpus (issue 23): one row per
Data/*.poly and option set, with the input's smallest angle, the triangle
count, the largest angle, how many triangles are above the bound and whether
the run converged.

    python3 Testing/Quality/max_angle_corpus.py --tool build/bin/ruppert-mesh [--jobs 2]
        [--sets "-q 30 --max-angle 110" "--max-angle 90"] [--data Data] [--markdown]

The smallest input angle is measured here from the .poly file: at every
vertex, the smallest angle between two consecutive segments leaving it (an
input without a closed loop meshes its convex hull; its hull corners are not
counted). "polygon" inputs are closed loops only (every vertex on exactly two
segments), holes included; the rest are PSLGs. The counts come from the tool's
--stats JSON (triangles_above_max_angle_at_input_angles counts every triangle
above the bound, whatever the reason); a budget of Steiner points keeps a
runaway case short: it ends unconverged and says so.

Summary lines at the end: per option set, how many inputs keep a triangle
above the bound (and how many of those have input angles all >= the minimum
angle bound), and how many converge, polygons and PSLGs apart.
"""

import argparse
import concurrent.futures
import glob
import json
import math
import os
import shlex
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT_SETS = ["-q 30 --max-angle 110", "--max-angle 90", "-q 30 --max-angle 90"]


def read_poly(path):
    """(points, segments) of a Triangle .poly file, vertex indices from 0."""
    rows = []
    with open(path) as f:
        for line in f:
            words = line.split("#", 1)[0].split()
            if words:
                rows.append(words)
    n = int(rows[0][0])
    first = int(rows[1][0]) if n else 0
    points = [(float(r[1]), float(r[2])) for r in rows[1:1 + n]]
    m = int(rows[1 + n][0])
    segments = [(int(r[1]) - first, int(r[2]) - first) for r in rows[2 + n:2 + n + m]]
    return points, segments


def smallest_input_angle(points, segments):
    """Degrees: the smallest angle between consecutive segments at a vertex
    (180 when no vertex has two segments)."""
    leaving = {}
    for a, b in segments:
        if a == b or points[a] == points[b]:
            continue
        for u, v in ((a, b), (b, a)):
            dx, dy = points[v][0] - points[u][0], points[v][1] - points[u][1]
            leaving.setdefault(u, set()).add(math.atan2(dy, dx))
    smallest = math.pi
    for directions in leaving.values():
        d = sorted(directions)
        if len(d) < 2:
            continue
        gaps = [d[i + 1] - d[i] for i in range(len(d) - 1)] + [d[0] + 2 * math.pi - d[-1]]
        smallest = min(smallest, min(gaps))
    return math.degrees(smallest)


def is_polygon(points, segments):
    """Closed loops only: every vertex that has a segment has exactly two."""
    degree = {}
    for a, b in segments:
        degree[a] = degree.get(a, 0) + 1
        degree[b] = degree.get(b, 0) + 1
    return bool(degree) and all(d == 2 for d in degree.values()) and len(degree) == len(points)


def run_case(tool, poly, options, budget, timeout):
    with tempfile.TemporaryDirectory() as work:
        stats = os.path.join(work, "s.json")
        command = [tool, poly, os.path.join(work, "m.vtk"), "--quiet", "--stats", stats, "-S", str(budget)]
        command += shlex.split(options)
        try:
            subprocess.run(command, capture_output=True, timeout=timeout, check=False)
            s = json.load(open(stats))
        except (subprocess.TimeoutExpired, OSError, ValueError):
            return {"triangles": 0, "max_angle": float("nan"), "above": -1, "converged": False, "error": True}
        return {"triangles": s["triangles"], "max_angle": s["max_angle"],
                "above": s["triangles_above_max_angle_at_input_angles"], "converged": bool(s["converged"]),
                "resolution": s["refused_at_resolution_limit"], "error": False}


def min_angle_of(options):
    words = shlex.split(options)
    for i, w in enumerate(words):
        if w in ("-q", "--min-angle"):
            return float(words[i + 1])
    return 20.0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tool", default=os.path.join(ROOT, "build", "bin", "ruppert-mesh"))
    parser.add_argument("--data", default=os.path.join(ROOT, "Data"))
    parser.add_argument("--sets", nargs="+", default=DEFAULT_SETS)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--budget", type=int, default=400000, help="Steiner point budget per run")
    parser.add_argument("--timeout", type=float, default=120.0)
    parser.add_argument("--markdown", action="store_true", help="a Markdown table")
    args = parser.parse_args()

    inputs = []
    for path in sorted(glob.glob(os.path.join(args.data, "*.poly"))):
        points, segments = read_poly(path)
        inputs.append((os.path.basename(path), path, smallest_input_angle(points, segments),
                       is_polygon(points, segments)))
    jobs = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for name, path, _, _ in inputs:
            for options in args.sets:
                jobs[(name, options)] = pool.submit(run_case, args.tool, path, options, args.budget, args.timeout)
    results = {key: job.result() for key, job in jobs.items()}

    sep = " | " if args.markdown else "  "
    head = ["input", "class", "input angle"]
    for options in args.sets:
        head += ["[%s] triangles" % options, "max", "above", "conv"]
    print(("| " if args.markdown else "") + sep.join(head) + (" |" if args.markdown else ""))
    if args.markdown:
        print("|" + "---|" * len(head))
    for name, _, angle, polygon in inputs:
        row = [name[:-5], "polygon" if polygon else "PSLG", "%.2f" % angle]
        for options in args.sets:
            r = results[(name, options)]
            row += ["error" if r["error"] else str(r["triangles"]), "%.2f" % r["max_angle"], str(r["above"]),
                    "yes" if r["converged"] else "NO"]
        print(("| " if args.markdown else "") + sep.join(row) + (" |" if args.markdown else ""))
    print()
    for options in args.sets:
        q = min_angle_of(options)
        above = [n for n, _, _, _ in inputs if results[(n, options)]["above"] != 0]
        eligible = [n for n, _, a, _ in inputs if a >= q]
        above_eligible = [n for n in above if n in eligible]
        for label, chosen in (("polygons", True), ("PSLGs", False)):
            names = [n for n, _, _, p in inputs if p == chosen]
            converged = [n for n in names if results[(n, options)]["converged"]]
            print("[%s] %s: %d of %d converge" % (options, label, len(converged), len(names)))
        print("[%s] %d of %d inputs keep a triangle above the bound; %d of the %d with input angles >= %g: %s"
              % (options, len(above), len(inputs), len(above_eligible), len(eligible), q,
                 " ".join(n[:-5] for n in above_eligible) or "none"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
