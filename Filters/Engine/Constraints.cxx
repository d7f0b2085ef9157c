// Constraints.cxx — segment insertion by flips, with crossings and collinear points.
#include "Constraints.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>

namespace ruppert
{

namespace
{
// The line of input segment ab, for "does z lie on the segment between p and
// q": within `distance` of the line (rounding, not geometry), and strictly
// between p and q measured along ab, not along pq: a piece whose ends are
// both within rounding of the line may run across it, and the segment's far
// end is then not "between" them.
struct SegmentLine
{
  const double* a;
  const double* b;
  double length;

  SegmentLine(const double* from, const double* to)
    : a(from)
    , b(to)
    , length(std::hypot(to[0] - from[0], to[1] - from[1]))
  {
  }
  double along(const double* z) const { return (z[0] - a[0]) * (b[0] - a[0]) + (z[1] - a[1]) * (b[1] - a[1]); }
  bool strictlyBetween(const double* p, const double* q, const double* z) const
  {
    const double ap = along(p), aq = along(q), az = along(z);
    return az > std::min(ap, aq) && az < std::max(ap, aq);
  }
  bool holdsBetween(const double* p, const double* q, const double* z, double distance) const
  {
    return strictlyBetween(p, q, z) && std::fabs(signedArea2(a, b, z)) <= distance * length;
  }
};
} // namespace

void ConstraintInserter::insertSegment(std::uint32_t u, std::uint32_t w, std::uint32_t s)
{
  if (s < kBoundarySegment)
  {
    if (s >= segmentEnds_.size())
    {
      segmentEnds_.resize(std::size_t(s) + 1, VertexPair(kNone, kNone));
    }
    segmentEnds_[s] = VertexPair(u, w);
  }
  work_.clear();
  work_.push_back({ u, w, s, u, w });
  // Each pass either finishes a piece or splits it (or the segment it
  // crosses) at a vertex strictly inside it; pieces get shorter, so this
  // ends. The guard only protects against a broken invariant.
  std::size_t guard = 0;
  while (!work_.empty() && guard++ < 100000000)
  {
    const Piece piece = work_.back();
    work_.pop_back();
    const std::uint32_t a = piece.a, b = piece.b;
    if (a == b)
    {
      continue;
    }
    const std::uint32_t reached = traceSegment(piece);
    if (reached == kNone)
    {
      // a->b crosses a constrained edge: split both at the crossing point.
      insertCrossing(piece, blockingEdge_);
      continue;
    }
    if (stoppedOffPiece_)
    {
      // A vertex exactly on the segment's line, an ulp beside this rounded
      // piece: the segment goes through it. Trace both halves afresh.
      work_.push_back({ reached, b, piece.s, piece.lineA, piece.lineB });
      work_.push_back({ a, reached, piece.s, piece.lineA, piece.lineB });
      pointsOnSegments += piece.s != kBoundarySegment; // the hull's or box's own edges are no input segments
      continue;
    }
    if (!crossings_.empty())
    {
      flipCrossingsAway(a, reached);
    }
    const std::uint32_t e = mesh_.findEdge(a, reached);
    if (e != kNone)
    {
      mesh_.constrain(e, piece.s);
    }
    restoreDelaunay();
    if (reached != b)
    {
      if (kinds_[reached] == VertexKind::Input && piece.s != kBoundarySegment)
      {
        ++pointsOnSegments; // (a hull edge through collinear input points is no input segment)
      }
      work_.push_back({ reached, b, piece.s, piece.lineA, piece.lineB });
    }
  }
}

ConstraintInserter::VertexPair ConstraintInserter::lineOf(std::uint32_t s, std::uint32_t x, std::uint32_t y) const
{
  if (s < segmentEnds_.size() && segmentEnds_[s].first != kNone)
  {
    return segmentEnds_[s];
  }
  return VertexPair(x, y); // a hull or box edge: its own line
}

std::uint32_t ConstraintInserter::traceSegment(const Piece& piece)
{
  const std::uint32_t u = piece.a, w = piece.b;
  crossings_.clear();
  blockingEdge_ = kNone;
  stoppedOffPiece_ = false;
  const double* pu = mesh_.point(u);
  const double* pw = mesh_.point(w);
  const double* pa = mesh_.point(piece.lineA);
  const double* pb = mesh_.point(piece.lineB);
  // A piece with a rounded end (a crossing) is not exactly on its segment's
  // line; a vertex exactly on that line, strictly between u and w, still
  // belongs to the segment even when the piece passes an ulp beside it.
  // And a vertex within onSegmentDistance of the segment's line (64 ulps of
  // the largest coordinate; measured from the input segment, not from the
  // piece, so that nearly collinear vertices cannot walk the segment away
  // step by step) is on it too: the segment bends by that much rather
  // than leaving a sliver of angle 1e-17 between it and a point that the
  // input meant to lie on it.
  // (A vertex exactly on the line is within that distance too: a piece with
  // a rounded end still splits at it.)
  const SegmentLine line(pa, pb);
  const auto onLineBetween = [&](const double* pz) { return line.holdsBetween(pu, pw, pz, onSegmentDistance); };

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
    if (onLineBetween(px))
    {
      stoppedOffPiece_ = true;
      return x;
    }
    const double* py = mesh_.point(mesh_.apex(h));
    if (ox < 0 && orientation(pu, pw, py) > 0)
    {
      if (onLineBetween(py))
      {
        // y, left of u->w, is on the segment to rounding: the walk below
        // starts across x->y and would never test y as an apex.
        stoppedOffPiece_ = true;
        return mesh_.apex(h);
      }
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
    const double* pz = mesh_.point(z);
    const int oz = orientation(pu, pw, pz);
    if (oz == 0)
    {
      return z; // z lies exactly on the segment, between u and w
    }
    if (onLineBetween(pz))
    {
      stoppedOffPiece_ = true;
      return z;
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

void ConstraintInserter::putOnNearbySegments(std::uint32_t v, std::uint32_t s1, std::uint32_t s2)
{
  // Where three segments cross nearly at one point, the crossing of two of
  // them can lie within rounding of the third, which is already in the mesh
  // and passes an ulp beside it. By the rule of traceSegment() the vertex is
  // on that segment too: the edge opposite v is unconstrained and its
  // segment re-inserted through v.
  const double* pv = mesh_.point(v);
  std::vector<std::uint32_t> opposite;
  mesh_.firstEdgeAround(v, [&](std::uint32_t e) {
    opposite.push_back(nextEdge(e));
    return false;
  });
  for (const std::uint32_t e : opposite)
  {
    const std::uint32_t s3 = mesh_.segment[e];
    if (s3 == kNone || s3 == s1 || s3 == s2 || s3 >= kBoundarySegment || s3 >= segmentEnds_.size())
    {
      continue;
    }
    const std::uint32_t x = mesh_.origin(e), y = mesh_.destination(e);
    const SegmentLine line(mesh_.point(segmentEnds_[s3].first), mesh_.point(segmentEnds_[s3].second));
    if (!line.holdsBetween(mesh_.point(x), mesh_.point(y), pv, onSegmentDistance))
    {
      continue;
    }
    mesh_.segment[e] = kNone;
    if (mesh_.twin[e] != kNone)
    {
      mesh_.segment[mesh_.twin[e]] = kNone;
    }
    ++pointsOnSegments;
    work_.push_back({ v, y, s3, segmentEnds_[s3].first, segmentEnds_[s3].second });
    work_.push_back({ x, v, s3, segmentEnds_[s3].first, segmentEnds_[s3].second });
  }
}

void ConstraintInserter::insertCrossing(const Piece& piece, std::uint32_t crossedEdge)
{
  const std::uint32_t a = piece.a, b = piece.b;
  const std::uint32_t x = mesh_.origin(crossedEdge), y = mesh_.destination(crossedEdge);
  const std::uint32_t crossedSegment = mesh_.segment[crossedEdge];
  const VertexPair crossedLine = lineOf(crossedSegment, x, y);
  const double* pa = mesh_.point(a);
  const double* pb = mesh_.point(b);
  // The crossing of the two input segments' lines, where it lies strictly
  // inside both pieces (along each line): then it is within rounding of
  // both segments however far their pieces have bent (a piece that starts
  // at an earlier crossing, or at a point within rounding of the segment, is
  // an ulp or more off its line, and the crossing of two such pieces a bit
  // more: crossings of crossings would drift from the segments step by
  // step). Else, and for nearly parallel lines whose crossing is far away,
  // the crossing of the pieces themselves.
  double p[2];
  const SegmentLine pieceLine(mesh_.point(piece.lineA), mesh_.point(piece.lineB));
  const SegmentLine crossedInputLine(mesh_.point(crossedLine.first), mesh_.point(crossedLine.second));
  if (!lineIntersection(pieceLine.a, pieceLine.b, crossedInputLine.a, crossedInputLine.b, p) ||
    !pieceLine.strictlyBetween(pa, pb, p) || !crossedInputLine.strictlyBetween(mesh_.point(x), mesh_.point(y), p))
  {
    lineIntersection(pa, pb, mesh_.point(x), mesh_.point(y), p);
  }

  // Rounded onto (or within a few ulps of) an end of either piece: the
  // crossing is that vertex. An end of the crossed edge: the piece a->b
  // passes through it. An end of a->b: the crossed edge is split there.
  const double ulps = 8 * 2.220446049250313e-16 * std::max({ std::fabs(p[0]), std::fabs(p[1]), 1e-300 });
  const auto near = [&](std::uint32_t v) {
    const double* q = mesh_.point(v);
    return std::fabs(q[0] - p[0]) <= ulps && std::fabs(q[1] - p[1]) <= ulps;
  };
  for (const std::uint32_t v : { x, y })
  {
    if (near(v))
    {
      ++intersectionsAtVertices;
      work_.push_back({ v, b, piece.s, piece.lineA, piece.lineB });
      work_.push_back({ a, v, piece.s, piece.lineA, piece.lineB });
      return;
    }
  }
  for (const std::uint32_t v : { a, b })
  {
    if (near(v))
    {
      ++intersectionsAtVertices;
      mesh_.segment[crossedEdge] = kNone;
      mesh_.segment[mesh_.twin[crossedEdge]] = kNone;
      work_.push_back(piece); // again, once the crossed segment goes through v
      work_.push_back({ v, y, crossedSegment, crossedLine.first, crossedLine.second });
      work_.push_back({ x, v, crossedSegment, crossedLine.first, crossedLine.second });
      return;
    }
  }

  std::uint32_t v = kNone;
  mesh_.findCavity(p, triangleOf(crossedEdge), crossedEdge);
  if (mesh_.cavityFanIsValid(p))
  {
    // The usual case: the crossing splits the constrained edge x-y, whose
    // halves keep its segment id.
    v = mesh_.addVertex(p[0], p[1]);
    kinds_.push_back(VertexKind::SegmentIntersection);
    mesh_.commitCavity(v);
    ++intersectionsInserted;
    putOnNearbySegments(v, piece.s, crossedSegment);
    work_.push_back({ v, b, piece.s, piece.lineA, piece.lineB });
    work_.push_back({ a, v, piece.s, piece.lineA, piece.lineB });
    return;
  }

  // The segments cross so obliquely, or so close to a third vertex, that the
  // rounded crossing point lies off the edge x-y, outside the fan the
  // split would make. Insert it where it lies (x-y unconstrained first), and
  // re-insert both segments through it: x->v->y and a->v->b, each an ulp
  // from its line.
  ++offEdgeIntersections;
  mesh_.segment[crossedEdge] = kNone;
  mesh_.segment[mesh_.twin[crossedEdge]] = kNone;
  const std::uint32_t before = mesh_.vertexCount();
  v = mesh_.insertBySplitting(p, triangleOf(crossedEdge));
  if (v == kNone)
  {
    // Outside the triangulation cannot happen for a point between four
    // vertices of it; keep the crossed edge and route a->b through x.
    mesh_.segment[crossedEdge] = crossedSegment;
    mesh_.segment[mesh_.twin[crossedEdge]] = crossedSegment;
    v = x;
  }
  else if (mesh_.vertexCount() > before)
  {
    kinds_.push_back(VertexKind::SegmentIntersection);
    ++intersectionsInserted;
    putOnNearbySegments(v, piece.s, crossedSegment);
  }
  if (v != x)
  {
    work_.push_back({ v, y, crossedSegment, crossedLine.first, crossedLine.second });
    work_.push_back({ x, v, crossedSegment, crossedLine.first, crossedLine.second });
  }
  work_.push_back({ v, b, piece.s, piece.lineA, piece.lineB });
  work_.push_back({ a, v, piece.s, piece.lineA, piece.lineB });
}

} // namespace ruppert
