// Triangulation.h — a constrained Delaunay triangulation in flat arrays.
//
// Storage follows the half-edge layout of delaunator: triangle t owns the
// half-edges 3t, 3t+1, 3t+2. Half-edge e starts at vertex corner[e] and ends
// at corner[next(e)]; the triangle is counter-clockwise, so its interior is
// to the left of each of its half-edges. twin[e] is the half-edge running the
// other way in the neighbouring triangle, or kNone on the boundary.
// segment[e] is the input segment a constrained edge lies on (stored on both
// half-edges), or kNone for an unconstrained edge. No per-triangle objects,
// all indices 32-bit; deleted triangles go to a free list and are reused.
//
// Invariant kept by every operation: the triangulation is constrained
// Delaunay — every unconstrained edge is locally Delaunay (the apex of one
// neighbour is not strictly inside the circumcircle of the other).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace ruppert
{

constexpr std::uint32_t kNone = 0xffffffffu;
// Segment id for constrained edges that are not input segments: the convex
// hull in hull mode and the bounding square in box mode.
constexpr std::uint32_t kBoundarySegment = 0xfffffffeu;
// findCavity()'s mark on a triangle's first corner while it is in the cavity.
constexpr std::uint32_t kCavityMark = 0x80000000u;

inline std::uint32_t triangleOf(std::uint32_t e)
{
  return e / 3;
}
inline std::uint32_t nextEdge(std::uint32_t e)
{
  return (e % 3 == 2) ? e - 2 : e + 1;
}
inline std::uint32_t prevEdge(std::uint32_t e)
{
  return (e % 3 == 0) ? e + 2 : e - 1;
}

class Triangulation
{
public:
  // --- storage -------------------------------------------------------------
  std::vector<double> xy;               // 2 per vertex
  std::vector<std::uint32_t> corner;    // 3 per triangle; corner[3t] == kNone marks a free slot
  std::vector<std::uint32_t> twin;      // 3 per triangle
  std::vector<std::uint32_t> segment;   // 3 per triangle
  std::vector<std::uint32_t> region;    // 1 per triangle: index into the caller's region table
  std::vector<std::uint32_t> vertexEdge; // per vertex: a half-edge starting there (kNone if unused)
  std::vector<std::uint32_t> freeTriangles;

  const double* point(std::uint32_t v) const { return &xy[2 * std::size_t(v)]; }
  std::uint32_t vertexCount() const { return std::uint32_t(xy.size() / 2); }
  // Slots in use (live or on the free list). The arrays are grown ahead in
  // chunks, so they may be longer; slots past this count are unused.
  std::uint32_t triangleSlots() const { return slotCount_; }
  bool isAlive(std::uint32_t t) const { return corner[3 * std::size_t(t)] != kNone; }
  std::uint32_t liveTriangleCount() const
  {
    return triangleSlots() - std::uint32_t(freeTriangles.size());
  }
  std::uint32_t origin(std::uint32_t e) const { return corner[e]; }
  std::uint32_t destination(std::uint32_t e) const { return corner[nextEdge(e)]; }
  std::uint32_t apex(std::uint32_t e) const { return corner[prevEdge(e)]; }
  bool isConstrained(std::uint32_t e) const { return segment[e] != kNone; }

  std::uint32_t addVertex(double x, double y);
  void reserve(std::size_t vertices);

  // --- construction --------------------------------------------------------
  // Start with one counter-clockwise triangle of three fresh vertices.
  void initialize(const double* a, const double* b, const double* c);

  // --- point location ------------------------------------------------------
  // A triangle containing p (inside or on its boundary), found by a walk from
  // triangle `start` that crosses any edge with p strictly beyond it; the edge
  // to try first rotates pseudo-randomly so the walk cannot cycle even in a
  // non-Delaunay triangulation. Returns kNone if p is outside the triangulated
  // region (the walk left through a boundary edge).
  std::uint32_t locate(const double* p, std::uint32_t start) const;

  struct WalkResult
  {
    std::uint32_t triangle = kNone;     // triangle containing p, if reached
    std::uint32_t blockingEdge = kNone; // constrained or boundary half-edge crossed first
  };
  // Walk along the straight line from a point inside triangle `start` (its
  // centroid) to p, stopping at the first constrained or boundary edge the
  // line crosses. This is the visibility question of Delaunay refinement: a
  // circumcenter hidden behind a subsegment is not inserted; the subsegment is
  // split instead.
  WalkResult walkToward(const double* p, std::uint32_t start) const;

  // --- insertion (Bowyer-Watson) ------------------------------------------
  // The cavity of p: the triangles whose circumcircle strictly contains p,
  // grown from `start` (which must contain p) across unconstrained edges, and
  // across `splitEdge` (a constrained half-edge p lies on) if given. Fills
  // cavityTriangles and cavityBoundary (half-edges of cavity triangles on its
  // boundary, in counter-clockwise order around p). Read-only.
  void findCavity(const double* p, std::uint32_t start, std::uint32_t splitEdge = kNone);
  // True when every triangle of the fan over the cavity boundary is strictly
  // counter-clockwise (guards floating-point split points on thin triangles).
  bool cavityFanIsValid(const double* p) const;
  // Replace the cavity found last by the fan of triangles joining its boundary
  // to the new vertex v. If the cavity was found with a split edge, the two
  // halves of that edge keep its segment id. New triangles are listed in
  // newTriangles.
  void commitCavity(std::uint32_t v);
  // Convenience: locate from `start`, find the cavity and commit it.
  std::uint32_t insertPoint(double x, double y, std::uint32_t start);
  // Insert p by splitting the triangle that contains it into three (or the
  // two triangles at the edge it lies on into four; a constrained edge's
  // halves keep its segment id), then make every edge around the new vertex
  // locally Delaunay again by Lawson flips, flipping only strictly convex
  // quadrilaterals. The pieces are counter-clockwise by construction, so
  // unlike the Bowyer-Watson cavity this needs no fan test and works in any
  // valid triangulation: it is the fallback for the rare rounded point whose
  // cavity fan fails. Returns the new vertex, the existing vertex when p is
  // one, or kNone when p is outside the triangulation.
  std::uint32_t insertBySplitting(const double* p, std::uint32_t start);

  std::vector<std::uint32_t> cavityTriangles;
  std::vector<std::uint32_t> cavityBoundary;
  std::vector<std::uint32_t> newTriangles;
  std::uint32_t cavitySplitEdge = kNone;

  // --- topology helpers ---------------------------------------------------
  // The half-edge from u to v, or kNone if uv is not an edge. Looks around u,
  // then around v (at a pinch vertex, where parts of the domain touch at a
  // point, the walk around a vertex sees one fan only).
  std::uint32_t findEdge(std::uint32_t u, std::uint32_t v) const;
  // The first half-edge leaving u for which stop(e) is true, or kNone:
  // counter-clockwise around u from vertexEdge[u] (e -> twin of the edge
  // entering u), and where that reaches the triangulation's boundary, the
  // rest clockwise from the start (e -> next of twin).
  template <class Stop>
  std::uint32_t firstEdgeAround(std::uint32_t u, Stop stop) const
  {
    const std::uint32_t first = vertexEdge[u];
    if (first == kNone)
    {
      return kNone;
    }
    std::uint32_t e = first;
    do
    {
      if (stop(e))
      {
        return e;
      }
      e = twin[prevEdge(e)];
    } while (e != kNone && e != first);
    if (e == first)
    {
      return kNone;
    }
    for (e = first; twin[e] != kNone;)
    {
      e = nextEdge(twin[e]);
      if (e == first)
      {
        break;
      }
      if (stop(e))
      {
        return e;
      }
    }
    return kNone;
  }
  // Flip the diagonal of the quadrilateral formed by the triangles of e and
  // twin[e] (which must be convex). Returns the new diagonal's half-edge
  // (running from the old apex of e to the old apex of twin[e]).
  std::uint32_t flip(std::uint32_t e);
  // After vertex v has moved inside the kernel of its star: make every edge
  // locally Delaunay again by Lawson flips, starting from the star's edges
  // and its link; the triangles the flips made, and v's star, are listed in
  // newTriangles. `fromV`: a half-edge leaving v.
  void restoreDelaunayAround(std::uint32_t v, std::uint32_t fromV);
  // Mark the edge e (both half-edges) as lying on segment id s.
  void constrain(std::uint32_t e, std::uint32_t s);
  // Delete triangle t (neighbours' twins become kNone).
  void deleteTriangle(std::uint32_t t);
  // Replace the triangles `old` (one region; their union a polygon, the
  // stars of both ends of an edge being contracted) by the `count` triangles
  // of `triangles` (counter-clockwise vertex triples that tile it: each
  // boundary edge once, each diagonal once in either direction). Boundary
  // edges keep their neighbours and segment ids, the new triangles the old
  // ones' region; they are listed in newTriangles. A vertex left in no
  // triangle must have its vertexEdge set to kNone by the caller.
  void replaceTriangles(const std::vector<std::uint32_t>& old, const std::uint32_t* triangles, std::uint32_t count);

private:
  // A free slot (the free list's last), else a new one. Inline: commitCavity
  // takes several per insertion.
  std::uint32_t allocateTriangle()
  {
    if (!freeTriangles.empty())
    {
      const std::uint32_t t = freeTriangles.back();
      freeTriangles.pop_back();
      return t;
    }
    return appendTriangleSlot();
  }
  std::uint32_t appendTriangleSlot(); // a slot past the last, the arrays grown when full
  void setTriangle(std::uint32_t t, std::uint32_t a, std::uint32_t b, std::uint32_t c)
  {
    std::uint32_t* k = &corner[3 * std::size_t(t)];
    k[0] = a;
    k[1] = b;
    k[2] = c;
    vertexEdge[a] = 3 * t;
    vertexEdge[b] = 3 * t + 1;
    vertexEdge[c] = 3 * t + 2;
  }
  void link(std::uint32_t e, std::uint32_t f) // make e and f twins (f may be kNone)
  {
    twin[e] = f;
    if (f != kNone)
    {
      twin[f] = e;
    }
  }

  mutable std::uint32_t randomState_ = 0x9e3779b9u; // xorshift state for locate()
  std::uint32_t slotCount_ = 0;
  std::vector<std::uint32_t> edgeStack_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> flipPending_; // restoreDelaunayAround(): edges to check
  struct BoundaryEdge
  {
    std::uint32_t from, to, outside, segment, region;
  };
  std::vector<BoundaryEdge> boundaryScratch_; // commitCavity(): the boundary before its slots are reused
};

// The ring of the vertex v at the origin of half-edge fromV, counter-clockwise
// from fromV's destination, with per ring vertex whether the ring edge after
// it (the edge opposite v) is constrained, and (when `triangles` is given) the
// star's triangles in the same order. False when v is not free (a constrained
// or boundary edge at it), when the rotation has not closed after `largest`
// + 1 ring vertices, or when the ring has fewer than 3. Relocation and edge
// contraction both walk their stars with it, once per candidate point.
[[gnu::always_inline]] inline bool collectFreeRing(const Triangulation& mesh, std::uint32_t fromV,
  std::size_t largest, std::vector<std::uint32_t>& ring, std::vector<char>& linkConstrained,
  std::vector<std::uint32_t>* triangles)
{
  ring.clear();
  linkConstrained.clear();
  if (triangles)
  {
    triangles->clear();
  }
  std::uint32_t e = fromV;
  do
  {
    if (mesh.isConstrained(e) || mesh.twin[e] == kNone)
    {
      return false;
    }
    ring.push_back(mesh.destination(e));
    linkConstrained.push_back(mesh.isConstrained(nextEdge(e)));
    if (triangles)
    {
      triangles->push_back(triangleOf(e));
    }
    e = mesh.twin[prevEdge(e)];
  } while (e != kNone && e != fromV && ring.size() <= largest);
  return e == fromV && ring.size() >= 3;
}

} // namespace ruppert
