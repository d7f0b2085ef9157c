// PartUnion.cxx — see the header.
#include "PartUnion.h"

#include "PartMesher.h"

#include <algorithm>
#include <numeric>
#include <thread>

namespace ruppert
{

namespace
{

// The steps of joinParts, on the numbering they build: each part's vertex
// -> the union's vertex (globalOf_), and the blocks of vertices and
// triangles each part's own get.
class PartJoiner
{
public:
  PartJoiner(std::vector<PartMesh>& parts, const MeshOutput& coarse,
    const std::unordered_map<PointKey, VertexKind, PointKeyHash>& splitKind, const MeshInput& input)
    : parts_(parts)
    , coarse_(coarse)
    , input_(input)
    , kindOfSharedPoint_(coarse, splitKind)
    , globalOf_(parts.size())
  {
  }

  MeshOutput join()
  {
    startFromCoarseStatistics();
    numberSharedVertices();
    placeBlocks();
    copyOtherParts();
    addSegmentEdgesAndPartStatistics();
    keepEachSegmentEdgeOnce();
    findInputPoints();
    countUnionStatistics();
    return std::move(out_);
  }

private:
  void startFromCoarseStatistics();
  void numberSharedVertices();
  void placeBlocks();
  void copyOtherParts();
  void copyVerticesAndRegions();
  void copyTriangles();
  void addSegmentEdgesAndPartStatistics();
  void keepEachSegmentEdgeOnce();
  void findInputPoints();
  void countUnionStatistics();

  std::vector<PartMesh>& parts_;
  const MeshOutput& coarse_;
  const MeshInput& input_;
  const SharedPointKinds kindOfSharedPoint_;
  MeshOutput out_;
  std::unordered_map<PointKey, std::uint32_t, PointKeyHash> vertexAt_; // shared point -> union vertex
  std::vector<std::vector<std::uint32_t>> globalOf_; // per part, per vertex: the union's vertex
  std::uint32_t nextShared_ = 0;
  std::vector<std::pair<std::uint32_t, std::pair<std::size_t, std::uint32_t>>> newShared_; // id -> (part, vertex)
  std::vector<std::size_t> firstVertex_, firstTriangle_; // per part: where its block starts
};

void PartJoiner::startFromCoarseStatistics()
{
  out_.stats = coarse_.stats; // input repair and domain are the coarse run's
  out_.warnings = coarse_.warnings;
  out_.stats.converged = true;
  out_.stats.trianglesBelowBoundAtSmallInputAngles = 0;
  out_.stats.pointsRefusedAtProtectedSegments = 0;
  out_.stats.relocations = 0;
  out_.stats.removedSteinerPoints = 0;
}

// Vertices. The first part's mesh is the start of the union as it is: its
// vertices keep their numbers. Then each other part's input points (coarse
// vertices, interface split points: the only vertices two parts can share,
// since a part's Steiner points lie inside it or on segments only it has —
// interfaces are never split) are looked up by their coordinates; its own
// vertices get a block of their own (placeBlocks).
void PartJoiner::numberSharedVertices()
{
  if (!parts_.empty())
  {
    MeshOutput& first = *parts_[0].mesh;
    globalOf_[0].resize(first.points.size() / 2);
    std::iota(globalOf_[0].begin(), globalOf_[0].end(), 0u);
    for (const std::uint32_t v : first.inputPointToVertex)
    {
      if (v != kNoVertex)
      {
        const PointKey key = keyOf(&first.points[2 * v]);
        vertexAt_.emplace(key, v);
        first.vertexKinds[v] = kindOfSharedPoint_(key);
      }
    }
    nextShared_ = std::uint32_t(first.points.size() / 2);
  }
  for (std::size_t p = 1; p < parts_.size(); ++p)
  {
    const MeshOutput& m = *parts_[p].mesh;
    std::vector<std::uint32_t>& global = globalOf_[p];
    global.assign(m.points.size() / 2, kNoVertex);
    for (const std::uint32_t v : m.inputPointToVertex)
    {
      if (v == kNoVertex || global[v] != kNoVertex)
      {
        continue;
      }
      auto [it, inserted] = vertexAt_.emplace(keyOf(&m.points[2 * v]), nextShared_);
      if (inserted)
      {
        newShared_.push_back({ nextShared_++, { p, v } });
      }
      global[v] = it->second;
    }
  }
}

// The first part's vertices and the shared ones first, then each other
// part's own vertices, numbered in its order; the triangles part after
// part.
void PartJoiner::placeBlocks()
{
  firstVertex_.assign(parts_.size() + 1, 0);
  firstTriangle_.assign(parts_.size() + 1, 0);
  firstVertex_[1] = nextShared_;
  firstTriangle_[1] = parts_.empty() ? 0 : parts_[0].mesh->triangles.size() / 3;
  for (std::size_t p = 1; p < parts_.size(); ++p)
  {
    std::uint32_t next = std::uint32_t(firstVertex_[p]);
    for (std::uint32_t& global : globalOf_[p])
    {
      global = global == kNoVertex ? next++ : global;
    }
    firstVertex_[p + 1] = next;
    firstTriangle_[p + 1] = firstTriangle_[p] + parts_[p].mesh->triangles.size() / 3;
  }
}

// The union's arrays are the first part's, grown to the whole: in place,
// when their capacity was reserved for it (ParallelMesher.cxx does for the
// first part's mesh), so that the first part is never copied. Two threads
// at once, each growing and filling its own arrays: one the vertices (the
// shared ones, then each other part's own block) and the regions, the
// other the triangles, renumbered.
void PartJoiner::copyOtherParts()
{
  if (parts_.empty())
  {
    return;
  }
  MeshOutput& first = *parts_[0].mesh;
  out_.points = std::move(first.points);
  out_.vertexKinds = std::move(first.vertexKinds);
  out_.triangles = std::move(first.triangles);
  out_.triangleRegion = std::move(first.triangleRegion);
  double seconds[2] = { 0.0, 0.0 };
  std::thread vertices([&] {
    const double start = threadCpuSeconds();
    copyVerticesAndRegions();
    seconds[0] = threadCpuSeconds() - start;
  });
  std::thread triangles([&] {
    const double start = threadCpuSeconds();
    copyTriangles();
    seconds[1] = threadCpuSeconds() - start;
  });
  vertices.join();
  triangles.join();
  out_.stats.phases.push_back({ "union", 0, seconds[0] });
  out_.stats.phases.push_back({ "union", 1, seconds[1] });
}

void PartJoiner::copyVerticesAndRegions()
{
  MeshOutput& out = out_;
  out.points.resize(2 * firstVertex_.back());
  out.vertexKinds.resize(firstVertex_.back());
  out.triangleRegion.resize(firstTriangle_.back());
  for (const auto& [id, where] : newShared_)
  {
    const MeshOutput& m = *parts_[where.first].mesh;
    out.points[2 * std::size_t(id)] = m.points[2 * where.second];
    out.points[2 * std::size_t(id) + 1] = m.points[2 * where.second + 1];
    out.vertexKinds[id] = kindOfSharedPoint_(keyOf(&m.points[2 * where.second]));
  }
  for (std::size_t p = 1; p < parts_.size(); ++p)
  {
    const MeshOutput& m = *parts_[p].mesh;
    const std::vector<std::uint32_t>& global = globalOf_[p];
    for (std::size_t v = 0; v < global.size(); ++v)
    {
      const std::size_t id = global[v];
      if (id >= firstVertex_[p]) // its own, not a shared one
      {
        out.points[2 * id] = m.points[2 * v];
        out.points[2 * id + 1] = m.points[2 * v + 1];
        out.vertexKinds[id] = m.vertexKinds[v];
      }
    }
    std::copy(m.triangleRegion.begin(), m.triangleRegion.end(),
      out.triangleRegion.begin() + std::ptrdiff_t(firstTriangle_[p]));
  }
}

void PartJoiner::copyTriangles()
{
  MeshOutput& out = out_;
  out.triangles.resize(3 * firstTriangle_.back());
  for (std::size_t p = 1; p < parts_.size(); ++p)
  {
    const std::vector<std::uint32_t>& corners = parts_[p].mesh->triangles;
    const std::vector<std::uint32_t>& global = globalOf_[p];
    std::uint32_t* triangle = &out.triangles[3 * firstTriangle_[p]];
    for (std::size_t i = 0; i < corners.size(); ++i)
    {
      triangle[i] = global[corners[i]];
    }
  }
}

void PartJoiner::addSegmentEdgesAndPartStatistics()
{
  MeshOutput& out = out_;
  for (std::size_t p = 0; p < parts_.size(); ++p)
  {
    const PartMesh& part = parts_[p];
    const MeshOutput& m = *part.mesh;
    const std::vector<std::uint32_t>& global = globalOf_[p];
    for (std::size_t i = 0; i < m.segmentEdgeInputSegment.size(); ++i)
    {
      const std::uint32_t s = (*part.segmentInputId)[m.segmentEdgeInputSegment[i]];
      if (s == kNoVertex)
      {
        continue; // an interface that is no input segment
      }
      // Interface pieces on an input segment come from both sides
      // (keepEachSegmentEdgeOnce keeps one).
      const std::uint32_t a = global[m.segmentEdges[2 * i]], b = global[m.segmentEdges[2 * i + 1]];
      out.segmentEdges.push_back(a);
      out.segmentEdges.push_back(b);
      out.segmentEdgeInputSegment.push_back(s);
    }
    out.warnings.insert(out.warnings.end(), m.warnings.begin(), m.warnings.end());
    out.stats.converged = out.stats.converged && m.stats.converged;
    out.stats.trianglesBelowBoundAtSmallInputAngles += m.stats.trianglesBelowBoundAtSmallInputAngles;
    out.stats.pointsRefusedAtProtectedSegments += m.stats.pointsRefusedAtProtectedSegments;
    out.stats.relocations += m.stats.relocations;
    out.stats.removedSteinerPoints += m.stats.removedSteinerPoints;
    out.stats.smoothingMoves += m.stats.smoothingMoves;
    out.stats.smoothedVertices += m.stats.smoothedVertices;
    out.stats.smoothingFreeVertices += m.stats.smoothingFreeVertices;
    out.stats.smoothingSweeps = std::max(out.stats.smoothingSweeps, m.stats.smoothingSweeps);
  }
}

// Segment edges on interfaces were listed by both parts: keep each once
// (the first listed, in the order of their edge keys). The warnings too.
void PartJoiner::keepEachSegmentEdgeOnce()
{
  MeshOutput& out = out_;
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
}

// The whole input's points: each is a shared point of some part (a coarse
// vertex), found by its coordinates.
void PartJoiner::findInputPoints()
{
  out_.inputPointToVertex.assign(input_.points.size() / 2, kNoVertex);
  for (std::size_t i = 0; i < out_.inputPointToVertex.size(); ++i)
  {
    const auto it = vertexAt_.find(keyOf(&input_.points[2 * i]));
    out_.inputPointToVertex[i] = it == vertexAt_.end() ? kNoVertex : it->second;
  }
}

// The statistics of the union.
void PartJoiner::countUnionStatistics()
{
  MeshStats& s = out_.stats;
  s.outputVertices = std::uint32_t(out_.points.size() / 2);
  s.triangles = std::uint32_t(out_.triangles.size() / 3);
  s.segmentSplitVertices = s.triangleSplitVertices = s.intersectionVertices = 0;
  for (const VertexKind k : out_.vertexKinds)
  {
    s.segmentSplitVertices += k == VertexKind::SegmentSplit;
    s.triangleSplitVertices += k == VertexKind::TriangleSplit;
    s.intersectionVertices += k == VertexKind::SegmentIntersection;
  }
  s.steinerPoints = s.segmentSplitVertices + s.triangleSplitVertices;
  s.minAngleDegrees = 180.0;
  s.maxAngleDegrees = 0.0;
  for (const PartMesh& part : parts_)
  {
    if (part.mesh->stats.triangles > 0) // (the first part's arrays are the union's now)
    {
      s.minAngleDegrees = std::min(s.minAngleDegrees, part.mesh->stats.minAngleDegrees);
      s.maxAngleDegrees = std::max(s.maxAngleDegrees, part.mesh->stats.maxAngleDegrees);
    }
  }
}

} // namespace

MeshOutput joinParts(std::vector<PartMesh>& parts, const MeshOutput& coarse,
  const std::unordered_map<PointKey, VertexKind, PointKeyHash>& splitKind, const MeshInput& input)
{
  return PartJoiner(parts, coarse, splitKind, input).join();
}

} // namespace ruppert
