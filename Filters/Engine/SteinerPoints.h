// SteinerPoints.h — where a skinny triangle is split.
//
// A skinny triangle pqr with shortest edge pq (its smallest angle at r, below
// the bound alpha) is removed by inserting a point x inside its circumcircle.
// Three choices, all on the side of pq where r lies (SteinerPlacement):
//
//   * the circumcenter c (Ruppert): the farthest point from p and q that the
//     triangle's circle allows; far out when the triangle is very skinny;
//   * the off-center (Üngör): the point on pq's bisector that sees pq under
//     exactly alpha, when c is beyond it: the triangle pqx just meets the
//     bound, and x stays near the short edge where the mesh needs a point;
//   * the locally optimal point (Erten & Üngör, SIAM J. Sci. Comput. 31(3),
//     2009): any x in the *petal* of pq makes a triangle with pq that sees pq
//     under at least alpha. Of those, take the one farthest from every
//     existing vertex: the largest empty circle centred in the petal. The new
//     edges at x are then as long as the petal allows, so the point does not
//     start a new cascade of short edges: refinement converges at 36-40
//     degrees where off-centers stop near 34, with fewer points.
//
// The petal. Points x that see pq under an angle >= alpha on r's side lie in
// the disk through p and q whose centre o is on pq's bisector at (|pq|/2)
// cot(alpha) from the midpoint m (inscribed angle theorem), radius |pq| / (2
// sin alpha). Its top, (|pq|/2) cot(alpha/2) from m, is the off-center. The
// triangle's own circumcircle passes through p and q too with its centre
// farther out, so on r's side it encloses the petal: any point of the petal
// lies inside the circumcircle, and inserting it destroys pqr.
//
// The farthest point. The distance from x to its nearest vertex is, over the
// plane, a function whose maxima over a region lie at Voronoi vertices (the
// circumcenters of Delaunay triangles, at distance their circumradius) inside
// the region or where Voronoi edges (the segment between the circumcenters of
// two triangles sharing an unconstrained edge uv, at distance |x - u| along
// it) cross the region's boundary. The triangles whose Voronoi vertices and
// edges can meet the petal are those whose circumdisk meets it; they form a
// connected set around pqr, found by a small walk that never crosses a
// subsegment (a point beyond one is not visible from pqr).
#pragma once

#include "Triangulation.h"

#include <array>
#include <cstdint>
#include <vector>

namespace ruppert
{

// The circumcenter of abc, from offsets relative to a (pass a corner of the
// shortest edge as a: the offsets are small, so cancellation stays in the
// small terms). Not finite for a degenerate triangle.
void circumcenter(const double* a, const double* b, const double* c, double* out);

class LocallyOptimalPlacement
{
public:
  // reach: the off-center's distance from the shortest edge's midpoint per
  // unit of that edge, with the engine's safety margin (Refiner's
  // offCenterReach_, 0.95 (1/2) cot(alpha/2)); the petal is shrunk about its
  // centre to end there, so every point of it sees pq under a little more
  // than alpha.
  LocallyOptimalPlacement(double minAngleDegrees, double reach);

  // The point at which to split skinny triangle triangleOf(shortestEdge),
  // whose shortest edge is the half-edge shortestEdge (p = its origin, q its
  // destination, the triangle to its left).
  void choose(const Triangulation& mesh, std::uint32_t shortestEdge, double* out);

private:
  struct Neighbour
  {
    std::uint32_t triangle;
    double center[2];
    double radius;
  };
  struct Candidate
  {
    double point[2];
    double distance; // to the nearest vertex
  };
  // The petal of the current edge: disk (center_, radius_) left of pq.
  bool inPetal(const double* x) const;
  // choose()'s steps. The petal of the shortest edge (center_,
  // petalRadius_) and the off-center, where the petal ends.
  void placePetal(const Triangulation& mesh, std::uint32_t shortestEdge, double* offCenter);
  // neighbours_: the triangles whose circumdisks meet the petal, from t.
  void walkPetal(const Triangulation& mesh, std::uint32_t t);
  void linkWalk(const Triangulation& mesh); // adjacent_
  // The candidates: the off-center, the Voronoi vertices in the petal and
  // the Voronoi edges' crossings of the petal's circle.
  void addOffCenter(const Triangulation& mesh, const double* offCenter);
  void addVoronoiCandidates(const Triangulation& mesh);
  void addPetalCrossings(const double* from, const double* other, const double* site);
  void addNeighbour(const Triangulation& mesh, std::uint32_t t);
  // The walk's triangles by id: a small open-addressing table, cleared after
  // each choice by resetting the slots it used (no per-call allocation).
  static constexpr int kAbsent = -1, kMissesPetal = -2;
  int lookup(std::uint32_t t) const;     // index into neighbours_, kAbsent or kMissesPetal
  void remember(std::uint32_t t, int index);
  void forgetAll();

  double centerHeight_ = 0.0; // |o - m| per unit of |pq|
  double radius_ = 0.0;       // petal radius per unit of |pq|
  double reach_ = 0.0;
  // The current edge, in absolute coordinates.
  double p_[2] = { 0.0, 0.0 }, q_[2] = { 0.0, 0.0 };
  double center_[2] = { 0.0, 0.0 };
  double petalRadius_ = 0.0;
  // The walk's triangles (bounded: kMaxNeighbours) and its stack; reused.
  static constexpr std::size_t kMaxNeighbours = 48;
  std::vector<Neighbour> neighbours_;
  std::vector<std::uint32_t> stack_;
  static constexpr std::uint32_t kSlotBits = 9; // 512 slots for at most 48 + 3 * 48 triangles
  std::array<std::uint32_t, 1u << kSlotBits> slotTriangle_;
  std::array<std::int16_t, 1u << kSlotBits> slotIndex_;
  std::vector<std::uint16_t> usedSlots_;
  std::vector<int> adjacent_;   // per walk triangle and edge: the walk triangle across, or -1
  std::vector<Candidate> candidates_;
};

} // namespace ruppert
