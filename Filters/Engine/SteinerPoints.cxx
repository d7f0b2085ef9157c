// SteinerPoints.cxx — the circumcenter and the locally optimal Steiner point.
#include "SteinerPoints.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>

namespace ruppert
{

void circumcenter(const double* a, const double* b, const double* c, double* out)
{
  const double bx = b[0] - a[0], by = b[1] - a[1];
  const double cx = c[0] - a[0], cy = c[1] - a[1];
  const double b2 = bx * bx + by * by;
  const double c2 = cx * cx + cy * cy;
  const double d = 2.0 * (bx * cy - by * cx);
  out[0] = a[0] + (cy * b2 - by * c2) / d;
  out[1] = a[1] + (bx * c2 - cx * b2) / d;
}

LocallyOptimalPlacement::LocallyOptimalPlacement(double minAngleDegrees, double reach)
  : reach_(reach)
{
  // Per unit of |pq|: the petal's centre o sits (1/2) cot(alpha) above the
  // midpoint; its top, (1/2) cot(alpha/2) above, is the off-center. Shrunk
  // about o so that the top is at `reach` (the safety margin): radius reach -
  // (1/2) cot(alpha), a little less than 1 / (2 sin alpha).
  const double alpha = minAngleDegrees * kPi / 180.0;
  centerHeight_ = 0.5 / std::tan(alpha);
  radius_ = reach_ - centerHeight_;
  neighbours_.reserve(kMaxNeighbours);
  stack_.reserve(kMaxNeighbours);
  slotTriangle_.fill(kNone);
  usedSlots_.reserve(4 * kMaxNeighbours);
}

bool LocallyOptimalPlacement::inPetal(const double* x) const
{
  // Inside the (shrunk) petal disk and strictly on the triangle's side of pq.
  const double dx = x[0] - center_[0], dy = x[1] - center_[1];
  if (!(dx * dx + dy * dy < petalRadius_ * petalRadius_))
  {
    return false;
  }
  return (q_[0] - p_[0]) * (x[1] - p_[1]) - (q_[1] - p_[1]) * (x[0] - p_[0]) > 0.0;
}

int LocallyOptimalPlacement::lookup(std::uint32_t t) const
{
  for (std::uint32_t h = (t * 2654435761u) >> (32 - kSlotBits);; h = (h + 1) & ((1u << kSlotBits) - 1))
  {
    if (slotTriangle_[h] == t)
    {
      return slotIndex_[h];
    }
    if (slotTriangle_[h] == kNone)
    {
      return kAbsent;
    }
  }
}

void LocallyOptimalPlacement::remember(std::uint32_t t, int index)
{
  std::uint32_t h = (t * 2654435761u) >> (32 - kSlotBits);
  while (slotTriangle_[h] != kNone && slotTriangle_[h] != t)
  {
    h = (h + 1) & ((1u << kSlotBits) - 1);
  }
  if (slotTriangle_[h] == kNone)
  {
    usedSlots_.push_back(std::uint16_t(h));
  }
  slotTriangle_[h] = t;
  slotIndex_[h] = std::int16_t(index);
}

void LocallyOptimalPlacement::forgetAll()
{
  for (const std::uint16_t h : usedSlots_)
  {
    slotTriangle_[h] = kNone;
  }
  usedSlots_.clear();
}

void LocallyOptimalPlacement::addNeighbour(const Triangulation& mesh, std::uint32_t t)
{
  const std::uint32_t* c = &mesh.corner[3 * std::size_t(t)];
  Neighbour n;
  n.triangle = t;
  circumcenter(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]), n.center);
  n.radius = std::sqrt(squaredDistance(n.center, mesh.point(c[0])));
  neighbours_.push_back(n);
}

void LocallyOptimalPlacement::choose(const Triangulation& mesh, std::uint32_t shortestEdge, double* out)
{
  double offCenter[2];
  placePetal(mesh, shortestEdge, offCenter);
  walkPetal(mesh, triangleOf(shortestEdge));
  linkWalk(mesh);
  // The candidates, each with its distance to the nearest vertex.
  candidates_.clear();
  addOffCenter(mesh, offCenter);
  addVoronoiCandidates(mesh);

  // The best: the candidate farthest from every vertex.
  const Candidate* best = &candidates_.front();
  for (const Candidate& c : candidates_)
  {
    if (c.distance > best->distance)
    {
      best = &c;
    }
  }
  out[0] = best->point[0];
  out[1] = best->point[1];
}

// choose()'s steps below are inlined into it, as they were when it was one
// function: out of line they cost calls per candidate and the invariants
// hoisted out of its loops (callgrind, lake-like at 30 degrees: +0.3% Ir
// with plain inline, -0.2% inlined). Each is called once.
[[gnu::always_inline]] inline void LocallyOptimalPlacement::placePetal(
  const Triangulation& mesh, std::uint32_t shortestEdge, double* offCenter)
{
  const double* p = mesh.point(mesh.origin(shortestEdge));
  const double* q = mesh.point(mesh.destination(shortestEdge));
  p_[0] = p[0];
  p_[1] = p[1];
  q_[0] = q[0];
  q_[1] = q[1];
  const double length = std::sqrt(squaredDistance(p, q));
  const double m[2] = { 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]) };
  // The unit normal of pq toward the triangle (to the left of p -> q).
  const double n[2] = { -(q[1] - p[1]) / length, (q[0] - p[0]) / length };
  center_[0] = m[0] + centerHeight_ * length * n[0];
  center_[1] = m[1] + centerHeight_ * length * n[1];
  petalRadius_ = radius_ * length;
  offCenter[0] = m[0] + reach_ * length * n[0];
  offCenter[1] = m[1] + reach_ * length * n[1];
}

[[gnu::always_inline]] inline void LocallyOptimalPlacement::walkPetal(const Triangulation& mesh, std::uint32_t t)
{
  // The walk: triangles whose circumdisk meets the petal, from t, never
  // across a subsegment or the domain's boundary.
  neighbours_.clear();
  stack_.clear();
  forgetAll();
  addNeighbour(mesh, t);
  remember(t, 0);
  stack_.push_back(0);
  while (!stack_.empty() && neighbours_.size() < kMaxNeighbours)
  {
    const Neighbour current = neighbours_[stack_.back()];
    stack_.pop_back();
    for (std::uint32_t k = 0; k < 3 && neighbours_.size() < kMaxNeighbours; ++k)
    {
      const std::uint32_t f = 3 * current.triangle + k;
      if (mesh.isConstrained(f) || mesh.twin[f] == kNone)
      {
        continue;
      }
      const std::uint32_t u = triangleOf(mesh.twin[f]);
      if (lookup(u) != kAbsent)
      {
        continue; // walked, or known to miss the petal
      }
      addNeighbour(mesh, u);
      const Neighbour& added = neighbours_.back();
      const double gap = std::sqrt(squaredDistance(added.center, center_));
      if (!(gap < added.radius + petalRadius_))
      {
        neighbours_.pop_back(); // its circumdisk misses the petal
        remember(u, kMissesPetal);
        continue;
      }
      remember(u, int(neighbours_.size() - 1));
      stack_.push_back(std::uint32_t(neighbours_.size() - 1));
    }
  }
}

[[gnu::always_inline]] inline void LocallyOptimalPlacement::linkWalk(const Triangulation& mesh)
{
  // Adjacency inside the walk: neighbour index across each edge, or -1.
  const std::size_t walked = neighbours_.size();
  adjacent_.assign(3 * walked, -1);
  for (std::size_t i = 0; i < walked; ++i)
  {
    for (std::uint32_t k = 0; k < 3; ++k)
    {
      const std::uint32_t f = 3 * neighbours_[i].triangle + k;
      if (!mesh.isConstrained(f) && mesh.twin[f] != kNone)
      {
        const int j = lookup(triangleOf(mesh.twin[f]));
        adjacent_[3 * i + k] = j >= 0 ? j : -1;
      }
    }
  }
}

[[gnu::always_inline]] inline void LocallyOptimalPlacement::addOffCenter(
  const Triangulation& mesh, const double* offCenter)
{
  // The off-center: nearest among the walk's vertices (the nearest vertex
  // of any point of the petal is a corner of a triangle whose circumdisk
  // contains the point, so one of them).
  double nearest = HUGE_VAL;
  for (const Neighbour& nb : neighbours_)
  {
    const std::uint32_t* c = &mesh.corner[3 * std::size_t(nb.triangle)];
    for (int k = 0; k < 3; ++k)
    {
      nearest = std::min(nearest, squaredDistance(offCenter, mesh.point(c[k])));
    }
  }
  candidates_.push_back({ { offCenter[0], offCenter[1] }, std::sqrt(nearest) });
}

[[gnu::always_inline]] inline void LocallyOptimalPlacement::addVoronoiCandidates(const Triangulation& mesh)
{
  const std::size_t walked = neighbours_.size();
  for (std::size_t i = 0; i < walked; ++i)
  {
    const Neighbour a = neighbours_[i];
    // A Voronoi vertex: the circumcenter, at its circumradius from the
    // triangle's corners and from every other vertex no nearer (empty circle).
    if (inPetal(a.center))
    {
      candidates_.push_back({ { a.center[0], a.center[1] }, a.radius });
    }
    // The Voronoi edges from it: to the circumcenter of each neighbour across
    // an unconstrained edge uv; along one the nearest vertices are u and v.
    for (std::uint32_t k = 0; k < 3; ++k)
    {
      const std::uint32_t f = 3 * a.triangle + k;
      if (mesh.isConstrained(f) || mesh.twin[f] == kNone)
      {
        continue;
      }
      const int j = adjacent_[3 * i + k];
      if (j >= 0 && std::size_t(j) < i)
      {
        continue; // that edge was seen from the other side
      }
      double other[2];
      if (j >= 0)
      {
        other[0] = neighbours_[j].center[0];
        other[1] = neighbours_[j].center[1];
      }
      else
      {
        const std::uint32_t* c = &mesh.corner[3 * std::size_t(triangleOf(mesh.twin[f]))];
        circumcenter(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]), other);
      }
      addPetalCrossings(a.center, other, mesh.point(mesh.origin(f)));
    }
  }
}

[[gnu::always_inline]] inline void LocallyOptimalPlacement::addPetalCrossings(
  const double* from, const double* other, const double* site)
{
  // Where from + s (other - from), s in [0, 1], meets the petal's
  // circle: |from - o + s d|^2 = R^2. Along the Voronoi edge the nearest
  // vertices are its two sites, site one of them.
  const double d[2] = { other[0] - from[0], other[1] - from[1] };
  const double w[2] = { from[0] - center_[0], from[1] - center_[1] };
  const double aa = d[0] * d[0] + d[1] * d[1];
  const double bb = w[0] * d[0] + w[1] * d[1];
  const double cc = w[0] * w[0] + w[1] * w[1] - petalRadius_ * petalRadius_;
  const double disc = bb * bb - aa * cc;
  if (!(aa > 0.0) || !(disc >= 0.0) || !std::isfinite(disc))
  {
    return;
  }
  const double root = std::sqrt(disc);
  for (const double s : { (-bb - root) / aa, (-bb + root) / aa })
  {
    if (!(s >= 0.0 && s <= 1.0))
    {
      continue;
    }
    // Pulled in by a hair so that the rounded point is inside the petal.
    const double x[2] = { from[0] + s * d[0] - 1e-9 * (w[0] + s * d[0]),
      from[1] + s * d[1] - 1e-9 * (w[1] + s * d[1]) };
    if (inPetal(x))
    {
      candidates_.push_back({ { x[0], x[1] }, std::sqrt(squaredDistance(x, site)) });
    }
  }
}

} // namespace ruppert
