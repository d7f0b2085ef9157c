// Relocation.cxx — moving a Steiner point instead of inserting another.
//
// Why insertion alone stalls above 30 degrees. A triangle pqr (shortest edge
// pq, smallest angle theta at r) is destroyed only by a point inside its
// circumcircle, of radius R = |pq| / (2 sin theta). The point's nearest
// vertex is then at most R away, so the edges it makes can be as short as
// |pq| / (2 sin theta): 1.0 |pq| at 30 degrees, which is why Ruppert's proof
// stops there, and 0.78 |pq| for a triangle just below 40 degrees. Such
// barely bad triangles are most of what is left at high bounds, and each
// point inserted for one makes edges shorter than the edge it was inserted
// for, next to which the next barely bad triangle sits. Measured on Data/ at
// 40 degrees with the locally optimal points alone: 59 of 65 inputs run away
// (fig3-polygon's shortest edge shrinks 12x between 200 and 400 Steiner
// points, all in one cluster).
//
// A barely bad triangle is nearly always fixed better by moving one of its
// corners a little, if that corner is a Steiner point refinement put inside
// the domain. So before a skinny triangle is split, each of its corners that
// is free (VertexKind::TriangleSplit, its star a closed ring with no
// constrained edge at it: input points and points on segments never move)
// is offered six positions, the full, half and quarter moves toward the
// optimal-Delaunay point of its star (Chen & Xu: the area-weighted mean of
// the star's circumcenters) and toward the centroid of its ring, as
// Smoothing.h does. A position is admissible only if every triangle of the
// star would meet the bounds there: all angles at least the bound (not
// merely better than now: a move never trades one bad triangle for another),
// the largest angle within the maximum angle bound, areas and edges within
// their bounds and the size field, every triangle counter-clockwise (the
// point stays in the kernel of its ring), and no subsegment of the ring
// encroached. Of the admissible positions over the three corners, the one
// that raises its star's smallest angle most wins; if none is admissible, the
// triangle is split as before.
//
// A triangle above the maximum angle bound is offered the same moves
// (Refinement.cxx says why insertion alone does not end there): any
// admissible position will do, the one with the largest smallest angle wins.
//
// After the move the triangulation is made constrained Delaunay again by
// Lawson flips from the star (Triangulation::restoreDelaunayAround); a flip
// raises the smaller of the two triangles' smallest angles, so the star's
// bound survives it, and every triangle the move or the flips made is
// assessed again. Moves are capped at 4 per vertex of the mesh plus 1000 in
// a run (so a cycle of moves cannot run forever; never reached on Data/).
//
// Measured on the 65 Data/*.poly inputs: at 40 degrees every input converges
// (6 without relocation); at 38 degrees 0.69x the triangles, at 30 and 33
// degrees 0.95x and 0.94x, on no input more.
#include "Refinement.h"
#include "StarDirections.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>

namespace ruppert
{

namespace
{
constexpr std::uint64_t kMovesPerVertex = 4;
constexpr std::uint64_t kExtraMoves = 1000;
constexpr std::size_t kLargestStar = 32;
} // namespace

bool Refiner::isStillSkinny(std::uint32_t t) const
{
  // The test assessTriangle() queued it by: (circumradius / shortest)^2
  // above the bound's.
  const std::uint32_t* c = &mesh_.corner[3 * std::size_t(t)];
  const double* p0 = mesh_.point(c[0]);
  const double* p1 = mesh_.point(c[1]);
  const double* p2 = mesh_.point(c[2]);
  return radiusEdgeRatioSquared(squaredDistance(p0, p1), squaredDistance(p1, p2), squaredDistance(p2, p0),
           signedArea2(p0, p1, p2)) > skinnyRatio_;
}

bool Refiner::bestRelocation(std::uint32_t v, std::uint32_t fromV, double* to, double& gain)
{
  if (kinds_[v] != VertexKind::TriangleSplit || !collectRelocatableRing(fromV))
  {
    return false;
  }
  const double* p = mesh_.point(v);
  double directions[2][2];
  double smallestNow = HUGE_VAL;
  if (!relocationDirections(p, directions, smallestNow))
  {
    return false;
  }
  // The star's triangles share one region (no constrained edge at v).
  const double maxArea = settings_.areaBoundIn(mesh_.region[triangleOf(fromV)]);
  const double maxEdge2 = settings_.maxEdgeLength > 0.0 ? settings_.maxEdgeLength * settings_.maxEdgeLength : 0.0;

  bool found = false;
  // The star triangle that turned the last candidate away is tried first:
  // neighbouring candidates mostly fail on the same one.
  std::size_t witness = 0;
  for (const auto& d : directions)
  {
    for (const double step : { 1.0, 0.5, 0.25 })
    {
      const double q[2] = { p[0] + step * d[0], p[1] + step * d[1] };
      if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || (q[0] == p[0] && q[1] == p[1]))
      {
        break;
      }
      double smallest = HUGE_VAL;
      const bool admissible = admitsRelocation(q, maxArea, maxEdge2, witness, smallest);
      if (admissible && smallest - smallestNow > gain)
      {
        gain = smallest - smallestNow;
        to[0] = q[0];
        to[1] = q[1];
        found = true;
      }
    }
  }
  return found;
}

// bestRelocation()'s steps below are inlined into it, as they were when it was one
// function: out of line they cost calls per candidate and the invariants
// hoisted out of its loops (callgrind, lake-like at 30 degrees: +0.3% Ir
// with plain inline, -0.2% inlined). Each is called once.
[[gnu::always_inline]] inline bool Refiner::collectRelocatableRing(std::uint32_t fromV)
{
  // The ring around v, counter-clockwise; v is free when the rotation closes
  // without meeting a constrained or boundary edge at v.
  if (!collectFreeRing(mesh_, fromV, kLargestStar, starRing_, starLinkConstrained_, nullptr))
  {
    return false;
  }
  const std::size_t k = starRing_.size();
  // The k angles at v add up to 360 degrees and each must reach the bound:
  // a ring of more than 360 / alpha cannot meet it wherever v goes.
  if (double(k) * settings_.minAngleDegrees > 360.0)
  {
    return false;
  }
  // Nor can it where the ring turns too sharply: the triangles on either
  // side of ring vertex a have angles at a of at least alpha each, so the
  // ring's interior angle at a must be at least 2 alpha wherever v goes. A
  // cheap test that turns away most corners before any candidate is tried.
  for (std::size_t j = 0; j < k; ++j)
  {
    const double* before = mesh_.point(starRing_[(j + k - 1) % k]);
    const double* a = mesh_.point(starRing_[j]);
    const double* after = mesh_.point(starRing_[(j + 1) % k]);
    const double ux = before[0] - a[0], uy = before[1] - a[1], wx = after[0] - a[0], wy = after[1] - a[1];
    // Counter-clockwise ring: at a reflex (or straight) vertex the interior
    // angle is 180 degrees or more.
    if (wx * uy - wy * ux <= 0.0)
    {
      continue;
    }
    const double dot = ux * wx + uy * wy;
    if (dot > relocationWedgeCos_ * std::sqrt((ux * ux + uy * uy) * (wx * wx + wy * wy)))
    {
      return false; // interior angle below 2 alpha
    }
  }
  return true;
}

[[gnu::always_inline]] inline bool Refiner::relocationDirections(
  const double* p, double directions[2][2], double& smallestNow) const
{
  // Toward the star's ODT point or the ring's centroid (StarDirections.h).
  const std::size_t k = starRing_.size();
  StarDirections toward;
  for (std::size_t j = 0; j < k; ++j)
  {
    const double* a = mesh_.point(starRing_[j]);
    const double* b = mesh_.point(starRing_[(j + 1) % k]);
    toward.add(a[0] - p[0], a[1] - p[1], b[0] - p[0], b[1] - p[1], double(k));
    smallestNow = std::min(smallestNow, smallestAngleSin2(p, a, b));
  }
  return toward.write(directions);
}

[[gnu::always_inline]] inline bool Refiner::admitsRelocation(
  const double* q, double maxArea, double maxEdge2, std::size_t& witness, double& smallest) const
{
  const std::size_t k = starRing_.size();
  bool admissible = true;
  for (std::size_t tried = 0; tried < k && admissible; ++tried)
  {
    const std::size_t j = (witness + tried) % k;
    const double* a = mesh_.point(starRing_[j]);
    const double* b = mesh_.point(starRing_[(j + 1) % k]);
    // The angle test first: it rejects most candidates, and costs less
    // than the orientation predicate (sin^2 cannot tell the orientation).
    const double sin2 = smallestAngleSin2(q, a, b);
    smallest = std::min(smallest, sin2);
    admissible = sin2 >= relocationGuardSin2_ && orientation(q, a, b) > 0;
    if (admissible && maxAngleCos_ > -2.0)
    {
      int corner = 0;
      admissible = !(largestAngleCos(q, a, b, corner) < maxAngleCos_);
    }
    if (admissible && (maxArea > 0.0 || settings_.areaField))
    {
      const double area = 0.5 * signedArea2(q, a, b);
      admissible = !(maxArea > 0.0) || area <= maxArea;
      if (admissible && settings_.areaField)
      {
        // The centroid as the criteria compute it (TriangleCriteria.cxx).
        const double wanted = settings_.areaField((q[0] + a[0] + b[0]) / 3.0, (q[1] + a[1] + b[1]) / 3.0);
        admissible = !(wanted > 0.0 && area > wanted);
      }
    }
    if (admissible && maxEdge2 > 0.0)
    {
      admissible = squaredDistance(q, a) <= maxEdge2;
    }
    if (admissible && settings_.sizeField)
    {
      const double wanted =
        settings_.sizeField((q[0] + a[0] + b[0]) * (1.0 / 3.0), (q[1] + a[1] + b[1]) * (1.0 / 3.0));
      const double longest = std::max({ squaredDistance(q, a), squaredDistance(q, b), squaredDistance(a, b) });
      admissible = !(wanted > 0.0 && longest > wanted * wanted);
    }
    if (admissible && starLinkConstrained_[j])
    {
      // A subsegment on the ring must stay unencroached (its split would
      // undo what the move is for).
      admissible = !encroaches(a, b, q);
    }
    if (!admissible)
    {
      witness = j;
    }
  }
  return admissible;
}

bool Refiner::relocateCorner(std::uint32_t t, double minimumGain)
{
  if (relocations >= kMovesPerVertex * std::uint64_t(mesh_.vertexCount()) + kExtraMoves)
  {
    return false;
  }
  double gain = minimumGain, best[2] = { 0.0, 0.0 };
  std::uint32_t moved = kNone, movedEdge = kNone;
  for (std::uint32_t i = 0; i < 3; ++i)
  {
    const std::uint32_t fromV = 3 * t + i;
    double to[2];
    if (bestRelocation(mesh_.corner[fromV], fromV, to, gain))
    {
      best[0] = to[0];
      best[1] = to[1];
      moved = mesh_.corner[fromV];
      movedEdge = fromV;
    }
  }
  if (moved == kNone)
  {
    return false;
  }
  mesh_.xy[2 * std::size_t(moved)] = best[0];
  mesh_.xy[2 * std::size_t(moved) + 1] = best[1];
  ++relocations;
  mesh_.restoreDelaunayAround(moved, movedEdge);
  for (const std::uint32_t u : mesh_.newTriangles)
  {
    checkSubsegmentsOf(u);
    assessTriangle(u);
  }
  return true;
}

} // namespace ruppert
