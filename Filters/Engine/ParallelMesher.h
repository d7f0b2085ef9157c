// ParallelMesher.h — refinement in parts, on threads (MeshOptions::threads).
//
// A mesh that size bounds make large is refined by domain decomposition, in
// the spirit of Linardakis & Chrisochoides' Delaunay decoupling (SIAM J. Sci.
// Comput. 2006): the parts are separated by interfaces that are refined
// before the parts are, so that no part ever needs to split an interface and
// the parts need no communication at all.
//
//   1. The coarse mesh: the whole input meshed serially with the same angle
//      bound and size bounds scaled up, to about 2000 triangles per part.
//      Its triangles have the angle bound, so its edges meet at no angle
//      below it (except at small input angles).
//   2. The partition: the coarse triangles along the Hilbert curve through
//      their centroids, cut into runs of equal expected work (the fine
//      triangles the bounds ask for in each: its area over the area a fine
//      triangle there will have).
//   3. The interfaces: every coarse edge between two parts is split into
//      pieces no longer than the edge a fine triangle there will have (0.75 x
//      the side of the equilateral triangle of the bound), at points computed
//      once, from the edge's own ends: both parts get the same points, bit for
//      bit. The pieces are protected segments (MeshInput::protectedSegments)
//      in both parts, so the two sides of an interface stay identical.
//   4. The parts: each is meshed on its own thread by the serial engine, as
//      a PSLG of its boundary (interface pieces, and the domain's boundary
//      and input segments, which it may split), its input points, and a
//      region seed in each of its faces (HoleRule::RegionSeedsOnly: nothing
//      outside the part is meshed), with the same bounds.
//   5. The union: the parts' meshes joined at their shared vertices (equal
//      coordinates), one output as the serial engine gives it.
// Deterministic for a given number of threads: the coarse mesh, the
// partition and each part's mesh are. Small meshes (fewer than 20 000
// expected triangles per part), a Steiner budget, conforming segments and
// smoothing before the union are not split into parts: the serial engine
// meshes them (threads = 1 is the serial engine, bit for bit).
#pragma once

#include "MeshTypes.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace ruppert
{

// The serial engine (RuppertMesher.cxx).
MeshOutput generateMeshSerially(const MeshInput& input, const MeshOptions& options);
// The same, writing the mesh into `out` (empty), whose vectors keep the
// capacity they came with: the first part's are reserved for the whole
// union (PartUnion.h), which then grows them in place.
void generateMeshSeriallyInto(const MeshInput& input, const MeshOptions& options, MeshOutput& out);

// MeshOptions::threads > 1: the steps above, or the serial engine when the
// mesh is too small to be worth it.
MeshOutput generateMeshInParts(const MeshInput& input, const MeshOptions& options);

// The same parts spread over processes (MPI ranks): each process, given the
// same input and options, computes the same coarse mesh, partition and
// interfaces, refines part `rank` only, and takes part in the collective
// exchanges: the repair rounds' interfaces to cut finer, failures (an error
// on one process is an error on all, never a hang), and the numbering.
struct PartExchange
{
  int rank = 0;
  int ranks = 1;
  // The concatenation, in rank order, of every process's `mine`. Collective:
  // every process calls it the same number of times.
  std::function<std::vector<std::uint64_t>(const std::vector<std::uint64_t>& mine)> allGather;
};

// This process's part of the whole mesh.
struct RankPart
{
  MeshOutput mesh;                            // its triangles; inputPointToVertex for the whole input
  std::vector<std::uint64_t> globalVertexIds; // per vertex of `mesh`: one numbering over all parts
  std::vector<std::uint8_t> ownsVertex;       // 1: the lowest part that has the vertex is this one
  std::vector<std::uint8_t> sharedVertex;     // 1: other parts may have it too (an interface or coarse vertex)
  std::uint64_t totalTriangles = 0;           // over all parts
  std::uint64_t totalVertices = 0;
  bool allConverged = true;
};

// False (and nothing exchanged) when the mesh is not worth splitting (as for
// threads: small meshes, a Steiner budget, conforming segments, hull or box
// domains): the caller meshes the whole input itself. Throws InputError or
// Aborted on every process alike.
bool generateMeshOfRank(const MeshInput& input, const MeshOptions& options, const PartExchange& exchange,
  RankPart& result);

} // namespace ruppert
