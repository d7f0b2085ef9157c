#!/usr/bin/env python3
"""steiner_floor.py - how far below Triangle's count a mesh at the default bound
can go at all (issue 23): per input of quality_vs_peers.py's set, the
triangles of the input's constrained Delaunay triangulation with no Steiner
point (Triangle's `p`, the same for both meshers) over Triangle's count at
-q ANGLE, and where our Steiner points at that bound are (on segments or
inside).

    python3 Testing/Benchmarks/steiner_floor.py --tool build/bin/ruppert-mesh \\
        --venv build/domain-venv [--angle 20] [--only TEXT,...] [--per-input]

Printed (Markdown): per class and overall, the geometric means of CDT / Triangle
and ours / Triangle, and the share of our triangles that the Steiner points
bring (what removal or better placement can act on), split between points on
segments and free points. A point on a segment adds one triangle per side,
a free point two: ours = CDT + segment points x (sides) + 2 x free points, so the
CDT is the floor no placement can go under; with an area bound the floor is the
domain's area over the bound when that is more.
"""

import argparse
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "Domain"))
import domain_venv  # noqa: E402
import quality_vs_peers as qvp  # noqa: E402


def cdt_triangles(case):
    """The CDT's triangles, and the floor: the CDT, or with an area bound the
    domain's area over the bound if that is more (no triangle may be larger)."""
    import triangle
    out = triangle.triangulate(qvp.triangle_data(case), "p" + ("" if case.closed else "c") + "Q")
    cdt = len(out["triangles"])
    floor = cdt
    if case.area_bound and case.expected_area:
        floor = max(cdt, case.expected_area / case.area_bound)
    return cdt, floor


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--tool", required=True)
    ap.add_argument("--venv", required=True)
    ap.add_argument("--angle", type=float, default=20.0)
    ap.add_argument("--only")
    ap.add_argument("--per-input", action="store_true")
    ap.add_argument("--in-venv", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if not args.in_venv:
        return domain_venv.run_in_venv(args.venv, __file__, "make the venv with Testing/Domain/domain_venv.py VENV")
    import domain_io
    qvp.domain_io = domain_io
    tool = os.path.abspath(args.tool)
    work = tempfile.mkdtemp(prefix="steiner-floor-")
    ours = qvp.Ours(tool, os.path.join(os.path.dirname(tool), "verify-mesh"), work)
    cases = qvp.load_cases(os.path.join(HERE, "..", "..", "Data"), [p for p in (args.only or "").split(",") if p],
                           work)
    rows = []
    for case in cases:
        if not case.clean:
            continue
        qvp.measure_input_angle(case)
        tri = qvp.run_triangle(case, args.angle)
        mine = ours.run(case, args.angle, None)
        if mine.get("status") != "ok":
            continue
        cdt, floor = cdt_triangles(case)
        rows.append((case.klass, case.name, cdt, tri, mine, floor))
    print(f"# The floor at {args.angle:g} degrees: the CDT against Triangle\n")
    print("| class | inputs | floor / Triangle | ours / Triangle | ours' extra triangles from points on segments "
          "| from free points | Triangle's segment points / free points | ours |")
    print("|---|---|---|---|---|---|---|---|")
    for klass in qvp.CLASSES + ["overall"]:
        sel = [r for r in rows if klass == "overall" or r[0] == klass]
        if not sel:
            continue
        floor = qvp.gmean([r[5] / r[3]["triangles"] for r in sel])
        now = qvp.gmean([r[4]["triangles"] / r[3]["triangles"] for r in sel])
        extra = sum(r[4]["triangles"] - r[2] for r in sel)
        free = sum(2 * r[4]["inside"] for r in sel)
        seg = extra - free
        tseg = sum(r[3]["segment_split"] for r in sel)
        tin = sum(r[3]["inside"] for r in sel)
        oseg = sum(r[4]["segment_split"] for r in sel)
        oin = sum(r[4]["inside"] for r in sel)
        print(f"| {klass} | {len(sel)} | {floor:.3f} | {now:.3f} | {seg / max(1, extra):.0%} | "
              f"{free / max(1, extra):.0%} | {tseg} / {tin} | {oseg} / {oin} |")
    if args.per_input:
        print("\n| input | class | CDT | Triangle | ours | floor / Triangle | ours / Triangle | ours: segment / free points "
              "| Triangle: segment / free points |")
        print("|---|---|---|---|---|---|---|---|---|")
        for klass, name, cdt, tri, mine, floor in rows:
            print(f"| {name} | {klass} | {cdt} | {tri['triangles']} | {mine['triangles']} | "
                  f"{floor / tri['triangles']:.3f} | {mine['triangles'] / tri['triangles']:.3f} | "
                  f"{mine['segment_split']} / {mine['inside']} | {tri['segment_split']} / {tri['inside']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
