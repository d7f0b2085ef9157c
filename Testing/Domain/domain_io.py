"""domain_io.py - the files Testing/Domain's tests read and write.

- Triangle's .poly: read_poly (vertices numbered from 0 or 1, attributes and
  boundary markers ignored, '#' comments, the `# key: value` header lines
  kept) and write_poly.
- The legacy VTK file ruppert-mesh writes for OUTPUT.vtk (VTK 9's
  vtkUnstructuredGridWriter, binary: big-endian values, the 5.1 cell layout
  OFFSETS/CONNECTIVITY): read_legacy_vtk returns the points and the
  triangles. Field data arrays before POINTS are skipped by their declared
  size.
- The input of Testing/Verifier's verify-mesh (format at the top of
  verify-mesh.cxx): write_verify_file, and parse_verify_output for what it
  prints.

Standard library and numpy only.
"""

import re

import numpy as np


class PolyFile:
    def __init__(self):
        self.vertices = []  # (x, y) floats
        self.segments = []  # (i, j), 0-based
        self.holes = []     # (x, y)
        self.regions = []   # (x, y, attribute, max_area)
        self.header = {}    # "# key: value" comment lines before the data


def read_poly(path):
    """The .poly file at path as a PolyFile; ValueError when malformed."""
    poly = PolyFile()
    words = []
    with open(path) as f:
        for line in f:
            text = line.strip()
            if text.startswith("#"):
                m = re.match(r"#\s*([A-Za-z][\w-]*)\s*:\s*(.*)$", text)
                if m and not words:
                    poly.header.setdefault(m.group(1), m.group(2).strip())
            body = line.split("#", 1)[0].split()
            if body:
                words.append(body)
    it = iter(words)

    def row():
        try:
            return next(it)
        except StopIteration:
            raise ValueError("%s: unexpected end of file" % path)

    first = row()
    n, attrs, markers = int(first[0]), int(first[2]), int(first[3])
    if n == 0:
        raise ValueError("%s: vertices in a separate .node file are not supported" % path)
    ids = []
    for _ in range(n):
        r = row()
        ids.append(int(r[0]))
        poly.vertices.append((float(r[1]), float(r[2])))
    base = min(ids)
    if sorted(ids) != list(range(base, base + n)):
        raise ValueError("%s: vertex numbers are not consecutive" % path)
    order = {v: k for k, v in enumerate(ids)}
    r = row()
    m = int(r[0])
    for _ in range(m):
        r = row()
        poly.segments.append((order[int(r[1])], order[int(r[2])]))
    r = row()
    for _ in range(int(r[0])):
        r = row()
        poly.holes.append((float(r[1]), float(r[2])))
    try:
        r = next(it)
    except StopIteration:
        return poly
    for _ in range(int(r[0])):
        r = row()
        attribute = float(r[3]) if len(r) > 3 else 0.0
        max_area = float(r[4]) if len(r) > 4 else -1.0
        poly.regions.append((float(r[1]), float(r[2]), attribute, max_area))
    del attrs, markers
    return poly


def write_poly(path, vertices, segments, holes=(), regions=(), comments=()):
    """Vertices numbered from 0; coordinates written with repr (exact doubles)."""
    out = ["# " + c for c in comments]
    out.append("%d 2 0 0" % len(vertices))
    out += ["%d %r %r" % (k, float(x), float(y)) for k, (x, y) in enumerate(vertices)]
    out.append("%d 0" % len(segments))
    out += ["%d %d %d" % (k, a, b) for k, (a, b) in enumerate(segments)]
    out.append("%d" % len(holes))
    out += ["%d %r %r" % (k, float(x), float(y)) for k, (x, y) in enumerate(holes)]
    out.append("%d" % len(regions))
    out += ["%d %r %r %r %r" % (k, float(x), float(y), float(a), float(m)) for k, (x, y, a, m) in enumerate(regions)]
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


# Sizes of the legacy VTK type names a binary file may hold. vtkIdType is
# written as 32-bit int by the legacy writer; the 5.1 cell arrays say
# vtktypeint64 (or vtktypeint32) explicitly.
_VTK_TYPES = {
    "bit": None, "unsigned_char": ">u1", "char": ">i1", "short": ">i2", "unsigned_short": ">u2",
    "int": ">i4", "unsigned_int": ">u4", "long": ">i8", "unsigned_long": ">u8", "float": ">f4",
    "double": ">f8", "vtkIdType": ">i4", "vtktypeint64": ">i8", "vtktypeuint64": ">u8",
    "vtktypeint32": ">i4", "vtktypeuint32": ">u4",
}


class _Reader:
    def __init__(self, data, path):
        self.data, self.pos, self.path = data, 0, path

    def line(self):
        while self.pos < len(self.data) and self.data[self.pos:self.pos + 1] in (b"\n", b"\r", b" ", b"\t"):
            self.pos += 1
        end = self.data.find(b"\n", self.pos)
        if end < 0:
            end = len(self.data)
        text = self.data[self.pos:end].decode("ascii", errors="replace").strip()
        self.pos = end + 1
        return text

    def array(self, count, type_name):
        dtype = _VTK_TYPES.get(type_name)
        if dtype is None:
            raise ValueError("%s: VTK type %r not supported" % (self.path, type_name))
        size = np.dtype(dtype).itemsize * count
        if self.pos + size > len(self.data):
            raise ValueError("%s: truncated %s array" % (self.path, type_name))
        values = np.frombuffer(self.data, dtype=dtype, count=count, offset=self.pos)
        self.pos += size
        return values

    def strings(self, count):
        """A binary vtkStringArray: each string its length (the top two bits
        of the first byte say 1, 2, 4 or 8 big-endian bytes), its bytes, a newline."""
        values = []
        for _ in range(count):
            if self.pos >= len(self.data):
                raise ValueError("%s: truncated string array" % self.path)
            first = self.data[self.pos]
            size = {3: 1, 2: 2, 1: 4, 0: 8}[first >> 6]
            length = int.from_bytes(self.data[self.pos:self.pos + size], "big")
            length &= (1 << (8 * size - 2)) - 1 if size < 8 else (1 << 64) - 1
            self.pos += size
            values.append(self.data[self.pos:self.pos + length].decode("utf-8", errors="replace"))
            self.pos += length
            if self.data[self.pos:self.pos + 1] == b"\n":
                self.pos += 1
        return values

    def skip_metadata(self):
        """VTK 9 may follow an array with METADATA ... and an empty line."""
        save = self.pos
        if self.line() != "METADATA":
            self.pos = save
            return
        while self.pos < len(self.data):
            end = self.data.find(b"\n", self.pos)
            text = self.data[self.pos:end].strip()
            self.pos = end + 1
            if not text:
                return


def read_legacy_vtk(path):
    """(points as an (n, 3) float array, triangles as an (m, 3) int array)
    of a binary legacy VTK unstructured grid; cells that are not triangles
    (VTK type 5) are an error."""
    with open(path, "rb") as f:
        r = _Reader(f.read(), path)
    if not r.line().startswith("# vtk DataFile Version"):
        raise ValueError("%s: not a legacy VTK file" % path)
    r.line()  # title
    if r.line() != "BINARY":
        raise ValueError("%s: not a binary legacy VTK file" % path)
    if r.line() != "DATASET UNSTRUCTURED_GRID":
        raise ValueError("%s: not an unstructured grid" % path)
    points = offsets = connectivity = types = None
    while r.pos < len(r.data):
        words = r.line().split()
        if not words:
            continue
        key = words[0]
        if key == "FIELD":
            for _ in range(int(words[2])):
                name, ncomp, ntuples, type_name = r.line().split()
                if type_name == "string":
                    r.strings(int(ncomp) * int(ntuples))
                else:
                    r.array(int(ncomp) * int(ntuples), type_name)
                r.skip_metadata()
        elif key == "POINTS":
            points = r.array(3 * int(words[1]), words[2]).astype(float).reshape(-1, 3)
            r.skip_metadata()
        elif key == "CELLS":
            n_offsets, n_conn = int(words[1]), int(words[2])
            w = r.line().split()
            if w[0] != "OFFSETS":
                raise ValueError("%s: legacy cell layout before VTK 9 not supported" % path)
            offsets = r.array(n_offsets, w[1]).astype(np.int64)
            w = r.line().split()
            if w[0] != "CONNECTIVITY":
                raise ValueError("%s: CONNECTIVITY expected" % path)
            connectivity = r.array(n_conn, w[1]).astype(np.int64)
        elif key == "CELL_TYPES":
            types = r.array(int(words[1]), "int")
        elif key in ("CELL_DATA", "POINT_DATA"):
            break
        else:
            raise ValueError("%s: unexpected section %r" % (path, key))
    if points is None or offsets is None or types is None:
        raise ValueError("%s: POINTS, CELLS or CELL_TYPES missing" % path)
    if len(types) != len(offsets) - 1:
        raise ValueError("%s: %d cell types for %d cells" % (path, len(types), len(offsets) - 1))
    if len(types) and (np.any(types != 5) or np.any(np.diff(offsets) != 3)):
        raise ValueError("%s: a cell that is not a triangle" % path)
    triangles = connectivity.reshape(-1, 3) if len(types) else np.zeros((0, 3), dtype=np.int64)
    if triangles.size and (triangles.min() < 0 or triangles.max() >= len(points)):
        raise ValueError("%s: a triangle index out of range" % path)
    return points, triangles


def write_legacy_vtk_lines(path, vertices, segments, title="segments"):
    """An ASCII legacy VTK polydata file: the points and one 2-point line per
    segment (what ruppert-mesh reads as a .vtk input, without seeds)."""
    out = ["# vtk DataFile Version 3.0", title, "ASCII", "DATASET POLYDATA",
           "POINTS %d double" % len(vertices)]
    out += ["%r %r 0" % (float(x), float(y)) for x, y in vertices]
    out.append("LINES %d %d" % (len(segments), 3 * len(segments)))
    out += ["2 %d %d" % (a, b) for a, b in segments]
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def write_verify_file(path, points, triangles, input_points, segments, holes, min_angle=0.0,
                      expected_area=None, area_tolerance=1e-12, require_all_segments=True):
    """The verify-mesh input (Testing/Verifier/verify-mesh.cxx); doubles by repr."""
    out = ["points %d" % len(points)]
    out += ["%r %r" % (float(p[0]), float(p[1])) for p in points]
    out.append("triangles %d" % len(triangles))
    out += ["%d %d %d" % (int(t[0]), int(t[1]), int(t[2])) for t in triangles]
    out.append("input-points %d" % len(input_points))
    out += ["%r %r" % (float(x), float(y)) for x, y in input_points]
    out.append("input-segments %d" % len(segments))
    out += ["%d %d" % (a, b) for a, b in segments]
    out.append("holes %d" % len(holes))
    out += ["%r %r" % (float(x), float(y)) for x, y in holes]
    out.append("min-angle %r" % float(min_angle))
    if expected_area is not None:
        out.append("expected-area %r" % float(expected_area))
        out.append("area-tolerance %r" % float(area_tolerance))
    out.append("require-all-segments %d" % (1 if require_all_segments else 0))
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def parse_verify_output(text):
    """(summary line, area, relative difference or None, failure lines)."""
    lines = text.splitlines()
    summary = lines[0] if lines else ""
    area = rel = None
    for line in lines:
        m = re.match(r"area (\S+) expected (\S+) relative-difference (\S+)$", line)
        if m:
            area = float(m.group(1))
            rel = None if m.group(3) == "nan" else float(m.group(3))
    failures = [l.strip() for l in lines if l.startswith("  ")]
    return summary, area, rel, failures
