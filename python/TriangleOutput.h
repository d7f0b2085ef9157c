// TriangleOutput.h — the engine's mesh in PyPI triangle's numbering and keys
// (ruppertmesh.triangulate), made in C++ in a few passes over the mesh.
//
// The engine numbers its vertices its own way and gives the mesh edges on
// input segments; Triangle's dictionary wants the input vertices first (as
// given, duplicates and outside points included), the Steiner points after
// them, and the edge table, the neighbours, the markers and the segments in
// Triangle's order. The rules are those of ruppertmesh/_triangle.py's module
// docstring; this is their one implementation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ruppert
{
namespace python
{

// The engine's output and what the caller gave, as flat arrays (x, y per
// point; 2 or 3 indices per row). Nothing is owned.
struct TriangleOutputInput
{
  const double* vertices = nullptr;     // the input vertices, vertexCount of them
  std::size_t vertexCount = 0;
  const std::uint32_t* segments = nullptr; // the segments the engine was given (a, b)
  std::size_t segmentCount = 0;
  const std::int64_t* vertexMarkers = nullptr;  // vertexCount of them, or null: all 0
  const std::int64_t* segmentMarkers = nullptr; // segmentCount of them, or null: all 0
  const double* vertexAttributes = nullptr;     // vertexCount x attributeCount, or null
  // The engine vertices' interpolated attributes (meshPointCount x attributeCount),
  // with vertexAttributes; the Steiner points' rows are kept.
  const double* meshAttributes = nullptr;
  std::size_t attributeCount = 0;

  const double* meshPoints = nullptr;   // the engine's MeshOutput::points
  std::size_t meshPointCount = 0;
  const std::uint32_t* meshTriangles = nullptr;
  std::size_t triangleCount = 0;
  const std::uint32_t* segmentEdges = nullptr;     // MeshOutput::segmentEdges
  const std::uint32_t* segmentEdgeInput = nullptr; // MeshOutput::segmentEdgeInputSegment
  std::size_t segmentEdgeCount = 0;
  const std::uint32_t* inputPointToVertex = nullptr; // vertexCount of them

  // Pieces of segments numbered this or above are left out (refining: the
  // interfaces between attributes are constraints but not Triangle's segments).
  std::size_t outputSegmentCount = 0;
  bool hullSegments = false; // c: the hull edges on no segment are segments too
  bool wantEdges = false;    // e (o2 needs the edge table too)
  bool quadratic = false;    // o2: a midpoint node per edge
  bool wantNeighbors = false;
};

struct TriangleOutput
{
  std::vector<double> vertices;          // x, y per vertex: the input vertices, then the Steiner points
  std::vector<double> vertexAttributes;  // attributeCount per vertex (with vertexAttributes)
  std::vector<std::int32_t> vertexMarkers;
  std::vector<std::int32_t> triangles;   // 3 per triangle, 6 with o2 (then the side midpoints)
  std::vector<std::int32_t> neighbors;   // 3 per triangle (wantNeighbors)
  std::vector<std::int32_t> segments;    // 2 per segment
  std::vector<std::int32_t> segmentMarkers;
  std::vector<std::int32_t> edges;       // 2 per edge (wantEdges)
  std::vector<std::int32_t> edgeMarkers;
};

TriangleOutput makeTriangleOutput(const TriangleOutputInput& in);

// triangulate's vertex numbering of the engine's triangles alone (delaunay()):
// an engine vertex takes the number of the first input point that became it,
// the Steiner points (a Delaunay triangulation has none) numbered after them.
std::vector<std::int32_t> renumberedTriangles(const std::uint32_t* inputPointToVertex, std::size_t vertexCount,
  std::size_t meshPointCount, const std::uint32_t* meshTriangles, std::size_t triangleCount);

// A triangle mesh's edge table for Python (refine's input checks, voronoi),
// the one triangulate's output is made with: the edges as (low, high) pairs
// in that order, for every side (3t + i, opposite corner i) its edge, for
// every edge the sides on it (1: the boundary; more than 2: triangles
// overlap), and the triangle across each side (-1: none; with overlapping
// triangles one of them). Corners below vertexCount, which is below 2^31.
struct MeshEdges
{
  std::vector<std::int64_t> ends;      // 2 per edge
  std::vector<std::int64_t> sideEdge;  // 3 per triangle
  std::vector<std::int64_t> uses;      // per edge
  std::vector<std::int32_t> neighbors; // 3 per triangle
};
MeshEdges meshEdges(const std::uint32_t* triangles, std::size_t triangleCount, std::size_t vertexCount);

// For each engine vertex, the first input point that became it; -1 for a
// Steiner point (ruppertmesh/_attributes.py).
std::vector<std::int64_t> firstInputPoints(const std::uint32_t* inputPointToVertex, std::size_t vertexCount,
  std::size_t meshPointCount);

} // namespace python
} // namespace ruppert
