// Domain.h — deciding which triangles are meshed, and deleting the rest.
//
// Faces. The constrained edges cut the triangulation into faces (maximal sets
// of triangles connected across unconstrained edges). The face holding the
// enclosing triangle's corners is the outside; every other face is bounded.
//
// Nesting by connected components (HoleRule::Nesting). The constrained edges
// fall into connected components (vertices joined by constrained edges). Each
// component C lies inside one face, its container: the face just left of C's
// lowest-leftmost vertex (nothing of C is left of that vertex, so that side is
// outside all of C's loops). Each bounded face G is bounded on the outside by
// exactly one component, its owner: the one component along G's boundary
// whose container is not G (the others lie inside G). Then
//     depth(outside) = 0,   depth(G) = 1 + depth(container(owner(G))),
// odd depths are meshed and even depths are holes. So
//   * all faces of one component share one depth: a map of regions that
//     share borders, a landlocked country among its neighbours, a square cut
//     by a diagonal are all meshed;
//   * a separate loop inside a face is one deeper: a lake in an island (a
//     hole), an island in that lake (meshed), the counter of an "O", a "B" or
//     an "A" (holes);
//   * an enclave whose border touches no other border is such a separate
//     loop too, and so a hole by nesting: give it a region seed (or use
//     HoleRule::Seeds) to keep it;
//   * dangling segments (a tree, no loop) and isolated points bound no face
//     and change nothing.
// Seeds (both rules): region seeds keep their face (even at even depth) and
// give it an attribute and an area bound; hole seeds remove their face.
//
// Triangle's rule (HoleRule::Seeds, the meaning of a .poly file for
// Triangle's -p): every bounded face is meshed; only hole seeds make holes.
//
// In ConvexHull and BoundingBox modes the hull or box edges are constrained
// and every bounded face is meshed (hole seeds still remove theirs).
#pragma once

#include "MeshTypes.h"
#include "Triangulation.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ruppert
{

struct RegionInfo
{
  double attribute = 0.0;
  double maxArea = 0.0; // <= 0: none
};

struct DomainResult
{
  bool hasClosedLoop = false;       // some bounded face exists
  std::uint32_t keptFaces = 0;
  std::uint32_t holesFromNesting = 0;
  std::uint32_t holesFromSeeds = 0;
  std::vector<RegionInfo> regions;  // index 0 is the default region
  std::vector<std::string> warnings;
};

// Faces only: does the PSLG have a closed loop (a bounded face)?
bool hasClosedLoop(const Triangulation& mesh, std::uint32_t outsideVertex);

// Classify, record each kept triangle's region index in mesh.region, and
// delete every other triangle. `outsideVertex` is a corner of the enclosing
// triangle. Seeds are in the triangulation's coordinates.
DomainResult carveDomain(Triangulation& mesh, DomainMode mode, HoleRule rule, std::uint32_t outsideVertex,
  const std::vector<double>& holes, const std::vector<RegionSeed>& regions);

// The convex hull of vertices [first, last) as a counter-clockwise cycle of
// vertex ids without collinear points (Andrew's monotone chain, exact turns).
std::vector<std::uint32_t> convexHull(const Triangulation& mesh, std::uint32_t first, std::uint32_t last);

} // namespace ruppert
