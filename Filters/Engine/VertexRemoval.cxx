// VertexRemoval.cxx — removing the Steiner points the finished mesh does not
// need (issue 23).
//
// Refinement inserts a point for the bad triangle of the moment; points
// inserted later near it often make it redundant: its star, triangulated
// without it, would meet every bound too. So when the queues are empty, each
// free Steiner point v (VertexKind::TriangleSplit, its star a closed ring
// with no subsegment at v; input points and points on segments stay) is
// taken out if the hole can be filled as follows:
//   * the ring's k vertices are cut into k - 2 triangles by ears. Of the
//     convex ears (a, b, c) of the ring, the one whose circumcircle holds v
//     deepest (least power of v, in-circle over area) is cut first: Devillers
//     ("On deletion in Delaunay triangulations", 1999) shows it is a triangle
//     of the Delaunay triangulation without v, so the ears give the hole's
//     Delaunay triangulation; every diagonal is checked locally Delaunay
//     again with the exact in-circle test, and the triangles beyond the ring
//     were constrained Delaunay before and stay so (their circumcircles held
//     no vertex, and now hold one fewer). The triangulation stays constrained
//     Delaunay, as every step of refinement leaves it;
//   * each ear, as it is cut, must meet every bound refinement ran with: the
//     minimum angle (with relocation's hair of margin), the maximum angle, the
//     area bound of its region and the area field, the edge length bound and
//     the size field; an ear on a subsegment of the ring must not encroach it
//     (implied by the angle with diametral lenses, not with circles). At the
//     first ear that fails the point stays.
// Removal never makes a triangle bad, so nothing is queued again; a removal
// can make a neighbour removable, so the points are swept in creation order
// until a sweep removes none (at most kSweeps).
//
// A free point has at least 3 and, with an angle bound alpha, at most
// 360 / alpha neighbours; stars above kLargestHole are left alone. The cheap
// test first: the k - 2 new triangles share the star's area, so a star of
// more than k - 2 times the area bound cannot lose its point.
#include "Refinement.h"

#include "Predicates.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ruppert
{

namespace
{
constexpr std::uint32_t kLargestHole = 18;
constexpr int kSweeps = 4;

// The in-circle determinant of d against counter-clockwise abc in doubles
// (> 0: d inside the circle); over twice abc's area it is the negative power
// of d with respect to the circle, up to a positive factor.
double inCircleApprox(const double* a, const double* b, const double* c, const double* d)
{
  const double adx = a[0] - d[0], ady = a[1] - d[1];
  const double bdx = b[0] - d[0], bdy = b[1] - d[1];
  const double cdx = c[0] - d[0], cdy = c[1] - d[1];
  return (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) + (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
    (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
}
} // namespace

void Refiner::removeRedundantVertices()
{
  for (int sweep = 0; sweep < kSweeps; ++sweep)
  {
    const std::uint64_t before = removedVertices;
    const std::uint32_t n = mesh_.vertexCount();
    for (std::uint32_t v = 0; v < n; ++v)
    {
      if (kinds_[v] == VertexKind::TriangleSplit && mesh_.vertexEdge[v] != kNone)
      {
        removeFreeVertex(v);
      }
    }
    if (removedVertices == before)
    {
      break;
    }
  }
}

bool Refiner::removeFreeVertex(std::uint32_t v)
{
  const std::uint32_t fromV = mesh_.vertexEdge[v];
  if (fromV == kNone || mesh_.corner[fromV] != v || !mesh_.isAlive(triangleOf(fromV)))
  {
    return false;
  }
  removalRing_.clear();
  removalLinkConstrained_.clear();
  std::uint32_t e = fromV;
  do
  {
    if (mesh_.isConstrained(e) || mesh_.twin[e] == kNone)
    {
      return false; // a subsegment or the boundary at v: not free
    }
    removalRing_.push_back(mesh_.destination(e));
    removalLinkConstrained_.push_back(mesh_.isConstrained(nextEdge(e)));
    e = mesh_.twin[prevEdge(e)];
  } while (e != kNone && e != fromV && removalRing_.size() <= kLargestHole);
  const std::uint32_t k = std::uint32_t(removalRing_.size());
  if (e != fromV || k < 3 || k > kLargestHole)
  {
    return false;
  }
  const std::uint32_t region = mesh_.region[triangleOf(fromV)];
  const double* p = mesh_.point(v);
  const double maxArea = settings_.areaBoundIn(region);
  if (maxArea > 0.0)
  {
    double area2 = 0.0;
    for (std::uint32_t j = 0; j < k; ++j)
    {
      area2 += signedArea2(p, mesh_.point(removalRing_[j]), mesh_.point(removalRing_[(j + 1) % k]));
    }
    if (0.5 * area2 > double(k - 2) * maxArea)
    {
      return false;
    }
  }
  if (!triangulateHole(p, region) || !holeIsDelaunay())
  {
    return false;
  }
  removalCorners_.clear();
  for (const std::uint32_t j : removalTriangles_)
  {
    removalCorners_.push_back(removalRing_[j]);
  }
  mesh_.replaceStar(v, fromV, removalCorners_.data(), std::uint32_t(removalCorners_.size() / 3));
  ++removedVertices;
  return true;
}

bool Refiner::triangulateHole(const double* p, std::uint32_t region)
{
  const std::uint32_t k = std::uint32_t(removalRing_.size());
  std::array<std::uint32_t, kLargestHole> before{}, after{};
  for (std::uint32_t j = 0; j < k; ++j)
  {
    before[j] = (j + k - 1) % k;
    after[j] = (j + 1) % k;
  }
  auto at = [this](std::uint32_t j) { return mesh_.point(removalRing_[j]); };
  // Ear (x, y, z) of ring positions: counter-clockwise, within the bounds,
  // and not encroaching a subsegment of the ring it lies on.
  auto earMeetsBounds = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
    const double* a = at(x);
    const double* b = at(y);
    const double* c = at(z);
    if (orientation(a, b, c) <= 0 || !meetsAllBounds(a, b, c, region))
    {
      return false;
    }
    const std::uint32_t corners[3] = { x, y, z };
    for (int i = 0; i < 3; ++i)
    {
      const std::uint32_t from = corners[i], to = corners[(i + 1) % 3];
      if (to == (from + 1) % k && removalLinkConstrained_[from] &&
        encroaches(at(from), at(to), at(corners[(i + 2) % 3])))
      {
        return false;
      }
    }
    return true;
  };
  removalTriangles_.clear();
  std::uint32_t left = k, start = 0;
  while (left > 3)
  {
    // The ear whose circumcircle holds p least deep (Devillers).
    std::uint32_t best = kNone;
    double deepest = HUGE_VAL;
    std::uint32_t j = start;
    for (std::uint32_t n = 0; n < left; ++n, j = after[j])
    {
      const double* a = at(before[j]);
      const double* c = at(after[j]);
      const double area2 = signedArea2(a, at(j), c);
      if (!(area2 > 0.0))
      {
        continue;
      }
      const double depth = inCircleApprox(a, at(j), c, p) / area2;
      if (depth < deepest)
      {
        deepest = depth;
        best = j;
      }
    }
    if (best == kNone || !earMeetsBounds(before[best], best, after[best]))
    {
      return false;
    }
    // No other ring vertex left may lie in the ear (rounding could pick one
    // that holds one).
    const double* a = at(before[best]);
    const double* b = at(best);
    const double* c = at(after[best]);
    for (std::uint32_t m = after[after[best]]; m != before[best]; m = after[m])
    {
      const double* q = at(m);
      if (orientation(a, b, q) >= 0 && orientation(b, c, q) >= 0 && orientation(c, a, q) >= 0)
      {
        return false;
      }
    }
    removalTriangles_.insert(removalTriangles_.end(), { before[best], best, after[best] });
    after[before[best]] = after[best];
    before[after[best]] = before[best];
    start = after[best];
    --left;
  }
  if (!earMeetsBounds(before[start], start, after[start]))
  {
    return false;
  }
  removalTriangles_.insert(removalTriangles_.end(), { before[start], start, after[start] });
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

bool Refiner::holeIsDelaunay() const
{
  // Each diagonal x -> y of one new triangle is y -> x of another; the apex
  // of the other must not be strictly inside the first one's circumcircle.
  const std::size_t count = removalTriangles_.size() / 3;
  for (std::size_t s = 0; s < count; ++s)
  {
    const std::uint32_t* t = &removalTriangles_[3 * s];
    for (int i = 0; i < 3; ++i)
    {
      const std::uint32_t x = t[i], y = t[(i + 1) % 3], z = t[(i + 2) % 3];
      for (std::size_t r = s + 1; r < count; ++r)
      {
        const std::uint32_t* u = &removalTriangles_[3 * r];
        for (int j = 0; j < 3; ++j)
        {
          if (u[j] == y && u[(j + 1) % 3] == x &&
            inCircle(mesh_.point(removalRing_[x]), mesh_.point(removalRing_[y]), mesh_.point(removalRing_[z]),
              mesh_.point(removalRing_[u[(j + 2) % 3]])) > 0)
          {
            return false;
          }
        }
      }
    }
  }
  return true;
}

} // namespace ruppert
