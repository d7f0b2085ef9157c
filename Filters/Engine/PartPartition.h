// PartPartition.h — cutting the coarse mesh of a parallel refinement
// (ParallelMesher.h) into parts whose interfaces the parts can live with.
#pragma once

#include "MeshTypes.h"

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

namespace ruppert
{

// Which triangle lies across each edge of a mesh given as triangle corners.
class CoarseAdjacency
{
public:
  explicit CoarseAdjacency(const MeshOutput& coarse);
  // The triangle on the other side of the directed edge u -> v (the one with
  // the edge v -> u), or -1 on the domain's boundary.
  std::int64_t neighbour(std::uint32_t u, std::uint32_t v) const;
  // The triangles at each vertex.
  const std::vector<std::vector<std::uint32_t>>& trianglesAt() const { return trianglesAt_; }

private:
  std::unordered_map<std::uint64_t, std::uint32_t> otherSide_; // directed edge u->v -> its triangle
  std::vector<std::vector<std::uint32_t>> trianglesAt_;
};

// The triangles along the Hilbert curve through their centroids, cut into
// `parts` runs of equal work (the fine triangles expected in each).
std::vector<int> partitionAlongCurve(const MeshOutput& coarse, const std::vector<double>& work, int parts);

// No interface near a small input angle: there the mesh grades down to the
// input's own features, and a protected interface through that grading
// would keep points from where they are needed (spokes meeting at 2
// degrees). The triangles within reachAt(a triangle there, the vertex) of a
// vertex where input segments meet below 60 degrees go to one part.
void keepSmallInputAnglesInOnePart(const MeshOutput& coarse, const CoarseAdjacency& adjacency, std::vector<int>& partOf,
  const std::function<double(std::uint32_t triangle, const double* vertex)>& reachAt);

// No acute corners on the interfaces: a wedge of one part's triangles around
// a vertex narrower than 75 degrees, between two interfaces or an interface
// and the domain's boundary, goes to the part next to it (a few sweeps).
void widenAcuteInterfaceCorners(const MeshOutput& coarse, const CoarseAdjacency& adjacency, std::vector<int>& partOf);

} // namespace ruppert
