// PartUnion.h — the union of the parts of a parallel refinement
// (ParallelMesher.h): one output, as the serial engine gives it, from the
// parts' meshes, which share the vertices of their interfaces bit for bit.
#pragma once

#include "MeshTypes.h"

#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <utility>
#include <vector>

namespace ruppert
{

// Exact coordinates as a hash key: the parts' shared vertices are equal bit
// for bit, never merely close.
struct PointKey
{
  std::uint64_t x, y;
  bool operator==(const PointKey& o) const { return x == o.x && y == o.y; }
};
struct PointKeyHash
{
  std::size_t operator()(const PointKey& k) const { return std::size_t(k.x * 0x9e3779b97f4a7c15ull ^ (k.y + (k.x >> 7))); }
};
inline PointKey keyOf(const double* p)
{
  PointKey k;
  const double x = p[0] == 0.0 ? 0.0 : p[0], y = p[1] == 0.0 ? 0.0 : p[1]; // -0 is 0
  std::memcpy(&k.x, &x, sizeof x);
  std::memcpy(&k.y, &y, sizeof y);
  return k;
}

// An undirected edge between two vertices as one number.
inline std::uint64_t edgeKey(std::uint32_t u, std::uint32_t v)
{
  return u < v ? (std::uint64_t(u) << 32) | v : (std::uint64_t(v) << 32) | u;
}
// The two vertices of an edgeKey, the smaller first.
inline std::pair<std::uint32_t, std::uint32_t> edgeEnds(std::uint64_t key)
{
  return { std::uint32_t(key >> 32), std::uint32_t(key & 0xffffffffu) };
}

// The kind of a vertex two parts share: a coarse vertex keeps its kind
// there; an interface split point lies in a triangle of the coarse mesh (a
// triangle split) or on an input segment (a segment split, splitKind says).
class SharedPointKinds
{
public:
  SharedPointKinds(const MeshOutput& coarse, const std::unordered_map<PointKey, VertexKind, PointKeyHash>& splitKind)
    : splitKind_(splitKind)
  {
    for (std::size_t v = 0; v < coarse.vertexKinds.size(); ++v)
    {
      coarseKind_.emplace(keyOf(&coarse.points[2 * v]), coarse.vertexKinds[v]);
    }
  }
  VertexKind operator()(const PointKey& key) const
  {
    const auto c = coarseKind_.find(key);
    if (c != coarseKind_.end())
    {
      return c->second;
    }
    const auto split = splitKind_.find(key);
    return split != splitKind_.end() ? split->second : VertexKind::TriangleSplit;
  }

private:
  std::unordered_map<PointKey, VertexKind, PointKeyHash> coarseKind_;
  const std::unordered_map<PointKey, VertexKind, PointKeyHash>& splitKind_;
};

// One part's mesh and, per segment of its input, the input segment it lies
// on (kNoVertex for an interface that is no input segment).
struct PartMesh
{
  MeshOutput* mesh; // the first part's points, kinds, triangles and regions become the union's
  const std::vector<std::uint32_t>* segmentInputId;
};

// The union: the first part's mesh as it is (its arrays grown in place to
// the whole when their capacity allows, else copied once), then each other
// part's vertices: its input points (coarse vertices and interface split
// points, the only ones two parts can share) found by their coordinates,
// every other vertex in a block per part; the vertex arrays and the
// triangles filled by two threads at once; the vertex kinds of the coarse
// mesh and of the interface split points (splitKind); segment edges once;
// the input points' vertices; the statistics of the union (the input repair
// and domain ones: the coarse run's; MeshStats::phases gets the two copy
// threads' CPU seconds as "union" parts 0 and 1).
MeshOutput joinParts(std::vector<PartMesh>& parts, const MeshOutput& coarse,
  const std::unordered_map<PointKey, VertexKind, PointKeyHash>& splitKind, const MeshInput& input);

} // namespace ruppert
