#!/usr/bin/env python3
"""parallel_bench.py - refinement in parts against the serial engine, measured
in one run on this machine (issue 13's benchmark; not a ctest).

    python3 Testing/Benchmarks/parallel_bench.py --build build [--sizes 10M,100M] [--plot docs/images/parallel.png]

The input is the benchmark's reference: the unit square with a square hole
(area 0.96), angle bound 30 degrees, area bound 1.4e-7 (about 10 M triangles)
and 1.4e-8 (about 100 M). Each case runs in its own process:
  * threads: build/bin/ruppert-bench --mesher ours -j 1 and -j 2 (the
    engine alone: seconds of generateMesh, peak RSS of the process);
  * ranks: mpiexec -np 1 and -np 2 pvbatch --symmetric with the same PSLG
    through the Ruppert Mesh filter (wall seconds of the filter's update, the
    slowest rank; peak RSS of each rank), at --mpi-sizes (default 10M).
It prints a table (seconds, M triangles/s, speed-up against 1, peak RSS per
process) and, with --plot and matplotlib importable, draws the speed-ups.
"""

import argparse
import json
import re
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Parallel"))
import square_hole  # noqa: E402 (the input, shared with Testing/Parallel)

SIZES = {"10M": 1.4e-7, "100M": 1.4e-8}

PVBATCH_SCRIPT = r'''
import json, resource, sys, time
SQUARE_HOLE = %r
from paraview.simple import LoadPlugin, ProgrammableSource
from vtkmodules.vtkParallelCore import vtkMultiProcessController
LoadPlugin(sys.argv[1], remote=False, ns=globals())
area = float(sys.argv[2])
c = vtkMultiProcessController.GetGlobalController()
rank, ranks = c.GetLocalProcessId(), c.GetNumberOfProcesses()
source = ProgrammableSource(OutputDataSetType="vtkPolyData", Script=SQUARE_HOLE)
mesh = RuppertMesh(Input=source, MinimumAngle=30, MaximumArea=area, MaximumMemory=-1)
algorithm = mesh.GetClientSideObject()
start = time.time()
algorithm.UpdatePiece(rank, ranks, 0)
seconds = time.time() - start
piece = algorithm.GetOutputDataObject(0)
triangles = piece.GetFieldData().GetArray("Triangles").GetValue(0)
print("RESULT " + json.dumps({"rank": rank, "ranks": ranks, "seconds": seconds, "triangles": triangles,
                              "piece_cells": piece.GetNumberOfCells(),
                              "peak_rss_kb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss}), flush=True)
'''


def run(cmd, timeout=3600):
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if result.returncode != 0:
        raise RuntimeError("%s failed: %s" % (" ".join(cmd), result.stderr[-2000:]))
    return result.stdout


def bench_threads(build, area, threads):
    out = run([os.path.join(build, "bin", "ruppert-bench"), "--mesher", "ours", "--input", "square-hole",
               "-q", "30", "-a", repr(area), "-j", str(threads)])
    r = json.loads(out.strip().splitlines()[-1])
    return {"seconds": r["seconds"], "triangles": r["triangles"], "rss_mb": [r["peak_rss_kb"] / 1024.0]}


def bench_ranks(build, area, ranks):
    plugin = os.path.join(build, "lib", "paraview-5.11", "plugins", "RuppertMesh", "RuppertMesh.so")
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as stream:
        stream.write(PVBATCH_SCRIPT % square_hole.SCRIPT)
        script = stream.name
    try:
        out = run(["mpiexec", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), "pvbatch", "--symmetric",
                   script, plugin, repr(area)])
    finally:
        os.unlink(script)
    # The ranks print at once: their lines may interleave, the objects not.
    results = [json.loads(found) for found in re.findall(r"RESULT (\{[^{}]*\})", out)]
    results.sort(key=lambda r: r["rank"])
    return {"seconds": max(r["seconds"] for r in results), "triangles": results[0]["triangles"],
            "rss_mb": [r["peak_rss_kb"] / 1024.0 for r in results],
            "cells": [r["piece_cells"] for r in results]}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default="build")
    parser.add_argument("--sizes", default="10M,100M")
    parser.add_argument("--no-mpi", action="store_true")
    parser.add_argument("--mpi-sizes", default="10M", help="sizes run through MPI too (each rank holds its part)")
    parser.add_argument("--plot")
    parser.add_argument("--results", help="write the measurements as JSON here")
    parser.add_argument("--plot-from", help="draw --plot from the JSON of an earlier run instead of measuring")
    args = parser.parse_args()
    rows = []
    if args.plot_from:
        with open(args.plot_from) as stream:
            rows = [tuple(row) for row in json.load(stream)]
    for size in ([] if args.plot_from else args.sizes.split(",")):
        area = SIZES[size]
        for threads in (1, 2):
            r = bench_threads(args.build, area, threads)
            rows.append(("threads", size, threads, r))
            print("threads %-4s -j %d: %.2f s, %d triangles, peak RSS %s MB" %
                  (size, threads, r["seconds"], r["triangles"], ", ".join("%.0f" % m for m in r["rss_mb"])), flush=True)
        if not args.no_mpi and size in args.mpi_sizes.split(","):
            for ranks in (1, 2):
                r = bench_ranks(args.build, area, ranks)
                rows.append(("ranks", size, ranks, r))
                print("ranks   %-4s -np %d: %.2f s, %d triangles, pieces %s, peak RSS per rank %s MB" %
                      (size, ranks, r["seconds"], r["triangles"], r["cells"],
                       ", ".join("%.0f" % m for m in r["rss_mb"])), flush=True)

    if args.results:
        with open(args.results, "w") as stream:
            json.dump(rows, stream, indent=1)
    print("\n| how | size | N | triangles | seconds | M triangles/s | speed-up vs N = 1 | peak RSS per process (MB) |")
    print("|---|---|---|---|---|---|---|---|")
    base = {}
    for how, size, n, r in rows:
        if n == 1:
            base[(how, size)] = r["seconds"]
        speedup = base[(how, size)] / r["seconds"]
        print("| %s | %s | %d | %d | %.2f | %.2f | %.2fx | %s |" % (
            "threads (`-j`)" if how == "threads" else "MPI ranks (pvbatch)", size, n, r["triangles"], r["seconds"],
            r["triangles"] / r["seconds"] / 1e6, speedup, ", ".join("%.0f" % m for m in r["rss_mb"])))
    if args.plot:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("no matplotlib: no plot (python3 -m venv v && v/bin/pip install matplotlib)", file=sys.stderr)
            return
        labels = ["%s %s N=%d" % ("-j" if how == "threads" else "ranks", size, n) for how, size, n, _ in rows]
        rates = [r["triangles"] / r["seconds"] / 1e6 for _, _, _, r in rows]
        figure, axes = plt.subplots(figsize=(8, 3.5))
        axes.barh(labels, rates, color=["#4c72b0" if how == "threads" else "#dd8452" for how, _, _, _ in rows])
        axes.set_xlabel("M triangles per second (square with a hole, 30 degrees)")
        axes.invert_yaxis()
        figure.tight_layout()
        figure.savefig(args.plot, dpi=110)
        print("plot written to " + args.plot)


if __name__ == "__main__":
    main()
