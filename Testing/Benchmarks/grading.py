#!/usr/bin/env python3
"""Grading benchmark of Ruppert 1995 (Figs. 21-23): vertex count against log10(d).

Usage: grading.py [--binary build/bin/ruppert-mesh] [--png Testing/Images/grading-nested-squares.png]
                  [--angle 20] [--no-triangle] [--no-png]

The input (Fig. 21) is a unit square centred in a square of side d; the annulus
between them is meshed (the same layout as Data/nested-squares-d*.poly: a hole
point at the origin makes the unit square a hole for ours and for Triangle). For d = 10^1 .. 10^6 every half decade, plus
the d where the manual construction is exact (see below), it meshes the input at
20 degrees with `ruppert-mesh` twice (default off-centers, and --circumcenters,
the paper's placement) and with Triangle 1.6 (PyPI `triangle`, `pq20`, a hole
point at the origin) when importable, prints a Markdown table of vertex counts
and their ratios to the manual construction, and draws the curves into one PNG
(matplotlib) unless --no-png.

Run it with a Python that has `triangle`, `numpy` and `matplotlib`, e.g.
  python3 -m venv /tmp/gradvenv && /tmp/gradvenv/bin/pip install triangle numpy matplotlib
  /tmp/gradvenv/bin/python Testing/Benchmarks/grading.py --binary build/bin/ruppert-mesh
Without them the Triangle columns are "-" and no PNG is drawn.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
    import triangle
except ImportError:
    triangle = None

REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

# The manual construction (Fig. 22, left). To each edge of a square of side s
# attach an isosceles triangle with its 20 degree angle opposite the edge: its
# apex lies s / (2 tan 10deg) beyond the edge. Four more triangles (each between
# two neighbouring apexes and a corner of the square: angles 110, 35, 35) fill
# out the square whose corners are the four apexes, rotated 45 degrees, of side
#   sqrt(2) (s/2 + s / (2 tan 10deg)) = s cos 35deg / sin 10deg = 4.717 s.
# Each new square adds its 4 corners. After k steps the outermost square has side
# r^k (r = 4.717) and the mesh has 4 (k + 1) vertices; it is axis-aligned, i.e.
# it can be the outer square of the input, only for even k. So at d = r^(2m) the
# construction has exactly
#   V(d) = 4 + 4 log(d) / log(r)       (= 4 + 8 m)
# vertices (the inner square's 4 and 4 per step). At the d in between the
# paper's Fig. 23 draws the same line; a real construction there needs a few
# more vertices to close the last gap, so the line favours the manual
# construction and our ratios to it are, if anything, pessimistic.
MANUAL_RATIO = math.cos(math.radians(35.0)) / math.sin(math.radians(10.0))


def manual_vertices(d):
    return 4.0 + 4.0 * math.log(d) / math.log(MANUAL_RATIO)


# Fig. 23: "meshes produced by the Delaunay refinement algorithm have about 4
# times as many vertices as the manual construction". The text gives no data
# points, so the paper's curve here is 4x the manual line.
PAPER_FACTOR = 4.0


def nested_squares_poly(d):
    """Data/nested-squares-d*.poly layout: outer square of side d, then the unit square, a hole point at the origin."""
    h = d / 2.0
    pts = [(-h, -h), (h, -h), (h, h), (-h, h), (-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
    segs = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4)]
    lines = ["# unit square centred in a square of side %r (Ruppert 1995, Fig. 21)" % d, "8 2 0 0"]
    lines += ["%d %r %r" % (i, x, y) for i, (x, y) in enumerate(pts)]
    lines += ["8 0"] + ["%d %d %d" % (i, a, b) for i, (a, b) in enumerate(segs)] + ["1", "0 0.0 0.0"]
    return "\n".join(lines) + "\n", pts, segs


def run_ours(binary, poly_path, angle, circumcenters, workdir):
    stats = os.path.join(workdir, "stats.json")
    cmd = [binary, poly_path, os.path.join(workdir, "out.vtu"), "-q", str(angle), "--stats", stats, "--quiet"]
    if circumcenters:
        cmd.append("--circumcenters")
    subprocess.run(cmd, check=True)
    with open(stats) as f:
        s = json.load(f)
    if not s["converged"]:
        raise RuntimeError("ruppert-mesh did not converge on %s" % poly_path)
    return s["output_vertices"], s["min_angle"]


def run_triangle(pts, segs, angle):
    data = {"vertices": np.array(pts, dtype=float), "segments": np.array(segs, dtype=np.int32),
            "holes": np.array([(0.0, 0.0)], dtype=float)}
    out = triangle.triangulate(data, "pq%gQ" % angle)
    return len(out["vertices"])


def measure_d_values():
    half_decades = [10.0 ** (k / 2.0) for k in range(2, 13)]
    manual_exact = []
    m = 1
    while MANUAL_RATIO ** (2 * m) <= 1e6:
        manual_exact.append(MANUAL_RATIO ** (2 * m))
        m += 1
    return sorted(half_decades + manual_exact), manual_exact


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--binary", default=os.path.join(REPO, "build", "bin", "ruppert-mesh"))
    parser.add_argument("--png", default=os.path.join(REPO, "Testing", "Images", "grading-nested-squares.png"))
    parser.add_argument("--angle", type=float, default=20.0)
    parser.add_argument("--no-triangle", action="store_true")
    parser.add_argument("--no-png", action="store_true")
    args = parser.parse_args()
    use_triangle = triangle is not None and not args.no_triangle
    if triangle is None and not args.no_triangle:
        print("Triangle (PyPI `triangle`, with numpy) is not importable here: its column is skipped.")

    d_values, manual_exact = measure_d_values()
    rows = []
    with tempfile.TemporaryDirectory() as workdir:
        for d in d_values:
            text, pts, segs = nested_squares_poly(d)
            poly = os.path.join(workdir, "nested-squares.poly")
            with open(poly, "w") as f:
                f.write(text)
            off, off_min = run_ours(args.binary, poly, args.angle, False, workdir)
            circ, circ_min = run_ours(args.binary, poly, args.angle, True, workdir)
            tri = run_triangle(pts, segs, args.angle) if use_triangle else None
            rows.append({"d": d, "off": off, "off_min": off_min, "circ": circ, "circ_min": circ_min, "tri": tri,
                         "manual": manual_vertices(d), "exact": d in manual_exact})

    print("Nested squares (Ruppert 1995, Figs. 21-23) at %g degrees: output vertices; manual = 4 + 4 log d / log %.4f"
          " (exact at the d marked *), paper = %gx manual." % (args.angle, MANUAL_RATIO, PAPER_FACTOR))
    print()
    print("| d | log10 d | ours, off-centers | ours, circumcenters | Triangle | manual construction | paper (~4x manual)"
          " | off-centers / manual | circumcenters / manual | Triangle / manual |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        d_text = ("%.4g" % r["d"]) + (" *" if r["exact"] else "")
        tri = "-" if r["tri"] is None else str(r["tri"])
        tri_ratio = "-" if r["tri"] is None else "%.2f" % (r["tri"] / r["manual"])
        print("| %s | %.2f | %d | %d | %s | %.1f | %.0f | %.2f | %.2f | %s |" % (
            d_text, math.log10(r["d"]), r["off"], r["circ"], tri, r["manual"], PAPER_FACTOR * r["manual"],
            r["off"] / r["manual"], r["circ"] / r["manual"], tri_ratio))
    print()
    print("min angle reached: off-centers %.2f-%.2f, circumcenters %.2f-%.2f degrees" % (
        min(r["off_min"] for r in rows), max(r["off_min"] for r in rows),
        min(r["circ_min"] for r in rows), max(r["circ_min"] for r in rows)))

    if not args.no_png:
        draw(rows, args)


def draw(rows, args):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not importable here: no PNG drawn.")
        return
    x = [math.log10(r["d"]) for r in rows]
    line_x = [1.0 + i * 5.0 / 100 for i in range(101)]
    manual_line = [manual_vertices(10.0 ** t) for t in line_x]
    fig, ax = plt.subplots(figsize=(7.5, 5.0), dpi=110)
    ax.plot(line_x, [PAPER_FACTOR * v for v in manual_line], "--", color="tab:gray",
            label="Ruppert 1995, circumcenters (~4x manual, Fig. 23)")
    ax.plot(x, [r["circ"] for r in rows], "o-", color="tab:orange", label="ours, circumcenters (--circumcenters)")
    if rows[0]["tri"] is not None:
        ax.plot(x, [r["tri"] for r in rows], "s-", color="tab:green", label="Triangle 1.6, pq%g (off-centers)" % args.angle)
    ax.plot(x, [r["off"] for r in rows], "o-", color="tab:blue", label="ours, off-centers (default)")
    ax.plot(line_x, manual_line, "-", color="black", label="manual construction, 4 + 4 log d / log 4.72")
    exact = [r for r in rows if r["exact"]]
    ax.plot([math.log10(r["d"]) for r in exact], [r["manual"] for r in exact], "kD", markersize=5,
            label="manual construction exact (d = 4.72^2m)")
    ax.set_xlabel("log10 d  (unit square centred in a square of side d)")
    ax.set_ylabel("output vertices")
    ax.set_title("Grading: nested squares at %g degrees (Ruppert 1995, Figs. 21-23)" % args.angle)
    ax.set_xlim(1.0, 6.0)
    ax.set_ylim(0, None)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    fig.text(0.01, 0.01, "The paper gives no data points for Fig. 23; its curve here is its text's \"about 4 times"
             " as many vertices as the manual construction\".", fontsize=6.5, color="dimgray")
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    os.makedirs(os.path.dirname(os.path.abspath(args.png)), exist_ok=True)
    fig.savefig(args.png)
    print("wrote %s" % args.png)


if __name__ == "__main__":
    sys.exit(main())
