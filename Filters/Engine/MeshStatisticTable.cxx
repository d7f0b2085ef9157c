// MeshStatisticTable.cxx — the rows; see the header.
#include "MeshStatisticTable.h"

#include "RuppertMesher.h"

namespace ruppert
{

namespace
{

StatisticValue number(double value)
{
  StatisticValue v;
  v.number = value;
  return v;
}

StatisticValue text(const char* value)
{
  StatisticValue v;
  v.text = value;
  return v;
}

StatisticValue bins(const AngleDistribution& distribution)
{
  StatisticValue v;
  v.bins = distribution.histogram.data();
  v.binCount = distribution.histogram.size();
  return v;
}

// The maximum angle bound applied: 0 or >= 180 mean none (reported as 0).
double maxAngleBoundApplied(const MeshOptions& o)
{
  return o.maxAngleDegrees > 0.0 && o.maxAngleDegrees < 180.0 ? o.maxAngleDegrees : 0.0;
}

using K = StatisticKind;
using S = const MeshStats&;
using O = const MeshOptions&;

// clang-format off
const StatisticSpec kRows[] = {
  { "input_vertices", "InputVertices", K::Count, false, "input points as given",
    [](S s, O) { return number(s.inputVertices); } },
  { "input_segments", "InputSegments", K::Count, false, "input segments as given",
    [](S s, O) { return number(s.inputSegments); } },
  { "merged_duplicate_points", "MergedDuplicatePoints", K::Count, false, "input points merged into an equal one",
    [](S s, O) { return number(s.mergedDuplicatePoints); } },
  { "dropped_zero_length_segments", "DroppedZeroLengthSegments", K::Count, false, "segments dropped for zero length",
    [](S s, O) { return number(s.droppedZeroLengthSegments); } },
  { "dropped_repeated_segments", "DroppedRepeatedSegments", K::Count, false, "segments dropped as repeats",
    [](S s, O) { return number(s.droppedRepeatedSegments); } },
  { "segment_intersections", "SegmentIntersections", K::Count, false, "crossing points of segments inserted",
    [](S s, O) { return number(s.segmentIntersections); } },
  { "points_splitting_segments", "PointsSplittingSegments", K::Count, false, "input points found inside segments",
    [](S s, O) { return number(s.pointsSplittingSegments); } },
  { "closed_loop_faces", "ClosedLoopFaces", K::Count, false, "faces of the PSLG kept in the interior domain",
    [](S s, O) { return number(s.closedLoopFaces); } },
  { "hole_rule", "HoleRule", K::Text, false, "the hole rule applied (nesting, seeds, region-seeds-only)",
    [](S s, O) { return text(toString(s.holeRule)); } },
  { "holes_from_nesting", "HolesFromNesting", K::Count, false, "faces removed by loop nesting",
    [](S s, O) { return number(s.holesFromNesting); } },
  { "holes_from_seeds", "HolesFromSeeds", K::Count, false, "faces removed by hole points",
    [](S s, O) { return number(s.holesFromSeeds); } },
  { "output_vertices", "OutputVertices", K::Count, false, "vertices of the mesh",
    [](S s, O) { return number(s.outputVertices); } },
  { "triangles", "Triangles", K::Count, false, "triangles of the mesh",
    [](S s, O) { return number(s.triangles); } },
  { "segment_split_vertices", "SegmentSplitVertices", K::Count, false, "Steiner points on segments",
    [](S s, O) { return number(s.segmentSplitVertices); } },
  { "triangle_split_vertices", "TriangleSplitVertices", K::Count, false, "Steiner points inside triangles",
    [](S s, O) { return number(s.triangleSplitVertices); } },
  { "intersection_vertices", "IntersectionVertices", K::Count, false, "vertices where segments cross",
    [](S s, O) { return number(s.intersectionVertices); } },
  { "steiner_points", "SteinerPoints", K::Count, false, "Steiner points inserted (segment and triangle splits)",
    [](S s, O) { return number(static_cast<double>(s.steinerPoints)); } },
  { "min_angle", "MinAngleReached", K::Real, false, "the smallest angle of the mesh, degrees",
    [](S s, O) { return number(s.minAngleDegrees); } },
  { "max_angle", "MaxAngleReached", K::Real, false, "the largest angle of the mesh, degrees",
    [](S s, O) { return number(s.maxAngleDegrees); } },
  { "triangles_below_bound_at_small_input_angles", "TrianglesBelowBoundAtSmallInputAngles", K::Count, false,
    "triangles left below the angle bound where the input's own angles (or protected segments) force it",
    [](S s, O) { return number(s.trianglesBelowBoundAtSmallInputAngles); } },
  { "points_refused_at_protected_segments", "PointsRefusedAtProtectedSegments", K::Count, false,
    "Steiner points not inserted because a segment that may not be split hid them",
    [](S s, O) { return number(static_cast<double>(s.pointsRefusedAtProtectedSegments)); } },
  { "relocations", "Relocations", K::Count, false, "Steiner points moved instead of a point inserted",
    [](S s, O) { return number(static_cast<double>(s.relocations)); } },
  { "removed_steiner_points", "RemovedSteinerPoints", K::Count, false,
    "free Steiner points removed after refinement with coarsen (two free points merged into one within the "
    "bounds; 0 without)",
    [](S s, O) { return number(static_cast<double>(s.removedSteinerPoints)); } },
  { "triangles_above_max_angle_at_input_angles", "TrianglesAboveMaxAngleAtInputAngles", K::Count, false,
    "triangles left above the maximum angle (converged: only at input angles below the minimum angle bound)",
    [](S s, O) { return number(s.trianglesAboveMaxAngleAtInputAngles); } },
  { "refused_at_resolution_limit", "RefusedAtResolutionLimit", K::Count, false,
    "splits refused at the resolution limit",
    [](S s, O) { return number(static_cast<double>(s.refusedAtResolutionLimit)); } },
  { "refused_thin_fan", "RefusedThinFan", K::Count, false, "splits refused because the new fan would be inverted",
    [](S s, O) { return number(static_cast<double>(s.refusedThinFan)); } },
  { "refused_boundary_rounding", "RefusedBoundaryRounding", K::Count, false,
    "boundary splits refused because the point rounds outside the domain",
    [](S s, O) { return number(static_cast<double>(s.refusedBoundaryRounding)); } },
  { "first_refusals", "FirstRefusals", K::Places, false, "where the first refused splits were, and why",
    [](S, O) { return StatisticValue(); } },
  { "converged", "Converged", K::Flag, false, "every triangle meets the bounds except where the input forbids",
    [](S s, O) { return number(s.converged ? 1.0 : 0.0); } },
  { "estimated_triangles", "EstimatedTriangles", K::Real, false,
    "the triangles the size bounds asked for, estimated before refinement (0 without size bounds)",
    [](S s, O) { return number(s.estimatedTriangles); } },
  { "placement", "SteinerPlacement", K::Text, false, "the Steiner placement applied",
    [](S, O o) { return text(toString(o.placement)); } },
  { "max_angle_bound", "MaximumAngleBound", K::Real, false, "the maximum angle bound applied (0: none)",
    [](S, O o) { return number(maxAngleBoundApplied(o)); } },
  { "seconds", "Seconds", K::Real, false, "the engine's time, seconds",
    [](S s, O) { return number(s.seconds); } },
  { "smoothing.free_vertices", "SmoothingFreeVertices", K::Count, true, "vertices smoothing may move",
    [](S s, O) { return number(s.smoothingFreeVertices); } },
  { "smoothing.moved_vertices", "SmoothedVertices", K::Count, true, "of those, moved at least once",
    [](S s, O) { return number(s.smoothedVertices); } },
  { "smoothing.moves", "SmoothingMoves", K::Count, true, "moves accepted over all sweeps",
    [](S s, O) { return number(static_cast<double>(s.smoothingMoves)); } },
  { "smoothing.sweeps", "SmoothingSweeps", K::Count, true, "sweeps run",
    [](S s, O) { return number(s.smoothingSweeps); } },
  { "smoothing.seconds", "SmoothingSeconds", K::Real, true, "smoothing's time, seconds",
    [](S s, O) { return number(s.smoothingSeconds); } },
  { "smoothing.before.min_angle", "MinAngleBeforeSmoothing", K::Real, true, "the smallest angle before smoothing",
    [](S s, O) { return number(s.anglesBeforeSmoothing.minAngleDegrees); } },
  { "smoothing.before.mean_min_angle", "MeanMinAngleBeforeSmoothing", K::Real, true,
    "the mean of the triangles' smallest angles before smoothing",
    [](S s, O) { return number(s.anglesBeforeSmoothing.meanMinAngleDegrees); } },
  { "smoothing.before.min_angle_histogram_5deg", "MinAngleHistogramBeforeSmoothing", K::Histogram, true,
    "triangles per 5-degree bin of their smallest angle before smoothing",
    [](S s, O) { return bins(s.anglesBeforeSmoothing); } },
  { "smoothing.after.min_angle", "MinAngleAfterSmoothing", K::Real, true, "the smallest angle after smoothing",
    [](S s, O) { return number(s.anglesAfterSmoothing.minAngleDegrees); } },
  { "smoothing.after.mean_min_angle", "MeanMinAngleAfterSmoothing", K::Real, true,
    "the mean of the triangles' smallest angles after smoothing",
    [](S s, O) { return number(s.anglesAfterSmoothing.meanMinAngleDegrees); } },
  { "smoothing.after.min_angle_histogram_5deg", "MinAngleHistogramAfterSmoothing", K::Histogram, true,
    "triangles per 5-degree bin of their smallest angle after smoothing",
    [](S s, O) { return bins(s.anglesAfterSmoothing); } },
};
// clang-format on

const char* const kVertexKindNames[] = { "input", "segment-split", "triangle-split", "segment-intersection",
  "bounding-box-corner" };

} // namespace

const char* toString(StatisticKind kind)
{
  switch (kind)
  {
    case StatisticKind::Count:
      return "count";
    case StatisticKind::Real:
      return "real";
    case StatisticKind::Flag:
      return "flag";
    case StatisticKind::Text:
      return "text";
    case StatisticKind::Histogram:
      return "histogram";
    case StatisticKind::Places:
      return "places";
  }
  return "unknown";
}

StatisticTable statisticTable()
{
  return { kRows, sizeof(kRows) / sizeof(kRows[0]) };
}

NameList vertexKindNames()
{
  return { kVertexKindNames, sizeof(kVertexKindNames) / sizeof(kVertexKindNames[0]) };
}

} // namespace ruppert
