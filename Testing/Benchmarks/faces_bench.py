#!/usr/bin/env python3
"""RuppertMesh faces benchmark (issue 22): every face of the mesher on one input, against Triangle.

Usage:
  faces_bench.py [--build DIR] [--sizes 100,1k,10k,100k,1M] [--with-10m] [--repeat N]
                 [--faces LIST] [--output FILE.md] [--check]
  faces_bench.py --doc-inputs [--build DIR] [--switches pq30] [--rounds N] [--output FILE.md]

The input is the unit square with the square hole [0.4, 0.6]^2 (area 0.96),
minimum angle 30 degrees, the area bound 1.44 / N for about N triangles.
Faces (--faces, comma-separated; default all):

  engine       <build>/bin/ruppert-bench --mesher ours: ruppert::generateMesh timed alone
  tool         <build>/bin/ruppert-mesh square-hole.poly out.vtu --stats: two rows, the
               wall time of the whole process (read, mesh, write .vtu) and the seconds
               its --stats reports (the meshing)
  filter       ruppert-bench --mesher ours-vtk: vtkRuppertMeshFilter::Update()
  pvbatch      pvbatch running this script: LoadPlugin, the square with a hole as
               vtkPolyData lines in a TrivialProducer, RuppertMesh(MinimumAngle=30,
               MaximumArea=...), the wall time of UpdatePipeline()
  mesh         ruppertmesh.mesh(points, segments, holes, min_angle=30, max_area=...)
  triangulate  ruppertmesh.triangulate(tri, 'pq30a...Q') (PyPI triangle's interface)
  triangle     PyPI triangle.triangulate(tri, 'pq30a...Q'): the reference
  floor        the final mesh's vertices (ruppertmesh.mesh's) Delaunay-triangulated
               with triangle.triangulate({'vertices': ...}) (no switches: Triangle's
               divide and conquer, which sorts them) and with ruppertmesh.delaunay

Every (size, face) runs as its own process (peak RSS = ru_maxrss of that child,
from wait4, as run_benchmarks.py does); the Python faces run in the venv
(<build>/python-venv: ruppertmesh, PyPI triangle, numpy). Seconds are the best
of --repeat runs for sizes up to 100k (one run above): the engine, the C++
filter, the Python and pvbatch faces repeat the call in one process (as
Triangle's row), the tool runs the process that many times (cold calls). Columns: vs Triangle = Triangle's seconds / this row's (> 1: we
are faster); x floor = this row's seconds / the floor's (triangle, no
switches); B/tri = peak RSS / triangles.

--doc-inputs: instead, Triangle's documentation inputs (every triangle.get_data
name without a numbered suffix: A, face, square_circle_hole, ...) through
ruppertmesh.triangulate(tri, SWITCHES) and triangle.triangulate(tri, SWITCHES)
in one venv process, the two calls alternating for --rounds rounds (at most
10 s an input, at least 5 rounds; best of each: the machine's noise hits both alike). Columns: triangles of each,
microseconds of each, ratio = Triangle's / ours (> 1: we are faster). An input
our engine refuses (box: every face is a hole, which Triangle leaves empty)
shows the error. An input of vertices only is run without p (with p Triangle
eats every triangle of a set of points).

--check (ctest's Benchmark.FacesSmoke): exit 1 unless every face gave a mesh
with triangles; nothing about times.
"""
import argparse
import datetime
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import run_benchmarks  # noqa: E402  (run_process, machine: one process, its peak RSS)

ANGLE = 30
AREA_TIMES_TRIANGLES = 1.44   # measured: 1.44e-2 -> 108 triangles, 1.44e-6 -> ~1.02 M
SIZES = {"100": 100, "1k": 1000, "10k": 10000, "100k": 100000, "1M": 10**6, "10M": 10**7}
DEFAULT_SIZES = "100,1k,10k,100k,1M"
REPEAT_UP_TO = 100000          # sizes above: one run
ALL_FACES = ["engine", "tool", "filter", "pvbatch", "mesh", "triangulate", "triangle", "floor"]

# The domain (0-based), as run_benchmarks.py's SQUARE_WITH_HOLE_POLY.
POINTS = [(0, 0), (1, 0), (1, 1), (0, 1), (0.4, 0.4), (0.6, 0.4), (0.6, 0.6), (0.4, 0.6)]
SEGMENTS = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4)]
HOLES = [(0.5, 0.5)]


def area_for(n):
    return AREA_TIMES_TRIANGLES / n


def triangle_switches(area):
    return "pq%ga%sQ" % (ANGLE, format(area, ".15f").rstrip("0"))


def write_poly(path):
    with open(path, "w") as f:
        f.write(run_benchmarks.SQUARE_WITH_HOLE_POLY)


# ---- Workers (run in the venv's Python or in pvbatch) --------------------------------

def python_worker(face, area, repeat, points_file):
    """One Python face, best of repeat calls in this process: one JSON line."""
    import numpy as np
    import ruppertmesh
    import triangle

    pts, seg, holes = (np.array(POINTS, dtype=float), np.array(SEGMENTS, dtype=np.int32),
                       np.array(HOLES, dtype=float))
    tri = {"vertices": pts, "segments": seg, "holes": holes}
    opts = triangle_switches(area)
    if face == "mesh":
        call = lambda: ruppertmesh.mesh(pts, seg, holes, min_angle=ANGLE, max_area=area)  # noqa: E731
        count = lambda r: len(r.triangles)  # noqa: E731
    elif face == "triangulate":
        call = lambda: ruppertmesh.triangulate(tri, opts)  # noqa: E731
        count = lambda r: len(r["triangles"])  # noqa: E731
    elif face == "triangle":
        call = lambda: triangle.triangulate(tri, opts)  # noqa: E731
        count = lambda r: len(r["triangles"])  # noqa: E731
    elif face in ("floor-triangle", "floor-delaunay"):
        if os.path.exists(points_file):
            final = np.load(points_file)
        else:
            final = np.ascontiguousarray(ruppertmesh.mesh(pts, seg, holes, min_angle=ANGLE, max_area=area).points)
            np.save(points_file, final)
        if face == "floor-triangle":
            call = lambda: triangle.triangulate({"vertices": final})  # noqa: E731
            count = lambda r: len(r["triangles"])  # noqa: E731
        else:
            call = lambda: ruppertmesh.delaunay(final)  # noqa: E731
            count = lambda r: len(r)  # noqa: E731
    else:
        raise SystemExit("unknown Python face " + face)
    best, result = None, None
    for _ in range(repeat):
        start = time.perf_counter()
        result = call()
        seconds = time.perf_counter() - start
        best = seconds if best is None else min(best, seconds)
    if face == "mesh" and not os.path.exists(points_file):
        np.save(points_file, np.ascontiguousarray(result.points))
    print(json.dumps({"triangles": int(count(result)), "seconds": best}))


DOC_SUFFIXES = (".node", ".poly")
DOC_BUDGET_SECONDS = 10   # per input, after at least 5 rounds
# Inputs left out, and why (measured 2026-12-24).
DOC_SKIPPED = {"greenland": "vertices only, so q30 without p: Triangle runs for more than 40 s (ours: 0.09 s)"}


def doc_input_names():
    """triangle.get_data's inputs that are not outputs of Triangle (no .1, .2, .v in the name)."""
    import triangle
    folder = os.path.join(os.path.dirname(triangle.__file__), "data")
    return sorted({f[:-5] for f in os.listdir(folder) if f.endswith(DOC_SUFFIXES) and "." not in f[:-5]})


def doc_inputs_worker(given, rounds):
    """In the venv: one JSON line per documentation input, ours and Triangle's calls interleaved."""
    import ruppertmesh
    import triangle

    for name in doc_input_names():
        switches = given
        if name in DOC_SKIPPED:
            print(json.dumps({"name": name, "switches": "", "error": "skipped: " + DOC_SKIPPED[name]}), flush=True)
            continue
        tri = triangle.get_data(name)
        if "segments" not in tri:
            switches = switches.replace("p", "")  # vertices only: Triangle's p would eat every triangle
        row = {"name": name, "switches": switches}
        calls = {"ours": lambda: ruppertmesh.triangulate(tri, switches),  # noqa: E731
                 "triangle": lambda: triangle.triangulate(tri, switches)}  # noqa: E731
        try:
            for key, call in calls.items():
                row[key + "_triangles"] = len(call().get("triangles", ()))  # warm up; Triangle may eat all
        except ValueError as error:
            row["error"] = str(error)
            print(json.dumps(row), flush=True)
            continue
        best = {key: float("inf") for key in calls}
        begun = time.perf_counter()
        for done in range(rounds):
            if done >= 5 and time.perf_counter() - begun > DOC_BUDGET_SECONDS:
                break  # greenland: a few rounds are plenty
            for key, call in calls.items():
                start = time.perf_counter()
                call()
                best[key] = min(best[key], time.perf_counter() - start)
        row.update({key + "_seconds": s for key, s in best.items()})
        print(json.dumps(row), flush=True)


def doc_inputs_table(rows):
    lines = ["| input | switches | triangles (ours / Triangle) | ours us | Triangle us | Triangle / ours |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        if "error" in r:
            lines.append("| %s | %s | %s | | | |" % (r["name"], r["switches"], r["error"][:100]))
            continue
        lines.append("| %s | %s | %d / %d | %.1f | %.1f | %.2f |" % (
            r["name"], r["switches"], r["ours_triangles"], r["triangle_triangles"], r["ours_seconds"] * 1e6,
            r["triangle_seconds"] * 1e6, r["triangle_seconds"] / r["ours_seconds"]))
    return lines


def run_doc_inputs(args, python):
    """--doc-inputs: the table of Triangle's documentation inputs (Markdown on stdout)."""
    cmd = [python, os.path.abspath(__file__), "--doc-inputs-worker", args.switches, str(args.rounds)]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
    if done.returncode != 0:
        print(done.stderr, file=sys.stderr)
        return 1
    rows = [json.loads(line) for line in done.stdout.splitlines() if line.startswith("{")]
    text = "\n".join(["# ruppertmesh.triangulate vs triangle.triangulate on Triangle's documentation inputs", "",
                      "- machine: %s; date %s UTC; load average (1 min) %.2f" % (
                          machine(), datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M"),
                          os.getloadavg()[0]),
                      "- command: `%s`" % " ".join(["Testing/Benchmarks/faces_bench.py"] + sys.argv[1:]),
                      "- one venv process, the two calls alternating, best of %d each (microseconds)" % args.rounds,
                      ""] + doc_inputs_table(rows)) + "\n"
    print(text)
    if args.output:
        with open(args.output, "w") as f:
            f.write(text)
    return 0


def pvbatch_worker(plugin, area, repeat):
    """In pvbatch: the plugin's RuppertMesh on the square with a hole as polydata."""
    from paraview import simple
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    simple.LoadPlugin(plugin, remote=False, ns=globals())
    points = vtkPoints()
    points.SetDataTypeToDouble()  # as ruppert-bench's ours-vtk: float would move 0.4 and 0.6
    for x, y in POINTS:
        points.InsertNextPoint(x, y, 0.0)
    lines = vtkCellArray()
    for a, b in SEGMENTS:
        lines.InsertNextCell(2)
        lines.InsertCellPoint(a)
        lines.InsertCellPoint(b)
    data = vtkPolyData()
    data.SetPoints(points)
    data.SetLines(lines)
    producer = simple.TrivialProducer()
    producer.GetClientSideObject().SetOutput(data)
    best, triangles = None, 0
    for _ in range(repeat):
        mesh = globals()["RuppertMesh"](Input=producer, MinimumAngle=ANGLE, MaximumArea=area)
        start = time.perf_counter()
        mesh.UpdatePipeline()
        seconds = time.perf_counter() - start
        triangles = mesh.GetClientSideObject().GetOutputDataObject(0).GetNumberOfCells()
        simple.Delete(mesh)
        del mesh
        best = seconds if best is None else min(best, seconds)
    print(json.dumps({"triangles": int(triangles), "seconds": best}))


# ---- One process, peak RSS by wait4 ----------------------------------------------------

def run_process(cmd, timeout):
    """run_benchmarks.py's, polled every 2 ms: the smallest cases' processes last ~35 ms."""
    return run_benchmarks.run_process(cmd, timeout, poll=0.002)


def outcome(code, err, timeout):
    if code is None:
        return "timeout (%d s)" % timeout
    if code < 0:
        return "crashed (signal %d)" % -code
    if code != 0:
        lines = err.strip().splitlines()
        return "failed: " + (lines[-1][:120] if lines else "exit status %d" % code)
    return None


def run_face(face, n, tools, work, repeat, timeout):
    """A list of (row name, result dict) for one face at one size."""
    area = area_for(n)
    runs = repeat if n <= REPEAT_UP_TO else 1
    if face in ("engine", "filter"):
        cmd = [tools["bench"], "--mesher", "ours" if face == "engine" else "ours-vtk", "--input", "square-hole",
               "-q", "%g" % ANGLE, "-a", repr(area)]
        # The best of the calls in one process, as Triangle's row is timed (warm caches).
        cmd += ["--repeat", str(runs)]
        runs = 1
        best, rss = None, 0
        for _ in range(runs):
            code, out, err, peak, wall = run_process(cmd, timeout)
            bad = outcome(code, err, timeout)
            if bad:
                return [(face, {"status": bad})]
            r = json.loads(out.strip().splitlines()[-1])
            rss = max(rss, peak)
            if best is None or r["seconds"] < best["seconds"]:
                best = {"triangles": r["triangles"], "seconds": r["seconds"]}
        best.update(status="ok", peak_rss=rss)
        name = "engine (ruppert-bench ours)" if face == "engine" else "C++ filter (ruppert-bench ours-vtk)"
        return [(name, best)]
    if face == "tool":
        stats, vtu = os.path.join(work, "tool-stats.json"), os.path.join(work, "tool-out.vtu")
        cmd = [tools["cli"], tools["poly"], vtu, "-q", "%g" % ANGLE, "-a", repr(area), "--stats", stats, "--quiet"]
        wall_best, stats_best, rss, triangles = None, None, 0, 0
        for _ in range(runs):
            code, out, err, peak, wall = run_process(cmd, timeout)
            bad = outcome(code, err, timeout)
            if bad:
                return [("tool", {"status": bad})]
            with open(stats) as f:
                s = json.load(f)
            triangles, rss = s["triangles"], max(rss, peak)
            wall_best = wall if wall_best is None else min(wall_best, wall)
            stats_best = s["seconds"] if stats_best is None else min(stats_best, s["seconds"])
        for path in (stats, vtu):
            if os.path.exists(path):
                os.remove(path)
        return [("tool (ruppert-mesh, process wall)", {"status": "ok", "triangles": triangles, "seconds": wall_best,
                                                       "peak_rss": rss}),
                ("tool (ruppert-mesh, --stats seconds)", {"status": "ok", "triangles": triangles,
                                                          "seconds": stats_best, "peak_rss": rss})]
    if face == "pvbatch":
        cmd = [tools["pvbatch"], os.path.abspath(__file__), "--pvbatch-worker", tools["plugin"], repr(area), str(runs)]
        names = [("pvbatch (plugin, UpdatePipeline)", None)]
    else:
        workers = {"mesh": [("ruppertmesh.mesh()", "mesh")],
                   "triangulate": [("ruppertmesh.triangulate()", "triangulate")],
                   "triangle": [("Triangle (triangle.triangulate)", "triangle")],
                   "floor": [("floor: triangle.triangulate(final vertices)", "floor-triangle"),
                             ("floor: ruppertmesh.delaunay(final vertices)", "floor-delaunay")]}[face]
        names = []
        for name, worker in workers:
            names.append((name, [tools["python"], os.path.abspath(__file__), "--python-worker", worker, repr(area),
                                 str(runs), os.path.join(work, "final-points-%d.npy" % n)]))
    rows = []
    for name, worker_cmd in names:
        code, out, err, peak, wall = run_process(worker_cmd or cmd, timeout)
        bad = outcome(code, err, timeout)
        if bad:
            rows.append((name, {"status": bad}))
            continue
        lines = [l for l in out.strip().splitlines() if l.startswith("{")]
        if not lines:
            rows.append((name, {"status": "failed: no result line"}))
            continue
        r = json.loads(lines[-1])
        r.update(status="ok", peak_rss=peak)
        rows.append((name, r))
    return rows


# ---- The table --------------------------------------------------------------------------

def ratio(x):
    return "-" if x is None else ("%.2f" % x if x < 10 else "%.1f" % x)


def table(results, labels):
    lines = ["| size | face | triangles | seconds | vs Triangle (Triangle s / ours) | x floor | peak RSS MB | B/tri | load |",
             "|---|---|---|---|---|---|---|---|---|"]
    for label in labels:
        rows = results[label]
        ref = dict(rows).get("Triangle (triangle.triangulate)")
        floor = dict(rows).get("floor: triangle.triangulate(final vertices)")
        ref_s = ref["seconds"] if ref and ref.get("status") == "ok" else None
        floor_s = floor["seconds"] if floor and floor.get("status") == "ok" else None
        for name, r in rows:
            if r.get("status") != "ok":
                lines.append("| %s | %s | %s | | | | | | %.2f |" % (label, name, r["status"], r["load"]))
                continue
            s = r["seconds"]
            vs = None if (ref_s is None or name.startswith("Triangle") or name.startswith("floor") or s <= 0) \
                else ref_s / s
            xf = None if (floor_s is None or name.startswith("floor: triangle") or floor_s <= 0) else s / floor_s
            lines.append("| %s | %s | %d | %.4g | %s | %s | %.1f | %.0f | %.2f |" % (
                label, name, r["triangles"], s, ratio(vs), ratio(xf), r["peak_rss"] / 1e6,
                r["peak_rss"] / max(r["triangles"], 1), r["load"]))
    return lines


machine = run_benchmarks.machine


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(REPO, "build"), help="the CMake build folder")
    parser.add_argument("--bench", help="ruppert-bench (default <build>/bin/ruppert-bench)")
    parser.add_argument("--cli", help="ruppert-mesh (default <build>/bin/ruppert-mesh)")
    parser.add_argument("--venv", help="venv with ruppertmesh, triangle, numpy (default <build>/python-venv)")
    parser.add_argument("--pvbatch", default="pvbatch")
    parser.add_argument("--plugin", help="RuppertMesh.so (default <build>/lib/paraview-5.11/plugins/RuppertMesh/)")
    parser.add_argument("--sizes", default=DEFAULT_SIZES, help="comma-separated of " + ",".join(SIZES))
    parser.add_argument("--with-10m", action="store_true", help="add the 10M size")
    parser.add_argument("--repeat", type=int, default=5, help="best of N, sizes up to 100k (default 5)")
    parser.add_argument("--faces", default=",".join(ALL_FACES), help="comma-separated subset of " + ",".join(ALL_FACES))
    parser.add_argument("--timeout", type=float, default=600, help="seconds per process")
    parser.add_argument("--output", help="also write the Markdown here")
    parser.add_argument("--check", action="store_true", help="exit 1 unless every face gave a mesh")
    parser.add_argument("--doc-inputs", action="store_true",
                        help="time triangulate against Triangle on triangle.get_data's inputs instead")
    parser.add_argument("--switches", default="pq30", help="--doc-inputs: Triangle's switches (default pq30)")
    parser.add_argument("--rounds", type=int, default=300, help="--doc-inputs: best of N interleaved calls")
    parser.add_argument("--python-worker", nargs=4, help=argparse.SUPPRESS)
    parser.add_argument("--doc-inputs-worker", nargs=2, help=argparse.SUPPRESS)
    parser.add_argument("--pvbatch-worker", nargs=3, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.python_worker:
        face, area, repeat, points_file = args.python_worker
        python_worker(face, float(area), int(repeat), points_file)
        return 0
    if args.doc_inputs_worker:
        doc_inputs_worker(args.doc_inputs_worker[0], int(args.doc_inputs_worker[1]))
        return 0
    if args.pvbatch_worker:
        plugin, area, repeat = args.pvbatch_worker
        pvbatch_worker(plugin, float(area), int(repeat))
        return 0

    build = os.path.abspath(args.build)
    tools = {"bench": args.bench or os.path.join(build, "bin", "ruppert-bench"),
             "cli": args.cli or os.path.join(build, "bin", "ruppert-mesh"),
             "python": os.path.join(args.venv or os.path.join(build, "python-venv"), "bin", "python"),
             "pvbatch": args.pvbatch,
             "plugin": args.plugin or os.path.join(build, "lib", "paraview-5.11", "plugins", "RuppertMesh",
                                                   "RuppertMesh.so")}
    if args.doc_inputs:
        return run_doc_inputs(args, tools["python"])
    faces = [f for f in args.faces.split(",") if f]
    unknown = [f for f in faces if f not in ALL_FACES]
    labels = [s for s in args.sizes.split(",") if s]
    if args.with_10m and "10M" not in labels:
        labels.append("10M")
    bad = [s for s in labels if s not in SIZES]
    if unknown or bad:
        sys.exit("faces_bench.py: unknown face(s) or size(s): %s" % ", ".join(unknown + bad))
    python_faces = {"mesh", "triangulate", "triangle", "floor"}
    if python_faces & set(faces):
        check = subprocess.run([tools["python"], "-c", "import ruppertmesh, triangle, numpy"], capture_output=True)
        if check.returncode != 0:
            print("SKIPPED: %s cannot import ruppertmesh, triangle and numpy" % tools["python"])
            return 77

    load_before = os.getloadavg()
    started = datetime.datetime.now(datetime.timezone.utc)
    results = {}
    with tempfile.TemporaryDirectory(prefix="faces-bench-") as work:
        tools["poly"] = os.path.join(work, "square-hole.poly")
        write_poly(tools["poly"])
        for label in labels:
            n = SIZES[label]
            results[label] = []
            # Triangle and the floor first: the reference for the others.
            for face in sorted(faces, key=lambda f: (f not in ("mesh", "triangle", "floor"), ALL_FACES.index(f))):
                for name, r in run_face(face, n, tools, work, args.repeat, args.timeout):
                    r["load"] = os.getloadavg()[0]
                    results[label].append((name, r))
                    shown = ("%d triangles, %.4g s, %.0f MB" % (r["triangles"], r["seconds"], r["peak_rss"] / 1e6)
                             if r["status"] == "ok" else r["status"])
                    print("%-5s %-45s %s  (load %.2f)" % (label, name, shown, os.getloadavg()[0]),
                          file=sys.stderr, flush=True)
            results[label].sort(key=lambda row: next((i for i, key in enumerate(
                ["engine", "tool (ruppert-mesh, process", "tool (ruppert-mesh, --stats", "C++ filter", "pvbatch",
                 "ruppertmesh.mesh", "ruppertmesh.triangulate", "Triangle", "floor: triangle", "floor: ruppertmesh"])
                if row[0].startswith(key)), len(ALL_FACES) + 2))
    load_after = os.getloadavg()

    command = " ".join(["Testing/Benchmarks/faces_bench.py"] + [a for a in sys.argv[1:]])
    out = ["# RuppertMesh faces benchmark (issue 22)", "",
           "- machine: %s; each (size, face) a separate process, one after another" % machine(),
           "- date: %s UTC; load average (1 min) %.2f at the start, %.2f at the end" % (
               started.strftime("%Y-%m-%d %H:%M"), load_before[0], load_after[0]),
           "- command: `%s`" % command,
           "- input: the unit square with the square hole [0.4, 0.6]^2, minimum angle %d, area bound 1.44 / size;"
           " Triangle's switches `pq%da<area>Q` with the hole point (0.5, 0.5)" % (ANGLE, ANGLE),
           "- seconds: best of %d for sizes up to 100k, one run above; vs Triangle = Triangle's seconds / the row's"
           " (> 1: faster than Triangle); x floor = the row's seconds / the floor's (Delaunay triangulation of the"
           " final mesh's vertices by Triangle, no switches; its triangles fill the hole, the convex hull); peak RSS: the whole"
           " process (ru_maxrss); load: the 1-minute load average when the row's process ended (2 cores, shared)"
           % args.repeat,
           "- the engine and the C++ filter (ruppert-bench --repeat N), pvbatch and the Python faces (Triangle"
           " included): best of N calls in one warm process; the tool: best of N processes, each one cold call, so"
           " at 100 and 1k triangles it pays first-call costs (page faults, cold caches) the others do not",
           ""]
    text = "\n".join(out + table(results, labels)) + "\n"
    print(text)
    if args.output:
        with open(args.output, "w") as f:
            f.write(text)
    if args.check:
        missing = ["%s / %s: %s" % (label, name, r.get("status")) for label in labels for name, r in results[label]
                   if r.get("status") != "ok" or r.get("triangles", 0) <= 0]
        if missing:
            print("faces smoke run failed:\n  " + "\n  ".join(missing), file=sys.stderr)
            return 1
        print("faces smoke run: %d rows, every face gave a mesh" % sum(len(r) for r in results.values()),
              file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
