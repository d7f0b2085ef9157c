#!/usr/bin/env python3
"""RuppertMesh benchmark: our engine, the VTK filter, the ruppert-mesh tool, CGAL's Mesh_2 and Triangle, side by side.

Usage:
  run_benchmarks.py [--build DIR] [--quick | --smoke] [--no-cgal-10m] [--no-triangle]
                    [--meshers LIST] [--only SUBSTRING] [--timeout-scale X] [--output FILE.md]

Every (case, mesher) pair runs as its own process, so the peak resident set
(ru_maxrss of the child, from wait4) is that case's, and each has a timeout (a
mesher that does not finish is reported as such and the run goes on):

  ours      build/bin/ruppert-bench --mesher ours: ruppert::generateMesh timed alone
  ours-vtk  ruppert-bench --mesher ours-vtk: vtkRuppertMeshFilter::Update() on a
            vtkPolyData built in memory first
  ours-cli  build/bin/ruppert-mesh (reader -> filter -> .vtu writer); seconds are the
            engine's own (its --stats), peak RSS is the whole process: the issue's
            memory target (square cases at 30 degrees only)
  cgal      ruppert-bench --mesher cgal: CGAL 5.5 refine_Delaunay_mesh_2 with
            Delaunay_mesh_size_criteria_2(sin^2(angle), S); CGAL bounds edge lengths,
            so area-bounded cases give it S = 1.8 sqrt(area), which makes about as many
            triangles as the area bound makes for us; the ratios are per triangle
  triangle  Triangle 1.6 through PyPI `triangle` in a virtual environment
            (<build>/bench-venv, made on first use with pip; skipped with a message
            when that fails): -pq<angle>[a<area>]; seconds are the triangulate()
            call (its numpy conversion included), peak RSS that of the Python process

Triangle and CGAL mesh the same domain as we do: ruppert-bench --write-poly
writes each input with a hole point in every face that loop nesting makes a
hole (Triangle finds holes from hole points only); CGAL gets the same seeds.

Cases: the unit square with a square hole (area 0.96) refined by area to about
100 k, 1 M and 10 M triangles at 20, 30 and 33 degrees; every closed Data/
input with the angle bound only (20, 30, 33); the nested-squares grading inputs
(d = 10 ... 10^6); and the largest Data/*.poly by segment count (a real
outline) at 20, 30, 33 degrees. --quick drops the 10 M cases (about 3
minutes); --no-cgal-10m keeps the 10 M cases but not CGAL's (about 2 minutes
each); CGAL runs at 10 M only at 30 degrees. --smoke runs tiny cases without
Triangle and exits non-zero unless every mesher gave a mesh (ctest's
Benchmark.Smoke).

Output: a Markdown table (CPU, date, the command) on stdout and in --output
(default <build>/benchmark.md), with the issue's targets measured below it;
<output>-summary.md has the same without the corpus and grading rows (their
geometric means stay), the form README.md keeps; <output>.json the measures.
"""
import argparse
import datetime
import json
import math
import os
import platform
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))

# Area bounds for the square with a hole: we make about 1.5 triangles per
# maximum area over the domain's 0.96.
SQUARE_SIZES = [("100k", 1e-5), ("1M", 1e-6), ("10M", 1.4e-7)]
SQUARE_ANGLES = [20, 30, 33]
CORPUS_ANGLES = [20, 30, 33]
# CGAL's edge bound for an area-bounded case: S = this x sqrt(area).
CGAL_EDGE_PER_SQRT_AREA = 1.8
ALL_MESHERS = ["ours", "ours-vtk", "ours-cli", "cgal", "triangle"]
# Seconds before a case is given up, per group (scaled by --timeout-scale).
TIMEOUTS = {"smoke": 60, "corpus": 10, "grading": 30, "outline": 60, "100k": 60, "1M": 120, "10M": 600}

SQUARE_WITH_HOLE_POLY = (
    "# the unit square with the square hole [0.4, 0.6]^2 (area 0.96), hole point at the centre\n"
    "8 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n4 0.4 0.4\n5 0.6 0.4\n6 0.6 0.6\n7 0.4 0.6\n"
    "8 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n4 4 5\n5 5 6\n6 6 7\n7 7 4\n1\n0 0.5 0.5\n")


# ---- .poly files (stdlib only: the driver runs without numpy) ---------------------------

def poly_tokens(path):
    with open(path) as f:
        for line in f:
            fields = line.split("#", 1)[0].split()
            if fields:
                yield fields


def read_poly(path):
    """Points, 0-based segments and hole points of a .poly file with its vertices inline."""
    rows = poly_tokens(path)
    count = int(next(rows)[0])
    points, first = [], None
    for _ in range(count):
        t = next(rows)
        first = int(t[0]) if first is None else first
        points.append((float(t[1]), float(t[2])))
    segments = []
    for _ in range(int(next(rows)[0])):
        t = next(rows)
        segments.append((int(t[1]) - (first or 0), int(t[2]) - (first or 0)))
    holes = [(float(t[1]), float(t[2])) for t in (next(rows) for _ in range(int(next(rows)[0])))]
    return points, segments, holes


def header_value(path, key):
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            m = re.match(r"#\s*%s:\s*(\S+)" % re.escape(key), line)
            if m:
                return m.group(1)
    return None


def segment_count(path):
    rows = poly_tokens(path)
    count = int(next(rows)[0])
    for _ in range(count):
        next(rows)
    return int(next(rows)[0])


# ---- Triangle, in the virtual environment's Python ------------------------------------

def triangle_worker(poly, angle, area):
    """Runs inside the venv: mesh with Triangle, print one JSON line."""
    import importlib.metadata
    import numpy as np
    import triangle

    points, segments, holes = read_poly(poly)
    data = {"vertices": np.array(points, dtype=float), "segments": np.array(segments, dtype=np.int32)}
    if holes:
        data["holes"] = np.array(holes, dtype=float)
    # Triangle's switches take plain decimals.
    opts = "pq%g" % angle + ("a" + format(area, ".15f").rstrip("0") if area > 0 else "") + "Q"
    start = time.perf_counter()
    out = triangle.triangulate(data, opts)
    seconds = time.perf_counter() - start
    v, t = out["vertices"], out["triangles"]
    a, b, c = v[t[:, 0]], v[t[:, 1]], v[t[:, 2]]

    def angle_at(p, q, r):
        u, w = q - p, r - p
        return np.degrees(np.arctan2(np.abs(u[:, 0] * w[:, 1] - u[:, 1] * w[:, 0]), (u * w).sum(1)))

    smallest = min(angle_at(a, b, c).min(), angle_at(b, c, a).min(), angle_at(c, a, b).min())
    print(json.dumps({"triangles": int(len(t)), "vertices": int(len(v)), "steiner_points": int(len(v) - len(points)),
                      "min_angle": float(smallest), "seconds": seconds, "options": opts,
                      "triangle_version": importlib.metadata.version("triangle")}))


def setup_triangle(venv):
    """The venv's python with `triangle` importable, or (None, reason)."""
    python = os.path.join(venv, "bin", "python")
    check = [python, "-c", "import triangle, numpy"]
    if os.path.exists(python) and subprocess.run(check, capture_output=True).returncode == 0:
        return python, None
    print("setting up Triangle: %s -m venv %s && pip install triangle numpy" % (sys.executable, venv), file=sys.stderr)
    steps = [[sys.executable, "-m", "venv", venv],
             [python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check", "triangle", "numpy"]]
    for step in steps:
        done = subprocess.run(step, capture_output=True, text=True)
        if done.returncode != 0:
            last = (done.stderr.strip().splitlines() or ["exit status %d" % done.returncode])[-1]
            return None, "`%s` failed (%s)" % (" ".join(step[:4]), last)
    if subprocess.run(check, capture_output=True).returncode != 0:
        return None, "the venv cannot import triangle"
    return python, None


# ---- Running one case in one process --------------------------------------------------

def run_process(cmd, timeout, poll=0.005):
    """(exit status or None on timeout, stdout, stderr, peak RSS in bytes, wall
    seconds: start to exit, polled every `poll` seconds). faces_bench.py
    calls it too."""
    start = time.monotonic()
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        proc = subprocess.Popen(cmd, stdout=out, stderr=err)
        timed_out = False
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() - start > timeout:
                proc.kill()  # the child this function started, by its pid
                pid, status, usage = os.wait4(proc.pid, 0)
                timed_out = True
                break
            time.sleep(poll)
        wall = time.monotonic() - start  # the process's time, not the reading of its output
        proc.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
        out.seek(0)
        err.seek(0)
        return (None if timed_out else proc.returncode, out.read().decode(errors="replace"),
                err.read().decode(errors="replace"), usage.ru_maxrss * 1024, wall)


class Case:
    def __init__(self, name, group, poly, angle, area=0.0, meshers=None):
        self.name, self.group, self.poly, self.angle, self.area = name, group, poly, angle, area
        self.meshers = meshers or ALL_MESHERS
        self.results = {}

    @property
    def cgal_edge(self):
        return CGAL_EDGE_PER_SQRT_AREA * math.sqrt(self.area) if self.area > 0 else 0.0


def run_case(case, mesher, tools, work, timeout):
    """One mesher on one case: a dict with status and the measures."""
    bench = tools["bench"]
    stats_file = None
    if mesher in ("ours", "ours-vtk", "cgal"):
        cmd = [bench, "--mesher", mesher, "--input", case.poly, "-q", "%g" % case.angle]
        if case.area > 0:
            cmd += ["--max-edge", repr(case.cgal_edge)] if mesher == "cgal" else ["-a", repr(case.area)]
    elif mesher == "ours-cli":
        stats_file = os.path.join(work, "cli-stats.json")
        cmd = [tools["cli"], case.poly, os.path.join(work, "cli-out.vtu"), "-q", "%g" % case.angle,
               "--stats", stats_file, "--quiet"] + (["-a", repr(case.area)] if case.area > 0 else [])
    else:
        seeded = os.path.join(work, "seeded-" + os.path.basename(case.poly))
        if not os.path.exists(seeded):
            made = subprocess.run([bench, "--input", case.poly, "--write-poly", seeded], capture_output=True, text=True)
            if made.returncode != 0:
                return {"status": "failed: --write-poly: " + made.stderr.strip()}
        cmd = [tools["triangle_python"], os.path.abspath(__file__), "--triangle-worker", seeded,
               "%g" % case.angle, repr(case.area)]
    code, out, err, rss, wall = run_process(cmd, timeout)
    if stats_file is not None:
        for leftover in ("cli-out.vtu",):
            path = os.path.join(work, leftover)
            if os.path.exists(path):
                os.remove(path)
    if code is None:
        return {"status": "timeout (%d s)" % timeout}
    if code < 0:
        return {"status": "crashed (signal %d)" % -code}
    if code != 0:
        lines = err.strip().splitlines()
        return {"status": "failed: " + (lines[-1] if lines else "exit status %d" % code)}
    if stats_file is not None:
        with open(stats_file) as f:
            stats = json.load(f)
        os.remove(stats_file)
        result = {"triangles": stats["triangles"], "steiner_points": stats["steiner_points"],
                  "min_angle": stats["min_angle"], "seconds": stats["seconds"]}
    else:
        result = json.loads(out.strip().splitlines()[-1])
    result.update(status="ok", peak_rss=rss, wall=wall)
    return result


# ---- The cases --------------------------------------------------------------------------

def make_cases(args, data, work):
    square = os.path.join(work, "square-hole.poly")
    with open(square, "w") as f:
        f.write(SQUARE_WITH_HOLE_POLY)
    if args.smoke:
        return [Case("square-hole a=1e-03 q30", "smoke", square, 30, 1e-3),
                Case("letter-a q30", "smoke", os.path.join(data, "letter-a.poly"), 30),
                Case("square-nested-holes q25", "smoke", os.path.join(data, "square-nested-holes.poly"), 25)]

    cases = []
    for label, area in SQUARE_SIZES:
        if label == "10M" and args.quick:
            continue
        for angle in SQUARE_ANGLES:
            meshers = ["ours", "ours-vtk", "ours-cli", "cgal", "triangle"]
            if angle != 30:
                meshers = [m for m in meshers if m != "ours-cli"]
            if label == "10M" and angle != 30:
                meshers = [m for m in meshers if m not in ("cgal", "ours-vtk")]
            if label == "10M" and args.no_cgal_10m:
                meshers = [m for m in meshers if m != "cgal"]
            cases.append(Case("square-hole %s a=%g q%d" % (label, area, angle), label, square, angle, area, meshers))

    polys = sorted(p for p in os.listdir(data) if p.endswith(".poly"))
    closed = [p for p in polys if header_value(os.path.join(data, p), "closed") == "yes"]
    by_segments = {p: segment_count(os.path.join(data, p)) for p in polys}
    outline = max(polys, key=lambda p: (by_segments[p], p))
    grading = sorted((p for p in closed if re.match(r"nested-squares-d\d+\.poly$", p)),
                     key=lambda p: int(re.findall(r"\d+", p)[0]))
    corpus = [p for p in closed if p not in grading and not p.startswith("real-")]
    others = ["ours", "ours-vtk", "cgal", "triangle"]
    for p in corpus:
        for angle in CORPUS_ANGLES:
            cases.append(Case("%s q%d" % (p[:-5], angle), "corpus", os.path.join(data, p), angle, 0.0, others))
    for p in grading:
        for angle in CORPUS_ANGLES:
            cases.append(Case("%s q%d" % (p[:-5], angle), "grading", os.path.join(data, p), angle, 0.0, others))
    for angle in CORPUS_ANGLES:
        cases.append(Case("%s (%d segments) q%d" % (outline[:-5], by_segments[outline], angle), "outline",
                          os.path.join(data, outline), angle, 0.0, others))
    return cases


# ---- The table --------------------------------------------------------------------------

def rate(r):
    return r["triangles"] / r["seconds"] if r.get("status") == "ok" and r["seconds"] > 0 else None


def fmt_ratio(x):
    return "-" if x is None else ("%.2f" % x if x < 10 else "%.1f" % x)


def table(cases, meshers):
    lines = ["| case | mesher | triangles | Steiner points | min angle | s | M tri/s | peak RSS MB | B/tri |"
             " tri/s vs Triangle | tri/s vs CGAL |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for case in cases:
        peers = {m: rate(case.results[m]) for m in ("triangle", "cgal") if m in case.results}
        for m in meshers:
            r = case.results.get(m)
            if r is None:
                continue
            if r["status"] != "ok":
                lines.append("| %s | %s | %s | | | | | | | | |" % (case.name, m, r["status"]))
                continue
            mine = rate(r)
            vs = []
            for peer in ("triangle", "cgal"):
                theirs = peers.get(peer)
                vs.append("-" if peer == m or not theirs or not mine else fmt_ratio(mine / theirs))
            lines.append("| %s | %s | %d | %d | %.2f | %.4g | %.2f | %.0f | %.0f | %s | %s |" % (
                case.name, m, r["triangles"], r["steiner_points"], r["min_angle"], r["seconds"],
                (mine or 0) / 1e6, r["peak_rss"] / 1e6, r["peak_rss"] / max(r["triangles"], 1), vs[0], vs[1]))
    return lines


def find_case(cases, prefix, angle):
    for c in cases:
        if c.name.startswith(prefix) and c.angle == angle:
            return c
    return None


def targets(cases):
    """The issue's targets, measured: a Markdown table."""
    rows = []

    def ok(r):
        return r is not None and r.get("status") == "ok"

    for label in ("1M", "10M"):
        for angle in SQUARE_ANGLES:
            c = find_case(cases, "square-hole %s " % label, angle)
            if not c or not ok(c.results.get("ours")):
                continue
            ours = rate(c.results["ours"])
            for peer, bar, name in (("triangle", 2.0, "Triangle"), ("cgal", 10.0, "CGAL")):
                if ok(c.results.get(peer)):
                    x = ours / rate(c.results[peer])
                    rows.append(("ours >= %gx %s's triangles/s" % (bar, name), c.name, "%.2fx" % x, x >= bar))
    for label in ("10M", "1M"):
        c = find_case(cases, "square-hole %s " % label, 30)
        if c and ok(c.results.get("ours-cli")):
            r = c.results["ours-cli"]
            x = r["peak_rss"] / r["triangles"]
            rows.append(("ruppert-mesh peak RSS <= 100 B/triangle", c.name, "%.0f B" % x, x <= 100 if label == "10M" else None))
        if c and ok(c.results.get("ours")):
            r = c.results["ours"]
            rows.append(("engine process peak RSS per triangle", c.name, "%.0f B" % (r["peak_rss"] / r["triangles"]), None))
    small, big = find_case(cases, "square-hole 100k ", 30), find_case(cases, "square-hole 10M ", 30)
    if small and big and ok(small.results.get("ours")) and ok(big.results.get("ours")):
        x = rate(small.results["ours"]) / rate(big.results["ours"])
        rows.append(("time per triangle at 10M <= 1.3x that at 100k", "square-hole q30", "%.2fx" % x, x <= 1.3))
    for label in ("1M", "10M"):
        c = find_case(cases, "square-hole %s " % label, 30)
        if c and ok(c.results.get("ours")) and ok(c.results.get("ours-vtk")):
            x = c.results["ours-vtk"]["seconds"] / c.results["ours"]["seconds"]
            rows.append(("vtkRuppertMeshFilter time <= 1.3x the engine's", c.name, "%.2fx" % x, x <= 1.3))
    for group in ("corpus", "grading", "outline"):
        for peer, name in (("triangle", "Triangle"), ("cgal", "CGAL")):
            logs = [math.log(rate(c.results["ours"]) / rate(c.results[peer])) for c in cases
                    if c.group == group and ok(c.results.get("ours")) and ok(c.results.get(peer))
                    and rate(c.results["ours"]) and rate(c.results[peer])]
            if logs:
                x = math.exp(sum(logs) / len(logs))
                rows.append(("geometric mean, ours / %s triangles/s" % name, "%s (%d cases)" % (group, len(logs)),
                             "%.2fx" % x, None))
    lines = ["| target | case | measured | met |", "|---|---|---|---|"]
    for what, where, value, met in rows:
        lines.append("| %s | %s | %s | %s |" % (what, where, value, "-" if met is None else ("yes" if met else "no")))
    return lines


def machine():
    cpu, cores = platform.processor() or "unknown CPU", 0
    try:
        with open("/proc/cpuinfo") as f:
            names = [l.split(":", 1)[1].strip() for l in f if l.startswith("model name")]
        cpu, cores = (names[0] if names else cpu), len(names)
    except OSError:
        pass
    memory = ""
    try:
        with open("/proc/meminfo") as f:
            kb = int(next(l for l in f if l.startswith("MemTotal")).split()[1])
        memory = ", %.0f GiB" % (kb / 2**20)
    except (OSError, StopIteration):
        pass
    return "%s (%d logical cores%s)" % (cpu, cores, memory)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", help="the CMake build folder (default: the one holding --bench, else build/)")
    parser.add_argument("--bench", help="ruppert-bench (default <build>/bin/ruppert-bench)")
    parser.add_argument("--cli", help="ruppert-mesh (default: next to ruppert-bench)")
    parser.add_argument("--data", default=os.path.join(REPO, "Data"))
    parser.add_argument("--quick", action="store_true", help="100k and 1M only (about 3 minutes)")
    parser.add_argument("--smoke", action="store_true", help="tiny cases, no Triangle; non-zero exit if a mesher fails")
    parser.add_argument("--no-cgal-10m", action="store_true", help="skip CGAL's 10M case (about 2 minutes)")
    parser.add_argument("--no-triangle", action="store_true")
    parser.add_argument("--meshers", default=",".join(ALL_MESHERS), help="comma-separated subset of " + ",".join(ALL_MESHERS))
    parser.add_argument("--only", help="run only the cases whose name contains this")
    parser.add_argument("--timeout-scale", type=float, default=1.0)
    parser.add_argument("--venv", help="virtual environment for Triangle (default <build>/bench-venv)")
    parser.add_argument("--output", help="Markdown file (default <build>/benchmark.md)")
    parser.add_argument("--triangle-worker", nargs=3, metavar=("POLY", "ANGLE", "AREA"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.triangle_worker:
        poly, angle, area = args.triangle_worker
        triangle_worker(poly, float(angle), float(area))
        return 0

    if args.build:
        build = os.path.abspath(args.build)
    else:
        build = os.path.dirname(os.path.dirname(os.path.abspath(args.bench))) if args.bench else os.path.join(REPO, "build")
    bench = os.path.abspath(args.bench or os.path.join(build, "bin", "ruppert-bench"))
    if not os.path.exists(bench):
        sys.exit("run_benchmarks.py: %s not found: build first (cmake --build %s)" % (bench, build))
    cli = args.cli or os.path.join(os.path.dirname(bench), "ruppert-mesh")
    meshers = [m for m in args.meshers.split(",") if m]
    unknown = [m for m in meshers if m not in ALL_MESHERS]
    if unknown:
        sys.exit("run_benchmarks.py: unknown mesher(s) %s" % ", ".join(unknown))
    notes = []
    if args.smoke or args.no_triangle:
        meshers = [m for m in meshers if m != "triangle"]
    if "ours-cli" in meshers and not os.path.exists(cli):
        notes.append("ours-cli skipped: %s not found" % cli)
        meshers.remove("ours-cli")
    tools = {"bench": bench, "cli": cli}
    triangle_version = None
    if "triangle" in meshers:
        python, why = setup_triangle(os.path.abspath(args.venv or os.path.join(build, "bench-venv")))
        if python is None:
            message = "Triangle skipped: %s" % why
            print(message, file=sys.stderr)
            notes.append(message)
            meshers.remove("triangle")
        tools["triangle_python"] = python

    load_before = os.getloadavg()
    started = datetime.datetime.now()
    cgal_version = None
    with tempfile.TemporaryDirectory(prefix="ruppert-bench-", dir=build if os.path.isdir(build) else None) as work:
        cases = make_cases(args, os.path.abspath(args.data), work)
        if args.only:
            cases = [c for c in cases if args.only in c.name]
        for case in cases:
            for m in meshers:
                if m not in case.meshers:
                    continue
                timeout = TIMEOUTS[case.group] * args.timeout_scale
                r = run_case(case, m, tools, work, timeout)
                case.results[m] = r
                cgal_version = r.get("cgal_version", cgal_version)
                triangle_version = r.get("triangle_version", triangle_version)
                shown = ("%d triangles, %.3f s, %.0f MB" % (r["triangles"], r["seconds"], r["peak_rss"] / 1e6)
                         if r["status"] == "ok" else r["status"])
                print("%-45s %-9s %s" % (case.name, m, shown), file=sys.stderr, flush=True)
    load_after = os.getloadavg()

    command = " ".join(["Testing/Benchmarks/run_benchmarks.py"] + sys.argv[1:])
    out = ["# RuppertMesh benchmark", "",
           "- machine: %s; one core per mesher (each case a separate process, run one after another)" % machine(),
           "- date: %s; load average %.1f at the start, %.1f at the end" % (
               started.strftime("%Y-%m-%d %H:%M"), load_before[0], load_after[0]),
           "- command: `%s`" % command,
           "- peers: CGAL %s (Delaunay_mesh_size_criteria_2, S = %.1f sqrt(area) on area-bounded cases); Triangle %s"
           " (PyPI `triangle`, Python process)" % (cgal_version or "?", CGAL_EDGE_PER_SQRT_AREA,
                                                   triangle_version or "not run")]
    out += ["- " + n for n in notes]
    out += ["", "Seconds: the meshing call alone (input read and converted before, output measured after); M tri/s ="
            " output triangles / s; peak RSS: the whole process (ru_maxrss); vs Triangle / vs CGAL: this row's"
            " triangles per second over theirs on the same case.", ""]
    goals = ["", "## Targets (from the performance issue)", ""] + targets(cases)
    text = "\n".join(out + table(cases, meshers) + goals) + "\n"
    print(text)
    output = args.output or os.path.join(build, "benchmark.md")
    with open(output, "w") as f:
        f.write(text)
    # The short form kept in README.md: the square with a hole and the outline
    # row by row, the many small corpus and grading cases only in the targets' means.
    big = [c for c in cases if c.group not in ("corpus", "grading")]
    summary = os.path.splitext(output)[0] + "-summary.md"
    with open(summary, "w") as f:
        f.write("\n".join(out + table(big, meshers) + goals) + "\n")
    raw = os.path.splitext(output)[0] + ".json"
    with open(raw, "w") as f:
        json.dump([{"case": c.name, "group": c.group, "input": os.path.basename(c.poly), "angle": c.angle,
                    "max_area": c.area, "cgal_max_edge": c.cgal_edge, "results": c.results} for c in cases], f, indent=1)
    print("table written to %s, short form to %s, measures to %s" % (output, summary, raw), file=sys.stderr)

    if args.smoke:
        missing = ["%s / %s: %s" % (c.name, m, c.results.get(m, {}).get("status", "not run")) for c in cases
                   for m in meshers if m in c.meshers and (c.results.get(m, {}).get("status") != "ok"
                                                          or c.results[m]["triangles"] <= 0)]
        if missing or "| case | mesher |" not in text:
            print("smoke run failed:\n  " + "\n  ".join(missing), file=sys.stderr)
            return 1
        print("smoke run: %d cases x %d meshers ran" % (len(cases), len(meshers)), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
