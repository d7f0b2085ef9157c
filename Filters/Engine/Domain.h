// Domain.h — deciding which triangles are meshed, and deleting the rest.
//
// The constrained edges cut the triangulation into faces (maximal sets of
// triangles connected across unconstrained edges). The face holding the
// enclosing triangle's corners is the outside. Crossing a constrained edge
// between two different faces goes one loop deeper; an edge with the same
// face on both sides is a dangling segment and does not count. The nesting
// depth of a face is the fewest loops crossed to reach it from the outside:
// in Interior mode odd depths are meshed and even depths are holes (a lake's
// island is a hole of the water). Hole seeds remove the face they lie in;
// region seeds give their face an attribute and an area bound, and keep it
// even at even depth. In ConvexHull and BoundingBox modes the hull or box
// edges are constrained and every face inside them is meshed.
#pragma once

#include "RuppertMesher.h"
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
  bool hasClosedLoop = false;       // some face has odd depth
  std::uint32_t keptFaces = 0;
  std::uint32_t holesFromNesting = 0;
  std::uint32_t holesFromSeeds = 0;
  std::vector<RegionInfo> regions;  // index 0 is the default region
  std::vector<std::string> warnings;
};

// Faces and depths only: does the PSLG have a closed loop?
bool hasClosedLoop(const Triangulation& mesh, std::uint32_t outsideVertex);

// Classify, record each kept triangle's region index in mesh.region, and
// delete every other triangle. `outsideVertex` is a corner of the enclosing
// triangle. Seeds are in the triangulation's coordinates.
DomainResult carveDomain(Triangulation& mesh, DomainMode mode, std::uint32_t outsideVertex,
  const std::vector<double>& holes, const std::vector<RegionSeed>& regions);

// The convex hull of vertices [first, last) as a counter-clockwise cycle of
// vertex ids without collinear points (Andrew's monotone chain, exact turns).
std::vector<std::uint32_t> convexHull(const Triangulation& mesh, std::uint32_t first, std::uint32_t last);

} // namespace ruppert
