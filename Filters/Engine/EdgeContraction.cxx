// EdgeContraction.cxx — two free Steiner points replaced by one (issue 23).
//
// Removing a point with its neighbours fixed (VertexRemoval.cxx) rarely
// keeps the bounds: the hole's constrained Delaunay triangulation is the
// best triangulation of it, and refinement put the point there because the
// neighbourhood needed one. Two neighbouring points often do the work one
// would, if that one were placed anew: contracting the edge vw between two
// free Steiner points (VertexKind::TriangleSplit, closed rings with no
// subsegment at either) replaces the two stars, n + 2 triangles, by a fan of
// n triangles from one point q over the union's ring of n vertices: one
// point and two triangles fewer.
//
// q is chosen among v, w, the midpoint m of vw, and the full and half moves
// from m toward the ODT point of the fan and the ring's centroid
// (StarDirections.h), as relocation chooses; admissible when every fan
// triangle is counter-clockwise (q in the ring's kernel) and meets every
// bound (VertexRemoval.cxx's meetsAllBounds: angles with relocation's
// margin, area, edge, size field) and no subsegment of the ring is
// encroached. Of the admissible positions, the one with the largest smallest
// angle wins. Then w moves to q, v leaves the mesh, and Lawson flips make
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
constexpr std::size_t kCandidates = 9; // v, w, m, and three steps toward each of two points

// The ring around the origin of half-edge fromV, counter-clockwise, starting
// with fromV's destination; per ring vertex whether the ring edge after it
// is a subsegment; the star's triangles. False when the origin is not free
// (a subsegment or the boundary at it) or its star is larger than `largest`.
bool collectFreeRing(const Triangulation& mesh, std::uint32_t fromV, std::size_t largest,
  std::vector<std::uint32_t>& ring, std::vector<char>& linkConstrained, std::vector<std::uint32_t>& triangles)
{
  ring.clear();
  linkConstrained.clear();
  triangles.clear();
  std::uint32_t e = fromV;
  do
  {
    if (mesh.isConstrained(e) || mesh.twin[e] == kNone)
    {
      return false;
    }
    ring.push_back(mesh.destination(e));
    linkConstrained.push_back(mesh.isConstrained(nextEdge(e)));
    triangles.push_back(triangleOf(e));
    e = mesh.twin[prevEdge(e)];
  } while (e != kNone && e != fromV && ring.size() <= largest);
  return e == fromV && ring.size() >= 3;
}
} // namespace

bool Refiner::contractEdge(std::uint32_t e)
{
  const std::uint32_t v = mesh_.origin(e), w = mesh_.destination(e);
  const std::uint32_t f = mesh_.twin[e];
  if (f == kNone || kinds_[w] != VertexKind::TriangleSplit ||
    !collectFreeRing(mesh_, e, kLargestUnion, contractRingV_, contractLinkV_, contractOld_) ||
    !collectFreeRing(mesh_, f, kLargestUnion, contractRingW_, contractLinkW_, contractOldW_))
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
  removalRing_.assign(contractRingV_.begin() + 1, contractRingV_.end());
  removalLinkConstrained_.assign(contractLinkV_.begin() + 1, contractLinkV_.end() - 1);
  removalLinkConstrained_.push_back(contractLinkW_[1]);
  for (std::size_t j = 2; j + 1 < kw; ++j)
  {
    removalRing_.push_back(contractRingW_[j]);
    removalLinkConstrained_.push_back(contractLinkW_[j]);
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (std::find(removalRing_.begin() + std::ptrdiff_t(i) + 1, removalRing_.end(), removalRing_[i]) !=
      removalRing_.end())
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
    const double* a = mesh_.point(removalRing_[i]);
    const double* b = mesh_.point(removalRing_[(i + 1) % n]);
    toward.add(a[0] - m[0], a[1] - m[1], b[0] - m[0], b[1] - m[1], double(n));
    area2 += signedArea2(m, a, b);
  }
  const double maxArea = settings_.areaBoundIn(region);
  double directions[2][2];
  if ((maxArea > 0.0 && 0.5 * area2 > double(n) * maxArea) || !toward.write(directions))
  {
    return false;
  }
  double candidates[kCandidates][2] = { { m[0], m[1] }, { pv[0], pv[1] }, { pw[0], pw[1] } };
  std::size_t count = 3;
  for (const auto& d : directions)
  {
    for (const double step : { 1.0, 0.5, 0.25 })
    {
      candidates[count][0] = m[0] + step * d[0];
      candidates[count][1] = m[1] + step * d[1];
      ++count;
    }
  }
  double bestSmallest = -1.0;
  double best[2] = { 0.0, 0.0 };
  for (std::size_t c = 0; c < kCandidates; ++c)
  {
    const double* q = candidates[c];
    double smallest = HUGE_VAL;
    if (admitsContraction(q, region, smallest) && smallest > bestSmallest)
    {
      bestSmallest = smallest;
      best[0] = q[0];
      best[1] = q[1];
    }
  }
  if (!(bestSmallest >= 0.0))
  {
    return false;
  }
  removalCorners_.clear();
  for (std::size_t i = 0; i < n; ++i)
  {
    removalCorners_.insert(removalCorners_.end(), { w, removalRing_[i], removalRing_[(i + 1) % n] });
  }
  mesh_.xy[2 * std::size_t(w)] = best[0];
  mesh_.xy[2 * std::size_t(w) + 1] = best[1];
  mesh_.vertexEdge[v] = kNone;
  mesh_.replaceTriangles(contractOld_, removalCorners_.data(), std::uint32_t(n));
  mesh_.restoreDelaunayAround(w, 3 * mesh_.newTriangles.front());
  for (const std::uint32_t u : mesh_.newTriangles)
  {
    checkSubsegmentsOf(u);
    assessTriangle(u);
  }
  ++removedVertices;
  return true;
}

bool Refiner::admitsContraction(const double* q, std::uint32_t region, double& smallest) const
{
  // The fan from q over removalRing_: counter-clockwise, every bound met,
  // no subsegment of the ring encroached.
  if (!std::isfinite(q[0]) || !std::isfinite(q[1]))
  {
    return false;
  }
  const std::size_t n = removalRing_.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const double* a = mesh_.point(removalRing_[i]);
    const double* b = mesh_.point(removalRing_[(i + 1) % n]);
    const double sin2 = smallestAngleSin2(q, a, b);
    smallest = std::min(smallest, sin2);
    if (sin2 < relocationGuardSin2_ || orientation(q, a, b) <= 0 || !meetsAllBounds(q, a, b, region) ||
      (removalLinkConstrained_[i] && encroaches(a, b, q)))
    {
      return false;
    }
  }
  return true;
}

bool Refiner::contractEdges()
{
  // Each free point with a free neighbour: its spokes, shortest first, until
  // one contracts.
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
    std::sort(contractSpokes_.begin(), contractSpokes_.end());
    for (const auto& spoke : contractSpokes_)
    {
      if (contractEdge(spoke.second))
      {
        break;
      }
    }
  }
  return removedVertices != before;
}

} // namespace ruppert
