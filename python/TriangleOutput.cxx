// TriangleOutput.cxx — the engine's mesh as PyPI triangle's dictionary
// (TriangleOutput.h): the numbering, the edge table, the segments in input
// order, the markers, the neighbours and the quadratic nodes.
#include "TriangleOutput.h"

#include <algorithm>
#include <utility>

namespace ruppert
{
namespace python
{
namespace
{

constexpr std::uint32_t kNone = 0xffffffffu; // ruppert::kNoVertex; also "no such side"

// triangulate's number of each engine vertex: the first input point that
// became it, or, for a Steiner point, vertexCount + its rank among the
// Steiner points in the engine's order (steiner lists them).
struct Numbering
{
  std::vector<std::uint32_t> number;
  std::vector<std::uint32_t> steiner;
};

Numbering numberVertices(const std::uint32_t* inputPointToVertex, std::size_t vertexCount, std::size_t meshPointCount)
{
  Numbering out;
  out.number.assign(meshPointCount, kNone);
  out.steiner.reserve(meshPointCount > vertexCount ? meshPointCount - vertexCount : 0); // about: merged points
  for (std::size_t i = 0; i < vertexCount; ++i)
  {
    const std::uint32_t v = inputPointToVertex[i];
    if (v != kNone && out.number[v] == kNone)
    {
      out.number[v] = static_cast<std::uint32_t>(i);
    }
  }
  auto next = static_cast<std::uint32_t>(vertexCount);
  for (std::size_t v = 0; v < meshPointCount; ++v)
  {
    if (out.number[v] == kNone)
    {
      out.steiner.push_back(static_cast<std::uint32_t>(v));
      out.number[v] = next++;
    }
  }
  return out;
}

// The mesh's edges in (low, high) vertex order (numpy's unique of the
// sides' keys low * n + high), each triangle side's edge (side 3t + i is
// the side opposite corner i), and per edge its first and second side (the
// lower index first; kNone for a boundary edge's second).
struct EdgeTable
{
  std::vector<std::uint32_t> ends;      // low, high per edge
  std::vector<std::uint32_t> sideEdge;  // per side
  std::vector<std::uint32_t> firstSide; // per edge
  std::vector<std::uint32_t> secondSide;
  std::vector<std::uint32_t> startOf;   // per vertex v: the first edge whose low end is >= v (n + 1 of them)

  bool onBoundary(std::size_t edge) const { return secondSide[edge] == kNone; }

  // The edge (a, b); an edge the mesh does not have gets the id where it
  // would go (numpy's searchsorted), which no caller meets.
  std::uint32_t find(std::uint32_t a, std::uint32_t b) const
  {
    const std::uint32_t low = std::min(a, b), high = std::max(a, b);
    std::uint32_t e = startOf[low];
    while (e < startOf[low + 1] && ends[2 * e + 1] < high)
    {
      ++e;
    }
    return e;
  }
};

// Insertion sort: a bucket holds the few sides at one vertex.
void sortSmall(std::uint64_t* begin, std::uint64_t* end)
{
  for (std::uint64_t* i = begin + 1; i < end; ++i)
  {
    const std::uint64_t value = *i;
    std::uint64_t* j = i;
    for (; j > begin && *(j - 1) > value; --j)
    {
      *j = *(j - 1);
    }
    *j = value;
  }
}

// Buckets of sides by their low end (counting sort), each bucket sorted by
// (high end, side): equal sides are then next to each other, lowest first.
EdgeTable makeEdgeTable(const std::vector<std::int32_t>& triangles, std::size_t vertexCount)
{
  const std::size_t sides = triangles.size();
  // Each side's ends once, as high << 32 | low (side 3t + i joins the
  // corners other than i).
  std::vector<std::uint64_t> ends(sides);
  for (std::size_t t = 0; t < sides; t += 3)
  {
    const auto c0 = static_cast<std::uint32_t>(triangles[t]), c1 = static_cast<std::uint32_t>(triangles[t + 1]),
               c2 = static_cast<std::uint32_t>(triangles[t + 2]);
    auto pack = [](std::uint32_t a, std::uint32_t b) {
      return a < b ? std::uint64_t(b) << 32 | a : std::uint64_t(a) << 32 | b;
    };
    ends[t] = pack(c1, c2);
    ends[t + 1] = pack(c2, c0);
    ends[t + 2] = pack(c0, c1);
  }
  std::vector<std::uint32_t> bucket(vertexCount + 2, 0);
  for (std::size_t s = 0; s < sides; ++s)
  {
    ++bucket[static_cast<std::uint32_t>(ends[s]) + 2];
  }
  for (std::size_t v = 2; v < bucket.size(); ++v)
  {
    bucket[v] += bucket[v - 1];
  }
  std::vector<std::uint64_t> entries(sides); // high << 32 | side
  for (std::size_t s = 0; s < sides; ++s)
  {
    entries[bucket[static_cast<std::uint32_t>(ends[s]) + 1]++] = (ends[s] & ~std::uint64_t(0xffffffffu)) | s;
  }

  EdgeTable table;
  table.sideEdge.resize(sides);
  table.startOf.resize(vertexCount + 1);
  table.ends.reserve(sides + 2);
  table.firstSide.reserve(sides / 2 + 2);
  table.secondSide.reserve(sides / 2 + 2);
  for (std::size_t v = 0; v < vertexCount; ++v)
  {
    table.startOf[v] = static_cast<std::uint32_t>(table.firstSide.size());
    sortSmall(entries.data() + bucket[v], entries.data() + bucket[v + 1]);
    for (std::size_t k = bucket[v]; k < bucket[v + 1]; ++k)
    {
      const auto high = static_cast<std::uint32_t>(entries[k] >> 32);
      const auto side = static_cast<std::uint32_t>(entries[k]);
      if (k > bucket[v] && static_cast<std::uint32_t>(entries[k - 1] >> 32) == high)
      {
        table.secondSide.back() = side; // a third side (never in a mesh) would replace the second
      }
      else
      {
        table.ends.push_back(static_cast<std::uint32_t>(v));
        table.ends.push_back(high);
        table.firstSide.push_back(side);
        table.secondSide.push_back(kNone);
      }
      table.sideEdge[side] = static_cast<std::uint32_t>(table.firstSide.size() - 1);
    }
  }
  table.startOf[vertexCount] = static_cast<std::uint32_t>(table.firstSide.size());
  return table;
}

// One piece of a segment: its ends (triangulate's numbers), the input
// segment it is on (kNone: a hull edge, c), its marker as given and its edge.
struct Piece
{
  std::uint32_t a, b, input;
  std::int64_t marker;
  std::uint32_t edge;
};

// The pieces of the input segments as Triangle lists them: by input
// segment, along it from its first end, each pointing the segment's way (an
// unrefined segment comes out as it went in); the refinement's interfaces
// (input >= outputSegmentCount) left out.
std::vector<Piece> segmentsInInputOrder(const TriangleOutputInput& in, const Numbering& numbering)
{
  struct Sorted
  {
    std::uint32_t a, b, input;
    double from;
  };
  std::vector<Sorted> pieces(in.segmentEdgeCount);
  const double* p = in.meshPoints;
  for (std::size_t j = 0; j < in.segmentEdgeCount; ++j)
  {
    const std::uint32_t input = in.segmentEdgeInput[j];
    const double* start = in.vertices + 2 * in.segments[2 * input];
    const double* end = in.vertices + 2 * in.segments[2 * input + 1];
    const double dx = end[0] - start[0], dy = end[1] - start[1];
    std::uint32_t a = in.segmentEdges[2 * j], b = in.segmentEdges[2 * j + 1];
    const double alongA = (p[2 * a] - start[0]) * dx + (p[2 * a + 1] - start[1]) * dy;
    const double alongB = (p[2 * b] - start[0]) * dx + (p[2 * b + 1] - start[1]) * dy;
    if (!(alongA <= alongB))
    {
      std::swap(a, b);
    }
    pieces[j] = { a, b, input, std::min(alongA, alongB) };
  }
  std::stable_sort(pieces.begin(), pieces.end(), [](const Sorted& x, const Sorted& y) {
    return x.input != y.input ? x.input < y.input : x.from < y.from;
  });
  std::vector<Piece> out;
  out.reserve(pieces.size());
  for (const Sorted& s : pieces)
  {
    if (s.input < in.outputSegmentCount)
    {
      const std::int64_t marker = in.segmentMarkers ? in.segmentMarkers[s.input] : 0;
      out.push_back({ numbering.number[s.a], numbering.number[s.b], s.input, marker, 0 });
    }
  }
  return out;
}

// Triangle's vertex markers: an input vertex's nonzero marker; else the
// nonzero marker of a segment through the vertex (the first such segment in
// input order); else 1 on the mesh's boundary, 0 inside.
std::vector<std::int64_t> vertexMarkers(const TriangleOutputInput& in, std::size_t count,
  const std::vector<Piece>& pieces, const EdgeTable& edges)
{
  std::vector<std::int64_t> markers(count, 0);
  if (in.vertexMarkers)
  {
    std::copy(in.vertexMarkers, in.vertexMarkers + in.vertexCount, markers.begin());
  }
  std::vector<bool> seen(count, false);
  for (const Piece& piece : pieces)
  {
    for (const std::uint32_t v : { piece.a, piece.b })
    {
      if (piece.marker != 0 && !seen[v])
      {
        seen[v] = true;
        markers[v] = markers[v] != 0 ? markers[v] : piece.marker;
      }
    }
  }
  for (std::size_t e = 0; e < edges.firstSide.size(); ++e)
  {
    if (edges.onBoundary(e))
    {
      for (const std::uint32_t v : { edges.ends[2 * e], edges.ends[2 * e + 1] })
      {
        markers[v] = markers[v] != 0 ? markers[v] : 1;
      }
    }
  }
  return markers;
}

// The output's vertices (and attributes): the input's, then the Steiner points.
void copyVertices(const TriangleOutputInput& in, const Numbering& numbering, TriangleOutput& out)
{
  const std::size_t k = in.attributeCount;
  out.vertices.assign(in.vertices, in.vertices + 2 * in.vertexCount);
  out.vertices.reserve(2 * (in.vertexCount + numbering.steiner.size()));
  if (in.vertexAttributes)
  {
    out.vertexAttributes.assign(in.vertexAttributes, in.vertexAttributes + k * in.vertexCount);
  }
  for (const std::uint32_t v : numbering.steiner)
  {
    out.vertices.insert(out.vertices.end(), { in.meshPoints[2 * v], in.meshPoints[2 * v + 1] });
    if (in.vertexAttributes)
    {
      out.vertexAttributes.insert(out.vertexAttributes.end(), in.meshAttributes + k * v, in.meshAttributes + k * (v + 1));
    }
  }
}

// o2: a node at the midpoint of every edge, after the corners, marked as
// its edge; a triangle's nodes 3, 4, 5 are on the sides opposite its
// corners 0, 1, 2 (Triangle's order).
void addMidpointNodes(const EdgeTable& edges, const std::vector<std::int32_t>& edgeMarkers, std::size_t attributeCount,
  TriangleOutput& out)
{
  const std::size_t n = out.vertices.size() / 2, k = attributeCount;
  for (std::size_t e = 0; e < edges.firstSide.size(); ++e)
  {
    const std::size_t a = edges.ends[2 * e], b = edges.ends[2 * e + 1];
    out.vertices.push_back(0.5 * (out.vertices[2 * a] + out.vertices[2 * b]));
    out.vertices.push_back(0.5 * (out.vertices[2 * a + 1] + out.vertices[2 * b + 1]));
    for (std::size_t j = 0; j < k && !out.vertexAttributes.empty(); ++j)
    {
      out.vertexAttributes.push_back(0.5 * (out.vertexAttributes[k * a + j] + out.vertexAttributes[k * b + j]));
    }
  }
  out.vertexMarkers.insert(out.vertexMarkers.end(), edgeMarkers.begin(), edgeMarkers.end());
  std::vector<std::int32_t> corners = std::move(out.triangles);
  out.triangles.resize(2 * corners.size());
  for (std::size_t t = 0; t < corners.size() / 3; ++t)
  {
    for (std::size_t i = 0; i < 3; ++i)
    {
      out.triangles[6 * t + i] = corners[3 * t + i];
      out.triangles[6 * t + 3 + i] = static_cast<std::int32_t>(n + edges.sideEdge[3 * t + i]);
    }
  }
}

// c: the boundary edges on no segment, in edge order, as pieces of no input segment.
std::vector<Piece> hullPieces(const EdgeTable& edges, const std::vector<Piece>& pieces)
{
  std::vector<bool> onSegment(edges.firstSide.size(), false);
  for (const Piece& piece : pieces)
  {
    onSegment[piece.edge] = true;
  }
  std::vector<Piece> hull;
  for (std::size_t e = 0; e < edges.firstSide.size(); ++e)
  {
    if (edges.onBoundary(e) && !onSegment[e])
    {
      hull.push_back({ edges.ends[2 * e], edges.ends[2 * e + 1], kNone, 0, static_cast<std::uint32_t>(e) });
    }
  }
  return hull;
}

// A segment's output marker: the one given, or 1 on the boundary and 0 inside.
std::int32_t segmentMarker(const Piece& piece, const EdgeTable& edges)
{
  return static_cast<std::int32_t>(piece.marker != 0 ? piece.marker : (edges.onBoundary(piece.edge) ? 1 : 0));
}

// e, o2: every edge's marker, 1 on the boundary, 0 inside, a segment's its own.
std::vector<std::int32_t> edgeMarkers(const EdgeTable& edges, const std::vector<Piece>& pieces,
  const std::vector<Piece>& hull)
{
  std::vector<std::int32_t> markers(edges.firstSide.size());
  for (std::size_t e = 0; e < markers.size(); ++e)
  {
    markers[e] = edges.onBoundary(e) ? 1 : 0;
  }
  for (const std::vector<Piece>* list : { &pieces, &hull })
  {
    for (const Piece& piece : *list)
    {
      markers[piece.edge] = segmentMarker(piece, edges);
    }
  }
  return markers;
}

// neighbors[t, i]: the triangle across the side opposite corner i, -1 at the boundary.
std::vector<std::int32_t> neighbors(const EdgeTable& edges)
{
  std::vector<std::int32_t> out(edges.sideEdge.size());
  for (std::size_t side = 0; side < out.size(); ++side)
  {
    const std::uint32_t e = edges.sideEdge[side];
    const std::uint32_t other = edges.firstSide[e] == side ? edges.secondSide[e] : edges.firstSide[e];
    out[side] = other == kNone ? -1 : static_cast<std::int32_t>(other / 3);
  }
  return out;
}

} // namespace

TriangleOutput makeTriangleOutput(const TriangleOutputInput& in)
{
  TriangleOutput out;
  const Numbering numbering = numberVertices(in.inputPointToVertex, in.vertexCount, in.meshPointCount);
  const std::size_t n = in.vertexCount + numbering.steiner.size();
  copyVertices(in, numbering, out);
  out.triangles.resize(3 * in.triangleCount);
  for (std::size_t c = 0; c < out.triangles.size(); ++c)
  {
    out.triangles[c] = static_cast<std::int32_t>(numbering.number[in.meshTriangles[c]]);
  }
  const EdgeTable edges = makeEdgeTable(out.triangles, n);

  std::vector<Piece> pieces = segmentsInInputOrder(in, numbering);
  for (Piece& piece : pieces)
  {
    piece.edge = edges.find(piece.a, piece.b);
  }
  const std::vector<Piece> hull = in.hullSegments ? hullPieces(edges, pieces) : std::vector<Piece>();
  out.segments.reserve(2 * (pieces.size() + hull.size()));
  out.segmentMarkers.reserve(pieces.size() + hull.size());
  for (const std::vector<Piece>* list : { &std::as_const(pieces), &hull })
  {
    for (const Piece& piece : *list)
    {
      out.segments.insert(out.segments.end(), { static_cast<std::int32_t>(piece.a), static_cast<std::int32_t>(piece.b) });
      out.segmentMarkers.push_back(segmentMarker(piece, edges));
    }
  }
  const std::vector<std::int64_t> markers = vertexMarkers(in, n, pieces, edges);
  out.vertexMarkers.assign(markers.begin(), markers.end()); // int64 to int32 as numpy's astype
  if (in.wantNeighbors)
  {
    out.neighbors = neighbors(edges);
  }
  if (in.wantEdges || in.quadratic)
  {
    std::vector<std::int32_t> marks = edgeMarkers(edges, pieces, hull);
    if (in.quadratic)
    {
      addMidpointNodes(edges, marks, in.attributeCount, out);
    }
    if (in.wantEdges)
    {
      out.edges.assign(edges.ends.begin(), edges.ends.end());
      out.edgeMarkers = std::move(marks);
    }
  }
  return out;
}

MeshEdges meshEdges(const std::uint32_t* triangles, std::size_t triangleCount, std::size_t vertexCount)
{
  const std::vector<std::int32_t> corners(triangles, triangles + 3 * triangleCount);
  const EdgeTable table = makeEdgeTable(corners, vertexCount);
  MeshEdges out;
  out.ends.assign(table.ends.begin(), table.ends.end());
  out.sideEdge.assign(table.sideEdge.begin(), table.sideEdge.end());
  out.uses.assign(table.firstSide.size(), 0);
  for (const std::uint32_t e : table.sideEdge)
  {
    ++out.uses[e]; // every side, a third one on an edge too (the table keeps two)
  }
  out.neighbors = neighbors(table);
  return out;
}

std::vector<std::int64_t> firstInputPoints(const std::uint32_t* inputPointToVertex, std::size_t vertexCount,
  std::size_t meshPointCount)
{
  std::vector<std::int64_t> first(meshPointCount, -1);
  for (std::size_t i = vertexCount; i-- > 0;)
  {
    if (inputPointToVertex[i] != kNone)
    {
      first[inputPointToVertex[i]] = static_cast<std::int64_t>(i); // the lowest i is written last
    }
  }
  return first;
}

std::vector<std::int32_t> renumberedTriangles(const std::uint32_t* inputPointToVertex, std::size_t vertexCount,
  std::size_t meshPointCount, const std::uint32_t* meshTriangles, std::size_t triangleCount)
{
  const Numbering numbering = numberVertices(inputPointToVertex, vertexCount, meshPointCount);
  std::vector<std::int32_t> out(3 * triangleCount);
  for (std::size_t c = 0; c < out.size(); ++c)
  {
    out[c] = static_cast<std::int32_t>(numbering.number[meshTriangles[c]]);
  }
  return out;
}

} // namespace python
} // namespace ruppert
