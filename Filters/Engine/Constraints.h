// Constraints.h — inserting segments into a Delaunay triangulation.
//
// A segment uv enters the triangulation as a constrained edge:
//   * if uv is already an edge, it is marked;
//   * if the open segment passes exactly through a vertex z (an input point
//     lying on the segment, found by exact orientation tests), the segment is
//     split there and uz, zw are inserted in turn;
//   * if it crosses an edge that is already constrained, the two segments
//     intersect: their crossing point (computed exactly, then rounded) is
//     inserted as a new vertex splitting the constrained edge, and the two
//     halves of uv are inserted in turn. A rounded crossing may fall just
//     off the crossed edge among thin triangles; it is then inserted where
//     it lies and both crossed pieces are re-inserted through it, so each
//     segment bends by an ulp at most, never onto a distant vertex;
//   * otherwise the edges it crosses are flipped away (Sloan's algorithm:
//     flip any crossing edge whose quadrilateral is convex, until none
//     crosses), and the edges created by the flips are made constrained
//     Delaunay again by Lawson flips.
#pragma once

#include "MeshTypes.h"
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
  std::uint32_t pointsOnSegments = 0;   // input vertices found inside input segments
  // Crossings whose rounded point fell off the crossed edge (inserted where
  // they lie) or onto an endpoint of either piece (to the rounding).
  std::uint32_t offEdgeIntersections = 0;
  std::uint32_t intersectionsAtVertices = 0;
  std::vector<std::string> warnings;
  double reportScale = 1.0; // multiplies coordinates in messages (undo the engine's scaling)
  // A vertex this close to a segment's line, strictly between its ends, lies
  // on it (64 * DBL_EPSILON * the largest |coordinate|: rounding, not geometry).
  double onSegmentDistance = 0.0;

private:
  using VertexPair = std::pair<std::uint32_t, std::uint32_t>;

  // A piece a->b still to be inserted, on input segment s whose end vertices
  // are lineA and lineB (a piece that starts or ends at a rounded crossing
  // is not exactly on that line; vertices exactly on the line still split it).
  struct Piece
  {
    std::uint32_t a, b, s, lineA, lineB;
  };

  // Walk from piece.a toward piece.b. Returns the vertex the walk stopped at
  // (b, or a vertex lying exactly on the open piece, exactly on the input
  // segment's line between a and b, or within a few ulps of the piece) and fills crossings_ with the
  // unconstrained edges crossed on the way. If a constrained edge is
  // crossed, returns kNone and sets blockingEdge_. stoppedOffPiece_ is set
  // when the vertex returned is not exactly on the piece.
  std::uint32_t traceSegment(const Piece& piece);
  void flipCrossingsAway(std::uint32_t u, std::uint32_t w);
  void restoreDelaunay();
  // Split the piece and the constrained edge it crosses at their crossing,
  // pushing the pieces still to insert onto work_.
  void insertCrossing(const Piece& piece, std::uint32_t crossedEdge);
  // Re-insert through vertex v every constrained edge of v's star that v
  // lies on to rounding (segments other than s1 and s2, which v is on).
  void putOnNearbySegments(std::uint32_t v, std::uint32_t s1, std::uint32_t s2);
  // The input segment's end vertices (for pieces of a crossed segment).
  VertexPair lineOf(std::uint32_t s, std::uint32_t x, std::uint32_t y) const;

  Triangulation& mesh_;
  std::vector<VertexKind>& kinds_;
  std::vector<VertexPair> crossings_;
  std::vector<VertexPair> created_;
  std::vector<Piece> work_;
  std::vector<VertexPair> segmentEnds_; // per input segment id, its end vertices (kNone: not seen yet)
  std::uint32_t blockingEdge_ = kNone;
  bool stoppedOffPiece_ = false;
};

} // namespace ruppert
