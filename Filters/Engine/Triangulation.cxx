// Triangulation.cxx — storage, point location, Bowyer-Watson insertion, flips.
#include "Triangulation.h"

#include "Predicates.h"

#include <algorithm>
#include <cassert>
#include <utility>

namespace ruppert
{

std::uint32_t Triangulation::addVertex(double x, double y)
{
  xy.push_back(x);
  xy.push_back(y);
  vertexEdge.push_back(kNone);
  return std::uint32_t(xy.size() / 2 - 1);
}

void Triangulation::reserve(std::size_t vertices)
{
  // A triangulation of n vertices has fewer than 2n triangles.
  xy.reserve(2 * vertices);
  vertexEdge.reserve(vertices);
  corner.reserve(6 * vertices);
  twin.reserve(6 * vertices);
  segment.reserve(6 * vertices);
  region.reserve(2 * vertices);
  // The insertion's work lists: a cavity's few dozen entries (growing them
  // from empty was ~20 allocations in a small run).
  cavityTriangles.reserve(32);
  cavityBoundary.reserve(64);
  newTriangles.reserve(64);
  freeTriangles.reserve(64);
}

std::uint32_t Triangulation::appendTriangleSlot()
{
  const std::uint32_t t = slotCount_++;
  if (3 * std::size_t(slotCount_) > corner.size())
  {
    // Grow all per-triangle arrays together, not per triangle: by half again
    // past the capacity reserve() made (which copies every array), and inside
    // it by a sixteenth only, since the new slots are written (kNone) and so
    // become resident memory before they are used.
    std::size_t slots = std::max<std::size_t>(64, slotCount_ + slotCount_ / 2);
    const std::size_t reserved = std::min(corner.capacity() / 3, region.capacity());
    if (slotCount_ < reserved)
    {
      slots = std::min(reserved, slotCount_ + std::max<std::size_t>(4096, slotCount_ / 16));
    }
    corner.resize(3 * slots, kNone);
    twin.resize(3 * slots, kNone);
    segment.resize(3 * slots, kNone);
    region.resize(slots, 0);
  }
  return t;
}

void Triangulation::initialize(const double* a, const double* b, const double* c)
{
  const std::uint32_t va = addVertex(a[0], a[1]);
  const std::uint32_t vb = addVertex(b[0], b[1]);
  const std::uint32_t vc = addVertex(c[0], c[1]);
  const std::uint32_t t = allocateTriangle();
  setTriangle(t, va, vb, vc);
  twin[3 * t] = twin[3 * t + 1] = twin[3 * t + 2] = kNone;
  segment[3 * t] = segment[3 * t + 1] = segment[3 * t + 2] = kNone;
}

std::uint32_t Triangulation::locate(const double* p, std::uint32_t start) const
{
  std::uint32_t t = start;
  std::uint32_t cameFrom = kNone;
  // Each step crosses an edge with p strictly on its far side. Trying the
  // edges in a rotating pseudo-random order makes this the "remembering
  // stochastic walk", which terminates in any triangulation.
  const std::size_t limit = 4 * std::size_t(triangleSlots()) + 64;
  for (std::size_t step = 0; step < limit; ++step)
  {
    randomState_ ^= randomState_ << 13;
    randomState_ ^= randomState_ >> 17;
    randomState_ ^= randomState_ << 5;
    const std::uint32_t offset = randomState_ % 3;
    std::uint32_t crossed = kNone;
    for (std::uint32_t i = 0; i < 3; ++i)
    {
      const std::uint32_t e = 3 * t + (offset + i) % 3;
      if (e == cameFrom)
      {
        continue;
      }
      if (orientation(point(corner[e]), point(corner[nextEdge(e)]), p) < 0)
      {
        crossed = e;
        break;
      }
    }
    if (crossed == kNone)
    {
      return t;
    }
    if (twin[crossed] == kNone)
    {
      return kNone;
    }
    cameFrom = twin[crossed];
    t = triangleOf(cameFrom);
  }
  return kNone; // not reached in a valid triangulation
}

Triangulation::WalkResult Triangulation::walkToward(const double* p, std::uint32_t start) const
{
  WalkResult result;
  const std::uint32_t* c = &corner[3 * start];
  const double q[2] = { (xy[2 * c[0]] + xy[2 * c[1]] + xy[2 * c[2]]) / 3.0,
    (xy[2 * c[0] + 1] + xy[2 * c[1] + 1] + xy[2 * c[2] + 1]) / 3.0 };

  // In the start triangle: p inside (or on it), or the line q->p leaves
  // through the edge a->b with a on its right (or on it) and b on its left.
  std::uint32_t exit = kNone;
  bool inside = true;
  for (std::uint32_t i = 0; i < 3; ++i)
  {
    const std::uint32_t e = 3 * start + i;
    const double* a = point(corner[e]);
    const double* b = point(corner[nextEdge(e)]);
    if (orientation(a, b, p) < 0)
    {
      inside = false;
      if (orientation(q, p, a) <= 0 && orientation(q, p, b) > 0)
      {
        exit = e;
      }
    }
  }
  if (inside)
  {
    result.triangle = start;
    return result;
  }
  if (exit == kNone)
  {
    // The centroid rounded outside a sliver: fall back to a walk that does not
    // follow the line; constraints are then checked by the caller's cavity.
    result.triangle = locate(p, start);
    return result;
  }

  const std::size_t limit = std::size_t(triangleSlots()) + 8;
  for (std::size_t step = 0; step < limit; ++step)
  {
    if (segment[exit] != kNone || twin[exit] == kNone)
    {
      result.blockingEdge = exit;
      return result;
    }
    // Enter the neighbour through b->a; its third vertex v decides where the
    // line leaves next: v left of q->p means through a->v, else through v->b.
    const std::uint32_t entry = twin[exit];
    const std::uint32_t av = nextEdge(entry);
    const std::uint32_t vb = prevEdge(entry);
    const double* a = point(corner[av]);
    const double* v = point(corner[vb]);
    const double* b = point(corner[entry]);
    const bool leftOfAV = orientation(a, v, p) >= 0;
    const bool leftOfVB = orientation(v, b, p) >= 0;
    if (leftOfAV && leftOfVB)
    {
      result.triangle = triangleOf(entry);
      return result;
    }
    exit = orientation(q, p, v) > 0 ? av : vb;
  }
  result.triangle = locate(p, start); // not reached in a valid triangulation
  return result;
}

void Triangulation::findCavity(const double* p, std::uint32_t start, std::uint32_t splitEdge)
{
  // Bowyer-Watson: the triangles whose circumcircles contain p form a region
  // that is star-shaped from p. Grow it depth first from the triangle holding
  // p; visiting each triangle's edges in counter-clockwise order emits the
  // boundary edges in counter-clockwise order around p. A triangle taken
  // into the cavity is marked by the top bit of its first corner (vertex ids
  // stay below 2^31), which sits in the cache line the in-circle test loads
  // anyway; the marks are cleared before returning.
  cavityTriangles.clear();
  cavityBoundary.clear();
  if (splitEdge != kNone && triangleOf(splitEdge) != start)
  {
    splitEdge = twin[splitEdge]; // the half-edge of the split edge that is in `start`
  }
  cavitySplitEdge = splitEdge;
  corner[3 * start] |= kCavityMark;
  cavityTriangles.push_back(start);
  // Visit the start triangle's edges beginning just after the split edge, so
  // that when the split edge is on the boundary of the triangulation (no
  // triangle beyond it) the cavity boundary is an open chain from the split
  // edge's destination around to its origin.
  const std::uint32_t firstEdge = splitEdge == kNone ? 3 * start : nextEdge(splitEdge);
  // The depth-first stack of edges to look across, in a buffer that only
  // grows (indexing it costs less than the vector's push and pop).
  if (edgeStack_.size() < 64)
  {
    edgeStack_.resize(64);
  }
  std::uint32_t* stack = edgeStack_.data();
  std::size_t top = 0;
  stack[top++] = prevEdge(firstEdge);
  stack[top++] = nextEdge(firstEdge);
  stack[top++] = firstEdge;
  const std::uint32_t splitTwin = splitEdge == kNone ? kNone : twin[splitEdge];
  while (top > 0)
  {
    const std::uint32_t e = stack[--top];
    const std::uint32_t f = twin[e];
    bool grow = false;
    if (f != kNone)
    {
      const std::uint32_t t = triangleOf(f);
      const bool visited = (corner[3 * t] & kCavityMark) != 0;
      if (e == splitEdge || e == splitTwin)
      {
        grow = !visited;
      }
      else if (segment[e] == kNone && !visited)
      {
        // The neighbour across a->b is (b, a, d): only d is new.
        const std::uint32_t a = corner[e] & ~kCavityMark;
        const std::uint32_t b = corner[nextEdge(e)] & ~kCavityMark;
        const std::uint32_t d = corner[prevEdge(f)];
        grow = inCircle(point(b), point(a), point(d), p) > 0;
      }
    }
    if (!grow)
    {
      if (e == splitEdge && f == kNone)
      {
        continue; // the split edge itself on the boundary: the fan stays open here
      }
      cavityBoundary.push_back(e);
      continue;
    }
    const std::uint32_t t = triangleOf(f);
    corner[3 * t] |= kCavityMark;
    cavityTriangles.push_back(t);
    if (top + 2 > edgeStack_.size())
    {
      edgeStack_.resize(2 * edgeStack_.size());
      stack = edgeStack_.data();
    }
    stack[top++] = prevEdge(f);
    stack[top++] = nextEdge(f);
  }
  for (const std::uint32_t t : cavityTriangles)
  {
    corner[3 * t] &= ~kCavityMark;
  }
}

bool Triangulation::cavityFanIsValid(const double* p) const
{
  // A cavity that is a triangulated disk without interior vertices has two
  // triangles fewer than boundary edges (one fewer when the fan is open at a
  // split boundary edge). More triangles mean the cavity swallowed a vertex
  // (p an ulp from it): the fan would orphan it inside a new triangle.
  const bool openFan = cavitySplitEdge != kNone && twin[cavitySplitEdge] == kNone;
  if (cavityTriangles.size() + (openFan ? 1 : 2) != cavityBoundary.size())
  {
    return false;
  }
  // Splitting an edge of the triangulation's boundary: p must not lie beyond
  // it. Rounded an ulp outside, the boundary would bulge into what lies
  // there: nothing, or (where the outside is a sliver between two nearly
  // collinear segments, 1e-16 wide) the triangles across it, and p would lie
  // on their edge.
  if (openFan && orientation(point(corner[cavitySplitEdge]), point(corner[nextEdge(cavitySplitEdge)]), p) < 0)
  {
    return false;
  }
  for (const std::uint32_t e : cavityBoundary)
  {
    if (orientation(point(corner[e]), point(corner[nextEdge(e)]), p) <= 0)
    {
      return false;
    }
  }
  return true;
}

void Triangulation::commitCavity(std::uint32_t v)
{
  const std::size_t n = cavityBoundary.size();
  std::uint32_t splitA = kNone, splitB = kNone, splitSegment = kNone;
  if (cavitySplitEdge != kNone)
  {
    splitA = corner[cavitySplitEdge];
    splitB = corner[nextEdge(cavitySplitEdge)];
    splitSegment = segment[cavitySplitEdge];
  }
  // Record what each boundary edge carries before the cavity slots are reused.
  std::vector<BoundaryEdge>& edges = boundaryScratch_;
  edges.resize(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    const std::uint32_t e = cavityBoundary[k];
    edges[k] = { corner[e], corner[nextEdge(e)], twin[e], segment[e], region[triangleOf(e)] };
  }
  // The fan's slots: as if the cavity's triangles were pushed on the free
  // list and n slots then popped: the cavity's in reverse order first, then
  // the free list's, then new ones. A Bowyer-Watson cavity has n >= m (m + 2,
  // m + 1 for an open fan), so its slots are taken without the round trip.
  const std::size_t m = cavityTriangles.size();
  newTriangles.resize(n);
  if (n >= m)
  {
    for (std::size_t k = 0; k < m; ++k)
    {
      newTriangles[k] = cavityTriangles[m - 1 - k];
    }
    for (std::size_t k = m; k < n; ++k)
    {
      newTriangles[k] = allocateTriangle();
    }
  }
  else
  {
    for (const std::uint32_t t : cavityTriangles)
    {
      corner[3 * t] = kNone;
      freeTriangles.push_back(t);
    }
    for (std::size_t k = 0; k < n; ++k)
    {
      newTriangles[k] = allocateTriangle();
    }
  }
  // The fan: triangle k is (from_k, to_k, v); its edge to_k->v is the twin of
  // triangle k+1's edge v->from_{k+1} because to_k == from_{k+1}.
  // Splitting an edge of the triangulation's boundary leaves an open fan: its
  // first and last triangles get the two halves of the split edge as
  // boundary edges.
  const bool openFan = cavitySplitEdge != kNone && twin[cavitySplitEdge] == kNone;
  for (std::size_t k = 0; k < n; ++k)
  {
    const BoundaryEdge& b = edges[k];
    const std::uint32_t t = newTriangles[k];
    setTriangle(t, b.from, b.to, v);
    region[t] = b.region;
    link(3 * t, b.outside);
    segment[3 * t] = b.segment;
    if (openFan && k + 1 == n)
    {
      twin[3 * t + 1] = kNone;
    }
    else
    {
      link(3 * t + 1, 3 * newTriangles[(k + 1) % n] + 2);
    }
    if (openFan && k == 0)
    {
      twin[3 * t + 2] = kNone;
    }
    // The edge v->from carries the split segment when `from` is one of the
    // split edge's endpoints.
    const std::uint32_t s = (b.from == splitA || b.from == splitB) ? splitSegment : kNone;
    segment[3 * t + 2] = s;
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    const std::uint32_t t = newTriangles[k];
    segment[3 * t + 1] = twin[3 * t + 1] == kNone ? splitSegment : segment[twin[3 * t + 1]];
  }
  cavitySplitEdge = kNone;
}

std::uint32_t Triangulation::insertPoint(double x, double y, std::uint32_t start)
{
  const double p[2] = { x, y };
  const std::uint32_t t = locate(p, start);
  if (t == kNone)
  {
    return kNone;
  }
  findCavity(p, t);
  const std::uint32_t v = addVertex(x, y);
  commitCavity(v);
  return v;
}

std::uint32_t Triangulation::insertBySplitting(const double* p, std::uint32_t start)
{
  const std::uint32_t t = locate(p, start);
  if (t == kNone)
  {
    return kNone;
  }
  // Where p is in t: strictly inside, on one edge (one zero orientation), or
  // at a corner (two zeros).
  std::uint32_t onEdge = kNone;
  int zeros = 0;
  for (std::uint32_t e = 3 * t; e < 3 * t + 3; ++e)
  {
    if (orientation(point(corner[e]), point(corner[nextEdge(e)]), p) == 0)
    {
      ++zeros;
      onEdge = e;
    }
  }
  if (zeros >= 2)
  {
    for (std::uint32_t e = 3 * t; e < 3 * t + 3; ++e)
    {
      const double* q = point(corner[e]);
      if (q[0] == p[0] && q[1] == p[1])
      {
        return corner[e];
      }
    }
    return kNone; // not reached: two zero orientations meet at a corner
  }
  // The "cavity" is t alone, or t and its neighbour across the edge p is on,
  // with the boundary listed counter-clockwise around p as findCavity() does.
  cavityTriangles.clear();
  cavityBoundary.clear();
  cavitySplitEdge = kNone;
  cavityTriangles.push_back(t);
  if (onEdge == kNone)
  {
    cavityBoundary.insert(cavityBoundary.end(), { 3 * t, 3 * t + 1, 3 * t + 2 });
  }
  else
  {
    cavitySplitEdge = onEdge;
    cavityBoundary.push_back(nextEdge(onEdge));
    cavityBoundary.push_back(prevEdge(onEdge));
    const std::uint32_t f = twin[onEdge];
    if (f != kNone)
    {
      cavityTriangles.push_back(triangleOf(f));
      cavityBoundary.push_back(nextEdge(f));
      cavityBoundary.push_back(prevEdge(f));
    }
  }
  const std::uint32_t v = addVertex(p[0], p[1]);
  commitCavity(v);

  // Lawson: the edge a->b opposite v in triangle (a, b, v) is flipped to v-d
  // when d, the apex beyond it, lies inside the circle of (a, b, v) and the
  // quadrilateral a, d, b, v is strictly convex; the two edges a->d and d->b
  // now opposite v are checked in turn. Edges are kept as vertex pairs since
  // flips reuse half-edge slots.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> opposite;
  for (const std::uint32_t nt : newTriangles)
  {
    opposite.emplace_back(corner[3 * nt], corner[3 * nt + 1]);
  }
  while (!opposite.empty())
  {
    const auto [a, b] = opposite.back();
    opposite.pop_back();
    const std::uint32_t e = findEdge(a, b);
    if (e == kNone || apex(e) != v || segment[e] != kNone || twin[e] == kNone)
    {
      continue;
    }
    const std::uint32_t d = apex(twin[e]);
    const double* pv = point(v);
    const double* pd = point(d);
    if (inCircle(point(a), point(b), pv, pd) > 0 && orientation(pv, pd, point(a)) < 0 &&
      orientation(pv, pd, point(b)) > 0)
    {
      flip(e);
      opposite.emplace_back(a, d);
      opposite.emplace_back(d, b);
    }
  }
  return v;
}

std::uint32_t Triangulation::findEdge(std::uint32_t u, std::uint32_t v) const
{
  const std::uint32_t e = firstEdgeAround(u, [&](std::uint32_t h) { return corner[nextEdge(h)] == v; });
  if (e != kNone)
  {
    return e;
  }
  // A vertex where two parts of the domain touch at a point only (a pinch:
  // two squares sharing a corner, a lake touching the shore) has one fan of
  // triangles per part, and the walk around it from vertexEdge sees only one
  // of them. Look from v's side then: u->v precedes a half-edge leaving v.
  const std::uint32_t f = firstEdgeAround(v, [&](std::uint32_t h) { return corner[prevEdge(h)] == u; });
  return f == kNone ? kNone : prevEdge(f);
}

std::uint32_t Triangulation::flip(std::uint32_t e)
{
  // e = a->b in triangle (a, b, c); f = b->a in triangle (b, a, d). The quad
  // a, d, b, c is convex; replace diagonal ab by cd: triangles (c, a, d) and
  // (d, b, c).
  const std::uint32_t f = twin[e];
  const std::uint32_t t1 = triangleOf(e), t2 = triangleOf(f);
  const std::uint32_t a = corner[e], b = corner[nextEdge(e)], c = corner[prevEdge(e)];
  const std::uint32_t d = corner[prevEdge(f)];
  const std::uint32_t bc = nextEdge(e), ca = prevEdge(e), ad = nextEdge(f), db = prevEdge(f);
  const std::uint32_t bcTwin = twin[bc], caTwin = twin[ca], adTwin = twin[ad], dbTwin = twin[db];
  const std::uint32_t bcSeg = segment[bc], caSeg = segment[ca], adSeg = segment[ad], dbSeg = segment[db];

  setTriangle(t1, c, a, d);
  setTriangle(t2, d, b, c);
  link(3 * t1, caTwin);
  segment[3 * t1] = caSeg;
  link(3 * t1 + 1, adTwin);
  segment[3 * t1 + 1] = adSeg;
  link(3 * t2, dbTwin);
  segment[3 * t2] = dbSeg;
  link(3 * t2 + 1, bcTwin);
  segment[3 * t2 + 1] = bcSeg;
  link(3 * t1 + 2, 3 * t2 + 2); // d->c and c->d
  segment[3 * t1 + 2] = segment[3 * t2 + 2] = kNone;
  return 3 * t2 + 2; // c->d
}

void Triangulation::restoreDelaunayAround(std::uint32_t v, std::uint32_t fromV)
{
  // Every edge that can have stopped being locally Delaunay has a corner in
  // v's star: the star's spokes and the link edges opposite v. Kept as vertex
  // pairs, since flips reuse half-edge slots; a flipped edge's four outer
  // edges are checked in turn (Lawson: terminates, and the triangulation is
  // then constrained Delaunay again). The list is a member: no allocation
  // per move.
  std::vector<std::pair<std::uint32_t, std::uint32_t>>& pending = flipPending_;
  pending.clear();
  newTriangles.clear();
  std::uint32_t e = fromV;
  do
  {
    newTriangles.push_back(triangleOf(e));
    pending.emplace_back(corner[e], corner[nextEdge(e)]);
    pending.emplace_back(corner[nextEdge(e)], corner[prevEdge(e)]);
    e = twin[prevEdge(e)];
  } while (e != kNone && e != fromV);
  while (!pending.empty())
  {
    const auto [a, b] = pending.back();
    pending.pop_back();
    const std::uint32_t h = findEdge(a, b);
    if (h == kNone || segment[h] != kNone || twin[h] == kNone)
    {
      continue;
    }
    const std::uint32_t c = apex(h), d = apex(twin[h]);
    if (inCircle(point(a), point(b), point(c), point(d)) > 0 && orientation(point(c), point(d), point(a)) < 0 &&
      orientation(point(c), point(d), point(b)) > 0)
    {
      const std::uint32_t cd = flip(h);
      newTriangles.push_back(triangleOf(cd));
      newTriangles.push_back(triangleOf(twin[cd]));
      pending.emplace_back(a, d);
      pending.emplace_back(d, b);
      pending.emplace_back(b, c);
      pending.emplace_back(c, a);
    }
  }
  std::sort(newTriangles.begin(), newTriangles.end());
  newTriangles.erase(std::unique(newTriangles.begin(), newTriangles.end()), newTriangles.end());
}

void Triangulation::constrain(std::uint32_t e, std::uint32_t s)
{
  segment[e] = s;
  if (twin[e] != kNone)
  {
    segment[twin[e]] = s;
  }
}

void Triangulation::replaceTriangles(
  const std::vector<std::uint32_t>& old, const std::uint32_t* triangles, std::uint32_t count)
{
  // The edges on the region's boundary (whose twin is outside it) and what
  // lies beyond them, read before the old slots are freed (and reused below).
  // A region has at most a few dozen triangles: searches in it cost less
  // than a map.
  boundaryScratch_.clear();
  const std::uint32_t oldRegion = region[old.front()];
  for (const std::uint32_t t : old)
  {
    for (std::uint32_t h = 3 * t; h < 3 * t + 3; ++h)
    {
      if (twin[h] == kNone || std::find(old.begin(), old.end(), triangleOf(twin[h])) == old.end())
      {
        boundaryScratch_.push_back({ corner[h], corner[nextEdge(h)], twin[h], segment[h], oldRegion });
      }
    }
  }
  for (const std::uint32_t t : old)
  {
    corner[3 * std::size_t(t)] = kNone;
    freeTriangles.push_back(t);
  }
  newTriangles.clear();
  for (std::uint32_t i = 0; i < count; ++i)
  {
    const std::uint32_t t = allocateTriangle();
    setTriangle(t, triangles[3 * i], triangles[3 * i + 1], triangles[3 * i + 2]);
    region[t] = oldRegion;
    newTriangles.push_back(t);
  }
  // Each new half-edge x -> y is a boundary edge (joined to the triangle
  // beyond it, with its segment id) or a diagonal (joined to the new
  // half-edge y -> x).
  for (const std::uint32_t t : newTriangles)
  {
    for (std::uint32_t h = 3 * t; h < 3 * t + 3; ++h)
    {
      const std::uint32_t x = corner[h], y = corner[nextEdge(h)];
      segment[h] = kNone;
      twin[h] = kNone;
      for (const BoundaryEdge& b : boundaryScratch_)
      {
        if (b.from == x && b.to == y)
        {
          link(h, b.outside);
          segment[h] = b.segment;
          break;
        }
      }
    }
  }
  for (const std::uint32_t t : newTriangles)
  {
    for (std::uint32_t h = 3 * t; h < 3 * t + 3; ++h)
    {
      if (twin[h] != kNone || segment[h] != kNone)
      {
        continue;
      }
      const std::uint32_t x = corner[h], y = corner[nextEdge(h)];
      for (const std::uint32_t u : newTriangles)
      {
        for (std::uint32_t g = 3 * u; g < 3 * u + 3; ++g)
        {
          if (corner[g] == y && corner[nextEdge(g)] == x)
          {
            link(h, g);
          }
        }
      }
    }
  }
}

void Triangulation::deleteTriangle(std::uint32_t t)
{
  for (std::uint32_t i = 0; i < 3; ++i)
  {
    const std::uint32_t e = 3 * t + i;
    if (twin[e] != kNone)
    {
      twin[twin[e]] = kNone;
      twin[e] = kNone;
    }
  }
  corner[3 * t] = kNone;
  freeTriangles.push_back(t);
}

} // namespace ruppert
