#!/usr/bin/env python3
"""Side-by-side: ruppert-mesh against Shewchuk's Triangle (PyPI `triangle`) on the same inputs.

Usage: compare_with_triangle.py RUPPERT_MESH_BINARY [DATA_DIR]

Runs both meshers in this one run on the Data/ inputs with explicit hole points
(Triangle finds holes only from hole points) at 20, 25, 30 and 33 degrees
(Triangle switches -pq<angle>), plus a unit square with a square hole refined by
area, and prints a Markdown table: triangles, min angle reached, seconds and the
ratios ours/Triangle. Our seconds are the engine's own (from --stats); Triangle's
are the triangulate() call (it includes the binding's array conversion, a few %).
Triangle is skipped with a message when the module is not importable
(install: python3 -m venv venv && venv/bin/pip install triangle numpy).
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
    import triangle
except ImportError:
    triangle = None

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_benchmarks import read_poly  # noqa: E402  (points, 0-based segments, hole points)


def min_angle(vertices, tris):
    v = np.asarray(vertices)
    t = np.asarray(tris)
    a, b, c = v[t[:, 0]], v[t[:, 1]], v[t[:, 2]]
    def ang(p, q, r):
        u, w = q - p, r - p
        return np.degrees(np.arctan2(np.abs(u[:, 0] * w[:, 1] - u[:, 1] * w[:, 0]), (u * w).sum(1)))
    return float(min(ang(a, b, c).min(), ang(b, c, a).min(), ang(c, a, b).min()))


def run_ours(binary, poly, angle, area=None):
    with tempfile.TemporaryDirectory() as d:
        stats = os.path.join(d, "s.json")
        cmd = [binary, poly, os.path.join(d, "o.vtu"), "-q", str(angle), "--stats", stats, "--quiet"]
        if area:
            cmd += ["-a", repr(area)]
        subprocess.run(cmd, check=True)
        with open(stats) as f:
            return json.load(f)


def run_triangle(pts, segs, holes, angle, area=None):
    data = {"vertices": np.array(pts, dtype=float), "segments": np.array(segs, dtype=np.int32)}
    if holes:
        data["holes"] = np.array(holes, dtype=float)
    opts = "pq%g" % angle + ("a%s" % format(area, ".12f").rstrip("0") if area else "") + "Q"  # Triangle reads no exponents
    start = time.perf_counter()
    out = triangle.triangulate(data, opts)
    seconds = time.perf_counter() - start
    return len(out["triangles"]), min_angle(out["vertices"], out["triangles"]), seconds


def main():
    binary = sys.argv[1]
    data_dir = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "..", "Data")
    inputs = ["lake-like.poly", "spokes.poly", "comb.poly", "letter-r.poly", "random-pslg-3.poly",
              "square-with-holes.poly", "fig3-polygon.poly"]
    cases = [(name, q, None) for name in inputs for q in (20, 25, 30, 33)]
    with tempfile.TemporaryDirectory() as d:
        square = os.path.join(d, "square-hole.poly")
        with open(square, "w") as f:
            f.write("8 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n4 0.4 0.4\n5 0.6 0.4\n6 0.6 0.6\n7 0.4 0.6\n"
                    "8 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n4 4 5\n5 5 6\n6 6 7\n7 7 4\n1\n0 0.5 0.5\n")
        cases += [(square, 30, 1e-5), (square, 30, 1e-6)]
        if triangle is None:
            print("Triangle (PyPI `triangle`) is not importable here: its columns are skipped.")
        print("| input | angle | area bound | ours: triangles | ours: min angle | ours: s | Triangle: triangles |"
              " Triangle: min angle | Triangle: s | triangles ours/Triangle | speed ours/Triangle |")
        print("|---|---|---|---|---|---|---|---|---|---|---|")
        ratios = []
        for name, q, area in cases:
            path = name if os.path.isabs(name) else os.path.join(data_dir, name)
            ours = run_ours(binary, path, q, area)
            row = [os.path.basename(path), str(q), "%g" % area if area else "-", str(ours["triangles"]),
                   "%.2f" % ours["min_angle"], "%.4f" % ours["seconds"]]
            if triangle is not None:
                pts, segs, holes = read_poly(path)
                tt, tmin, ts = run_triangle(pts, segs, holes, q, area)
                count_ratio = ours["triangles"] / tt
                speed_ratio = (ours["triangles"] / ours["seconds"]) / (tt / ts)
                ratios.append((count_ratio, speed_ratio))
                row += [str(tt), "%.2f" % tmin, "%.4f" % ts, "%.3f" % count_ratio, "%.2f" % speed_ratio]
            else:
                row += ["-"] * 5
            print("| " + " | ".join(row) + " |")
        if ratios:
            gm = lambda xs: math.exp(sum(math.log(x) for x in xs) / len(xs))
            print("\ngeometric mean over %d cases: triangles ours/Triangle %.3f, triangles-per-second ours/Triangle %.2f"
                  % (len(ratios), gm([r[0] for r in ratios]), gm([r[1] for r in ratios])))


if __name__ == "__main__":
    main()
