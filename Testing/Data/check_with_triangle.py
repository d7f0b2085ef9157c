#!/usr/bin/env python3
"""check_with_triangle.py - checks that every Data/*.poly means to Shewchuk's
Triangle what its `# area:` header says.

For each .poly file in DATA_DIR, Triangle (the `triangle` package on PyPI, a
wrapper of Triangle 1.6) triangulates the file's vertices and segments with its
hole points and region seeds, and the area of the triangles it keeps is compared
with the header:

- `# closed: yes`: switches `pA` (the PSLG's faces; every face enclosed by
  segments is meshed unless a hole point is in it: Triangle's meaning of a .poly,
  our HoleRule::Seeds);
- `# closed: no`: switches `pcA` (the convex hull: the meaning of our default
  domain for an input without closed loops).

The area must equal `# area:` within 1e-12 relative. The area is summed exactly
(fractions of the doubles Triangle returns), so for a file without crossings it is
the exact area of the domain. A file whose header says `# seeded: every face`
must also give every triangle a nonzero regional attribute (every face of the
domain holds a region seed). `# area-nesting:` (two-surfaces.poly) is the area
under our nesting rule, which Triangle does not have; it is not checked here
(make_inputs.py computes and checks it exactly).

Files listed in SKIP are not given to Triangle, with the reason printed.

Usage: python check_with_triangle.py DATA_DIR
Exit 0 when every file passes; otherwise one line per failure and exit 1.
"""

import glob
import os
import sys
from fractions import Fraction

# A file Triangle cannot mesh goes here, with the reason. None today: Triangle
# meshes crossing-segments.poly too (it splits the crossings, ignores the
# duplicate vertex and the zero-length and repeated segments).
SKIP = {}

TOLERANCE = 1e-12


def read_poly(path):
    """(header {key: text}, vertices, segments, holes, regions) of a .poly file."""
    header = {}
    rows = []
    with open(path, encoding="ascii") as f:
        for line in f:
            text = line.strip()
            if text.startswith("#"):
                body = text[1:].strip()
                key, sep, value = body.partition(":")
                if sep and key in ("area", "area-nesting", "closed", "seeded"):
                    header[key] = value.strip()
                continue
            text = text.split("#", 1)[0].split()
            if text:
                rows.append(text)
    at = 0

    def take(count, width):
        nonlocal at
        out = [rows[at + i][1:1 + width] for i in range(count)]
        at += count
        return out

    nv = int(rows[at][0]); at += 1
    vertices = [[float(v) for v in r] for r in take(nv, 2)]
    ns = int(rows[at][0]); at += 1
    segments = [[int(v) for v in r] for r in take(ns, 2)]
    nh = int(rows[at][0]); at += 1
    holes = [[float(v) for v in r] for r in take(nh, 2)]
    regions = []
    if at < len(rows):
        nr = int(rows[at][0]); at += 1
        regions = [[float(v) for v in r] for r in take(nr, 4)]
    return header, vertices, segments, holes, regions


def triangle_area(path):
    """(area as a Fraction, triangle count, triangles without a regional attribute)."""
    import numpy
    import triangle

    header, vertices, segments, holes, regions = read_poly(path)
    data = {"vertices": numpy.array(vertices, dtype=float)}
    if segments:
        data["segments"] = numpy.array(segments, dtype=numpy.int32)
    if holes:
        data["holes"] = numpy.array(holes, dtype=float)
    if regions:
        data["regions"] = numpy.array(regions, dtype=float)
    switches = "pA" if header.get("closed") == "yes" else "pcA"
    out = triangle.triangulate(data, switches)
    points = out.get("vertices")
    triangles = out.get("triangles")
    if triangles is None or points is None:
        return header, Fraction(0), 0, 0
    exact = [(Fraction(float(x)), Fraction(float(y))) for x, y in points]
    twice = Fraction(0)
    for a, b, c in triangles:
        (ax, ay), (bx, by), (cx, cy) = exact[a], exact[b], exact[c]
        twice += (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    attributes = out.get("triangle_attributes")
    unseeded = 0
    if attributes is not None and len(attributes):
        unseeded = int((attributes[:, 0] == 0).sum())
    elif regions:
        unseeded = len(triangles)
    return header, abs(twice) / 2, len(triangles), unseeded


def main():
    if len(sys.argv) != 2:
        print("usage: check_with_triangle.py DATA_DIR")
        return 2
    files = sorted(glob.glob(os.path.join(sys.argv[1], "*.poly")))
    if not files:
        print(f"no .poly files in {sys.argv[1]}")
        return 1
    failures = 0
    for path in files:
        name = os.path.basename(path)
        if name in SKIP:
            print(f"skip {name}: {SKIP[name]}")
            continue
        header, area, count, unseeded = triangle_area(path)
        if "area" not in header:
            print(f"FAIL {name}: no '# area:' header")
            failures += 1
            continue
        expected = Fraction(float(header["area"]))
        relative = abs(area - expected) / max(abs(expected), Fraction(1, 10 ** 300))
        ok = relative <= TOLERANCE
        seeded_ok = header.get("seeded") != "every face" or unseeded == 0
        status = "ok  " if ok and seeded_ok else "FAIL"
        extra = f", {unseeded} triangles outside every region seed" if header.get("seeded") == "every face" else ""
        print(f"{status} {name}: Triangle {float(area)!r} ({count} triangles{extra}), "
              f"header {float(expected)!r}, relative difference {float(relative):.3g}")
        failures += not (ok and seeded_ok)
    total = len(files) - sum(1 for f in files if os.path.basename(f) in SKIP)
    print(f"{total - failures} passed, {failures} failed, {len(files) - total} skipped")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
