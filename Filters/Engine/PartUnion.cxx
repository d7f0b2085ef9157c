// PartUnion.cxx — see the header.
#include "PartUnion.h"

#include <algorithm>
#include <numeric>
#include <thread>

namespace ruppert
{

MeshOutput joinParts(const std::vector<PartMesh>& parts, const MeshOutput& coarse,
  const std::unordered_map<PointKey, VertexKind, PointKeyHash>& splitKind, const MeshInput& input)
{
  MeshOutput out;
  out.stats = coarse.stats; // input repair and domain are the coarse run's
  out.warnings = coarse.warnings;
  std::unordered_map<PointKey, std::uint32_t, PointKeyHash> vertexAt;
  std::unordered_map<PointKey, VertexKind, PointKeyHash> coarseKind;
  for (std::size_t v = 0; v < coarse.vertexKinds.size(); ++v)
  {
    coarseKind.emplace(keyOf(&coarse.points[2 * v]), coarse.vertexKinds[v]);
  }
  out.stats.converged = true;
  out.stats.trianglesBelowBoundAtSmallInputAngles = 0;
  out.stats.pointsRefusedAtProtectedSegments = 0;
  // Vertices: first those a part has as input points (coarse vertices,
  // interface split points), the only ones another part can have too — a
  // part's Steiner points lie inside it or on segments only it has, since
  // interfaces are never split — looked up by their coordinates; then each
  // part's own vertices, in a block of its own, copied by its own thread.
  std::vector<std::vector<std::uint32_t>> globalOf(parts.size());
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    const MeshOutput& m = *parts[p].mesh;
    std::vector<std::uint32_t>& global = globalOf[p];
    global.assign(m.points.size() / 2, kNoVertex);
    for (const std::uint32_t v : m.inputPointToVertex)
    {
      if (v == kNoVertex || global[v] != kNoVertex)
      {
        continue;
      }
      const PointKey key = keyOf(&m.points[2 * v]);
      auto [it, inserted] = vertexAt.emplace(key, std::uint32_t(out.points.size() / 2));
      if (inserted)
      {
        out.points.push_back(m.points[2 * v]);
        out.points.push_back(m.points[2 * v + 1]);
        // A coarse vertex keeps its kind there; an interface split point is
        // in a triangle of the coarse mesh (a triangle split) or on an input
        // segment (a segment split).
        const auto c = coarseKind.find(key);
        const auto split = splitKind.find(key);
        out.vertexKinds.push_back(c != coarseKind.end()
            ? c->second
            : (split != splitKind.end() ? split->second : VertexKind::TriangleSplit));
      }
      global[v] = it->second;
    }
  }
  std::vector<std::size_t> firstVertex(parts.size() + 1), firstTriangle(parts.size() + 1);
  firstVertex[0] = out.points.size() / 2;
  firstTriangle[0] = 0;
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    const std::size_t own = std::size_t(std::count(globalOf[p].begin(), globalOf[p].end(), kNoVertex));
    firstVertex[p + 1] = firstVertex[p] + own;
    firstTriangle[p + 1] = firstTriangle[p] + parts[p].mesh->triangles.size() / 3;
  }
  out.points.resize(2 * firstVertex.back());
  out.vertexKinds.resize(firstVertex.back());
  out.triangles.resize(3 * firstTriangle.back());
  out.triangleRegion.resize(firstTriangle.back());
  std::vector<std::thread> threads;
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    threads.emplace_back([&, p] {
      const MeshOutput& m = *parts[p].mesh;
      std::vector<std::uint32_t>& global = globalOf[p];
      std::uint32_t next = std::uint32_t(firstVertex[p]);
      for (std::size_t v = 0; v < global.size(); ++v)
      {
        if (global[v] == kNoVertex)
        {
          global[v] = next;
          out.points[2 * std::size_t(next)] = m.points[2 * v];
          out.points[2 * std::size_t(next) + 1] = m.points[2 * v + 1];
          out.vertexKinds[next] = m.vertexKinds[v];
          ++next;
        }
      }
      std::uint32_t* triangle = &out.triangles[3 * firstTriangle[p]];
      for (std::size_t i = 0; i < m.triangles.size(); ++i)
      {
        triangle[i] = global[m.triangles[i]];
      }
      std::copy(m.triangleRegion.begin(), m.triangleRegion.end(), out.triangleRegion.begin() + std::ptrdiff_t(firstTriangle[p]));
    });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    const PartMesh& part = parts[p];
    const MeshOutput& m = *part.mesh;
    const std::vector<std::uint32_t>& global = globalOf[p];
    for (std::size_t i = 0; i < m.segmentEdgeInputSegment.size(); ++i)
    {
      const std::uint32_t s = (*part.segmentInputId)[m.segmentEdgeInputSegment[i]];
      if (s == kNoVertex)
      {
        continue; // an interface that is no input segment
      }
      // Interface pieces on an input segment come from both sides: once.
      const std::uint32_t a = global[m.segmentEdges[2 * i]], b = global[m.segmentEdges[2 * i + 1]];
      out.segmentEdges.push_back(a);
      out.segmentEdges.push_back(b);
      out.segmentEdgeInputSegment.push_back(s);
    }
    out.warnings.insert(out.warnings.end(), m.warnings.begin(), m.warnings.end());
    out.stats.converged = out.stats.converged && m.stats.converged;
    out.stats.trianglesBelowBoundAtSmallInputAngles += m.stats.trianglesBelowBoundAtSmallInputAngles;
    out.stats.pointsRefusedAtProtectedSegments += m.stats.pointsRefusedAtProtectedSegments;
    out.stats.smoothingMoves += m.stats.smoothingMoves;
    out.stats.smoothedVertices += m.stats.smoothedVertices;
    out.stats.smoothingFreeVertices += m.stats.smoothingFreeVertices;
    out.stats.smoothingSweeps = std::max(out.stats.smoothingSweeps, m.stats.smoothingSweeps);
  }
  // Segment edges on interfaces were listed by both parts: keep each once.
  {
    std::vector<std::size_t> order(out.segmentEdgeInputSegment.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    auto key = [&](std::size_t i) { return edgeKey(out.segmentEdges[2 * i], out.segmentEdges[2 * i + 1]); };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
    std::vector<std::uint32_t> edges, ids;
    for (std::size_t j = 0; j < order.size(); ++j)
    {
      if (j > 0 && key(order[j]) == key(order[j - 1]))
      {
        continue;
      }
      edges.push_back(out.segmentEdges[2 * order[j]]);
      edges.push_back(out.segmentEdges[2 * order[j] + 1]);
      ids.push_back(out.segmentEdgeInputSegment[order[j]]);
    }
    out.segmentEdges.swap(edges);
    out.segmentEdgeInputSegment.swap(ids);
  }
  std::sort(out.warnings.begin(), out.warnings.end());
  out.warnings.erase(std::unique(out.warnings.begin(), out.warnings.end()), out.warnings.end());
  out.inputPointToVertex.assign(input.points.size() / 2, kNoVertex);
  for (std::size_t i = 0; i < out.inputPointToVertex.size(); ++i)
  {
    const auto it = vertexAt.find(keyOf(&input.points[2 * i]));
    out.inputPointToVertex[i] = it == vertexAt.end() ? kNoVertex : it->second;
  }

  // The statistics of the union.
  MeshStats& s = out.stats;
  s.outputVertices = std::uint32_t(out.points.size() / 2);
  s.triangles = std::uint32_t(out.triangles.size() / 3);
  s.segmentSplitVertices = s.triangleSplitVertices = s.intersectionVertices = 0;
  for (const VertexKind k : out.vertexKinds)
  {
    s.segmentSplitVertices += k == VertexKind::SegmentSplit;
    s.triangleSplitVertices += k == VertexKind::TriangleSplit;
    s.intersectionVertices += k == VertexKind::SegmentIntersection;
  }
  s.steinerPoints = s.segmentSplitVertices + s.triangleSplitVertices;
  s.minAngleDegrees = 180.0;
  s.maxAngleDegrees = 0.0;
  for (const PartMesh& part : parts)
  {
    if (!part.mesh->triangles.empty())
    {
      s.minAngleDegrees = std::min(s.minAngleDegrees, part.mesh->stats.minAngleDegrees);
      s.maxAngleDegrees = std::max(s.maxAngleDegrees, part.mesh->stats.maxAngleDegrees);
    }
  }
  return out;
}

} // namespace ruppert
