#!/usr/bin/env python3
"""Fingerprints of the meshes ruppert-mesh makes: one line per (input, option
set) with the triangle count and a SHA-256 of the points, the triangles and
the vertex kinds, bit for bit. For refactorings that must not change a mesh:

    python3 Testing/Benchmarks/mesh_fingerprints.py --tool OLD/bin/ruppert-mesh > before.txt
    python3 Testing/Benchmarks/mesh_fingerprints.py --tool NEW/bin/ruppert-mesh > after.txt
    diff before.txt after.txt

The tool writes legacy .vtk files (binary, big-endian); this script reads the
POINTS, CELLS and VertexKind sections itself, so it needs only Python 3.
"""

import argparse
import hashlib
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Option sets that reach every placement, relocation, smoothing, threads and
# both bounds.
OPTION_SETS = [
    [],
    ["-q", "30"],
    ["-q", "34", "--placement", "off-center"],
    ["-q", "25", "--no-relocation", "--smooth", "3"],
    ["-q", "30", "--max-angle", "110"],
    ["-q", "28", "--placement", "circumcenter", "--domain", "hull"],
]

INPUTS = [
    "letter-a.poly", "lake-like.poly", "square-with-holes.poly", "map-enclaves.poly", "spokes.poly",
    "fig3-polygon.poly", "real-greece.poly", "curved-gear-z30-keyway.poly", "random-pslg-2.poly",
    "dangling-and-isolated.poly", "grid-3x3.vtp",
]


def read_section(data, keyword, start=0):
    """(header line, offset after it) of the first line starting with keyword."""
    position = data.index(b"\n" + keyword, start) + 1
    end = data.index(b"\n", position)
    return data[position:end].decode(), end + 1


def bounding_box_area(path):
    """The area of the bounding box of a .vtk file's points (x, y)."""
    import struct
    data = open(path, "rb").read()
    header, offset = read_section(data, b"POINTS")
    count = int(header.split()[1])
    double = header.split()[2] == "double"
    values = struct.unpack(">%d%s" % (3 * count, "d" if double else "f"),
                           data[offset:offset + 3 * count * (8 if double else 4)])
    xs, ys = values[0::3], values[1::3]
    return (max(xs) - min(xs)) * (max(ys) - min(ys))


def fingerprint(path):
    data = open(path, "rb").read()
    digest = hashlib.sha256()
    header, offset = read_section(data, b"POINTS")
    count = int(header.split()[1])
    width = 8 if header.split()[2] == "double" else 4
    digest.update(data[offset:offset + 3 * count * width])
    header, offset = read_section(data, b"CELLS", offset)
    _, first, second = header.split()
    if header.startswith("CELLS") and "OFFSETS" in data[offset:offset + 40].decode(errors="replace"):
        # VTK 5.1 legacy layout: OFFSETS then CONNECTIVITY arrays.
        connectivity_header, connectivity = read_section(data, b"CONNECTIVITY", offset)
        kind = connectivity_header.split()[1]
        size = 8 if "64" in kind else 4
        digest.update(data[connectivity:connectivity + int(second) * size])
        triangles = int(first) - 1
    else:
        digest.update(data[offset:offset + int(second) * 4])
        triangles = int(first)
    try:
        header, offset = read_section(data, b"VertexKind", offset)
        digest.update(data[offset:offset + count])
    except ValueError:
        pass
    return triangles, digest.hexdigest()[:16]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tool", required=True, help="the ruppert-mesh binary")
    parser.add_argument("--threads", action="store_true",
                        help="also -q 30 -j 2 with an area bound of the input's bounding box / 100 000 (large enough "
                             "a mesh to be refined in two parts)")
    arguments = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        output = os.path.join(scratch, "mesh.vtk")
        for name in INPUTS:
            sets = list(OPTION_SETS)
            for options in sets:
                command = [arguments.tool, os.path.join(ROOT, "Data", name), output, "--quiet"] + options
                run = subprocess.run(command, capture_output=True, text=True)
                label = "%-34s %-48s" % (name, " ".join(options) or "(defaults)")
                if run.returncode != 0:
                    print(label, "exit", run.returncode, run.stderr.strip().splitlines()[-1:])
                    continue
                triangles, digest = fingerprint(output)
                print(label, triangles, digest)
                sys.stdout.flush()
                if arguments.threads and not options:
                    box = bounding_box_area(output)
                    sets.append(["-q", "30", "-a", "%.6g" % (box / 100000.0), "-j", "2"])


if __name__ == "__main__":
    main()
