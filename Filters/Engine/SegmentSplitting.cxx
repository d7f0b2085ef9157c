// SegmentSplitting.cxx — the subsegments' side of Delaunay refinement (Refiner,
// Refinement.h): which subsegments are encroached (diametral circles or
// lenses), which may be split at all (protected, boundary, none), and where a
// subsegment is split: at its midpoint, or on the concentric shells of
// radius 2^k around an input vertex (the paper's Section 5 remedy for small
// input angles), found around the acute apexes before refinement starts.
#include "Refinement.h"

#include "Predicates.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ruppert
{

void Refiner::findAcuteApexes()
{
  // Sort the directions of the subsegments leaving each vertex by angle; the
  // vertex is an acute apex when two consecutive ones are less than 90
  // degrees apart. There splits can bounce between segments (the paper's
  // Fig. 24), so there even a segment's first split goes on a shell, keeping
  // the split points of all segments around the apex on the same circles.
  struct Direction
  {
    std::uint32_t vertex;
    double angle;
  };
  std::vector<Direction> directions;
  directions.reserve(2 * std::size_t(mesh_.vertexCount()));
  // The triangles' slots in use (corner has room for more, all dead).
  const std::uint32_t halfEdges = 3 * mesh_.triangleSlots();
  for (std::uint32_t e = 0; e < halfEdges; ++e)
  {
    if (!mesh_.isConstrained(e) || !mesh_.isAlive(triangleOf(e)))
    {
      continue;
    }
    // Each subsegment once from each end: from the origin of each half-edge,
    // and from the destination of a boundary half-edge (no twin to see it).
    const std::uint32_t ends[2][2] = { { mesh_.origin(e), mesh_.destination(e) },
      { mesh_.destination(e), mesh_.origin(e) } };
    for (int k = 0; k < (mesh_.twin[e] == kNone ? 2 : 1); ++k)
    {
      const double* a = mesh_.point(ends[k][0]);
      const double* b = mesh_.point(ends[k][1]);
      directions.push_back({ ends[k][0], std::atan2(b[1] - a[1], b[0] - a[0]) });
    }
  }
  std::sort(directions.begin(), directions.end(), [](const Direction& x, const Direction& y) {
    return x.vertex != y.vertex ? x.vertex < y.vertex : x.angle < y.angle;
  });
  acuteApex_.assign(mesh_.vertexCount(), 0);
  smallApex_.assign(mesh_.vertexCount(), 0);
  for (std::size_t i = 0; i < directions.size();)
  {
    std::size_t j = i;
    while (j < directions.size() && directions[j].vertex == directions[i].vertex)
    {
      ++j;
    }
    for (std::size_t k = i; j - i >= 2 && k < j; ++k)
    {
      const double next = k + 1 < j ? directions[k + 1].angle : directions[i].angle + 2.0 * kPi;
      if (next - directions[k].angle < kPi / 3.0)
      {
        acuteApex_[directions[i].vertex] = 1;
      }
      if (next - directions[k].angle < settings_.minAngleDegrees * kPi / 180.0 && !smallApex_[directions[i].vertex])
      {
        smallApex_[directions[i].vertex] = 1;
        smallApexList_.push_back(directions[i].vertex);
      }
    }
    i = j;
  }
  // By x, for altitudeFoot's look-up of the small apexes near a subsegment
  // (a binary search on x, then the few in the strip): it used to scan them
  // all on every call.
  std::sort(smallApexList_.begin(), smallApexList_.end(), [this](std::uint32_t u, std::uint32_t w) {
    return mesh_.point(u)[0] < mesh_.point(w)[0] || (mesh_.point(u)[0] == mesh_.point(w)[0] && u < w);
  });
  smallApexX_.clear();
  for (const std::uint32_t w : smallApexList_)
  {
    smallApexX_.push_back(mesh_.point(w)[0]);
  }
}

bool Refiner::smallApexWithin(const double* p, double squaredRadius) const
{
  // The strip |x - p.x| <= r holds every apex the distance test can accept:
  // the test's (x - p.x)^2 alone is below r^2 (a hair of slack for the
  // rounded square root), and the differences are the test's own.
  const double r = std::sqrt(squaredRadius) * (1.0 + 1e-9);
  const auto first = std::partition_point(
    smallApexX_.begin(), smallApexX_.end(), [p, r](double x) { return p[0] - x > r; });
  for (auto it = first; it != smallApexX_.end() && !(*it - p[0] > r); ++it)
  {
    if (squaredDistance(mesh_.point(smallApexList_[std::size_t(it - smallApexX_.begin())]), p) < squaredRadius)
    {
      return true;
    }
  }
  return false;
}

bool Refiner::encroaches(const double* a, const double* b, const double* c) const
{
  // c sees ab under the angle acb; (a - c).(b - c) = |a - c| |b - c| cos(acb).
  const double ax = a[0] - c[0], ay = a[1] - c[1], bx = b[0] - c[0], by = b[1] - c[1];
  const double dot = ax * bx + ay * by;
  if (!(dot < 0.0))
  {
    return false; // acute or right: outside the diametral circle
  }
  return dot * dot > encroachCos2_ * (ax * ax + ay * ay) * (bx * bx + by * by);
}

bool Refiner::isProtected(std::uint32_t e) const
{
  const std::uint32_t s = mesh_.segment[e];
  return settings_.protectedSegments && s < settings_.protectedSegments->size() && (*settings_.protectedSegments)[s];
}

bool Refiner::maySplit(std::uint32_t e) const
{
  if (isProtected(e))
  {
    return false;
  }
  switch (settings_.splitting)
  {
    case SegmentSplitting::NoSegmentSplits:
      return false;
    case SegmentSplitting::NoBoundarySplits:
      return mesh_.twin[e] != kNone; // the mesh on both sides: not boundary
    default:
      return true;
  }
}

bool Refiner::encroachedByApex(std::uint32_t e) const
{
  // The apex c encroaches subsegment ab when it lies strictly inside the
  // circle with diameter ab: the angle acb is obtuse, (a - c).(b - c) < 0.
  // In a constrained Delaunay triangulation a subsegment is encroached by
  // some visible vertex exactly when one of its two apexes encroaches it.
  const double* a = mesh_.point(mesh_.origin(e));
  const double* b = mesh_.point(mesh_.destination(e));
  const double* c = mesh_.point(mesh_.apex(e));
  return encroaches(a, b, c);
}

void Refiner::checkSubsegmentsOf(std::uint32_t t)
{
  for (std::uint32_t i = 0; i < 3; ++i)
  {
    const std::uint32_t e = 3 * t + i;
    if (mesh_.isConstrained(e) && maySplit(e) && encroachedByApex(e))
    {
      encroached_.push_back({ mesh_.origin(e), mesh_.destination(e), false });
    }
  }
}

bool Refiner::splitPoint(std::uint32_t e, double* out) const
{
  std::uint32_t a = mesh_.origin(e), b = mesh_.destination(e);
  const double* pa = mesh_.point(a);
  const double* pb = mesh_.point(b);
  const double length = std::sqrt(squaredDistance(pa, pb));
  if (!(length > settings_.resolutionLimit) || !maySplit(e))
  {
    return false;
  }
  double t = 0.5;
  // Concentric shells: when exactly one end is an input vertex, put the
  // split point at the power-of-two distance from it nearest to half the
  // length (between 1/(2 sqrt 2) and sqrt(2)/2 of the way along).
  bool aInput = isInputLike(a), bInput = isInputLike(b);
  if (aInput && bInput && acuteApex_[a] != acuteApex_[b])
  {
    // A whole input segment with one end at an acute apex: split it on the
    // apex's shells at once.
    aInput = acuteApex_[a];
    bInput = acuteApex_[b];
  }
  if (aInput != bInput)
  {
    const double shell = std::ldexp(1.0, int(std::lround(std::log2(0.5 * length))));
    t = shell / length;
    if (bInput)
    {
      t = 1.0 - t;
    }
  }
  out[0] = pa[0] + t * (pb[0] - pa[0]);
  out[1] = pa[1] + t * (pb[1] - pa[1]);
  if ((out[0] == pa[0] && out[1] == pa[1]) || (out[0] == pb[0] && out[1] == pb[1]))
  {
    return false;
  }
  return true;
}

void Refiner::keepInsideBoundaryEdge(std::uint32_t e, double* p) const
{
  // The split point of an edge on the boundary of the triangulation (the
  // domain's boundary) may round an ulp beyond the edge. Usually nothing is
  // there, but between two nearly collinear segments the outside can be a
  // sliver 1e-16 wide with triangles across it: move the point back one ulp
  // at a time toward the inside (left of e), x, y or both.
  const double* pa = mesh_.point(mesh_.origin(e));
  const double* pb = mesh_.point(mesh_.destination(e));
  if (orientation(pa, pb, p) >= 0)
  {
    return;
  }
  const double towardX = pa[1] > pb[1] ? HUGE_VAL : -HUGE_VAL; // the inward normal is (ay - by, bx - ax)
  const double towardY = pb[0] > pa[0] ? HUGE_VAL : -HUGE_VAL;
  double q[2] = { p[0], p[1] };
  for (int step = 0; step < 4; ++step)
  {
    const double x = std::nextafter(q[0], towardX), y = std::nextafter(q[1], towardY);
    for (const auto& candidate : { std::array<double, 2>{ x, q[1] }, std::array<double, 2>{ q[0], y },
           std::array<double, 2>{ x, y } })
    {
      if (orientation(pa, pb, candidate.data()) >= 0)
      {
        p[0] = candidate[0];
        p[1] = candidate[1];
        return;
      }
    }
    q[0] = x;
    q[1] = y;
  }
  // Left where it is: the fan check refuses the split.
}

bool Refiner::splitSegment(std::uint32_t e, const double* at)
{
  double p[2];
  if (at != nullptr)
  {
    p[0] = at[0];
    p[1] = at[1];
  }
  else if (!splitPoint(e, p))
  {
    const double* a = mesh_.point(mesh_.origin(e));
    const double* b = mesh_.point(mesh_.destination(e));
    const double middle[2] = { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]) };
    refuse(RefusalCause::ResolutionLimit, middle);
    return false;
  }
  bool roundedOutside = false;
  if (mesh_.twin[e] == kNone)
  {
    keepInsideBoundaryEdge(e, p);
    roundedOutside = orientation(mesh_.point(mesh_.origin(e)), mesh_.point(mesh_.destination(e)), p) < 0;
  }
  mesh_.findCavity(p, triangleOf(e), e);
  if (!mesh_.cavityFanIsValid(p))
  {
    refuse(roundedOutside ? RefusalCause::BoundaryRounding : RefusalCause::ThinFan, p);
    return false;
  }
  const std::uint32_t a = mesh_.origin(e), b = mesh_.destination(e);
  const std::uint32_t v = mesh_.addVertex(p[0], p[1]);
  kinds_.push_back(VertexKind::SegmentSplit);
  // The new vertex lies on the same piece of segment as a and b: between the
  // nearest input-like vertices along the segment.
  std::uint32_t ends[2] = { a, b };
  if (!isInputLike(a))
  {
    ends[0] = pieceEnds_[2 * std::size_t(a)];
    ends[1] = pieceEnds_[2 * std::size_t(a) + 1];
  }
  else if (!isInputLike(b))
  {
    ends[0] = pieceEnds_[2 * std::size_t(b)];
    ends[1] = pieceEnds_[2 * std::size_t(b) + 1];
  }
  pieceEnds_.push_back(ends[0]);
  pieceEnds_.push_back(ends[1]);
  mesh_.commitCavity(v);
  ++segmentSplits;
  afterInsertion();
  return true;
}

bool Refiner::altitudeFoot(std::uint32_t t, std::uint32_t& edge, double* foot) const
{
  // A triangle vab above the maximum angle bound has its obtuse corner v
  // opposite its longest edge ab, and v lies inside ab's diametral circle.
  // Its circumcenter lies beyond ab; when ab is a subsegment the walk toward
  // it stops there and ab would be split at its midpoint m, which leaves one
  // of vam and vmb obtuse at m unless v is right above m. The foot f of the
  // altitude from v is the classical fix: vaf and vfb are right-angled at f,
  // non-obtuse, and the new edge vf runs into the domain.
  const std::uint32_t* c = &mesh_.corner[3 * std::size_t(t)];
  const double l[3] = { squaredDistance(mesh_.point(c[0]), mesh_.point(c[1])),
    squaredDistance(mesh_.point(c[1]), mesh_.point(c[2])), squaredDistance(mesh_.point(c[2]), mesh_.point(c[0])) };
  const std::uint32_t j = l[0] >= l[1] ? (l[0] >= l[2] ? 0 : 2) : (l[1] >= l[2] ? 1 : 2);
  edge = 3 * t + j;
  if (!mesh_.isConstrained(edge) || !maySplit(edge))
  {
    return false;
  }
  // Where v is a free Steiner point (relocation could not move it out of
  // ab's circle), not near an input angle below the minimum angle bound: a
  // small apex within 4 |ab| of ab's midpoint. Feet from free points there
  // cascaded: the trailing edge of curved-airfoil-naca0012-100 (16.7 degrees)
  // ran to the budget at --max-angle 90 with them and converges without.
  // Elsewhere they help: with feet from boundary corners only, 22 of the 56
  // Data polygons converged at -q 30 --max-angle 90; with these, 29.
  const std::uint32_t a = mesh_.origin(edge), b = mesh_.destination(edge), v = mesh_.apex(edge);
  const double* pa = mesh_.point(a);
  const double* pb = mesh_.point(b);
  if (kinds_[v] == VertexKind::TriangleSplit)
  {
    const double mid[2] = { 0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]) };
    if (smallApexWithin(mid, 16.0 * l[j]))
    {
      return false;
    }
  }
  // Nor on a segment that ends at an input angle below the minimum angle
  // bound: there the split points stay on the concentric shells (and their
  // midpoints), so that the two segments of the narrow wedge keep split
  // points at the same distances from its apex; a foot anywhere else on them
  // starts the ping-pong the shells prevent (real-benelux, 8.8 degrees, ran
  // to the budget with feet there). Wedges between the bound and 60 degrees
  // take feet: lake-like (23.8 degrees) converges only with them.
  for (const std::uint32_t u : { a, b })
  {
    const std::uint32_t ends[2] = { isInputLike(u) ? u : pieceEnds_[2 * std::size_t(u)],
      isInputLike(u) ? u : pieceEnds_[2 * std::size_t(u) + 1] };
    for (const std::uint32_t e : ends)
    {
      if (e != kNone && smallApex_[e])
      {
        return false;
      }
    }
  }
  // f = a + s (b - a), s = (v - a).(b - a) / |b - a|^2. The angles at a and
  // b are acute (the obtuse one is at v), so 0 < s < 1 up to rounding.
  const double* pv = mesh_.point(v);
  const double dx = pb[0] - pa[0], dy = pb[1] - pa[1];
  const double s = ((pv[0] - pa[0]) * dx + (pv[1] - pa[1]) * dy) / l[j];
  if (!(s > 0.0 && s < 1.0) || !(std::sqrt(l[j]) > settings_.resolutionLimit))
  {
    return false;
  }
  foot[0] = pa[0] + s * dx;
  foot[1] = pa[1] + s * dy;
  return !(foot[0] == pa[0] && foot[1] == pa[1]) && !(foot[0] == pb[0] && foot[1] == pb[1]);
}

} // namespace ruppert
