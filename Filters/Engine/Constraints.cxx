// Constraints.cxx — segment insertion by flips, with crossings and collinear points.
#include "Constraints.h"

#include "Predicates.h"

#include <cmath>
#include <deque>
#include <sstream>

namespace ruppert
{

void ConstraintInserter::insertSegment(std::uint32_t u, std::uint32_t w, std::uint32_t s)
{
  work_.clear();
  work_.emplace_back(u, w);
  // Each pass either finishes a piece or splits it at a vertex strictly
  // inside it; pieces get shorter, so this ends. The guard only protects
  // against a broken invariant.
  std::size_t guard = 0;
  while (!work_.empty() && guard++ < 100000000)
  {
    const auto [a, b] = work_.back();
    work_.pop_back();
    if (a == b)
    {
      continue;
    }
    const std::uint32_t reached = traceSegment(a, b);
    if (reached == kNone)
    {
      // a->b crosses a constrained edge: split both at the crossing point.
      const std::uint32_t x = insertCrossing(a, b, blockingEdge_);
      work_.emplace_back(x, b);
      work_.emplace_back(a, x);
      continue;
    }
    if (!crossings_.empty())
    {
      flipCrossingsAway(a, reached);
    }
    const std::uint32_t e = mesh_.findEdge(a, reached);
    if (e != kNone)
    {
      mesh_.constrain(e, s);
    }
    restoreDelaunay();
    if (reached != b)
    {
      if (kinds_[reached] == VertexKind::Input)
      {
        ++pointsOnSegments;
      }
      work_.emplace_back(reached, b);
    }
  }
}

std::uint32_t ConstraintInserter::traceSegment(std::uint32_t u, std::uint32_t w)
{
  crossings_.clear();
  blockingEdge_ = kNone;
  const double* pu = mesh_.point(u);
  const double* pw = mesh_.point(w);

  // Rotate around u to the wedge (u, x, y) that the ray u->w enters: x
  // strictly right of the ray, y strictly left. On the way, an edge u->x
  // with x on the ray ahead is either the segment itself or the first piece.
  const std::uint32_t first = mesh_.vertexEdge[u];
  std::uint32_t h = first;
  std::uint32_t cross = kNone;
  do
  {
    const std::uint32_t x = mesh_.destination(h);
    if (x == w)
    {
      return w;
    }
    const double* px = mesh_.point(x);
    const int ox = orientation(pu, pw, px);
    if (ox == 0 && (px[0] - pu[0]) * (pw[0] - pu[0]) + (px[1] - pu[1]) * (pw[1] - pu[1]) > 0)
    {
      return x; // x lies on the open segment u->w
    }
    const double* py = mesh_.point(mesh_.apex(h));
    if (ox < 0 && orientation(pu, pw, py) > 0)
    {
      cross = nextEdge(h); // x->y, x right of u->w, y left
      break;
    }
    h = mesh_.twin[prevEdge(h)];
  } while (h != kNone && h != first);
  if (cross == kNone)
  {
    return kNone; // not reached: u is interior to the triangulation
  }

  // Walk through the triangles the segment crosses. `cross` always runs from
  // a vertex right of u->w to a vertex left of it.
  for (;;)
  {
    if (mesh_.isConstrained(cross))
    {
      blockingEdge_ = cross;
      return kNone;
    }
    crossings_.emplace_back(mesh_.origin(cross), mesh_.destination(cross));
    const std::uint32_t f = mesh_.twin[cross];
    const std::uint32_t z = mesh_.apex(f);
    if (z == w)
    {
      return w;
    }
    const int oz = orientation(pu, pw, mesh_.point(z));
    if (oz == 0)
    {
      return z; // z lies exactly on the segment, between u and w
    }
    cross = oz > 0 ? nextEdge(f) : prevEdge(f);
  }
}

void ConstraintInserter::flipCrossingsAway(std::uint32_t u, std::uint32_t w)
{
  // Sloan: take crossing edges in turn; flip the ones whose quadrilateral is
  // strictly convex (the new diagonal cd separates the old endpoints), put
  // back the others. A new diagonal that still crosses uw goes back in the
  // queue; one that does not is kept for the Delaunay repair.
  const double* pu = mesh_.point(u);
  const double* pw = mesh_.point(w);
  std::deque<VertexPair> queue(crossings_.begin(), crossings_.end());
  created_.clear();
  std::size_t guard = 0;
  const std::size_t limit = 64 * queue.size() * queue.size() + 1024;
  while (!queue.empty() && guard++ < limit)
  {
    const VertexPair edge = queue.front();
    queue.pop_front();
    const std::uint32_t e = mesh_.findEdge(edge.first, edge.second);
    if (e == kNone)
    {
      continue;
    }
    const std::uint32_t c = mesh_.apex(e);
    const std::uint32_t d = mesh_.apex(mesh_.twin[e]);
    const double* pc = mesh_.point(c);
    const double* pd = mesh_.point(d);
    if (orientation(pc, pd, mesh_.point(edge.first)) * orientation(pc, pd, mesh_.point(edge.second)) >= 0)
    {
      queue.push_back(edge);
      continue;
    }
    mesh_.flip(e);
    if (orientation(pu, pw, pc) * orientation(pu, pw, pd) < 0)
    {
      queue.emplace_back(c, d);
    }
    else
    {
      created_.emplace_back(c, d);
    }
  }
}

void ConstraintInserter::restoreDelaunay()
{
  // Lawson: flip any unconstrained edge whose far apex lies inside the
  // circumcircle of the near triangle, then recheck the four edges around.
  std::vector<VertexPair>& stack = created_;
  while (!stack.empty())
  {
    const VertexPair edge = stack.back();
    stack.pop_back();
    const std::uint32_t e = mesh_.findEdge(edge.first, edge.second);
    if (e == kNone || mesh_.isConstrained(e) || mesh_.twin[e] == kNone)
    {
      continue;
    }
    const std::uint32_t x = edge.first, y = edge.second;
    const std::uint32_t c = mesh_.apex(e);
    const std::uint32_t d = mesh_.apex(mesh_.twin[e]);
    if (inCircle(mesh_.point(x), mesh_.point(y), mesh_.point(c), mesh_.point(d)) > 0)
    {
      mesh_.flip(e);
      stack.emplace_back(x, d);
      stack.emplace_back(d, y);
      stack.emplace_back(y, c);
      stack.emplace_back(c, x);
    }
  }
}

std::uint32_t ConstraintInserter::insertCrossing(std::uint32_t u, std::uint32_t w, std::uint32_t crossedEdge)
{
  // The crossing of uw with the constrained edge xy, from the signed areas:
  // X = u + t (w - u) with t = area(x, y, u) / (area(x, y, u) - area(x, y, w)).
  const std::uint32_t x = mesh_.origin(crossedEdge), y = mesh_.destination(crossedEdge);
  const double* pu = mesh_.point(u);
  const double* pw = mesh_.point(w);
  const double* px = mesh_.point(x);
  const double* py = mesh_.point(y);
  const double au = signedArea2(px, py, pu);
  const double aw = signedArea2(px, py, pw);
  const double t = au / (au - aw);
  const double p[2] = { pu[0] + t * (pw[0] - pu[0]), pu[1] + t * (pw[1] - pu[1]) };

  mesh_.findCavity(p, triangleOf(crossedEdge), crossedEdge);
  if (std::isfinite(p[0]) && std::isfinite(p[1]) && mesh_.cavityFanIsValid(p))
  {
    const std::uint32_t v = mesh_.addVertex(p[0], p[1]);
    kinds_.push_back(VertexKind::SegmentIntersection);
    mesh_.commitCavity(v);
    ++intersectionsInserted;
    return v;
  }
  // The segments cross so obliquely that the rounded crossing point falls
  // outside the two triangles at the crossed edge: route uw through the
  // endpoint of xy nearest to the line of uw instead.
  ++snappedIntersections;
  const double dx = std::fabs(signedArea2(pu, pw, px));
  const double dy = std::fabs(signedArea2(pu, pw, py));
  const std::uint32_t snap = dx <= dy ? x : y;
  if (snappedIntersections <= 10)
  {
    std::ostringstream msg;
    msg.precision(17);
    msg << "segments cross at a tiny angle near (" << p[0] * reportScale << ", " << p[1] * reportScale
        << "); the crossing was moved to the nearby vertex";
    warnings.push_back(msg.str());
  }
  return snap;
}

} // namespace ruppert
