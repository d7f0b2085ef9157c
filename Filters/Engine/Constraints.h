// Constraints.h — inserting segments into a Delaunay triangulation.
//
// A segment uv enters the triangulation as a constrained edge:
//   * if uv is already an edge, it is marked;
//   * if the open segment passes exactly through a vertex z (an input point
//     lying on the segment, found by exact orientation tests), the segment is
//     split there and uz, zw are inserted in turn;
//   * if it crosses an edge that is already constrained, the two segments
//     intersect: their crossing point is inserted as a new vertex splitting
//     the constrained edge, and the two halves of uv are inserted in turn;
//   * otherwise the edges it crosses are flipped away (Sloan's algorithm:
//     flip any crossing edge whose quadrilateral is convex, until none
//     crosses), and the edges created by the flips are made constrained
//     Delaunay again by Lawson flips.
#pragma once

#include "RuppertMesher.h"
#include "Triangulation.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace ruppert
{

class ConstraintInserter
{
public:
  ConstraintInserter(Triangulation& mesh, std::vector<VertexKind>& kinds)
    : mesh_(mesh)
    , kinds_(kinds)
  {
  }

  // Insert the segment from vertex u to vertex w, lying on input segment id s.
  void insertSegment(std::uint32_t u, std::uint32_t w, std::uint32_t s);

  std::uint32_t intersectionsInserted = 0;
  std::uint32_t pointsOnSegments = 0;   // input vertices found inside segments
  std::uint32_t snappedIntersections = 0; // crossings too thin to construct; rerouted
  std::vector<std::string> warnings;
  double reportScale = 1.0; // multiplies coordinates in messages (undo the engine's scaling)

private:
  using VertexPair = std::pair<std::uint32_t, std::uint32_t>;

  // Walk from u toward w. Returns the vertex the walk stopped at (w, or a
  // vertex lying exactly on the open segment) and fills crossings_ with the
  // unconstrained edges crossed on the way. If a constrained edge is crossed,
  // returns kNone and sets blockingEdge_.
  std::uint32_t traceSegment(std::uint32_t u, std::uint32_t w);
  void flipCrossingsAway(std::uint32_t u, std::uint32_t w);
  void restoreDelaunay();
  std::uint32_t insertCrossing(std::uint32_t u, std::uint32_t w, std::uint32_t crossedEdge);

  Triangulation& mesh_;
  std::vector<VertexKind>& kinds_;
  std::vector<VertexPair> crossings_;
  std::vector<VertexPair> created_;
  std::vector<VertexPair> work_;
  std::uint32_t blockingEdge_ = kNone;
};

} // namespace ruppert
