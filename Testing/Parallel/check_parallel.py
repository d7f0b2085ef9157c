"""pvpython: checks the pieces parallel_case.py wrote under MPI against the
reference run on one process.

    pvpython check_parallel.py SERIAL_DIR PARALLEL_DIR EXPECTED_AREA MIN_ANGLE GHOSTS exact|close

EXPECTED_AREA is a number, or "loop": the input is one closed loop of
segments, whose area is computed here by walking it (shoelace). Checks
(RUPPERT_VERIFY_MESH names the independent verifier):
  * every rank ran without error, and saw the same number of ranks;
  * every triangle is in exactly one piece as its own (vtkGhostType 0);
  * "exact" (the input pieces together are the reference input, as when one
    rank reads a file): the own cells together are the reference mesh, bit
    for bit (compared by exact point coordinates), and GlobalIds are the
    reference's point ids. "parts" (refinement in parts, one per rank): the
    own cells together are the reference mesh made with as many threads, bit
    for bit; the numbering is the parts' own. "close" (a source that computes the points on
    its piece boundaries once per piece, not always bit for bit alike, e.g.
    Sphere -> Slice): the union is a mesh of the pieces' input as the ranks
    gathered it, with the reference's area to 1e-9 and its triangle count
    to 3%;
  * balance: own triangle counts within 10% of the mean (to one triangle);
  * GlobalIds: a point's global id names the same coordinates bit for bit
    on every piece (interface points agree);
  * with GHOSTS > 0: each piece holds every triangle sharing a point with its
    own ones, as ghost cells (owned by another piece);
  * the union, rebuilt through GlobalIds, passes the independent verifier
    against the reference input: a valid mesh, every input segment a chain
    of edges, the angle bound, the area EXPECTED_AREA.
"""

import glob
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Plugin"))

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TRIANGLE, vtkPolyData, vtkUnstructuredGrid
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader

import plugin_test_support as support

serial_dir, parallel_dir, expected_area, min_angle, ghosts, mode = sys.argv[1:7]
min_angle, ghosts = float(min_angle), int(ghosts)
exact = mode in ("exact", "parts")
same_numbering = mode == "exact"
failures = support.Failures()


def read(path, reader_class):
    reader = reader_class()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def status(path):
    values, errors = {}, []
    with open(path) as stream:
        for line in stream:
            key, _, value = line.strip().partition(" ")
            if key == "error":
                errors.append(value)
            else:
                values[key] = int(value)
    return values, errors


def triangle_key(grid, c):
    cell = grid.GetCell(c)
    return tuple(sorted(repr(grid.GetPoint(cell.GetPointId(k))) for k in range(cell.GetNumberOfPoints())))


def loop_area(polydata):
    """Area of the one closed loop the input's segments form (points joined
    by coordinates), by walking it: half the sum of the cross products."""
    neighbours = {}
    for c in range(polydata.GetNumberOfCells()):
        cell = polydata.GetCell(c)
        ids = [polydata.GetPoint(cell.GetPointId(k))[:2] for k in range(cell.GetNumberOfPoints())]
        for a, b in zip(ids, ids[1:]):
            if a != b:
                neighbours.setdefault(a, set()).add(b)
                neighbours.setdefault(b, set()).add(a)
    if not neighbours or any(len(n) != 2 for n in neighbours.values()):
        return float("nan")
    start = next(iter(neighbours))
    previous, current, twice = None, start, 0.0
    for _ in range(len(neighbours)):
        following = next(n for n in sorted(neighbours[current]) if n != previous)
        twice += current[0] * following[1] - following[0] * current[1]
        previous, current = current, following
    return abs(0.5 * twice) if current == start else float("nan")


def gathered_input(directory):
    """The ranks' input pieces appended in rank order, the ends of one
    piece's lines that lie within 1e-6 of the size of an end of a lower
    piece's lines moved onto it: how the filter joins the seams of a source
    computed piece by piece (vtkRuppertDistributed.cxx), written again here."""
    pieces = [read(path, vtkXMLPolyDataReader) for path in
              sorted(glob.glob(os.path.join(directory, "input-*.vtp")), key=lambda p: int(p.split("-")[-1][:-4]))]
    append = vtkAppendPolyData()
    for piece in pieces:
        append.AddInputData(piece)
    append.Update()
    whole = vtkPolyData()
    whole.DeepCopy(append.GetOutput())
    bounds = whole.GetBounds()
    tolerance = 1e-6 * math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))
    ends, first = [], 0
    for index, piece in enumerate(pieces):
        degree = {}
        for c in range(piece.GetNumberOfCells()):
            cell = piece.GetCell(c)
            ids = [cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())]
            for a, b in zip(ids, ids[1:]):
                degree[a] = degree.get(a, 0) + 1
                degree[b] = degree.get(b, 0) + 1
        ends += [(index, first + p) for p, d in sorted(degree.items()) if d == 1]
        first += piece.GetNumberOfPoints()
    points = whole.GetPoints()
    for i, (piece_i, point_i) in enumerate(ends):
        for piece_j, point_j in ends:
            if piece_j >= piece_i:
                break
            if 0 < math.dist(points.GetPoint(point_i), points.GetPoint(point_j)) <= tolerance:
                points.SetPoint(point_i, points.GetPoint(point_j))
                break
    return whole


serial = read(os.path.join(serial_dir, "piece-0.vtu"), vtkXMLUnstructuredGridReader)
source = read(os.path.join(serial_dir, "input-0.vtp"), vtkXMLPolyDataReader)
seed_kind = source.GetPointData().GetArray("SeedKind")
gathered = gathered_input(parallel_dir)
expected_area = loop_area(gathered) if expected_area == "loop" else float(expected_area)
failures.check(expected_area == expected_area, "the expected area is known (%r)" % expected_area)
if not exact:
    reference_area = loop_area(source)
    failures.check(abs(expected_area - reference_area) <= 1e-9 * reference_area,
                   "the gathered input encloses the reference's area %.17g (got %.17g)" % (reference_area, expected_area))
reference = {triangle_key(serial, c): c for c in range(serial.GetNumberOfCells())}
failures.check(len(reference) == serial.GetNumberOfCells() > 0, "the reference mesh has distinct triangles")

ranks = len(glob.glob(os.path.join(parallel_dir, "status-*.txt")))
failures.check(ranks >= 2, "%d ranks wrote their pieces" % ranks)
own_counts, seen, point_of_id, union_cells = [], {}, {}, []
pieces_own, pieces_ghost = [], []
union = vtkUnstructuredGrid()
for rank in range(ranks):
    values, errors = status(os.path.join(parallel_dir, "status-%d.txt" % rank))
    failures.check(values.get("ranks") == ranks and not errors,
                   "rank %d: ran as one of %d ranks without error (%s)" % (rank, ranks, errors[:2]))
    piece = read(os.path.join(parallel_dir, "piece-%d.vtu" % rank), vtkXMLUnstructuredGridReader)
    ghost_array = piece.GetCellData().GetArray("vtkGhostType")
    global_ids = piece.GetPointData().GetGlobalIds()
    if not failures.check(global_ids is not None and global_ids.GetName() == "GlobalIds",
                          "rank %d: point GlobalIds set as the GlobalIds attribute" % rank):
        continue
    mismatched = 0
    for p in range(piece.GetNumberOfPoints()):
        gid = global_ids.GetValue(p)
        if gid in point_of_id and point_of_id[gid] != piece.GetPoint(p):
            mismatched += 1
        point_of_id[gid] = piece.GetPoint(p)
        if same_numbering and (not (0 <= gid < serial.GetNumberOfPoints()) or serial.GetPoint(gid) != piece.GetPoint(p)):
            mismatched += 1
    failures.check(mismatched == 0, "rank %d: every point's GlobalIds names the same coordinates bit for bit on "
                   "every piece%s (%d differ)" % (rank, " and in the reference" if exact else "", mismatched))
    own, ghost_cells = set(), set()
    for c in range(piece.GetNumberOfCells()):
        key = triangle_key(piece, c)
        is_ghost = ghost_array is not None and ghost_array.GetValue(c) != 0
        (ghost_cells if is_ghost else own).add(key)
        if not is_ghost:
            failures.check(key not in seen, "triangle %s is own to rank %d and to rank %s" % (key, rank, seen.get(key)))
            seen[key] = rank
            cell = piece.GetCell(c)
            union_cells.append([global_ids.GetValue(cell.GetPointId(k)) for k in range(3)])
    own_counts.append(len(own))
    if exact:
        failures.check(own <= set(reference) and ghost_cells <= set(reference),
                       "rank %d: every triangle is a triangle of the reference mesh" % rank)
    pieces_own.append(own)
    pieces_ghost.append((ghost_array is not None, ghost_cells))

if exact:
    failures.check(set(seen) == set(reference),
                   "the pieces' own triangles are the reference mesh: %d of %d, %d extra" %
                   (len(set(seen) & set(reference)), len(reference), len(set(seen) - set(reference))))
else:
    failures.check(abs(len(seen) - len(reference)) <= 0.03 * len(reference),
                   "the union has %d triangles, within 3%% of the reference's %d" % (len(seen), len(reference)))
if ghosts > 0:
    # The ghost layer: every triangle of the union sharing a point with an own one.
    for rank, (own, (has_array, ghost_cells)) in enumerate(zip(pieces_own, pieces_ghost)):
        own_points = {k for key in own for k in key}
        wanted = {key for key in seen if key not in own and any(k in own_points for k in key)}
        failures.check(has_array and ghost_cells == wanted,
                       "rank %d: one layer of ghost cells, the %d triangles around its own (got %d)" %
                       (rank, len(wanted), len(ghost_cells)))
if own_counts:
    mean = sum(own_counts) / len(own_counts)
    failures.check(max(own_counts) - min(own_counts) <= max(1.0, 0.1 * mean),
                   "balanced: own triangles per rank %s" % own_counts)
union_points = vtkPoints()
union_points.SetDataTypeToDouble()
union_points.SetNumberOfPoints(max(point_of_id) + 1 if point_of_id else 0)
for gid, xyz in point_of_id.items():
    union_points.SetPoint(gid, xyz)
union.SetPoints(union_points)
for corners in union_cells:
    union.InsertNextCell(VTK_TRIANGLE, 3, corners)
union.GetFieldData().ShallowCopy(serial.GetFieldData())
support.verify(failures, union, gathered, "the union of the pieces", expected_area, min_angle)
print("pieces: %d ranks, own triangles %s, reference %d" % (ranks, own_counts, len(reference)))
failures.exit()
