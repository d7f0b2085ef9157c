"""parity_cases.py - the inputs and option sets of the parity suite (issue 20)
and how each of the six faces spells an option set.

Standard library only: run_parity.py (the venv's Python) and
paraview_faces.py (pvpython) both import it.

An option set is a dict of ruppertmesh.mesh() keywords (the engine's options
by their Python names). Each face gets it in its own spelling:

  tool         ruppert-mesh's options (-q, -a, --placement, ...)
  filter       vtkRuppertMeshFilter's properties (the C++ driver ParityFilter.cxx)
  plugin       the same names as paraview.simple.RuppertMesh properties
  mesh         ruppertmesh.mesh() keywords
  triangulate  a switch string of PyPI triangle's interface, or None where
               Triangle's switches cannot say it (placement, relocation,
               coarsening, smoothing, a maximum angle, the nesting rule)
  vtk          ruppertmesh.vtk.mesh() keywords (those of mesh())

An option not in the set is not given at all, so each face uses its own
default: the "defaults" set gives none, and is all faces' defaults.

Domain semantics. A .poly file means Triangle's -p: every enclosed face is
meshed and only hole points make holes. ruppert-mesh (--holes auto), the
filter and the plugin (HoleDetection Auto, via the reader's InputFormat) and
ruppertmesh.triangulate('p...') apply it by themselves; ruppertmesh.mesh()
and ruppertmesh.vtk.mesh() take arrays and cannot see where they came from
(their default is nesting), so their spelling of a .poly case adds
hole_rule='seeds' unless the set names a rule: that is "auto" said in their
words. For .vtp input every face's default is nesting, except
triangulate('p'), which is always seeds (the .vtp used here meshes the same
under both).
"""

import math
import os
import random

# Data/ inputs: Triangle .poly files, and one VTK polydata of polygons.
DATA_INPUTS = [
    "letter-a.poly",               # a hole point
    "square-with-holes.poly",      # three holes by hole points
    "lake-like.poly",              # the largest (3008 segments, small input angles)
    "map-enclaves.poly",           # shared borders, an enclave, region seeds
    "dangling-and-isolated.poly",  # dangling segments, isolated points (one outside)
    "two-surfaces.poly",           # the one file whose faces differ between the hole rules
    "crossing-segments.poly",      # input repair: crossings, duplicates, zero-length segments
    "random-pslg-2.poly",          # make_inputs.py's random polygon with a hole
    "grid-3x3.vtp",                # nine VTK polygons sharing edges
]

# Random PSLGs made here with fixed seeds (make_random_inputs).
RANDOM_SEEDS = {"random-star-hole-s7.poly": 7, "random-crossings-s11.poly": 11}

# name -> ruppertmesh.mesh() keywords. max_area "auto": a round number near
# 1/300 of the input's bounding box area (area_bound), the same double for
# every face. Every set but "defaults" names its min_angle, so that it does
# not depend on the faces' defaults agreeing.
OPTION_SETS = {
    "defaults": {},
    "q20": {"min_angle": 20.0},
    "q30-area": {"min_angle": 30.0, "max_area": "auto"},
    "off-center": {"min_angle": 30.0, "steiner": "off-center"},
    "hull": {"min_angle": 20.0, "domain": "hull"},
    "box": {"min_angle": 20.0, "domain": "box"},
    "max-angle-110": {"min_angle": 20.0, "max_angle": 110.0},
    "no-relocation": {"min_angle": 30.0, "relocate": False},
    "coarsen": {"min_angle": 30.0, "coarsen": True},
    "smooth-5": {"min_angle": 25.0, "smooth": 5},
    "nesting": {"min_angle": 20.0, "hole_rule": "nesting"},
    "no-boundary-steiner": {"min_angle": 20.0, "split_segments": "no-boundary"},
    "conforming": {"min_angle": 20.0, "conforming": True},
}

FACES = ["tool", "filter", "plugin", "mesh", "triangulate", "vtk"]

_PLACEMENTS = {"off-center": 0, "circumcenter": 1, "locally-optimal": 2}
_DOMAINS = {"interior": 0, "hull": 1, "box": 2}
_HOLE_RULES = {"nesting": 1, "seeds": 2}
_SPLITS = {"allowed": 0, "no-boundary": 1, "none": 2}
_TOOL_SPLITS = {"no-boundary": "--no-boundary-steiner", "none": "--no-segment-steiner"}


def area_bound(bounds):
    """A round max_area near 1/300 of the bounding box (xmin, xmax, ymin, ymax)."""
    box = (bounds[1] - bounds[0]) * (bounds[3] - bounds[2])
    return float("%.1g" % (box / 300.0))


def resolve(options, bounds):
    """The option set with "auto" values made numbers."""
    out = dict(options)
    if out.get("max_area") == "auto":
        out["max_area"] = area_bound(bounds)
    return out


def tool_args(options):
    args = []
    for key, value in options.items():
        if key == "min_angle":
            args += ["-q", repr(value)]
        elif key == "max_area":
            args += ["-a", repr(value)]
        elif key == "max_angle":
            args += ["--max-angle", repr(value)]
        elif key == "steiner":
            args += ["--placement", value]
        elif key == "domain":
            args += ["--domain", value]
        elif key == "hole_rule":
            args += ["--holes", value]
        elif key == "relocate":
            args += [] if value else ["--no-relocation"]
        elif key == "coarsen":
            args += ["--coarsen"] if value else []
        elif key == "smooth":
            args += ["--smooth", str(value)]
        elif key == "conforming":
            args += ["--conforming"] if value else []
        elif key == "split_segments":
            args += [_TOOL_SPLITS[value]] if value != "allowed" else []
        else:
            raise KeyError(key)
    return args


def filter_properties(options):
    """vtkRuppertMeshFilter property -> number (the plugin's property names too)."""
    props = {}
    for key, value in options.items():
        if key == "min_angle":
            props["MinimumAngle"] = value
        elif key == "max_area":
            props["MaximumArea"] = value
        elif key == "max_angle":
            props["MaximumAngle"] = value
        elif key == "steiner":
            props["SteinerPlacement"] = _PLACEMENTS[value]
        elif key == "domain":
            props["Domain"] = _DOMAINS[value]
        elif key == "hole_rule":
            props["HoleDetection"] = _HOLE_RULES[value]
        elif key == "relocate":
            props["RelocateSteinerPoints"] = int(bool(value))
        elif key == "coarsen":
            props["Coarsen"] = int(bool(value))
        elif key == "smooth":
            props["SmoothingIterations"] = int(value)
        elif key == "conforming":
            props["ConformingSegments"] = int(bool(value))
        elif key == "split_segments":
            props["SegmentSplitting"] = _SPLITS[value]
        else:
            raise KeyError(key)
    return props


def mesh_kwargs(options, is_poly):
    """ruppertmesh.mesh() / ruppertmesh.vtk.mesh() keywords; see the module
    docstring for hole_rule on .poly input."""
    kwargs = dict(options)
    if is_poly and "hole_rule" not in kwargs:
        kwargs["hole_rule"] = "seeds"
    return kwargs


def triangulate_switches(options):
    """Triangle's switches for the set, or None where they cannot say it.
    Without an angle Triangle's q (no number) is its default bound, 20
    degrees, which is what the other faces' default must be."""
    s = "p"
    for key, value in options.items():
        if key == "min_angle":
            continue
        if key == "max_area":
            s += "a%r" % value
        elif key == "domain" and value == "hull":
            s += "c"
        elif key == "conforming" and value:
            s += "D"
        elif key == "split_segments" and value in ("no-boundary", "none"):
            s += "Y" if value == "no-boundary" else "YY"
        elif key == "hole_rule" and value == "seeds":
            pass
        else:
            return None
    q = options.get("min_angle")
    return s + ("q" if q is None else ("q%r" % q if q > 0 else ""))


# --- random inputs -------------------------------------------------------

def _star(rng, cx, cy, radius, count, wobble):
    """A star-shaped polygon about (cx, cy): count vertices at increasing angles."""
    angles = sorted(rng.uniform(0.0, 2.0 * math.pi) for _ in range(count))
    return [(cx + radius * (1.0 - wobble * rng.random()) * math.cos(a),
             cy + radius * (1.0 - wobble * rng.random()) * math.sin(a)) for a in angles]


def _shoelace(loop):
    return 0.5 * sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(loop, loop[1:] + loop[:1]))


def random_star_hole(seed):
    """A star polygon of 40 vertices about (5, 5), radius 5, with a star hole of
    16 vertices (radius at most 1.5) and its hole point at the centre, and 6
    isolated points in the annulus. Returns (vertices, segments, holes, area,
    area under nesting): the hole is one by nesting too."""
    rng = random.Random(seed)
    outer = _star(rng, 5.0, 5.0, 5.0, 40, 0.35)
    inner = _star(rng, 5.0, 5.0, 1.5, 16, 0.3)
    vertices = outer + inner
    segments = [(i, (i + 1) % 40) for i in range(40)] + [(40 + i, 40 + (i + 1) % 16) for i in range(16)]
    for _ in range(6):
        a, r = rng.uniform(0, 2 * math.pi), rng.uniform(2.2, 3.0)
        vertices.append((5.0 + r * math.cos(a), 5.0 + r * math.sin(a)))
    area = abs(_shoelace(outer)) - abs(_shoelace(inner))
    return vertices, segments, [(5.0, 5.0)], area, area


def random_crossings(seed):
    """The square [0, 10]^2 with 7 random segments inside it (which cross one
    another: the engine splits them at the crossings) and 5 isolated points.
    Returns (vertices, segments, holes, area, area under nesting): NaN, not
    known here (loops the crossings close are holes by nesting)."""
    rng = random.Random(seed)
    vertices = [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)]
    segments = [(0, 1), (1, 2), (2, 3), (3, 0)]
    for _ in range(7):
        k = len(vertices)
        vertices += [(rng.uniform(1, 9), rng.uniform(1, 9)), (rng.uniform(1, 9), rng.uniform(1, 9))]
        segments.append((k, k + 1))
    for _ in range(5):
        vertices.append((rng.uniform(0.5, 9.5), rng.uniform(0.5, 9.5)))
    return vertices, segments, [], 100.0, float("nan")


def write_poly(path, vertices, segments, holes, comments):
    out = ["# " + c for c in comments]
    out.append("%d 2 0 0" % len(vertices))
    out += ["%d %r %r" % (k, x, y) for k, (x, y) in enumerate(vertices)]
    out.append("%d 0" % len(segments))
    out += ["%d %d %d" % (k, a, b) for k, (a, b) in enumerate(segments)]
    out.append("%d" % len(holes))
    out += ["%d %r %r" % (k, x, y) for k, (x, y) in enumerate(holes)]
    out.append("0")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def make_random_inputs(folder):
    """Writes the random PSLGs into folder; {file name: path}."""
    os.makedirs(folder, exist_ok=True)
    paths = {}
    for name, seed in RANDOM_SEEDS.items():
        maker = random_star_hole if name.startswith("random-star-hole") else random_crossings
        vertices, segments, holes, area, area_nesting = maker(seed)
        path = os.path.join(folder, name)
        write_poly(path, vertices, segments, holes,
                   ["%s: %s, seed %d (Testing/Parity/parity_cases.py)" % (name, " ".join(maker.__doc__.split(".")[0].split()), seed),
                    "area: %r" % area, "area-nesting: %r" % area_nesting])
        paths[name] = path
    return paths
