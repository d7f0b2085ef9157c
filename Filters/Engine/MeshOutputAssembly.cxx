// MeshOutputAssembly.cxx — MeshingRun::writeOutput(): the mesh's live
// triangles and vertices written into MeshOutput's flat arrays, each array of
// the triangulation released once the output no longer reads it.
#include "MeshingRun.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ruppert
{

namespace
{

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

template <typename T>
void release(std::vector<T>& v)
{
  std::vector<T>().swap(v);
}

} // namespace

void MeshingRun::writeOutput()
{
  // The triangulation is not needed after this stage: each of its arrays is
  // released as soon as the output no longer reads it, so that the output
  // does not come on top of the whole triangulation (at 10 M triangles the
  // triangulation is ~50 bytes per triangle and the output ~30).
  outputTriangles_ = mesh_.liveTriangleCount();
  std::uint32_t outputVertices = 0;
  const std::vector<std::uint32_t> outputId = numberOutputVertices(outputVertices);
  writeSegmentEdges(outputId);
  writeTrianglesAndAngles(outputId);
  writePoints(outputId, outputVertices);
}

std::vector<std::uint32_t> MeshingRun::numberOutputVertices(std::uint32_t& outputVertices)
{
  MeshOutput& out = out_;
  const Triangulation& mesh = mesh_;
  const RepairedInput& repaired = repaired_;
  const std::uint32_t inputFirst = inputFirst_;
  const std::uint32_t slots = mesh.triangleSlots();

  // Output: live triangles, their vertices renumbered in creation order.
  std::vector<std::uint32_t> outputId(mesh.vertexCount(), kNoVertex);
  for (std::uint32_t t = 0; t < slots; ++t)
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
    if (outputId[v] != kNoVertex)
    {
      outputId[v] = outputVertices++;
    }
  }
  // Input points keep their coordinates bit for bit: scaling by a power of two and back is exact.
  out.inputPointToVertex.resize(repaired.inputToUnique.size());
  for (std::size_t i = 0; i < repaired.inputToUnique.size(); ++i)
  {
    out.inputPointToVertex[i] = outputId[inputFirst + repaired.inputToUnique[i]];
  }
  return outputId;
}

void MeshingRun::writeSegmentEdges(const std::vector<std::uint32_t>& outputId)
{
  MeshOutput& out = out_;
  Triangulation& mesh = mesh_;
  const std::uint32_t slots = mesh.triangleSlots();

  // Mesh edges on input segments, once each (from the half-edge with the
  // larger id, or the only one). A small mesh's in one allocation each.
  out.segmentEdges.reserve(256);
  out.segmentEdgeInputSegment.reserve(128);
  for (std::uint32_t t = 0; t < slots; ++t)
  {
    if (!mesh.isAlive(t))
    {
      continue;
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
  release(mesh.twin);
  release(mesh.segment);
  release(mesh.vertexEdge);
  release(mesh.freeTriangles);
}

void MeshingRun::writeTrianglesAndAngles(const std::vector<std::uint32_t>& outputId)
{
  MeshOutput& out = out_;
  MeshStats& stats = stats_;
  Triangulation& mesh = mesh_;
  const DomainResult& domain = domain_;
  const MeshOptions& options = options_;
  const std::uint32_t slots = mesh.triangleSlots();
  const std::size_t triangleCount = outputTriangles_;

  // Angle statistics without trigonometry per triangle: the smallest angle
  // is opposite the shortest edge and sin^2 of it, lmin^2 cross^2 / (l0 l1 l2),
  // grows with it up to 60 degrees; the largest is opposite the longest edge
  // and its cosine, (la + lb - lc) / (2 sqrt(la lb)), falls as it grows. Only
  // the two extreme triangles get their angles measured.
  const double minAngleBound = options.refine ? options.minAngleDegrees : 0.0;
  const double sinBound = std::sin(minAngleBound * kPi / 180.0);
  const double sin2Bound = sinBound * sinBound;
  const double cosMaxBound = options.refine ? maxAngleBoundCos(options.maxAngleDegrees) : -2.0;
  double smallestSin2 = HUGE_VAL, largestCos = HUGE_VAL;
  std::uint32_t smallestAt = kNone, largestAt = kNone;
  out.triangles.resize(3 * triangleCount);
  out.triangleRegion.resize(triangleCount);
  std::size_t k = 0;
  for (std::uint32_t t = 0; t < slots; ++t)
  {
    if (!mesh.isAlive(t))
    {
      continue;
    }
    const std::uint32_t* c = &mesh.corner[3 * t];
    out.triangles[3 * k] = outputId[c[0]];
    out.triangles[3 * k + 1] = outputId[c[1]];
    out.triangles[3 * k + 2] = outputId[c[2]];
    out.triangleRegion[k] = domain.regions[mesh.region[t]].attribute;
    ++k;
    const double* p0 = mesh.point(c[0]);
    const double* p1 = mesh.point(c[1]);
    const double* p2 = mesh.point(c[2]);
    const double l[3] = { (p0[0] - p1[0]) * (p0[0] - p1[0]) + (p0[1] - p1[1]) * (p0[1] - p1[1]),
      (p1[0] - p2[0]) * (p1[0] - p2[0]) + (p1[1] - p2[1]) * (p1[1] - p2[1]),
      (p2[0] - p0[0]) * (p2[0] - p0[0]) + (p2[1] - p0[1]) * (p2[1] - p0[1]) };
    const double cross = signedArea2(p0, p1, p2);
    double lmin, lmid, lmax;
    sortSquaredEdges(l, lmin, lmid, lmax);
    // lmin cross^2 / (l0 l1 l2), without the triple product that
    // underflows for features 1e-100 of the input's size.
    const double sin2 = cross * cross / (lmid * lmax);
    // The refinement's own formula (Predicates.h): the count above the bound
    // is of the triangles the refinement saw above it.
    const double cosLargest = largestAngleCosOfSquaredEdges(l);
    if (sin2 < smallestSin2 || smallestAt == kNone)
    {
      smallestSin2 = sin2;
      smallestAt = t;
    }
    if (cosLargest < largestCos || largestAt == kNone)
    {
      largestCos = cosLargest;
      largestAt = t;
    }
    if (cosLargest < cosMaxBound)
    {
      ++stats.trianglesAboveMaxAngleAtInputAngles;
    }
    if (sin2 < sin2Bound)
    {
      ++stats.trianglesBelowBoundAtSmallInputAngles;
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
  release(mesh.corner);
  release(mesh.region);
}

void MeshingRun::writePoints(const std::vector<std::uint32_t>& outputId, std::uint32_t outputVertices)
{
  MeshOutput& out = out_;
  MeshStats& stats = stats_;
  Triangulation& mesh = mesh_;
  const std::vector<VertexKind>& kinds = kinds_;
  const double unscale = unscale_;
  const std::size_t triangleCount = outputTriangles_;

  out.points.resize(2 * std::size_t(outputVertices));
  out.vertexKinds.resize(outputVertices);
  for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v)
  {
    const std::uint32_t id = outputId[v];
    if (id == kNoVertex)
    {
      continue;
    }
    out.points[2 * std::size_t(id)] = mesh.xy[2 * std::size_t(v)] * unscale;
    out.points[2 * std::size_t(id) + 1] = mesh.xy[2 * std::size_t(v) + 1] * unscale;
    out.vertexKinds[id] = kinds[v];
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
  release(mesh.xy);
  stats.outputVertices = outputVertices;
  stats.triangles = std::uint32_t(triangleCount);
  stats.steinerPoints = stats.segmentSplitVertices + stats.triangleSplitVertices;
}

} // namespace ruppert
