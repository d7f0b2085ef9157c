// RuppertMesher.cxx — the pipeline: repair and scale, triangulate the points,
// insert the segments, carve the domain, refine, smooth (MeshingRun.h); the
// output's assembly is MeshOutputAssembly.cxx.
#include "RuppertMesher.h"

#include "Constraints.h"
#include "Domain.h"
#include "ParallelMesher.h"
#include "HilbertCurve.h"
#include "InputRepair.h"
#include "MeshEstimate.h"
#include "MeshOptionTable.h"
#include "MeshingRun.h"
#include "Predicates.h"
#include "Refinement.h"
#include "Smoothing.h"
#include "Triangulation.h"

#include <algorithm>
#include <chrono>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <new>
#include <numeric>
#include <stdexcept>
#include <memory>
#include <sstream>

namespace ruppert
{

const char* toString(DomainMode mode)
{
  switch (mode)
  {
    case DomainMode::Interior:
      return "interior";
    case DomainMode::ConvexHull:
      return "hull";
    case DomainMode::BoundingBox:
      return "box";
  }
  return "unknown";
}

const char* toString(HoleRule rule)
{
  switch (rule)
  {
    case HoleRule::Nesting:
      return "nesting";
    case HoleRule::Seeds:
      return "seeds";
    case HoleRule::RegionSeedsOnly:
      return "region-seeds-only";
  }
  return "unknown";
}

const char* toString(VertexKind kind)
{
  switch (kind)
  {
    case VertexKind::Input:
      return "input";
    case VertexKind::SegmentSplit:
      return "segment-split";
    case VertexKind::TriangleSplit:
      return "triangle-split";
    case VertexKind::SegmentIntersection:
      return "segment-intersection";
    case VertexKind::BoundingBoxCorner:
      return "bounding-box-corner";
  }
  return "unknown";
}

const char* toString(SteinerPlacement placement)
{
  switch (placement)
  {
    case SteinerPlacement::OffCenter:
      return "off-center";
    case SteinerPlacement::Circumcenter:
      return "circumcenter";
    case SteinerPlacement::LocallyOptimal:
      return "locally-optimal";
  }
  return "unknown";
}

const char* toString(RefusalCause cause)
{
  switch (cause)
  {
    case RefusalCause::ResolutionLimit:
      return "resolution-limit";
    case RefusalCause::ThinFan:
      return "thin-fan";
    case RefusalCause::BoundaryRounding:
      return "boundary-rounding";
  }
  return "unknown";
}

namespace
{

// The options against MeshOptionTable.h's ranges, in the table's words:
// every face that checks them itself checks the same ranges.
void checkOptions(const MeshOptions& o)
{
  auto rangeText = [](const OptionSpec& spec) {
    std::ostringstream text;
    text << "[" << spec.minimum << ", " << spec.maximum << "]";
    return text.str();
  };
  auto check = [&](const OptionSpec& spec, double value, const char* what) {
    if (!option::inRange(spec, value))
    {
      std::ostringstream message;
      message << what << " (" << spec.key << ") must be in " << rangeText(spec) << ", got " << value;
      throw InputError(message.str());
    }
  };
  check(option::MinAngle, o.minAngleDegrees, "the minimum angle in degrees");
  check(option::MaxArea, o.maxArea, "the maximum area");
  check(option::MaxEdge, o.maxEdgeLength, "the maximum edge length");
  check(option::MaxAngle, o.maxAngleDegrees, "the maximum angle in degrees");
  if (o.maxAngleDegrees != 0.0 && o.maxAngleDegrees < 180.0 && !(o.maxAngleDegrees > 60.0))
  {
    throw InputError("maximum angle must be above 60 degrees (every triangle has an angle of 60 or more), or 0 for "
                     "none, got " + std::to_string(o.maxAngleDegrees));
  }
  check(option::Smooth, o.smoothingIterations, "the smoothing sweeps");
  check(option::Threads, o.threads, "the number of threads");
  if (o.splitting != SegmentSplitting::Allowed && o.segmentMode == SegmentMode::Conforming)
  {
    throw InputError("conforming segments are recovered by splitting them; they cannot be combined with a ban on "
                     "Steiner points on segments or on the boundary");
  }
}

class Clock
{
public:
  double seconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

} // namespace



void MeshingRun::repairAndScale()
{
  stats_.inputVertices = std::uint32_t(input_.points.size() / 2);
  stats_.inputSegments = std::uint32_t(input_.segments.size() / 2);
  repaired_ = repairInput(input_);
  stats_.mergedDuplicatePoints = repaired_.mergedPoints;
  stats_.droppedZeroLengthSegments = repaired_.zeroLengthSegments;
  stats_.droppedRepeatedSegments = repaired_.repeatedSegments;
  const std::uint32_t uniqueCount = std::uint32_t(repaired_.points.size() / 2);
  if (uniqueCount < 3)
  {
    throw InputError("the input has " + std::to_string(uniqueCount) +
      " distinct points; at least three that are not collinear are needed");
  }
  double maxAbs = 0.0, lo[2] = { HUGE_VAL, HUGE_VAL }, hi[2] = { -HUGE_VAL, -HUGE_VAL };
  for (std::uint32_t i = 0; i < uniqueCount; ++i)
  {
    for (int k = 0; k < 2; ++k)
    {
      const double c = repaired_.points[2 * i + k];
      maxAbs = std::max(maxAbs, std::fabs(c));
      lo[k] = std::min(lo[k], c);
      hi[k] = std::max(hi[k], c);
    }
  }
  int exponent = 0;
  std::frexp(maxAbs, &exponent);
  scaleExponent_ = -exponent;
  scale_ = std::abs(scaleExponent_) <= 1022 ? std::ldexp(1.0, scaleExponent_) : 0.0;
  unscale_ = std::ldexp(1.0, exponent);
  center_[0] = scaled(0.5 * lo[0] + 0.5 * hi[0]);
  center_[1] = scaled(0.5 * lo[1] + 0.5 * hi[1]);
  span_ = std::max(scaled(hi[0]) - scaled(lo[0]), scaled(hi[1]) - scaled(lo[1]));
  constraints_.reportScale = unscale_;
  constraints_.onSegmentDistance = 64 * DBL_EPSILON * scaled(maxAbs);
}

void MeshingRun::triangulatePoints()
{
  const std::uint32_t uniqueCount = std::uint32_t(repaired_.points.size() / 2);
  mesh_.reserve(std::size_t(uniqueCount) * 3 + 16);
  const double r = 16.0 * span_;
  const double s0[2] = { center_[0] - r, center_[1] - r };
  const double s1[2] = { center_[0] + r, center_[1] - r };
  const double s2[2] = { center_[0], center_[1] + r };
  mesh_.initialize(s0, s1, s2);
  kinds_.assign(3, VertexKind::Input);
  if (options_.domain == DomainMode::BoundingBox)
  {
    // The paper's bounding square: side 3x the span, centred on the input.
    boxFirst_ = mesh_.vertexCount();
    const double h = 1.5 * span_;
    mesh_.addVertex(center_[0] - h, center_[1] - h);
    mesh_.addVertex(center_[0] + h, center_[1] - h);
    mesh_.addVertex(center_[0] + h, center_[1] + h);
    mesh_.addVertex(center_[0] - h, center_[1] + h);
    kinds_.insert(kinds_.end(), 4, VertexKind::BoundingBoxCorner);
  }
  inputFirst_ = mesh_.vertexCount();
  for (std::uint32_t i = 0; i < uniqueCount; ++i)
  {
    mesh_.addVertex(scaled(repaired_.points[2 * i]), scaled(repaired_.points[2 * i + 1]));
    kinds_.push_back(VertexKind::Input);
  }

  // Bowyer-Watson insertion in Hilbert order, each walk starting from the
  // triangle the previous insertion made.
  // Sorted as (Hilbert index, vertex) packed in 64 bits: the order of a stable
  // sort by the index alone, without its buffer and indirect comparisons.
  std::vector<std::uint64_t> order(mesh_.vertexCount() - 3);
  const double cell = span_ > 0.0 ? 65535.0 / span_ : 0.0;
  for (std::uint32_t v = 3; v < mesh_.vertexCount(); ++v)
  {
    const double* p = mesh_.point(v);
    const double gx = std::min(65535.0, std::max(0.0, (p[0] - (center_[0] - 0.5 * span_)) * cell));
    const double gy = std::min(65535.0, std::max(0.0, (p[1] - (center_[1] - 0.5 * span_)) * cell));
    const std::uint64_t key = hilbertIndex(std::uint32_t(gx), std::uint32_t(gy), 16); // grid 2^16 x 2^16
    order[v - 3] = key << 32 | v;
  }
  std::sort(order.begin(), order.end());
  std::uint32_t last = 0;
  std::size_t done = 0;
  for (const std::uint64_t entry : order)
  {
    const std::uint32_t v = std::uint32_t(entry);
    const std::uint32_t t = mesh_.locate(mesh_.point(v), last);
    mesh_.findCavity(mesh_.point(v), t);
    mesh_.commitCavity(v);
    last = mesh_.newTriangles.front();
    if ((++done & 0xffff) == 0)
    {
      progress(0.1 * double(done) / double(order.size()), "triangulating");
    }
  }

  bool anyRealTriangle = false;
  for (std::uint32_t t = 0; t < mesh_.triangleSlots() && !anyRealTriangle; ++t)
  {
    const std::uint32_t* c = &mesh_.corner[3 * t];
    anyRealTriangle = mesh_.isAlive(t) && c[0] >= 3 && c[1] >= 3 && c[2] >= 3;
  }
  if (!anyRealTriangle)
  {
    throw InputError("all " + std::to_string(uniqueCount) +
      " input points are collinear; there is nothing to triangulate");
  }
}

void MeshingRun::constrainConvexHull()
{
  const std::vector<std::uint32_t> hull = convexHull(mesh_, 3, mesh_.vertexCount());
  for (std::size_t i = 0; i < hull.size(); ++i)
  {
    constraints_.insertSegment(hull[i], hull[(i + 1) % hull.size()], kBoundarySegment);
  }
}

void MeshingRun::insertSegments()
{
  const std::size_t count = repaired_.segmentInputId.size();
  for (std::size_t i = 0; i < count; ++i)
  {
    constraints_.insertSegment(inputFirst_ + repaired_.segments[2 * i], inputFirst_ + repaired_.segments[2 * i + 1],
      repaired_.segmentInputId[i]);
    if ((i & 0xfff) == 0xfff)
    {
      progress(0.1 + 0.1 * double(i) / double(count), "inserting segments");
    }
  }
  // The outer boundary when the input does not give one.
  if (options_.domain == DomainMode::BoundingBox)
  {
    for (std::uint32_t i = 0; i < 4; ++i)
    {
      constraints_.insertSegment(boxFirst_ + i, boxFirst_ + (i + 1) % 4, kBoundarySegment);
    }
  }
  else if (options_.domain == DomainMode::ConvexHull)
  {
    constrainConvexHull();
  }
  else if (!hasClosedLoop(mesh_, 0))
  {
    out_.warnings.push_back("the input has no closed loop of segments; meshing its convex hull");
    constrainConvexHull();
  }
  stats_.segmentIntersections = constraints_.intersectionsInserted;
  stats_.pointsSplittingSegments = constraints_.pointsOnSegments;
  out_.warnings.insert(out_.warnings.end(), constraints_.warnings.begin(), constraints_.warnings.end());
  if (stats_.segmentIntersections > 0)
  {
    out_.warnings.push_back(std::to_string(stats_.segmentIntersections) +
      " segment crossings were split at their intersection points");
  }
}

void MeshingRun::keepInputTriangulation()
{
  // The triangles not at the enclosing triangle's corners (0-2), vertex v
  // numbered v - 3: the input points in their unique order (inputFirst_ is 3
  // outside box mode, where the box corners come first), then the crossings.
  MeshOutput::InputTriangulation& kept = out_.inputTriangulation;
  const std::uint32_t vertices = mesh_.vertexCount() - 3;
  kept.points.resize(2 * std::size_t(vertices));
  for (std::size_t i = 0; i < kept.points.size(); ++i)
  {
    kept.points[i] = mesh_.xy[6 + i] * unscale_; // exact: scaling by a power of two and back
  }
  kept.inputPoint.assign(vertices, kNoVertex);
  for (std::size_t i = repaired_.inputToUnique.size(); i-- > 0;)
  {
    kept.inputPoint[inputFirst_ - 3 + repaired_.inputToUnique[i]] = std::uint32_t(i); // the first one stays
  }
  kept.triangles.reserve(3 * std::size_t(mesh_.liveTriangleCount()));
  for (std::uint32_t t = 0; t < mesh_.triangleSlots(); ++t)
  {
    const std::uint32_t* c = &mesh_.corner[3 * std::size_t(t)];
    if (mesh_.isAlive(t) && c[0] >= 3 && c[1] >= 3 && c[2] >= 3)
    {
      kept.triangles.insert(kept.triangles.end(), { c[0] - 3, c[1] - 3, c[2] - 3 });
    }
  }
}

void MeshingRun::carveDomain()
{
  std::vector<double> holes(input_.holes.size());
  std::transform(input_.holes.begin(), input_.holes.end(), holes.begin(), [this](double c) { return scaled(c); });
  std::vector<RegionSeed> regions = input_.regions;
  for (RegionSeed& seed : regions)
  {
    seed.x = scaled(seed.x);
    seed.y = scaled(seed.y);
    seed.maxArea = seed.maxArea > 0.0 ? std::ldexp(seed.maxArea, 2 * scaleExponent_) : 0.0;
  }
  domain_ = ruppert::carveDomain(mesh_, options_.domain, options_.holes, 0, holes, regions);
  stats_.holeRule = options_.holes;
  out_.warnings.insert(out_.warnings.end(), domain_.warnings.begin(), domain_.warnings.end());
  stats_.closedLoopFaces = domain_.keptFaces;
  stats_.holesFromNesting = domain_.holesFromNesting;
  stats_.holesFromSeeds = domain_.holesFromSeeds;
  if (mesh_.liveTriangleCount() == 0)
  {
    throw InputError("the domain is empty: every face of the input is a hole or lies outside the boundary");
  }
  progress(0.2, "refining");
}

RefinementSettings MeshingRun::refinementSettings()
{
  RefinementSettings settings;
  const bool refine = options_.refine;
  settings.minAngleDegrees = refine ? options_.minAngleDegrees : 0.0;
  settings.maxAngleDegrees = refine ? options_.maxAngleDegrees : 0.0;
  settings.trace = options_.trace ? &options_.trace : nullptr;
  settings.maxArea = refine && options_.maxArea > 0.0 ? std::ldexp(options_.maxArea, 2 * scaleExponent_) : 0.0;
  settings.maxEdgeLength = refine && options_.maxEdgeLength > 0.0 ? std::ldexp(options_.maxEdgeLength, scaleExponent_) : 0.0;
  settings.maxSteinerPoints = options_.maxSteinerPoints;
  settings.splitTriangles = refine;
  settings.offCenters = options_.placement != SteinerPlacement::Circumcenter;
  settings.locallyOptimal = options_.placement == SteinerPlacement::LocallyOptimal;
  settings.relocateFreeVertices = options_.relocateSteinerPoints;
  settings.coarsen = options_.coarsen;
  settings.diametralLenses = options_.segmentMode == SegmentMode::Constrained;
  settings.splitting = options_.splitting;
  settings.protectedSegments = input_.protectedSegments.empty() ? nullptr : &input_.protectedSegments;
  // Below 2^-40 of the input's span nothing is split: this bounds every
  // cascade (an unreachable angle bound ends here instead of looping). Nor
  // below 2^6 ulps of the coordinates (scaled to magnitude below 1): an
  // input far from the origin for its size (1e12 away, 1 across) would
  // otherwise be split down to points an ulp apart, where rounded split
  // points land on each other.
  settings.resolutionLimit = std::max(std::ldexp(span_, -40), std::ldexp(1.0, -46));
  settings.regions = &domain_.regions;
  settings.progress = &options_.progress;
  if (refine && options_.sizeField)
  {
    // In the engine's units: positions unscaled for the caller, the size it
    // returns scaled (both by powers of two, exactly).
    const int exponent = scaleExponent_;
    const std::function<double(double, double)>& field = options_.sizeField;
    settings.sizeField = [&field, exponent](double x, double y) {
      const double h = field(std::ldexp(x, -exponent), std::ldexp(y, -exponent));
      return h > 0.0 ? std::ldexp(h, exponent) : 0.0;
    };
  }
  if (refine && options_.areaField)
  {
    // Areas scale by the square of the lengths' factor.
    const int exponent = scaleExponent_;
    const std::function<double(double, double)>& field = options_.areaField;
    settings.areaField = [&field, exponent](double x, double y) {
      const double a = field(std::ldexp(x, -exponent), std::ldexp(y, -exponent));
      return a > 0.0 ? std::ldexp(a, 2 * exponent) : 0.0;
    };
  }

  // What the size bounds ask for, before any of it is built: a request that
  // cannot fit in memory is refused here, at once (MeshEstimate.h).
  const MeshEstimate estimate = estimateMesh(mesh_, settings, settings.maxSteinerPoints);
  if (estimate.sizeBoundTriangles > 0.0)
  {
    stats_.estimatedTriangles = estimate.triangles;
  }
  refuseIfTooLarge(estimate, options_);

  // The internal safety stop: 10^5 + 200 per input vertex, plus five times
  // the size-bound count (about 6x the Steiner points such a mesh has: half
  // a vertex per triangle, 1.5-2.4 triangles per size-bound triangle), so
  // never reached before the estimate is; at most what the 32-bit indices
  // hold (two triangles per vertex).
  const double limit = 1e5 + 200.0 * double(mesh_.vertexCount()) + 5.0 * estimate.sizeBoundTriangles;
  settings.internalSteinerLimit = std::uint64_t(std::min(limit, 0.5 * kMaxTriangles));
  // About 0.8 vertices per maxArea (triangles of about two thirds of the
  // bound each), and per 0.433 maxEdge^2 (the equilateral triangle's area);
  // one per size-field triangle.
  double expectedVertices = std::max(
    0.8 * (estimate.areaBoundTriangles + estimate.regionBoundTriangles + estimate.areaFieldTriangles),
    std::max(0.8 * estimate.edgeBoundTriangles, estimate.fieldTriangles));
  // Reserve storage from that estimate, so the arrays do not grow by copying
  // during refinement — never beyond what the Steiner budget allows. A
  // quarter more than the estimate (at 33 degrees the mesh has ~0.93 vertices
  // per maxArea): reserved capacity that is never written costs address
  // space, not memory, whereas growing past it copies every array.
  expectedVertices *= 1.25;
  if (settings.maxSteinerPoints >= 0)
  {
    expectedVertices = std::min(expectedVertices, double(settings.maxSteinerPoints));
  }
  settings.expectedVertices = expectedVertices / 1.25;
  // Only what passed the memory check, and never an error of its own: where
  // the address space refuses the reservation (no check asked for, an
  // address-space limit) the arrays grow as the mesh does instead.
  if (expectedVertices > 0.0 && expectedVertices < 0.5 * kMaxTriangles)
  {
    try
    {
      mesh_.reserve(mesh_.vertexCount() + std::size_t(expectedVertices));
      kinds_.reserve(mesh_.vertexCount() + std::size_t(expectedVertices));
    }
    catch (const std::bad_alloc&)
    {
    }
    catch (const std::length_error&)
    {
    }
  }
  return settings;
}

void MeshingRun::refine()
{
  // Refinement also performs the conforming recovery of segments.
  if (!options_.refine && options_.segmentMode != SegmentMode::Conforming)
  {
    return;
  }
  const RefinementSettings settings = refinementSettings();
  refined_ = settings;
  refinedRan_ = true;
  bool ranTwice = false;
  auto refiner = refineWithRetryForMaxAngle(mesh_, kinds_, settings, ranTwice);
  if (ranTwice)
  {
    out_.warnings.push_back(
      "refinement ran twice: the maximum angle bound was met with lenses no wider than it (the first run did not)");
  }
  if (refiner->stoppedAtInternalLimit)
  {
    out_.warnings.push_back("refinement stopped at the internal limit of " +
      std::to_string(settings.internalSteinerLimit) +
      " Steiner points: the bounds are probably unreachable for this input (an angle bound above ~34 degrees"
      " with off-centers and no relocation, ~40 with locally optimal points and relocation, or features near the"
      " resolution limit)");
  }
  else if (refiner->stoppedAtBudget)
  {
    out_.warnings.push_back("refinement stopped at the Steiner point budget of " +
      std::to_string(options_.maxSteinerPoints) + " points");
  }
  if (refiner->refusedNextToProtected > 0)
  {
    out_.warnings.push_back(std::to_string(refiner->refusedNextToProtected) +
      " Steiner points were not inserted because a segment that may not be split hides them; triangles next to"
      " those segments may miss the bounds");
  }
  stats_.pointsRefusedAtProtectedSegments = refiner->refusedNextToProtected;
  stats_.relocations = refiner->relocations;
  stats_.removedSteinerPoints = refiner->removedVertices;
  stats_.refusedAtResolutionLimit = refiner->refusedAtResolutionLimit;
  stats_.refusedThinFan = refiner->refusedThinFan;
  stats_.refusedBoundaryRounding = refiner->refusedBoundaryRounding;
  for (const Refusal& r : refiner->firstRefusals)
  {
    stats_.firstRefusals.push_back({ std::ldexp(r.x, -scaleExponent_), std::ldexp(r.y, -scaleExponent_), r.cause });
  }
  if (options_.smoothingIterations > 0 && refiner->badTrianglesLeft > 0 && !refiner->stoppedAtBudget &&
    !refiner->stoppedAtInternalLimit)
  {
    // Triangles were left below the bounds next to refused splits; smoothing
    // may lift them. Whether it did is said after it (smooth()).
    unfinished_ = std::move(refiner);
    return;
  }
  reportWhatIsLeft(*refiner);
}

void MeshingRun::reportWhatIsLeft(const Refiner& refiner)
{
  stats_.converged = refiner.converged;
  if (refiner.refusals() > 0)
  {
    const Refusal& first = stats_.firstRefusals.front();
    std::ostringstream text;
    text.precision(9);
    text << refiner.refusals() << " splits were refused (" << refiner.refusedAtResolutionLimit << " at the resolution limit, "
         << refiner.refusedThinFan << " thin fan, " << refiner.refusedBoundaryRounding
         << " boundary rounding; the first, " << toString(first.cause) << ", at (" << first.x << ", " << first.y << ")); ";
    if (refiner.converged)
    {
      text << "every triangle still meets the bounds, except at input angles below the bound";
    }
    else if (refiner.stoppedAtBudget || refiner.stoppedAtInternalLimit)
    {
      text << "some triangles may miss the bounds";
    }
    else
    {
      text << "some triangles miss the bounds";
    }
    out_.warnings.push_back(text.str());
  }
  if (refiner.badTrianglesLeft > 0)
  {
    std::ostringstream text;
    text.precision(9);
    text << refiner.badTrianglesLeft << " triangles were left below the bounds away from small input angles (the first "
         << "at (" << std::ldexp(refiner.firstBadTriangleLeft[0], -scaleExponent_) << ", "
         << std::ldexp(refiner.firstBadTriangleLeft[1], -scaleExponent_) << "))";
    out_.warnings.push_back(text.str());
  }
}

// Optional smoothing of the free Steiner points (Smoothing.h), with the
// bounds refinement ran with, in the same scaled units.
void MeshingRun::smooth()
{
  if (options_.smoothingIterations <= 0 || !refinedRan_ || !options_.refine)
  {
    if (unfinished_)
    {
      reportWhatIsLeft(*unfinished_);
      unfinished_.reset();
    }
    return;
  }
  const Clock clock;
  SmoothingSettings settings;
  settings.iterations = options_.smoothingIterations;
  settings.minAngleDegrees = refined_.minAngleDegrees;
  settings.maxAngleDegrees = refined_.maxAngleDegrees;
  settings.maxArea = refined_.maxArea;
  settings.maxEdgeLength = refined_.maxEdgeLength;
  settings.sizeField = refined_.sizeField;
  settings.areaField = refined_.areaField;
  settings.regions = &domain_.regions;
  settings.progress = &options_.progress;
  stats_.anglesBeforeSmoothing = measureAngles(mesh_);
  const SmoothingResult result = smoothFreeVertices(mesh_, kinds_, settings);
  stats_.anglesAfterSmoothing = measureAngles(mesh_);
  stats_.smoothingFreeVertices = result.freeVertices;
  stats_.smoothedVertices = result.movedVertices;
  stats_.smoothingMoves = result.moves;
  stats_.smoothingSweeps = result.sweeps;
  stats_.smoothingSeconds = clock.seconds();
  if (unfinished_)
  {
    // Smoothing never lowers an angle below the bounds, and may have lifted
    // the triangles refinement left below them: check again.
    unfinished_->auditAgain();
    reportWhatIsLeft(*unfinished_);
    unfinished_.reset();
  }
}


MeshOutput generateMesh(const MeshInput& input, const MeshOptions& options)
{
  checkOptions(options);
  if (!input.protectedSegments.empty() && input.protectedSegments.size() != input.segments.size() / 2)
  {
    throw InputError("protectedSegments has " + std::to_string(input.protectedSegments.size()) +
      " flags for " + std::to_string(input.segments.size() / 2) + " segments");
  }
  if (options.threads > 1)
  {
    return generateMeshInParts(input, options); // ParallelMesher.h; falls back to the below when small
  }
  return generateMeshSerially(input, options);
}

MeshOutput generateMeshSerially(const MeshInput& input, const MeshOptions& options)
{
  MeshOutput out;
  generateMeshSeriallyInto(input, options, out);
  return out;
}

void generateMeshSeriallyInto(const MeshInput& input, const MeshOptions& options, MeshOutput& out)
{
  const Clock clock;
  checkOptions(options);
  MeshingRun run(input, options, out);
  // Memory that runs out anyway (the check off, an estimate too low for an
  // input whose features are finer than its bounds, other processes taking
  // memory meanwhile) ends the run like a refused request, with one line —
  // composed once the mesh is freed, so that there is memory to compose it.
  double trianglesWhenOutOfMemory = -1.0;
  try
  {
    run.repairAndScale();
    run.triangulatePoints();
    run.insertSegments();
    if (options.keepInputTriangulation)
    {
      run.keepInputTriangulation();
    }
    run.carveDomain();
    run.refine();
    run.smooth();
    run.writeOutput();
  }
  catch (const std::bad_alloc&)
  {
    trianglesWhenOutOfMemory = double(run.trianglesSoFar());
  }
  catch (const std::length_error&) // a vector asked to grow past its largest size
  {
    trianglesWhenOutOfMemory = double(run.trianglesSoFar());
  }
  if (trianglesWhenOutOfMemory >= 0.0)
  {
    run.releaseMemory();
    out = MeshOutput();
    char count[32];
    std::snprintf(count, sizeof(count), "%.0f", trianglesWhenOutOfMemory);
    throw TooLarge(std::string("out of memory after ") + count + " triangles (about " +
      formatBytes(trianglesWhenOutOfMemory * bytesPerTriangle(options)) +
      "); ask for fewer triangles (larger area or edge bounds, a lower angle bound) or free memory");
  }
  out.stats.seconds = clock.seconds();
  if (options.progress && !options.progress(1.0, "done"))
  {
    throw Aborted("meshing aborted at the end");
  }
}

} // namespace ruppert
