// MeshOptionTable.h — the one table of the mesher's options, for every face.
//
// RuppertMesh has six faces: the engine (MeshOptions), the VTK filter
// (vtkRuppertMeshFilter, C++ and pvpython), the ParaView plugin (its XML),
// the tool (ruppert-mesh), ruppertmesh.mesh() and the adapters, and
// ruppertmesh.triangulate() (Triangle's switches). Each spells an option in
// its own way, but the option — its kind, default, range and the names of
// its values — is one thing, and it is written down once, here:
//
//   * the tool builds its command line from it (CommandLine.cxx: ranges,
//     defaults, the names of choices);
//   * the filter's setters clamp to its ranges and its constructor takes its
//     defaults (vtkRuppertMeshFilter.cxx);
//   * ruppertmesh reads it through the binding (_core.option_table()) for
//     its keyword defaults and checks;
//   * the engine checks MeshOptions against it (checkOptions);
//   * Testing/Contract checks the plugin XML (default_values, range and
//     enumeration domains) and every face against it, and fails where one
//     disagrees.
//
// Plain constexpr data with no engine types, so that any face can include
// it and the filter's header can use its values.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

namespace ruppert
{

enum class OptionKind : std::uint8_t
{
  Real,    // a double
  Integer, // a whole number (the range says which)
  Flag,    // on (1) or off (0)
  Choice,  // one of OptionSpec::choices, by name; its value is the filter's enumeration value
  Text,    // a string (a file or array name); empty: none
};

// "real", "integer", "flag", "choice", "text": the kind as --describe and
// ruppertmesh.OPTIONS name it.
constexpr const char* toString(OptionKind kind)
{
  switch (kind)
  {
    case OptionKind::Real:
      return "real";
    case OptionKind::Integer:
      return "integer";
    case OptionKind::Flag:
      return "flag";
    case OptionKind::Choice:
      return "choice";
    case OptionKind::Text:
      return "text";
  }
  return "unknown";
}

// One value of a Choice option.
struct OptionChoice
{
  const char* name;  // on the command line, in Python and in the --stats JSON: "locally-optimal"
  const char* label; // the plugin's EnumerationDomain entry text: "Locally optimal"
  int value;         // the filter's enumeration value (and the plugin's)
  const char* alias; // an older Python spelling still accepted ("" if none)
};

struct OptionSpec
{
  // Its name as ruppertmesh.mesh()'s keyword and the --stats JSON's
  // "options" key.
  const char* key;
  OptionKind kind;
  // The default, a Choice's by value; a Text option's is always empty.
  double defaultValue;
  // The range accepted, inclusive (Real and Integer; Flag 0..1; Choice the
  // values' range).
  double minimum;
  double maximum;
  // The tool's spellings, comma separated ("-q,--min-angle DEG"), "" when the
  // tool has none. A Flag's tool flag flips the default (--no-relocation).
  const char* toolFlags;
  // vtkRuppertMeshFilter's property (Set<name>/Get<name>) and the plugin's
  // XML property of the same name; "" when the filter has none.
  const char* vtkProperty;
  // Triangle's switch for it in ruppertmesh.triangulate() ("" if none).
  const char* triangleSwitch;
  const OptionChoice* choices;
  std::size_t choiceCount;
  // What it means, in a line (the faces' documentation says more).
  const char* meaning;

  constexpr const OptionChoice* begin() const { return choices; }
  constexpr const OptionChoice* end() const { return choices + choiceCount; }
};

namespace option
{

constexpr double kUnbounded = std::numeric_limits<double>::infinity();
// The largest count an Integer option takes where it has no bound of its own
// (2^53: every such count is exact in a double).
constexpr double kLargestCount = 9007199254740992.0;

inline constexpr OptionChoice kDomains[] = {
  { "interior", "Interior", 0, "" },     // inside closed loops of segments, minus holes
  { "hull", "Convex hull", 1, "" },      // the convex hull of the points
  { "box", "Bounding box", 2, "" },      // the paper's bounding square, 3x the input's span
};

inline constexpr OptionChoice kHoleRules[] = {
  { "auto", "Auto", 0, "" },       // seeds for Triangle .poly/.node input, nesting otherwise
  { "nesting", "Nesting", 1, "" }, // loops one deeper are holes (a lake in an island)
  { "seeds", "Seeds", 2, "" },     // Triangle's -p: only hole points make holes
};

inline constexpr OptionChoice kPlacements[] = {
  { "off-center", "Off-center", 0, "" },           // Üngör's off-centers
  { "circumcenter", "Circumcenter", 1, "" },       // Ruppert's paper
  { "locally-optimal", "Locally optimal", 2, "" }, // Erten and Üngör's points
};

inline constexpr OptionChoice kSegmentSplittings[] = {
  { "allowed", "Allowed", 0, "" },
  { "not-on-boundary", "No Steiner points on the boundary", 1, "no-boundary" }, // Triangle's -Y
  { "not-on-segments", "No Steiner points on segments", 2, "none" },            // Triangle's -YY
};

inline constexpr OptionChoice kPlanes[] = {
  { "auto", "Auto", 0, "" }, // an axis plane if a coordinate is constant, else the best fit
  { "xy", "XY", 1, "" },
  { "yz", "YZ", 2, "" },
  { "xz", "XZ", 3, "" },
};

inline constexpr OptionChoice kMeshInputs[] = {
  { "auto", "Auto", 0, "" },                         // a grid, or all-triangle polydata: refine; else constrain-edges
  { "refine", "Refine", 1, "" },                     // Triangle's -r: the cells are the starting mesh
  { "remesh", "Remesh", 2, "" },                     // the same borders, interior vertices dropped
  { "constrain-edges", "Constrain every edge", 3, "" }, // every cell edge a segment (polygons as regions)
};

// clang-format off
inline constexpr OptionSpec MinAngle{ "min_angle", OptionKind::Real, 20.0, 0.0, 45.0,
  "-q,--min-angle DEG", "MinimumAngle", "q", nullptr, 0,
  "smallest angle allowed, degrees (0: no angle bound); converges up to about 40" };
inline constexpr OptionSpec MaxAngle{ "max_angle", OptionKind::Real, 0.0, 0.0, 180.0,
  "--max-angle DEG", "MaximumAngle", "", nullptr, 0,
  "largest angle allowed, degrees, above 60 (0 or 180: none; 90-120 is the useful range)" };
inline constexpr OptionSpec MaxArea{ "max_area", OptionKind::Real, 0.0, 0.0, kUnbounded,
  "-a,--max-area AREA", "MaximumArea", "a", nullptr, 0,
  "largest triangle area (0: none)" };
inline constexpr OptionSpec MaxEdge{ "max_edge", OptionKind::Real, 0.0, 0.0, kUnbounded,
  "--max-edge L", "MaximumEdgeLength", "", nullptr, 0,
  "longest triangle edge (0: none)" };
inline constexpr OptionSpec MaxSteiner{ "max_steiner", OptionKind::Integer, -1.0, -1.0, kLargestCount,
  "-S,--max-steiner N", "MaximumSteinerPoints", "S", nullptr, 0,
  "most Steiner points refinement may insert (-1: no limit)" };
inline constexpr OptionSpec Domain{ "domain", OptionKind::Choice, 0.0, 0.0, 2.0,
  "--domain MODE", "Domain", "c", kDomains, 3,
  "the part of the plane meshed" };
inline constexpr OptionSpec HoleRule{ "hole_rule", OptionKind::Choice, 0.0, 0.0, 2.0,
  "--holes RULE", "HoleDetection", "", kHoleRules, 3,
  "which enclosed faces of the interior are holes" };
inline constexpr OptionSpec Conforming{ "conforming", OptionKind::Flag, 0.0, 0.0, 1.0,
  "--conforming", "ConformingSegments", "D", nullptr, 0,
  "recover segments by splitting them (conforming Delaunay) instead of inserting them as constraints" };
inline constexpr OptionSpec Placement{ "placement", OptionKind::Choice, 2.0, 0.0, 2.0,
  "--placement WHERE", "SteinerPlacement", "", kPlacements, 3,
  "where a skinny triangle is split" };
inline constexpr OptionSpec Relocate{ "relocate", OptionKind::Flag, 1.0, 0.0, 1.0,
  "--no-relocation", "RelocateSteinerPoints", "", nullptr, 0,
  "relocation: a skinny triangle's free Steiner corner is moved instead of a point inserted where that makes "
  "every triangle around it good (fewer triangles, convergence up to 40 degrees)" };
inline constexpr OptionSpec Coarsen{ "coarsen", OptionKind::Flag, 0.0, 0.0, 1.0,
  "--coarsen", "Coarsen", "", nullptr, 0,
  "coarsening after refinement: pairs of free Steiner points merged into one where every bound still holds "
  "(1-2% fewer triangles under an angle bound, ~11% under an area bound, for ~1.8x the instructions)" };
inline constexpr OptionSpec Refine{ "refine", OptionKind::Flag, 1.0, 0.0, 1.0,
  "--no-refine", "Refine", "", nullptr, 0,
  "refinement to the bounds (off: the constrained Delaunay triangulation only)" };
inline constexpr OptionSpec Smooth{ "smooth", OptionKind::Integer, 0.0, 0.0, 100.0,
  "--smooth N", "SmoothingIterations", "", nullptr, 0,
  "sweeps of smoothing of the free Steiner points after refinement (0: off)" };
inline constexpr OptionSpec SegmentSplitting{ "segment_splitting", OptionKind::Choice, 0.0, 0.0, 2.0,
  "--segment-splitting WHICH", "SegmentSplitting", "Y", kSegmentSplittings, 3,
  "which segments refinement may put Steiner points on" };
inline constexpr OptionSpec Threads{ "threads", OptionKind::Integer, 1.0, 1.0, 256.0,
  "-j,--threads N", "NumberOfThreads", "", nullptr, 0,
  "threads for the refinement of a large mesh (1: the serial engine)" };
inline constexpr OptionSpec MaxMemory{ "max_memory", OptionKind::Integer, 0.0, -1.0, kLargestCount,
  "--max-memory SIZE", "MaximumMemory", "", nullptr, 0,
  "refuse a mesh that needs more memory than this (bytes; the filter's property in MB; 0: what is available; "
  "-1: no check)" };
inline constexpr OptionSpec Quadratic{ "quadratic", OptionKind::Flag, 0.0, 0.0, 1.0,
  "--quadratic", "QuadraticTriangles", "o2", nullptr, 0,
  "quadratic triangles: a shared node at every edge's midpoint" };
inline constexpr OptionSpec SizeArray{ "size_array", OptionKind::Text, 0.0, 0.0, 0.0,
  "--size-array NAME", "SizeArrayName", "", nullptr, 0,
  "the point array giving the longest edge wanted near each point (a size field)" };
inline constexpr OptionSpec Trace{ "trace", OptionKind::Text, 0.0, 0.0, 0.0,
  "--trace FILE.csv", "TraceFile", "", nullptr, 0,
  "a CSV file the refinement's progress is written to" };
inline constexpr OptionSpec Plane{ "plane", OptionKind::Choice, 0.0, 0.0, 3.0,
  "", "Plane", "", kPlanes, 4,
  "the plane a 3D input is meshed in" };
inline constexpr OptionSpec PlanarityTolerance{ "planarity_tolerance", OptionKind::Real, 1e-6, 0.0, kUnbounded,
  "", "PlanarityTolerance", "", nullptr, 0,
  "how far from the plane an input point may be, as a fraction of the input's bounding box diagonal" };
inline constexpr OptionSpec OffCenters{ "off_centers", OptionKind::Flag, 1.0, 0.0, 1.0,
  "--circumcenters", "OffCenters", "", nullptr, 0,
  "Steiner points smarter than circumcenters (the older switch; off: Ruppert's circumcenters whatever the "
  "placement says)" };
inline constexpr OptionSpec MeshInput{ "mesh_input", OptionKind::Choice, 0.0, 0.0, 3.0,
  "--mesh-input WHAT", "MeshInput", "", kMeshInputs, 4,
  "what the input's 2D cells mean: a mesh to refine (Triangle's -r) or remesh, or every edge a constraint" };
inline constexpr OptionSpec RegionArray{ "region_array", OptionKind::Text, 0.0, 0.0, 0.0,
  "--region-array NAME", "RegionArrayName", "", nullptr, 0,
  "mesh input: the cell array whose values are regions (empty: Region when there is one; else one region per "
  "connected set of cells)" };
inline constexpr OptionSpec AreaArray{ "area_array", OptionKind::Text, 0.0, 0.0, 0.0,
  "--area-array NAME", "AreaArrayName", "", nullptr, 0,
  "mesh input: the cell array giving each cell's largest triangle area (<= 0: none), Triangle's .area" };
// clang-format on

// Every option, in the order the faces document them.
inline constexpr const OptionSpec* kAll[] = { &MinAngle, &MaxAngle, &MaxArea, &MaxEdge, &MaxSteiner, &Domain,
  &HoleRule, &Conforming, &Placement, &Relocate, &Coarsen, &Refine, &Smooth, &SegmentSplitting, &Threads,
  &MaxMemory, &Quadratic, &SizeArray, &Trace, &Plane, &PlanarityTolerance, &OffCenters, &MeshInput, &RegionArray,
  &AreaArray };

// The choice of `spec` named `name` (or its alias); nullptr if none.
inline const OptionChoice* choiceNamed(const OptionSpec& spec, const char* name)
{
  auto same = [](const char* a, const char* b) {
    for (; *a && *a == *b; ++a, ++b)
    {
    }
    return *a == *b;
  };
  for (const OptionChoice& choice : spec)
  {
    if (same(choice.name, name) || (*choice.alias && same(choice.alias, name)))
    {
      return &choice;
    }
  }
  return nullptr;
}

// The name of `spec`'s choice with `value` (the first choice's when none).
constexpr const char* choiceName(const OptionSpec& spec, int value)
{
  for (const OptionChoice& choice : spec)
  {
    if (choice.value == value)
    {
      return choice.name;
    }
  }
  return spec.choiceCount > 0 ? spec.choices[0].name : "";
}

// value, clamped to spec's range (NaN: the default). The filter's setters.
constexpr double clampToRange(const OptionSpec& spec, double value)
{
  if (value != value)
  {
    return spec.defaultValue;
  }
  return value < spec.minimum ? spec.minimum : (value > spec.maximum ? spec.maximum : value);
}

// Whether value is in spec's range (NaN is not).
constexpr bool inRange(const OptionSpec& spec, double value)
{
  return value >= spec.minimum && value <= spec.maximum;
}

} // namespace option
} // namespace ruppert
