// RuppertMesher.cxx — the pipeline: repair, triangulate, constrain, carve, refine, output.
#include "RuppertMesher.h"

#include "Constraints.h"
#include "Domain.h"
#include "InputRepair.h"
#include "Predicates.h"
#include "Refinement.h"
#include "Triangulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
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

const char* toString(VertexKind kind)
{
  switch (kind)
  {
    case VertexKind::Input:
      return "input";
    case VertexKind::SegmentSplit:
      return "segment split";
    case VertexKind::TriangleSplit:
      return "triangle split";
    case VertexKind::SegmentIntersection:
      return "segment intersection";
    case VertexKind::BoundingBoxCorner:
      return "bounding box corner";
  }
  return "unknown";
}

namespace
{
constexpr double kPi = 3.14159265358979323846;

void checkOptions(const MeshOptions& o)
{
  if (!(o.minAngleDegrees >= 0.0) || !(o.minAngleDegrees < 60.0))
  {
    throw InputError("minimum angle must be in [0, 60) degrees, got " + std::to_string(o.minAngleDegrees));
  }
  if (std::isnan(o.maxArea) || std::isnan(o.maxEdgeLength))
  {
    throw InputError("maximum area and maximum edge length must be numbers");
  }
}

// Position of (x, y) in [0, 2^16)^2 along a Hilbert curve: consecutive points
// of the order are close in the plane, so each insertion's point location
// walks only a few triangles from the previous one.
std::uint32_t hilbertIndex(std::uint32_t x, std::uint32_t y)
{
  std::uint32_t d = 0;
  for (std::uint32_t s = 1u << 15; s > 0; s >>= 1)
  {
    const std::uint32_t rx = (x & s) ? 1u : 0u;
    const std::uint32_t ry = (y & s) ? 1u : 0u;
    d += s * s * ((3u * rx) ^ ry);
    if (ry == 0)
    {
      if (rx == 1)
      {
        x = s - 1 - (x & (s - 1)) + (x & ~(s - 1));
        y = s - 1 - (y & (s - 1)) + (y & ~(s - 1));
      }
      std::swap(x, y);
    }
  }
  return d;
}

void triangleAngles(const double* a, const double* b, const double* c, double& minAngle, double& maxAngle)
{
  // Angles from the three edge vectors with atan2 (accurate for tiny angles).
  const double* p[3] = { a, b, c };
  minAngle = 180.0;
  maxAngle = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const double* o = p[i];
    const double* u = p[(i + 1) % 3];
    const double* v = p[(i + 2) % 3];
    const double ux = u[0] - o[0], uy = u[1] - o[1], vx = v[0] - o[0], vy = v[1] - o[1];
    const double angle = std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / kPi;
    minAngle = std::min(minAngle, angle);
    maxAngle = std::max(maxAngle, angle);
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

MeshOutput generateMesh(const MeshInput& input, const MeshOptions& options)
{
  const Clock clock;
  checkOptions(options);
  MeshOutput out;
  MeshStats& stats = out.stats;
  stats.inputVertices = std::uint32_t(input.points.size() / 2);
  stats.inputSegments = std::uint32_t(input.segments.size() / 2);

  const RepairedInput repaired = repairInput(input);
  stats.mergedDuplicatePoints = repaired.mergedPoints;
  stats.droppedZeroLengthSegments = repaired.zeroLengthSegments;
  stats.droppedRepeatedSegments = repaired.repeatedSegments;
  const std::uint32_t uniqueCount = std::uint32_t(repaired.points.size() / 2);
  if (uniqueCount < 3)
  {
    throw InputError("the input has " + std::to_string(uniqueCount) +
      " distinct points; at least three that are not collinear are needed");
  }
  auto progress = [&options](double fraction, const char* phase) {
    if (options.progress && !options.progress(fraction, phase))
    {
      throw Aborted(std::string("meshing aborted during ") + phase);
    }
  };

  // Scale by a power of two (exact) so the largest coordinate is of order 1:
  // the predicates' error bounds then hold for inputs at 1e-150 or 1e150.
  double maxAbs = 0.0, lo[2] = { HUGE_VAL, HUGE_VAL }, hi[2] = { -HUGE_VAL, -HUGE_VAL };
  for (std::uint32_t i = 0; i < uniqueCount; ++i)
  {
    for (int k = 0; k < 2; ++k)
    {
      const double c = repaired.points[2 * i + k];
      maxAbs = std::max(maxAbs, std::fabs(c));
      lo[k] = std::min(lo[k], c);
      hi[k] = std::max(hi[k], c);
    }
  }
  int exponent = 0;
  std::frexp(maxAbs, &exponent);
  const int scaleExponent = -exponent;
  auto scaled = [scaleExponent](double c) { return std::ldexp(c, scaleExponent); };
  const double unscale = std::ldexp(1.0, -scaleExponent);
  const double center[2] = { scaled(0.5 * lo[0] + 0.5 * hi[0]), scaled(0.5 * lo[1] + 0.5 * hi[1]) };
  const double span = std::max(scaled(hi[0]) - scaled(lo[0]), scaled(hi[1]) - scaled(lo[1]));

  // Vertices: 0-2 the enclosing triangle, then the box corners (box mode),
  // then the unique input points.
  Triangulation mesh;
  mesh.reserve(std::size_t(uniqueCount) * 3 + 16);
  std::vector<VertexKind> kinds;
  const double r = 16.0 * span;
  const double s0[2] = { center[0] - r, center[1] - r };
  const double s1[2] = { center[0] + r, center[1] - r };
  const double s2[2] = { center[0], center[1] + r };
  mesh.initialize(s0, s1, s2);
  kinds.assign(3, VertexKind::Input);
  std::uint32_t boxFirst = kNone;
  if (options.domain == DomainMode::BoundingBox)
  {
    // The paper's bounding square: side 3x the span, centred on the input.
    boxFirst = mesh.vertexCount();
    const double h = 1.5 * span;
    mesh.addVertex(center[0] - h, center[1] - h);
    mesh.addVertex(center[0] + h, center[1] - h);
    mesh.addVertex(center[0] + h, center[1] + h);
    mesh.addVertex(center[0] - h, center[1] + h);
    kinds.insert(kinds.end(), 4, VertexKind::BoundingBoxCorner);
  }
  const std::uint32_t inputFirst = mesh.vertexCount();
  for (std::uint32_t i = 0; i < uniqueCount; ++i)
  {
    mesh.addVertex(scaled(repaired.points[2 * i]), scaled(repaired.points[2 * i + 1]));
    kinds.push_back(VertexKind::Input);
  }

  // Delaunay triangulation by Bowyer-Watson insertion in Hilbert order.
  {
    std::vector<std::uint32_t> order(mesh.vertexCount() - 3);
    std::iota(order.begin(), order.end(), 3u);
    std::vector<std::uint32_t> key(mesh.vertexCount(), 0);
    const double cell = span > 0.0 ? 65535.0 / span : 0.0;
    for (const std::uint32_t v : order)
    {
      const double* p = mesh.point(v);
      const double gx = std::min(65535.0, std::max(0.0, (p[0] - (center[0] - 0.5 * span)) * cell));
      const double gy = std::min(65535.0, std::max(0.0, (p[1] - (center[1] - 0.5 * span)) * cell));
      key[v] = hilbertIndex(std::uint32_t(gx), std::uint32_t(gy));
    }
    std::stable_sort(order.begin(), order.end(), [&key](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
    std::uint32_t last = 0;
    std::size_t done = 0;
    for (const std::uint32_t v : order)
    {
      const std::uint32_t t = mesh.locate(mesh.point(v), last);
      mesh.findCavity(mesh.point(v), t);
      mesh.commitCavity(v);
      last = mesh.newTriangles.front();
      if ((++done & 0xffff) == 0)
      {
        progress(0.1 * double(done) / double(order.size()), "triangulating");
      }
    }
  }
  {
    bool anyRealTriangle = false;
    for (std::uint32_t t = 0; t < mesh.triangleSlots() && !anyRealTriangle; ++t)
    {
      const std::uint32_t* c = &mesh.corner[3 * t];
      anyRealTriangle = mesh.isAlive(t) && c[0] >= 3 && c[1] >= 3 && c[2] >= 3;
    }
    if (!anyRealTriangle)
    {
      throw InputError("all " + std::to_string(uniqueCount) +
        " input points are collinear; there is nothing to triangulate");
    }
  }

  // Segments as constraints.
  ConstraintInserter constraints(mesh, kinds);
  constraints.reportScale = unscale;
  for (std::size_t i = 0; i < repaired.segmentInputId.size(); ++i)
  {
    constraints.insertSegment(inputFirst + repaired.segments[2 * i], inputFirst + repaired.segments[2 * i + 1],
      repaired.segmentInputId[i]);
    if ((i & 0xfff) == 0xfff)
    {
      progress(0.1 + 0.1 * double(i) / double(repaired.segmentInputId.size()), "inserting segments");
    }
  }
  auto constrainHull = [&]() {
    const std::vector<std::uint32_t> hull = convexHull(mesh, 3, mesh.vertexCount());
    for (std::size_t i = 0; i < hull.size(); ++i)
    {
      constraints.insertSegment(hull[i], hull[(i + 1) % hull.size()], kBoundarySegment);
    }
  };
  if (options.domain == DomainMode::BoundingBox)
  {
    for (std::uint32_t i = 0; i < 4; ++i)
    {
      constraints.insertSegment(boxFirst + i, boxFirst + (i + 1) % 4, kBoundarySegment);
    }
  }
  else if (options.domain == DomainMode::ConvexHull)
  {
    constrainHull();
  }
  else if (!hasClosedLoop(mesh, 0))
  {
    out.warnings.push_back("the input has no closed loop of segments; meshing its convex hull");
    constrainHull();
  }
  stats.segmentIntersections = constraints.intersectionsInserted;
  stats.pointsSplittingSegments = constraints.pointsOnSegments;
  out.warnings.insert(out.warnings.end(), constraints.warnings.begin(), constraints.warnings.end());
  if (stats.segmentIntersections > 0)
  {
    out.warnings.push_back(std::to_string(stats.segmentIntersections) +
      " segment crossings were split at their intersection points");
  }

  // The domain.
  std::vector<double> holes(input.holes.size());
  std::transform(input.holes.begin(), input.holes.end(), holes.begin(), scaled);
  std::vector<RegionSeed> regions = input.regions;
  for (RegionSeed& seed : regions)
  {
    seed.x = scaled(seed.x);
    seed.y = scaled(seed.y);
    seed.maxArea = seed.maxArea > 0.0 ? std::ldexp(seed.maxArea, 2 * scaleExponent) : 0.0;
  }
  DomainResult domain = carveDomain(mesh, options.domain, 0, holes, regions);
  out.warnings.insert(out.warnings.end(), domain.warnings.begin(), domain.warnings.end());
  stats.closedLoopFaces = domain.keptFaces;
  stats.holesFromNesting = domain.holesFromNesting;
  stats.holesFromSeeds = domain.holesFromSeeds;
  if (mesh.liveTriangleCount() == 0)
  {
    throw InputError("the domain is empty: every face of the input is a hole or lies outside the boundary");
  }
  progress(0.2, "refining");

  // Refinement (also the conforming recovery of segments).
  if (options.refine || options.segmentMode == SegmentMode::Conforming)
  {
    RefinementSettings settings;
    settings.minAngleDegrees = options.refine ? options.minAngleDegrees : 0.0;
    settings.maxArea = options.refine && options.maxArea > 0.0 ? std::ldexp(options.maxArea, 2 * scaleExponent) : 0.0;
    settings.maxEdgeLength =
      options.refine && options.maxEdgeLength > 0.0 ? std::ldexp(options.maxEdgeLength, scaleExponent) : 0.0;
    settings.maxSteinerPoints = options.maxSteinerPoints;
    {
      // The internal safety stop: 10^5 + 200 per input vertex, plus four
      // times the count the size bounds alone call for.
      double domainArea = 0.0;
      for (std::uint32_t t = 0; t < mesh.triangleSlots(); ++t)
      {
        if (mesh.isAlive(t))
        {
          const std::uint32_t* c = &mesh.corner[3 * t];
          domainArea += 0.5 * signedArea2(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]));
        }
      }
      double limit = 1e5 + 200.0 * double(mesh.vertexCount());
      if (settings.maxArea > 0.0)
      {
        limit += 4.0 * domainArea / settings.maxArea;
      }
      if (settings.maxEdgeLength > 0.0)
      {
        limit += 4.0 * domainArea / (0.4 * settings.maxEdgeLength * settings.maxEdgeLength);
      }
      settings.internalSteinerLimit = std::uint64_t(std::min(limit, 4e9));
      // Reserve storage from the size bounds' estimate (triangles of about
      // two thirds of the area bound each: about 0.8 vertices per maxArea),
      // so the arrays do not grow by copying during refinement.
      double expectedVertices = 0.0;
      if (settings.maxArea > 0.0)
      {
        expectedVertices = 0.8 * domainArea / settings.maxArea;
      }
      if (settings.maxEdgeLength > 0.0)
      {
        expectedVertices = std::max(expectedVertices,
          0.8 * domainArea / (0.433 * settings.maxEdgeLength * settings.maxEdgeLength));
      }
      if (expectedVertices > 0.0 && expectedVertices < 2e9)
      {
        mesh.reserve(mesh.vertexCount() + std::size_t(expectedVertices));
        kinds.reserve(mesh.vertexCount() + std::size_t(expectedVertices));
      }
    }
    settings.splitTriangles = options.refine;
    // Below 2^-40 of the input's span nothing is split: this bounds every
    // cascade (an unreachable angle bound ends here instead of looping).
    settings.resolutionLimit = std::ldexp(span, -40);
    settings.regions = &domain.regions;
    settings.progress = &options.progress;
    Refiner refiner(mesh, kinds, settings);
    refiner.run();
    stats.converged = refiner.converged;
    if (refiner.stoppedAtInternalLimit)
    {
      out.warnings.push_back("refinement stopped at the internal limit of " +
        std::to_string(settings.internalSteinerLimit) +
        " Steiner points: the angle bound is probably unreachable for this input (above ~34 degrees)");
    }
    else if (!refiner.converged)
    {
      out.warnings.push_back("refinement stopped at the Steiner point budget of " +
        std::to_string(options.maxSteinerPoints) + " points");
    }
    if (refiner.unsplittable > 0)
    {
      out.warnings.push_back(std::to_string(refiner.unsplittable) +
        " splits were refused at the resolution limit; some triangles may miss the bounds");
    }
  }

  // Output: live triangles, their vertices renumbered in creation order.
  std::vector<std::uint32_t> outputId(mesh.vertexCount(), kNoVertex);
  for (std::uint32_t t = 0; t < mesh.triangleSlots(); ++t)
  {
    if (mesh.isAlive(t))
    {
      for (int i = 0; i < 3; ++i)
      {
        outputId[mesh.corner[3 * t + i]] = 0;
      }
    }
  }
  for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v)
  {
    if (outputId[v] == kNoVertex)
    {
      continue;
    }
    outputId[v] = std::uint32_t(out.points.size() / 2);
    out.points.push_back(mesh.xy[2 * v] * unscale);
    out.points.push_back(mesh.xy[2 * v + 1] * unscale);
    out.vertexKinds.push_back(kinds[v]);
    switch (kinds[v])
    {
      case VertexKind::SegmentSplit:
        ++stats.segmentSplitVertices;
        break;
      case VertexKind::TriangleSplit:
        ++stats.triangleSplitVertices;
        break;
      case VertexKind::SegmentIntersection:
        ++stats.intersectionVertices;
        break;
      default:
        break;
    }
  }
  // Input points keep their coordinates bit for bit: scaling by a power of two and back is exact.
  out.inputPointToVertex.resize(repaired.inputToUnique.size());
  for (std::size_t i = 0; i < repaired.inputToUnique.size(); ++i)
  {
    out.inputPointToVertex[i] = outputId[inputFirst + repaired.inputToUnique[i]];
  }
  // Angle statistics without trigonometry per triangle: the smallest angle
  // is opposite the shortest edge and sin^2 of it, lmin^2 cross^2 / (l0 l1 l2),
  // grows with it up to 60 degrees; the largest is opposite the longest edge
  // and its cosine, (la + lb - lc) / (2 sqrt(la lb)), falls as it grows. Only
  // the two extreme triangles get their angles measured.
  const double minAngleBound = options.refine ? options.minAngleDegrees : 0.0;
  const double sinBound = std::sin(minAngleBound * kPi / 180.0);
  const double sin2Bound = sinBound * sinBound;
  double smallestSin2 = HUGE_VAL, largestCos = HUGE_VAL;
  std::uint32_t smallestAt = kNone, largestAt = kNone;
  out.triangles.reserve(3 * std::size_t(mesh.liveTriangleCount()));
  out.triangleRegion.reserve(mesh.liveTriangleCount());
  for (std::uint32_t t = 0; t < mesh.triangleSlots(); ++t)
  {
    if (!mesh.isAlive(t))
    {
      continue;
    }
    const std::uint32_t* c = &mesh.corner[3 * t];
    for (int i = 0; i < 3; ++i)
    {
      out.triangles.push_back(outputId[c[i]]);
    }
    out.triangleRegion.push_back(domain.regions[mesh.region[t]].attribute);
    {
      const double* p0 = mesh.point(c[0]);
      const double* p1 = mesh.point(c[1]);
      const double* p2 = mesh.point(c[2]);
      double l[3];
      for (int i = 0; i < 3; ++i)
      {
        const double* a = mesh.point(c[i]);
        const double* b = mesh.point(c[(i + 1) % 3]);
        l[i] = (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
      }
      const double cross = signedArea2(p0, p1, p2);
      const double lmin = std::min(l[0], std::min(l[1], l[2]));
      const double lmax = std::max(l[0], std::max(l[1], l[2]));
      const double lmid = l[0] + l[1] + l[2] - lmin - lmax;
      const double sin2 = lmin * cross * cross / (l[0] * l[1] * l[2]);
      const double cosLargest = (lmin + lmid - lmax) / (2.0 * std::sqrt(lmin * lmid));
      if (sin2 < smallestSin2)
      {
        smallestSin2 = sin2;
        smallestAt = t;
      }
      if (cosLargest < largestCos)
      {
        largestCos = cosLargest;
        largestAt = t;
      }
      if (sin2 < sin2Bound)
      {
        ++stats.trianglesBelowBoundAtSmallInputAngles;
      }
    }
    for (std::uint32_t i = 0; i < 3; ++i)
    {
      const std::uint32_t e = 3 * t + i;
      const std::uint32_t s = mesh.segment[e];
      const std::uint32_t f = mesh.twin[e];
      if (s == kNone || s == kBoundarySegment || (f != kNone && f < e))
      {
        continue;
      }
      out.segmentEdges.push_back(outputId[mesh.origin(e)]);
      out.segmentEdges.push_back(outputId[mesh.destination(e)]);
      out.segmentEdgeInputSegment.push_back(s);
    }
  }
  {
    double lo = 0.0, hi = 0.0;
    const std::uint32_t* c = &mesh.corner[3 * std::size_t(smallestAt)];
    triangleAngles(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]), lo, hi);
    stats.minAngleDegrees = lo;
    c = &mesh.corner[3 * std::size_t(largestAt)];
    triangleAngles(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]), lo, hi);
    stats.maxAngleDegrees = hi;
  }
  stats.outputVertices = std::uint32_t(out.points.size() / 2);
  stats.triangles = std::uint32_t(out.triangles.size() / 3);
  stats.steinerPoints = stats.segmentSplitVertices + stats.triangleSplitVertices;
  stats.seconds = clock.seconds();
  progress(1.0, "done");
  return out;
}

} // namespace ruppert
