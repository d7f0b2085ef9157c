// EdgeContraction.cxx — two free Steiner points replaced by one (issue 23).
//
// Removing a point with its neighbours fixed rarely keeps the bounds: the
// hole's constrained Delaunay triangulation is its best triangulation (it
// maximizes the smallest angle), and refinement put the point there because
// the neighbourhood needed one (measured, docs/quality.md: 6 of 1279 free
// points of lake-like at 20 degrees could go; over Data 0.2% fewer
// triangles, for 70% more instructions on the square at 100 k; not kept). Two neighbouring points often do the work one
// would, if that one were placed anew: contracting the edge vw between two
// free Steiner points (VertexKind::TriangleSplit, closed rings with no
// subsegment at either) replaces the two stars, n + 2 triangles, by a fan of
// n triangles from one point q over the union's ring of n vertices: one
// point and two triangles fewer.
//
// q is the ODT point of the fan from the midpoint m of vw (StarDirections.h,
// as relocation moves), m itself or the ring's centroid, the first that is
// admissible: every fan triangle counter-clockwise (q in the ring's kernel)
// and meeting every bound refinement ran with (meetsAllBounds: the minimum
// angle with relocation's hair of margin, the maximum angle, the area bound
// of the region and the area field, the edge length and the size field),
// and no subsegment of the ring encroached. Then w moves to q, v leaves the mesh, and Lawson flips make
// the triangulation constrained Delaunay again (a flip raises the smaller
// of its two triangles' smallest angles); the triangles they make are
// assessed again like a relocation's, so a flip that broke a size bound is
// refined as usual.
//
// Cheap tests first: n times the angle bound must fit in 360 degrees, and the
// union's area in n times the area bound.
#include "Refinement.h"
#include "StarDirections.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>

namespace ruppert
{

namespace
{
constexpr std::size_t kLargestUnion = 18;
constexpr std::size_t kCandidates = 3;

// A star's ring and triangles (collectFreeRing), out of line: inlined into
// contractEdge the walk pushes contractEdge's own vector calls out of line
// (callgrind, --coarsen at 13 k triangles: +3.4% instructions).
[[gnu::noinline]] bool collectStar(const Triangulation& mesh, std::uint32_t fromV, std::vector<std::uint32_t>& ring,
  std::vector<char>& linkConstrained, std::vector<std::uint32_t>& triangles)
{
  return collectFreeRing(mesh, fromV, kLargestUnion, ring, linkConstrained, &triangles);
}

} // namespace

bool Refiner::contractEdge(std::uint32_t e)
{
  const std::uint32_t v = mesh_.origin(e), w = mesh_.destination(e);
  const std::uint32_t f = mesh_.twin[e];
  if (f == kNone || kinds_[w] != VertexKind::TriangleSplit ||
    !collectStar(mesh_, e, contractRingV_, contractLinkV_, contractOld_) ||
    !collectStar(mesh_, f, contractRingW_, contractLinkW_, contractOldW_))
  {
    return false;
  }
  // ring(v) = w, x, ..., y and ring(w) = v, y, ..., x: the union's ring is
  // x, ..., y from the first and what lies between y and x in the second.
  const std::size_t kv = contractRingV_.size(), kw = contractRingW_.size();
  const std::size_t n = kv + kw - 4;
  if (n < 3 || double(n) * settings_.minAngleDegrees > 360.0 || contractRingV_[1] != contractRingW_[kw - 1] ||
    contractRingV_[kv - 1] != contractRingW_[1])
  {
    return false;
  }
  contractUnionRing_.assign(contractRingV_.begin() + 1, contractRingV_.end());
  contractUnionLink_.assign(contractLinkV_.begin() + 1, contractLinkV_.end() - 1);
  contractUnionLink_.push_back(contractLinkW_[1]);
  for (std::size_t j = 2; j + 1 < kw; ++j)
  {
    contractUnionRing_.push_back(contractRingW_[j]);
    contractUnionLink_.push_back(contractLinkW_[j]);
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (std::find(contractUnionRing_.begin() + std::ptrdiff_t(i) + 1, contractUnionRing_.end(), contractUnionRing_[i]) !=
      contractUnionRing_.end())
    {
      return false; // a vertex joined to both v and w by more than the two triangles on vw
    }
  }
  // The triangles on vw are in both stars.
  contractOld_.insert(contractOld_.end(), contractOldW_.begin() + 1, contractOldW_.end() - 1);
  const std::uint32_t region = mesh_.region[triangleOf(e)];
  const double* pv = mesh_.point(v);
  const double* pw = mesh_.point(w);
  const double m[2] = { 0.5 * (pv[0] + pw[0]), 0.5 * (pv[1] + pw[1]) };
  StarDirections toward;
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double* a = mesh_.point(contractUnionRing_[i]);
    const double* b = mesh_.point(contractUnionRing_[(i + 1) % n]);
    toward.add(a[0] - m[0], a[1] - m[1], b[0] - m[0], b[1] - m[1], double(n));
    area2 += signedArea2(m, a, b);
  }
  const double maxArea = settings_.areaBoundIn(region);
  double directions[2][2];
  if ((maxArea > 0.0 && 0.5 * area2 > double(n) * maxArea) || !toward.write(directions))
  {
    return false;
  }
  // The ODT point (where the fan's triangles are closest to the best
  // shape), then the midpoint and the ring's centroid; the first admissible
  // one is taken. (Nine positions, the best of them taken, with the half and
  // quarter moves and the two ends: 88 829 triangles against 90 477 on the
  // square at 100 k, for 3.4x the coarsening's instructions.)
  const double candidates[kCandidates][2] = { { m[0] + directions[0][0], m[1] + directions[0][1] },
    { m[0], m[1] }, { m[0] + directions[1][0], m[1] + directions[1][1] } };
  const double* best = nullptr;
  std::size_t witness = 0;
  for (std::size_t c = 0; c < kCandidates && best == nullptr; ++c)
  {
    if (admitsContraction(candidates[c], region, witness))
    {
      best = candidates[c];
    }
  }
  if (best == nullptr)
  {
    return false;
  }
  contractFan_.clear();
  for (std::size_t i = 0; i < n; ++i)
  {
    contractFan_.insert(contractFan_.end(), { w, contractUnionRing_[i], contractUnionRing_[(i + 1) % n] });
  }
  mesh_.xy[2 * std::size_t(w)] = best[0];
  mesh_.xy[2 * std::size_t(w) + 1] = best[1];
  mesh_.vertexEdge[v] = kNone;
  mesh_.replaceTriangles(contractOld_, contractFan_.data(), std::uint32_t(n));
  mesh_.restoreDelaunayAround(w, 3 * mesh_.newTriangles.front());
  for (const std::uint32_t u : mesh_.newTriangles)
  {
    checkSubsegmentsOf(u);
    assessTriangle(u);
  }
  ++removedVertices;
  return true;
}

bool Refiner::meetsAllBounds(const double* a, const double* b, const double* c, std::uint32_t region) const
{
  if (skinnyRatio_ > 0.0 && smallestAngleSin2(a, b, c) < relocationGuardSin2_)
  {
    return false;
  }
  int corner = 0;
  if (maxAngleCos_ > -2.0 && largestAngleCos(a, b, c, corner) < maxAngleCos_)
  {
    return false;
  }
  const double longest = std::max({ squaredDistance(a, b), squaredDistance(b, c), squaredDistance(c, a) });
  const double centroid[2] = { (a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0 };
  // The area bound as assessTriangle() reads it (the area field at the
  // centroid computed the same way).
  const double maxArea =
    settings_.areaField ? settings_.areaBoundAt(region, centroid[0], centroid[1]) : settings_.areaBoundIn(region);
  if (maxArea > 0.0 && 0.5 * signedArea2(a, b, c) > maxArea)
  {
    return false;
  }
  if (settings_.maxEdgeLength > 0.0 && longest > settings_.maxEdgeLength * settings_.maxEdgeLength)
  {
    return false;
  }
  if (settings_.sizeField)
  {
    const double wanted = settings_.sizeField(
      (a[0] + b[0] + c[0]) * (1.0 / 3.0), (a[1] + b[1] + c[1]) * (1.0 / 3.0));
    if (wanted > 0.0 && longest > wanted * wanted)
    {
      return false;
    }
  }
  return true;
}

bool Refiner::admitsContraction(const double* q, std::uint32_t region, std::size_t& witness) const
{
  // The fan from q over contractUnionRing_: counter-clockwise, every bound met,
  // no subsegment of the ring encroached. The triangle that turned the last
  // candidate away is tried first: neighbouring candidates mostly fail on it.
  if (!std::isfinite(q[0]) || !std::isfinite(q[1]))
  {
    return false;
  }
  const std::size_t n = contractUnionRing_.size();
  for (std::size_t tried = 0; tried < n; ++tried)
  {
    const std::size_t i = (witness + tried) % n;
    const double* a = mesh_.point(contractUnionRing_[i]);
    const double* b = mesh_.point(contractUnionRing_[(i + 1) % n]);
    if (orientation(q, a, b) <= 0 || !meetsAllBounds(q, a, b, region) ||
      (contractUnionLink_[i] && encroaches(a, b, q)))
    {
      witness = i;
      return false;
    }
  }
  return true;
}

bool Refiner::contractEdges()
{
  // Each free point with a free neighbour, in creation order: its shortest
  // spoke to one. (All its spokes, shortest first until one contracts:
  // 88 937 triangles against 90 569 on the square at 100 k, for 1.6x the
  // time.)
  const std::uint64_t before = removedVertices;
  const std::uint32_t count = mesh_.vertexCount();
  for (std::uint32_t v = 0; v < count; ++v)
  {
    const std::uint32_t fromV = mesh_.vertexEdge[v];
    if (kinds_[v] != VertexKind::TriangleSplit || fromV == kNone || mesh_.corner[fromV] != v)
    {
      continue;
    }
    contractSpokes_.clear();
    std::uint32_t e = fromV;
    do
    {
      if (mesh_.isConstrained(e) || mesh_.twin[e] == kNone)
      {
        break;
      }
      if (kinds_[mesh_.destination(e)] == VertexKind::TriangleSplit)
      {
        contractSpokes_.emplace_back(squaredDistance(mesh_.point(v), mesh_.point(mesh_.destination(e))), e);
      }
      e = mesh_.twin[prevEdge(e)];
    } while (e != kNone && e != fromV && contractSpokes_.size() <= kLargestUnion);
    if (e != fromV)
    {
      continue;
    }
    if (!contractSpokes_.empty())
    {
      contractEdge(std::min_element(contractSpokes_.begin(), contractSpokes_.end())->second);
    }
  }
  return removedVertices != before;
}

} // namespace ruppert
