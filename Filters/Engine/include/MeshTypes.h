// MeshTypes.h — the vocabulary of the RuppertMesh engine: what goes in
// (MeshInput, MeshOptions and the choices it offers: DomainMode, HoleRule,
// SegmentMode, SteinerPlacement, SegmentSplitting), what comes out
// (MeshOutput, MeshStats, VertexKind, Refusal), the callbacks, and the errors
// (InputError, TooLarge, Aborted).
//
// The pipeline (RuppertMesher.h, generateMesh) takes and returns these, and
// every engine part below it (Constraints.h, Domain.h, Refinement.h, ...)
// works in them: the parts include this header, never the pipeline's, so the
// pipeline is the only place that knows about all of them. Plain data and the
// standard library only: no VTK, flat arrays indexed by 32-bit integers.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ruppert
{

// Which part of the plane is meshed.
enum class DomainMode : std::uint8_t
{
  // Triangles enclosed by closed loops of segments, minus the holes that the
  // HoleRule finds (nesting of loops and/or hole points). Faces holding a
  // region seed are kept even where nesting would make a hole. An input
  // without any closed loop meshes its convex hull, with a warning.
  Interior = 0,
  // The convex hull of all input points.
  ConvexHull = 1,
  // The paper's basic algorithm: a bounding square of side 3x the input's
  // span, centred on the input, everything inside kept.
  BoundingBox = 2,
};

// Which enclosed faces are holes in DomainMode::Interior (Domain.h has the
// geometry and pictures in words).
enum class HoleRule : std::uint8_t
{
  // Nesting by connected components of the segment graph: the faces of one
  // component (regions sharing borders) share one depth, 1 + the depth of the
  // face that contains the component (the outside has depth 0); odd depths
  // are meshed, even depths are holes (a lake in an island, a glyph's
  // counter). Hole points remove their face too.
  Nesting = 0,
  // Triangle's meaning of a .poly file (-p): every face enclosed by segments
  // is meshed; only hole points make holes.
  Seeds = 1,
  // Only the faces holding a region seed are meshed (each with its seed's
  // attribute and area bound). The parts of a parallel run are given so.
  RegionSeedsOnly = 2,
};

// How input segments enter the triangulation.
enum class SegmentMode : std::uint8_t
{
  // Inserted as constraints of a constrained Delaunay triangulation.
  Constrained = 0,
  // Recovered by splitting segments that are missing or encroached until every
  // subsegment is a Delaunay edge (the paper's conforming variant).
  Conforming = 1,
};

// Where an output vertex came from.
enum class VertexKind : std::uint8_t
{
  Input = 0,               // an input point (after merging duplicates)
  SegmentSplit = 1,        // a Steiner point inserted on a subsegment
  TriangleSplit = 2,       // a Steiner point splitting a triangle (off-center or circumcenter)
  SegmentIntersection = 3, // where two input segments cross
  BoundingBoxCorner = 4,   // a corner of the bounding square (DomainMode::BoundingBox)
};

// Where a skinny triangle is split.
enum class SteinerPlacement : std::uint8_t
{
  // Üngör's off-center (A. Üngör, "Off-centers: A new type of Steiner points
  // for computing size-optimal quality-guaranteed Delaunay triangulations",
  // LATIN 2004 / CGTA 2009): on the bisector of the shortest edge, no farther
  // from it than the apex of the triangle that meets the angle bound, the
  // circumcenter when that is nearer. Same guarantees, far fewer points.
  OffCenter = 0,
  // The paper's choice: always the circumcenter.
  Circumcenter = 1,
  // Erten and Üngör's locally optimal Steiner point ("Quality triangulations
  // with locally optimal Steiner points", SIAM J. Sci. Comput. 31(3), 2009;
  // their aCute mesher): of the points in the petal of the shortest edge
  // (where the new point sees that edge under at least the angle bound), the
  // one farthest from every existing vertex. The circumcenter and the
  // off-center are the cases where that point lies on the edge's Voronoi
  // edge; otherwise it is a Voronoi vertex or where a Voronoi edge leaves the
  // petal. New edges stay long, so refinement converges at 36-40 degrees
  // where off-centers stop near 34. See SteinerPoints.h. The default:
  // measured on Data/ (quality bound only), 0.83x the off-centers' triangles
  // at 30 degrees and 0.74x at 33.
  LocallyOptimal = 2,
};

// Why a split was refused during refinement (MeshStats::firstRefusals).
enum class RefusalCause : std::uint8_t
{
  // The subsegment or circumradius is below the resolution limit (2^-40 of
  // the input's span, or 2^6 ulps of its coordinates).
  ResolutionLimit = 0,
  // The new point's cavity is not a valid fan: the point would see one of
  // its new triangles inverted after rounding (thin, nearly flat fans).
  ThinFan = 1,
  // A split point on the domain's boundary rounds outside the domain.
  BoundaryRounding = 2,
};

// One refused split, where it happened (input coordinates).
struct Refusal
{
  double x = 0.0;
  double y = 0.0;
  RefusalCause cause = RefusalCause::ResolutionLimit;
};

// A sample of the refinement's progress (MeshOptions::trace): Ruppert's
// Fig. 19 is the minimum angle against the Steiner points inserted.
struct TraceSample
{
  std::uint64_t steinerPoints = 0;   // inserted so far (segment and triangle splits)
  std::uint32_t triangles = 0;       // live triangles of the domain now
  double minAngleDegrees = 0.0;      // smallest angle over them now
  std::uint64_t encroachedQueue = 0; // subsegments waiting to be split
  std::uint64_t badQueue = 0;        // bad triangles waiting
};
using TraceCallback = std::function<void(const TraceSample&)>;

// Which segments refinement may split (Triangle's -Y and -YY). Protected
// subsegments keep exactly the vertices the input gives them (its points and
// crossings), so two meshes can share a boundary vertex for vertex. A point
// that would encroach a protected subsegment (or is hidden behind one) is not
// inserted, so triangles next to protected subsegments may stay below the
// bounds: the cost is reported (MeshStats, warnings).
enum class SegmentSplitting : std::uint8_t
{
  Allowed = 0,
  // No Steiner point on the domain's boundary: subsegments with the mesh on
  // one side only (the outer boundary and the boundaries of holes).
  NoBoundarySplits = 1,
  // No Steiner point on any segment.
  NoSegmentSplits = 2,
};

// A seed point marking the face of the PSLG it lies in as a region with an
// attribute and, optionally, its own maximum triangle area.
struct RegionSeed
{
  double x = 0.0;
  double y = 0.0;
  double attribute = 0.0;
  double maxArea = 0.0; // <= 0: no region-specific area bound
};

struct MeshInput
{
  std::vector<double> points;          // x0, y0, x1, y1, ...
  std::vector<std::uint32_t> segments; // a0, b0, a1, b1, ... (indices into points)
  std::vector<double> holes;           // x0, y0, ... : hole seeds
  std::vector<RegionSeed> regions;
  // Empty, or one flag per segment: 1 = never split (it keeps exactly the
  // vertices the input gives it, as SegmentSplitting::NoSegmentSplits does
  // for all segments). The interfaces between the parts of a parallel run.
  std::vector<std::uint8_t> protectedSegments;
};

// Called now and then during long runs with a fraction in [0, 1] (a best
// estimate during refinement) and a phase name. Return false to abort: the
// engine then throws ruppert::Aborted and returns no partial output.
using ProgressCallback = std::function<bool(double fraction, const char* phase)>;

struct MeshOptions
{
  double minAngleDegrees = 20.0;   // 0 disables the angle criterion
  double maxArea = 0.0;            // <= 0: off
  double maxEdgeLength = 0.0;      // longest edge bound (CGAL's size bound); <= 0: off
  std::int64_t maxSteinerPoints = -1; // < 0: unlimited
  DomainMode domain = DomainMode::Interior;
  HoleRule holes = HoleRule::Nesting; // DomainMode::Interior only
  SegmentMode segmentMode = SegmentMode::Constrained;
  bool refine = true;              // false: stop after the (constrained) Delaunay triangulation
  // Also hand back MeshOutput::inputTriangulation, the constrained Delaunay
  // triangulation of the input as it stands before the domain is carved and
  // refined (ruppertmesh interpolates Triangle's vertex attributes on it).
  bool keepInputTriangulation = false;
  SteinerPlacement placement = SteinerPlacement::LocallyOptimal; // for skinny triangles
  // Before a skinny triangle is split, move one of its corners instead when
  // that corner is a free Steiner point and every triangle around it then
  // meets the bounds (Relocation.cxx). Fewer points at every bound (0.95x at
  // 30 degrees on Data/, 0.69x at 38) and convergence at 40 degrees; false
  // gives plain insertion (Ruppert's algorithm with the chosen placement).
  bool relocateSteinerPoints = true;
  // After refinement, pairs of free Steiner points merged into one where
  // every bound still holds (EdgeContraction.cxx), with or without
  // relocation. Off by default: on the square with a hole at 30 degrees
  // (100 k and 1 M triangles) 1-2% fewer triangles where the angle bound
  // sets the count, ~11% where an area bound does, for +79% instructions.
  bool coarsen = false;
  // Sweeps of smoothing after refinement (0: off). Only free Steiner points
  // (VertexKind::TriangleSplit, no constrained edge at them) move, toward
  // their optimal-Delaunay (ODT) position or their neighbours' centroid, and
  // a move is kept only if it raises the smallest angle around the point,
  // does not lower the sum of its triangles' minimum angles, and keeps the
  // bounds: the minimum and the mean minimum angle never go down. Same
  // triangles; the mesh may no longer be exactly Delaunay. See Smoothing.h.
  int smoothingIterations = 0;
  SegmentSplitting splitting = SegmentSplitting::Allowed; // not with SegmentMode::Conforming
  // A size field: the longest edge wanted for a triangle whose centroid is at
  // (x, y) (input coordinates); <= 0 or NaN there: no bound. Applied with the
  // other bounds (a triangle is oversized when its longest edge exceeds it);
  // the angle bound grades the mesh smoothly between regions of different
  // size. Empty: none.
  std::function<double(double x, double y)> sizeField;
  // An area field: the largest area wanted for a triangle whose centroid is
  // at (x, y) (input coordinates); <= 0 or NaN there: no bound. Applied with
  // maxArea and the regions' bounds (the smallest holds). Per-triangle area
  // bounds of a mesh being refined (Triangle's -ra) are this field with the
  // bound of the old triangle containing the point. May be called from
  // several threads at once (threads > 1). Empty: none.
  std::function<double(double x, double y)> areaField;
  // Memory. Before refining, the engine estimates the triangles the size
  // bounds ask for (MeshEstimate.h: the area, edge, region and size field
  // bounds over the carved domain, on the low side) and throws TooLarge when
  // that many need more than this many bytes. 0 (default): the memory the
  // machine has available (Linux: MemAvailable in /proc/meminfo; no check
  // where that cannot be read); < 0: no check. Memory running out anyway
  // ends in TooLarge too, never in a crash.
  std::int64_t maxMemoryBytes = 0;
  // Peak bytes per output triangle that check counts; <= 0: the engine's own
  // (kEngineBytesPerTriangle, 60). Callers that copy the mesh into bigger
  // structures give theirs (vtkRuppertMeshFilter: its output grid).
  double bytesPerTriangle = 0.0;
  // Threads for the refinement (ParallelMesher.h): 1 is the serial engine;
  // N > 1 refines N parts of a coarse mesh at once when the size bounds ask
  // for a large mesh. Deterministic for a given N.
  int threads = 1;
  // Maximum angle bound in degrees (aCute's); 0 (default) or >= 180: off.
  // A triangle with an angle above it is bad and is split like a skinny one
  // (a free corner moved first), at an input corner too: a corner a triangle
  // spans is below 180 degrees and can be cut. Every triangle has an
  // angle of 60 or more, so a bound at or below 60 is an InputError; 90-120
  // is the useful range (no obtuse triangles at 90).
  double maxAngleDegrees = 0.0;
  // Called after each of the first 4096 insertions and then after every
  // 1/256 growth of the Steiner point count; empty: off (a pass over the
  // mesh per sample: for plots, not production runs). Serial engine only
  // (threads > 1 traces nothing).
  TraceCallback trace;
  ProgressCallback progress;       // may be empty; called from the calling thread only
};

// The minimum angle of each triangle, summarised.
struct AngleDistribution
{
  // Triangles by their minimum angle in 5-degree bins: [0, 5), [5, 10), ...,
  // [55, 60].
  static constexpr int kBins = 12;
  static constexpr double kBinDegrees = 5.0;
  std::array<std::uint32_t, kBins> histogram{};
  double minAngleDegrees = 0.0;     // smallest angle of the mesh
  double meanMinAngleDegrees = 0.0; // mean over triangles of their smallest angle
  // Triangles whose minimum angle is below `degrees` (a multiple of 5).
  std::uint32_t trianglesBelow(double degrees) const
  {
    std::uint32_t n = 0;
    for (int i = 0; i < kBins && (i + 1) * kBinDegrees <= degrees; ++i)
    {
      n += histogram[i];
    }
    return n;
  }
};

struct MeshStats
{
  // Input as given and what the repair step did to it.
  std::uint32_t inputVertices = 0;
  std::uint32_t inputSegments = 0;
  std::uint32_t mergedDuplicatePoints = 0;
  std::uint32_t droppedZeroLengthSegments = 0;
  std::uint32_t droppedRepeatedSegments = 0;
  std::uint32_t segmentIntersections = 0;  // crossing points inserted
  std::uint32_t pointsSplittingSegments = 0; // input points found inside segments
  std::uint32_t closedLoopFaces = 0;       // faces of the PSLG kept in Interior mode
  HoleRule holeRule = HoleRule::Nesting;   // the rule applied (MeshOptions::holes)
  std::uint32_t holesFromNesting = 0;      // faces removed because of loop nesting (HoleRule::Nesting)
  std::uint32_t holesFromSeeds = 0;        // faces removed by hole points

  // Output.
  std::uint32_t outputVertices = 0;
  std::uint32_t triangles = 0;
  std::uint32_t segmentSplitVertices = 0;
  std::uint32_t triangleSplitVertices = 0;
  std::uint32_t intersectionVertices = 0;
  std::uint64_t steinerPoints = 0; // segment splits + triangle splits
  double minAngleDegrees = 0.0;    // over all output triangles
  double maxAngleDegrees = 0.0;
  // Triangles left below the angle bound because their small angle is fixed
  // by the input (two segments meeting at a small input angle) or, with
  // SegmentSplitting other than Allowed, by segments that may not be split.
  std::uint32_t trianglesBelowBoundAtSmallInputAngles = 0;
  // SegmentSplitting: Steiner points dropped because such a segment hid them.
  std::uint64_t pointsRefusedAtProtectedSegments = 0;
  // MeshOptions::relocateSteinerPoints: Steiner points moved instead of a
  // point inserted (counts moves; a point can move more than once).
  std::uint64_t relocations = 0;
  // MeshOptions::coarsen: free Steiner points removed after refinement, a
  // pair of them replaced by one where every bound still holds
  // (EdgeContraction.cxx).
  std::uint64_t removedSteinerPoints = 0;
  // Triangles left above MeshOptions::maxAngleDegrees (0 without a maximum
  // angle bound). In a converged run only skinny ones at input angles below
  // the minimum angle bound: an input corner above the bound is split.
  std::uint32_t trianglesAboveMaxAngleAtInputAngles = 0;
  // Splits refinement refused, by cause (RefusalCause), and where the first
  // few happened (at most kRecordedRefusals). A refusal is not a failure:
  // converged says whether a triangle was left below the bounds.
  std::uint64_t refusedAtResolutionLimit = 0;
  std::uint64_t refusedThinFan = 0;
  std::uint64_t refusedBoundaryRounding = 0;
  static constexpr std::size_t kRecordedRefusals = 8;
  std::vector<Refusal> firstRefusals;
  // True when every triangle meets the bounds except those whose small angle
  // the input makes (a corner in a wedge between segments narrower than the
  // bound; trianglesBelowBoundAtSmallInputAngles counts them); false when
  // refinement stopped at the Steiner budget or the internal limit, or left a
  // triangle below the bounds anywhere else, next to segments that may not be
  // split included (then a warning says how many and where the first is).
  bool converged = true;
  // The triangles the size bounds asked for, estimated before refinement
  // (MeshEstimate.h; 0 without size bounds or refinement).
  double estimatedTriangles = 0.0;
  double seconds = 0.0;

  // Smoothing (MeshOptions::smoothingIterations > 0; all zero otherwise).
  AngleDistribution anglesBeforeSmoothing; // the refined mesh
  AngleDistribution anglesAfterSmoothing;  // the output mesh
  std::uint32_t smoothingFreeVertices = 0; // vertices allowed to move
  std::uint32_t smoothedVertices = 0;      // of those, moved at least once
  std::uint64_t smoothingMoves = 0;        // moves accepted over all sweeps
  std::uint32_t smoothingSweeps = 0;       // sweeps run (stops early when nothing moves)
  double smoothingSeconds = 0.0;

  // Refinement in parts (MeshOptions::threads > 1, ParallelMesher.h): the CPU
  // seconds of each step on the thread that ran it, in order. part -1: a
  // step on the calling thread alone; part p >= 0: part p's share of a step
  // all parts run at once. The two-thread time as the machine would give it
  // unloaded is the sum over steps of the largest share (serial + the
  // slowest part). Empty for the serial engine; no face reports it.
  struct Phase
  {
    const char* step; // "split check", "coarse mesh", ..., "parts", "repair", "union"
    int part;
    double cpuSeconds;
  };
  std::vector<Phase> phases;
};

struct MeshOutput
{
  std::vector<double> points;             // x0, y0, ... (input points come through exactly)
  std::vector<std::uint32_t> triangles;   // v0, v1, v2 per triangle, counter-clockwise
  std::vector<VertexKind> vertexKinds;    // one per output point
  std::vector<double> triangleRegion;     // region attribute per triangle (0 if none)
  // Mesh edges lying on input segments: pairs of output vertex ids, and for
  // each pair the index of the input segment (as given in MeshInput) it is on.
  std::vector<std::uint32_t> segmentEdges;
  std::vector<std::uint32_t> segmentEdgeInputSegment;
  // For every input point, the output vertex it became (merged duplicates map
  // to the same vertex); kNoVertex for points outside the meshed domain.
  std::vector<std::uint32_t> inputPointToVertex;
  // With MeshOptions::keepInputTriangulation (serial runs: threads 1): the
  // constrained Delaunay triangulation of the input points and segments,
  // before carving and refinement. Its vertices are the input points (merged
  // duplicates once) and the segments' crossing points; its triangles, in
  // the engine's order, counter-clockwise, cover the domain and, in
  // DomainMode::ConvexHull and without a closed loop, the convex hull
  // (elsewhere the hull's pockets may be missing: they lie outside the domain).
  struct InputTriangulation
  {
    std::vector<double> points;           // x, y per vertex (input points bit for bit)
    std::vector<std::uint32_t> triangles; // 3 vertex ids each
    std::vector<std::uint32_t> inputPoint; // per vertex: the first input point at it; kNoVertex: a crossing
  } inputTriangulation;
  std::vector<std::string> warnings;
  MeshStats stats;
};

constexpr std::uint32_t kNoVertex = 0xffffffffu;

// Bad input (NaN coordinates, indices out of range, degenerate input): the
// message is one line naming the point or segment.
class InputError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

// A request that cannot fit: before refinement, the triangles the size
// bounds ask for need more memory than MeshOptions::maxMemoryBytes allows (or
// more than the 32-bit indices hold); during the run, memory ran out. The
// message is one line with the estimate or the count reached. An InputError,
// so callers that report bad input report this too.
class TooLarge : public InputError
{
public:
  using InputError::InputError;
};

// The progress callback asked to stop.
class Aborted : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

const char* toString(DomainMode mode);
const char* toString(HoleRule rule); // "nesting", "seeds", "region-seeds-only"
const char* toString(VertexKind kind);
const char* toString(SteinerPlacement placement); // "off-center", "circumcenter", "locally-optimal"
const char* toString(RefusalCause cause);         // "resolution-limit", "thin-fan", "boundary-rounding"

} // namespace ruppert
