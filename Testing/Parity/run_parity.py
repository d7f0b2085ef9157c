#!/usr/bin/env python3
"""run_parity.py - the same inputs through RuppertMesh's six faces give the
same mesh (issue 20; ctest Parity.Defaults and Parity.Options).

    python3 run_parity.py --venv VENV --tool ruppert-mesh --filter ruppert-parity-filter
        --pvpython pvpython --plugin RuppertMesh.so --verifier verify-mesh
        --data DATA_DIR --work DIR [--sets NAME,...] [--inputs NAME,...]

Any Python starts it; it runs itself again under VENV's (Testing/Python/
python_venv.py: the pip package and numpy). The faces:
  tool         ruppert-mesh INPUT OUT.vtk (binary legacy VTK), one process per mesh
  filter       vtkRuppertMeshFilter in a C++ pipeline (ParityFilter.cxx), one process
  plugin       paraview.simple.RuppertMesh in pvpython    } paraview_faces.py,
  vtk          ruppertmesh.vtk.mesh(polydata) in pvpython } one pvpython
  mesh         ruppertmesh.mesh(points, segments, holes, regions, ...), here
  triangulate  ruppertmesh.triangulate(read_poly(...), 'p...'), here
parity_cases.py holds the inputs, the option sets and each face's spelling.

Comparison, per case (input x option set), of every face against the tool:
  points     the vertices the triangles use, as a set of (x, y) doubles,
             bit for bit (every face hands the engine the same doubles and
             none transforms them: the filter's XY plane is u = x, v = y
             exactly, and input points come through unchanged), and z = 0;
  triangles  the set of triangles, each as its three corners' coordinates
             in counter-clockwise order starting at the smallest corner, bit
             for bit: the same triangles with the same orientation whatever
             the numbering.
A difference fails the case, with the counts and the largest distance in
ulps of the points that differ. Whether the raw arrays (the numbering) are
also identical between faces is printed as information.

Every case's mesh goes through Testing/Verifier's verify-mesh once, from one
face (the faces take turns): the input's segments as chains of edges, the
angle bound (not for hull and no-boundary-steiner, whose bound may be out of
reach next to the protected or hull edges), the maximum area and angle, and
the area the input file states for its rule and domain.

Exit 0 when every face made every mesh it can spell and all agree and verify;
1 otherwise; 77 ("SKIPPED: ...") when the venv's ruppertmesh is not there.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import time
import xml.etree.ElementTree as ElementTree

HERE = os.path.dirname(os.path.abspath(__file__))


def _in_venv():
    """Runs this script again under --venv's Python unless this is it; 77 when
    that venv has no ruppertmesh (Python.Venv was skipped)."""
    venv = sys.argv[sys.argv.index("--venv") + 1] if "--venv" in sys.argv[:-1] else None
    if venv is None or os.path.realpath(sys.prefix) == os.path.realpath(venv):
        return
    python = os.path.join(venv, "bin", "python")
    if not os.path.exists(os.path.join(venv, "ruppertmesh-source.sha256")) or not os.path.exists(python):
        print("SKIPPED: no venv with ruppertmesh at %s (Python.Venv was skipped)" % venv)
        sys.exit(77)
    sys.stdout.flush()
    os.execv(python, [python, os.path.abspath(__file__)] + sys.argv[1:])


_in_venv()
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "Domain"))
import parity_cases as cases  # noqa: E402

try:
    import numpy as np
    import ruppertmesh
except ImportError as error:
    print("SKIPPED: this Python has no numpy or ruppertmesh (%s); run it with the venv's" % error)
    sys.exit(77)
import domain_io  # noqa: E402


def header(path):
    """The '# key: value' lines of a .poly file."""
    out = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"#\s*([A-Za-z][\w-]*)\s*:\s*(.*)$", line.strip())
            if m:
                out.setdefault(m.group(1), m.group(2).strip())
    return out


def vtp_bounds(path):
    """(xmin, xmax, ymin, ymax) of an ASCII .vtp's points (for the area bound only)."""
    root = ElementTree.parse(path).getroot()
    values = np.array(root.find(".//Points/DataArray").text.split(), dtype=np.float64).reshape(-1, 3)
    return values[:, 0].min(), values[:, 0].max(), values[:, 1].min(), values[:, 1].max()


class Input:
    def __init__(self, name, path):
        self.name, self.path = name, path
        self.is_poly = path.endswith(".poly")
        self.tri = ruppertmesh.read_poly(path) if self.is_poly else None
        self.header = header(path) if self.is_poly else {"area": "9.0"}
        if self.is_poly:
            v = self.tri["vertices"]
            self.bounds = (v[:, 0].min(), v[:, 0].max(), v[:, 1].min(), v[:, 1].max())
        else:
            self.bounds = vtp_bounds(path)
        self.graph = None  # for .vtp: (points, segments) from pvpython

    def arrays(self):
        """(points, segments, holes, regions) as the array faces get them."""
        if self.is_poly:
            t = self.tri
            return (t["vertices"], t.get("segments"), t.get("holes"), t.get("regions"))
        return self.graph[0], self.graph[1], None, None

    def expected_area(self, options):
        if options.get("domain", "interior") != "interior":
            return None
        rule = options.get("hole_rule", "seeds" if self.is_poly else "nesting")
        text = self.header.get("area-nesting", self.header.get("area")) if rule == "nesting" else self.header.get("area")
        return None if text is None else float(text)


class Case:
    def __init__(self, source, set_name, options):
        self.input, self.set_name = source, set_name
        self.options = cases.resolve(options, source.bounds)
        self.tag = "%s--%s" % (os.path.splitext(source.name)[0], set_name)
        self.spelling = {
            "tool": cases.tool_args(self.options),
            "filter": cases.filter_properties(self.options),
            "plugin": cases.filter_properties(self.options),
            "mesh": cases.mesh_kwargs(self.options, source.is_poly),
            "triangulate": cases.triangulate_switches(self.options),
            "vtk": cases.mesh_kwargs(self.options, source.is_poly),
        }
        self.meshes = {}   # face -> (points (n, 3), triangles (m, 3))
        self.errors = {}   # face -> message

    def output(self, work, face, extension):
        return os.path.join(work, "meshes", "%s--%s.%s" % (self.tag, face, extension))


def run_tool(args, case):
    path = case.output(args.work, "tool", "vtk")
    command = [args.tool, case.input.path, path, "--quiet"] + case.spelling["tool"]
    done = subprocess.run(command, capture_output=True, text=True, timeout=120)
    if done.returncode != 0:
        case.errors["tool"] = "exit %d: %s" % (done.returncode, done.stderr.strip()[-300:])
        return
    case.meshes["tool"] = domain_io.read_legacy_vtk(path)


def run_filter(args, all_cases):
    jobs = os.path.join(args.work, "filter-jobs.txt")
    with open(jobs, "w") as f:
        for case in all_cases:
            settings = " ".join("%s=%r" % item for item in case.spelling["filter"].items())
            f.write("%s %s %s\n" % (case.input.path, case.output(args.work, "filter", "vtk"), settings))
    done = subprocess.run([args.filter, jobs], capture_output=True, text=True, timeout=300)
    failed = set(re.findall(r"^ruppert-parity-filter: \S+ (\S+)", done.stderr, re.M))
    for case in all_cases:
        path = case.output(args.work, "filter", "vtk")
        if path in failed or not os.path.exists(path):
            case.errors["filter"] = "the driver failed: %s" % done.stderr.strip()[-300:]
        else:
            case.meshes["filter"] = domain_io.read_legacy_vtk(path)


def run_paraview(args, all_cases, inputs):
    jobs = []
    for source in inputs.values():
        if not source.is_poly:
            jobs.append({"face": "graph", "input": source.path,
                         "output": os.path.join(args.work, "meshes", source.name + ".graph.npz")})
    for case in all_cases:
        jobs.append({"face": "plugin", "input": case.input.path, "options": case.spelling["plugin"],
                     "output": case.output(args.work, "plugin", "npz")})
        jobs.append({"face": "vtk", "input": case.input.path, "options": case.spelling["vtk"],
                     "output": case.output(args.work, "vtk", "npz")})
    path = os.path.join(args.work, "paraview-jobs.json")
    with open(path, "w") as f:
        json.dump(jobs, f)
    for job in jobs:
        if os.path.exists(job["output"]):
            os.remove(job["output"])
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    done = subprocess.run([args.pvpython, os.path.join(HERE, "paraview_faces.py"), args.plugin, args.venv_site, path],
                          capture_output=True, text=True, timeout=600, env=env)
    print(done.stdout.strip())
    if done.returncode != 0:
        print("pvpython failed (exit %d):\n%s" % (done.returncode, done.stderr[-2000:]))
    for source in inputs.values():
        if not source.is_poly:
            graph_path = os.path.join(args.work, "meshes", source.name + ".graph.npz")
            if os.path.exists(graph_path):
                graph = np.load(graph_path)
                source.graph = (graph["points"], graph["segments"])
    for case in all_cases:
        for face in ("plugin", "vtk"):
            out = case.output(args.work, face, "npz")
            if not os.path.exists(out):
                case.errors[face] = "pvpython wrote nothing"
                continue
            data = np.load(out)
            if "error" in data:
                case.errors[face] = str(data["error"])
            else:
                case.meshes[face] = (data["points"], data["triangles"])


def run_python_faces(case):
    points, segments, holes, regions = case.input.arrays()
    try:
        result = ruppertmesh.mesh(points, segments, holes, regions, **case.spelling["mesh"])
        case.meshes["mesh"] = (result.points, result.triangles.astype(np.int64))
    except Exception as error:
        case.errors["mesh"] = "%s: %s" % (type(error).__name__, error)
    switches = case.spelling["triangulate"]
    if switches is None:
        return
    if case.input.is_poly:
        tri = dict(case.input.tri)
    else:
        tri = {"vertices": points, "segments": segments}
    try:
        out = ruppertmesh.triangulate(tri, switches)
        case.meshes["triangulate"] = (out["vertices"], out["triangles"].astype(np.int64))
    except Exception as error:
        case.errors["triangulate"] = "%s: %s" % (type(error).__name__, error)


# --- comparison -------------------------------------------------------------

def canonical(mesh):
    """(used points as sorted (k, 2) uint64 bit rows, triangles as sorted
    (m, 6) uint64 rows of corner bits, CCW from the smallest corner, the
    largest |z|)."""
    points, triangles = mesh
    points = np.asarray(points, dtype=np.float64)
    z = float(np.abs(points[:, 2]).max()) if points.shape[1] == 3 and len(points) else 0.0
    xy = np.ascontiguousarray(points[:, :2])
    triangles = np.asarray(triangles, dtype=np.int64)
    used = np.unique(triangles)
    bits = xy.view(np.uint64).reshape(-1, 2)
    # Rank the points by (x, y) value, so that the starting corner does not
    # depend on the numbering.
    order = np.lexsort((xy[:, 1], xy[:, 0]))
    rank = np.empty(len(xy), dtype=np.int64)
    rank[order] = np.arange(len(xy))
    r = rank[triangles]
    start = np.argmin(r, axis=1)
    rows = np.arange(len(triangles))
    rotated = np.stack([triangles[rows, (start + k) % 3] for k in range(3)], axis=1)
    corners = bits[rotated].reshape(-1, 6)
    corner_values = xy[rotated].reshape(-1, 6)
    tri_order = np.lexsort(corner_values.T[::-1])
    used_points = bits[used]
    used_order = np.lexsort((xy[used][:, 1], xy[used][:, 0]))
    return used_points[used_order], corners[tri_order], z


def ulps(a_bits, b_bits):
    """Largest distance in ulps between two equal-shape arrays of float64 bits
    (same sign assumed; inf when signs differ)."""
    a = a_bits.view(np.float64)
    b = b_bits.view(np.float64)
    if np.any(np.signbit(a) != np.signbit(b)):
        return float("inf")
    return int(np.abs(a_bits.astype(np.int64) - b_bits.astype(np.int64)).max()) if a.size else 0


def compare(reference, other):
    """None when the meshes are the same, else what differs."""
    pa, ta, za = reference
    pb, tb, zb = other
    problems = []
    if zb != 0.0:
        problems.append("points off the plane z = 0 (|z| up to %r)" % zb)
    if len(pa) != len(pb) or len(ta) != len(tb):
        sa = {tuple(r) for r in pa}
        sb = {tuple(r) for r in pb}
        problems.append("%d vs %d vertices (%d only in the reference, %d only here), %d vs %d triangles"
                        % (len(pa), len(pb), len(sa - sb), len(sb - sa), len(ta), len(tb)))
    elif not np.array_equal(pa, pb):
        differ = np.any(pa != pb, axis=1)
        problems.append("%d of %d vertices differ, by up to %s ulp" % (differ.sum(), len(pa), ulps(pa[differ], pb[differ])))
    elif not np.array_equal(ta, tb):
        problems.append("the same vertices, but %d of %d triangles differ"
                        % (np.any(ta != tb, axis=1).sum(), len(ta)))
    return "; ".join(problems) or None


def comparator_self_check(case):
    """The comparison is not vacuous: the tool's mesh of the case against
    itself with one Steiner point moved by one ulp in x, with one triangle's
    orientation flipped, and with one triangle dropped. Returns a problem or None."""
    points, triangles = case.meshes["tool"]
    reference = canonical((points, triangles))
    if compare(reference, canonical((points, triangles))) is not None:
        return "comparator self-check: a mesh differs from itself"
    moved = np.array(points, dtype=np.float64)
    k = len(moved) - 1
    moved[k, 0] = np.nextafter(moved[k, 0], np.inf)
    flipped = np.array(triangles)
    flipped[0] = flipped[0, ::-1]
    for what, mesh in (("a point moved by one ulp", (moved, triangles)), ("a triangle flipped", (points, flipped)),
                       ("a triangle dropped", (points, triangles[1:]))):
        if compare(reference, canonical(mesh)) is None:
            return "comparator self-check: %s is not seen" % what
    return None


def verify(args, case, face):
    points, triangles = case.meshes[face]
    source = case.input
    in_points, segments, holes, _ = source.arrays()
    opts = case.options
    min_angle = opts.get("min_angle", 20.0)
    if opts.get("domain", "interior") != "interior" or opts.get("split_segments", "allowed") != "allowed":
        min_angle = 0.0
    expected = source.expected_area(opts)
    path = os.path.join(args.work, "verify", "%s--%s.verify.txt" % (case.tag, face))
    domain_io.write_verify_file(path, np.asarray(points)[:, :2], triangles, np.asarray(in_points),
                                np.asarray(segments if segments is not None else np.zeros((0, 2)), dtype=np.int64),
                                np.asarray(holes if holes is not None else np.zeros((0, 2))),
                                min_angle=min_angle, expected_area=expected, area_tolerance=1e-9)
    with open(path, "a") as f:
        if opts.get("max_area"):
            f.write("max-area %r\n" % opts["max_area"])
        if opts.get("max_angle"):
            f.write("max-angle %r\n" % opts["max_angle"])
    done = subprocess.run([args.verifier, path], capture_output=True, text=True, timeout=120)
    summary, area, rel, failures = domain_io.parse_verify_output(done.stdout)
    if done.returncode == 0:
        os.remove(path)
        return None
    return "verify-mesh (%s's mesh) exit %d: %s %s" % (face, done.returncode, summary, "; ".join(failures[:3]) or
                                                       done.stderr.strip())


def main():
    parser = argparse.ArgumentParser()
    for name in ("venv", "tool", "filter", "pvpython", "plugin", "verifier", "data", "work"):
        parser.add_argument("--" + name, required=True)
    parser.add_argument("--sets", default=",".join(cases.OPTION_SETS))
    parser.add_argument("--inputs", default="")
    args = parser.parse_args()
    import sysconfig
    args.venv_site = sysconfig.get_paths()["purelib"]
    for folder in ("meshes", "verify", "inputs"):
        os.makedirs(os.path.join(args.work, folder), exist_ok=True)
    begin = time.time()

    paths = {name: os.path.join(args.data, name) for name in cases.DATA_INPUTS}
    paths.update(cases.make_random_inputs(os.path.join(args.work, "inputs")))
    wanted = [w for w in args.inputs.split(",") if w]
    inputs = {name: Input(name, path) for name, path in paths.items() if not wanted or name in wanted}
    sets = [s for s in args.sets.split(",") if s]
    all_cases = [Case(source, s, cases.OPTION_SETS[s]) for source in inputs.values() for s in sets]
    print("%d inputs x %d option sets (%s) = %d cases, 6 faces" % (len(inputs), len(sets), ", ".join(sets),
                                                                  len(all_cases)))
    timings = {}

    start = time.time()
    run_paraview(args, all_cases, inputs)
    timings["pvpython (plugin, vtk)"] = time.time() - start
    start = time.time()
    for case in all_cases:
        run_tool(args, case)
    timings["tool"] = time.time() - start
    start = time.time()
    run_filter(args, all_cases)
    timings["filter"] = time.time() - start
    start = time.time()
    for case in all_cases:
        run_python_faces(case)
    timings["mesh, triangulate"] = time.time() - start

    start = time.time()
    failures = 0
    checked = next((c for c in all_cases if "tool" in c.meshes), None)
    problem = comparator_self_check(checked) if checked else "no tool mesh at all"
    if problem:
        print("FAIL " + problem)
        failures += 1
    else:
        print("comparator self-check (%s): one ulp, a flipped and a dropped triangle are all seen" % checked.tag)
    raw_same = {}
    not_spelled = {}
    for index, case in enumerate(all_cases):
        lines = []
        for face, message in case.errors.items():
            lines.append("%s failed: %s" % (face, message))
        if "tool" in case.meshes:
            reference = canonical(case.meshes["tool"])
            for face in cases.FACES[1:]:
                if face not in case.meshes:
                    if face == "triangulate" and case.spelling["triangulate"] is None:
                        not_spelled.setdefault(case.set_name, True)
                    continue
                problem = compare(reference, canonical(case.meshes[face]))
                if problem:
                    lines.append("%s differs from tool: %s" % (face, problem))
        # The faces take turns at the verifier.
        faces_here = [f for f in cases.FACES if f in case.meshes]
        if faces_here:
            face = faces_here[index % len(faces_here)]
            problem = verify(args, case, face)
            if problem:
                lines.append(problem)
        # Information: which faces number the points and triangles alike.
        for a in case.meshes:
            for b in case.meshes:
                if a < b:
                    (pa, ta), (pb, tb) = case.meshes[a], case.meshes[b]
                    same = (np.asarray(pa).shape[0] == np.asarray(pb).shape[0]
                            and np.array_equal(np.asarray(pa)[:, :2], np.asarray(pb)[:, :2])
                            and np.array_equal(np.asarray(ta), np.asarray(tb)))
                    raw_same.setdefault((a, b), []).append(same)
        n = len(case.meshes["tool"][1]) if "tool" in case.meshes else -1
        status = "FAIL" if lines else "ok"
        print("%-4s %-45s %6d triangles, faces %s" % (status, case.tag, n, ",".join(sorted(case.meshes))))
        for line in lines:
            print("       " + line)
        failures += bool(lines)
    timings["compare, verify"] = time.time() - start

    print("numbering (raw points and triangle arrays identical), over the cases both faces made:")
    for (a, b), values in sorted(raw_same.items()):
        print("  %-11s = %-11s %d of %d" % (a, b, sum(values), len(values)))
    if not_spelled:
        print("triangulate has no switches for: %s" % ", ".join(sorted(not_spelled)))
    print("time: %s; total %.1f s" % (", ".join("%s %.1f s" % item for item in timings.items()), time.time() - begin))
    print("%d passed, %d failed" % (len(all_cases) - min(failures, len(all_cases)), failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
