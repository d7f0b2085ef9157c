"""Draw the faces benchmark: each interface's speed against Triangle's by mesh size.

    build/python-venv/bin/python docs/figures/faces_plot.py docs/benchmarks-faces.md --out docs/images/faces-speed.png

Reads every Markdown table row of the file that Testing/Benchmarks/faces_bench.py
writes (| size | face | triangles | seconds | vs Triangle | ...); rows without a
ratio (Triangle itself, the floors) are left out. y is Triangle's seconds over
the face's on the same input and bounds in the same run: above 1 we are faster.
"""

import argparse
import re

SIZE = {"100": 1e2, "1k": 1e3, "10k": 1e4, "100k": 1e5, "1M": 1e6, "10M": 1e7, "100M": 1e8}
SHOWN = ("engine", "tool (ruppert-mesh, --stats", "C++ filter", "pvbatch", "ruppertmesh.mesh()",
         "ruppertmesh.triangulate()")


def read_ratios(paths):
    """{face: [(size, ratio)]} from the benchmark's Markdown tables, by size."""
    ratios = {}
    for path in paths:
        with open(path) as f:
            for line in f:
                cells = [c.strip() for c in line.strip().strip("|").split("|")]
                if len(cells) < 5 or cells[0] not in SIZE or not re.match(r"^[0-9.]+$", cells[4]):
                    continue
                face = next((s for s in SHOWN if cells[1].startswith(s)), None)
                if face is not None:  # a later table's row for the same face and size wins
                    ratios.setdefault(cells[1], {})[SIZE[cells[0]]] = float(cells[4])
    return {face: sorted(by_size.items()) for face, by_size in ratios.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tables", nargs="+", help="faces_bench.py Markdown output(s)")
    parser.add_argument("--out", required=True, help="PNG to write")
    args = parser.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=110)
    for face, points in sorted(read_ratios(args.tables).items()):
        ax.plot([p[0] for p in points], [p[1] for p in points], marker="o", label=face)
    ax.axhline(1.0, color="black", linewidth=0.8)
    ax.set_xscale("log")
    ax.set_xlabel("triangles (unit square with a square hole, 30 degrees)")
    ax.set_ylabel("Triangle's seconds / ours (> 1: faster)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out)


if __name__ == "__main__":
    main()
