#!/usr/bin/env python3
"""Draw our mesh beside CGAL's, with both minimum-angle histograms, in one PNG.

Usage: draw_comparison.py MESH_DIR OUT_DIR

MESH_DIR is where the CgalComparison ctest writes <input>-q<angle>-ours.txt and
-cgal.txt for its picture cases (<build>/Testing/CGAL). Needs matplotlib
(Debian: python3-matplotlib; or pip). Writes OUT_DIR/<input>-q<angle>.png.
"""
import glob
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402


def read_mesh(path):
    with open(path) as f:
        n = int(f.readline().split()[1])
        points = [tuple(map(float, f.readline().split())) for _ in range(n)]
        m = int(f.readline().split()[1])
        triangles = [tuple(map(int, f.readline().split())) for _ in range(m)]
    return points, triangles


def min_angles(points, triangles):
    out = []
    for t in triangles:
        p = [points[i] for i in t]
        angles = []
        for k in range(3):
            o, a, b = p[k], p[(k + 1) % 3], p[(k + 2) % 3]
            ux, uy, vx, vy = a[0] - o[0], a[1] - o[1], b[0] - o[0], b[1] - o[1]
            angles.append(math.degrees(math.atan2(abs(ux * vy - uy * vx), ux * vx + uy * vy)))
        out.append(min(angles))
    return out


def draw(stem, out_dir):
    name = os.path.basename(stem)
    meshes = {who: read_mesh("%s-%s.txt" % (stem, who)) for who in ("ours", "cgal")}
    fig, axes = plt.subplots(2, 2, figsize=(13, 11), gridspec_kw={"height_ratios": [3, 1]})
    bins = [i * 1.0 for i in range(0, 61)]
    for column, (who, label) in enumerate((("ours", "RuppertMesh"), ("cgal", "CGAL 5.5 Mesh_2"))):
        points, triangles = meshes[who]
        angles = min_angles(points, triangles)
        ax = axes[0][column]
        polys = [[points[i] for i in t] for t in triangles]
        ax.add_collection(PolyCollection(polys, array=angles, cmap="viridis", clim=(0, 60),
                                         edgecolors="black", linewidths=0.15))
        ax.autoscale_view()
        ax.set_aspect("equal")
        ax.set_axis_off()
        ax.set_title("%s: %d triangles, min angle %.2f" % (label, len(triangles), min(angles)))
        hist = axes[1][column]
        hist.hist(angles, bins=bins, color="tab:blue" if who == "ours" else "tab:orange")
        hist.set_xlabel("minimum angle of the triangle (degrees)")
        hist.set_ylabel("triangles")
    fig.suptitle("%s: RuppertMesh beside CGAL, same input and criteria" % name)
    fig.tight_layout()
    out = os.path.join(out_dir, name + ".png")
    fig.savefig(out, dpi=80)
    plt.close(fig)
    print("wrote " + out)


def main():
    mesh_dir, out_dir = sys.argv[1], sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    stems = sorted(p[: -len("-ours.txt")] for p in glob.glob(os.path.join(mesh_dir, "*-ours.txt")))
    if not stems:
        sys.exit("no <input>-q<angle>-ours.txt files in %s: run ctest -R CgalComparison first" % mesh_dir)
    for stem in stems:
        draw(stem, out_dir)


if __name__ == "__main__":
    main()
