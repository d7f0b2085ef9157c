// TriangleBinding.cxx — ruppertmesh._core.triangle_output and
// delaunay_triangles: TriangleOutput.h for numpy (ruppertmesh/_triangle.py).
#include "AttributeInterpolation.h"
#include "NumpyArrays.h"
#include "TriangleOutput.h"

namespace ruppert
{
namespace python
{
namespace
{

// triangulate's dictionary, keys in PyPI triangle's order up to
// edge_markers (the caller adds holes and regions). The engine's arrays are
// those of _core.generate_mesh (in the r case with input_point_to_vertex
// in the caller's numbering); an empty marker or attribute array means none.
nb::dict triangleOutput(const PointArray& vertices, const PairArray& segments, const MarkerArray& vertexMarkers,
  const MarkerArray& segmentMarkers, const TableArray& vertexAttributes, const TableArray& meshAttributes,
  const PointArray& meshPoints, const TripleArray& meshTriangles, const PairArray& segmentEdges,
  const IndexArray& segmentEdgeInput, const IndexArray& inputPointToVertex, std::size_t outputSegmentCount,
  bool wantSegments, bool hullSegments, bool wantEdges, bool quadratic, bool wantNeighbors,
  nb::object triangleAttributes)
{
  const std::size_t n = vertices.shape(0);
  if (inputPointToVertex.shape(0) != n || segmentEdgeInput.shape(0) != segmentEdges.shape(0) ||
    (vertexMarkers.shape(0) != 0 && vertexMarkers.shape(0) != n) ||
    (segmentMarkers.shape(0) != 0 && segmentMarkers.shape(0) != segments.shape(0)))
  {
    throw nb::value_error("triangle_output: arrays of mismatched lengths");
  }
  TriangleOutputInput in;
  in.vertices = vertices.data();
  in.vertexCount = n;
  in.segments = segments.data();
  in.segmentCount = segments.shape(0);
  in.vertexMarkers = vertexMarkers.shape(0) ? vertexMarkers.data() : nullptr;
  in.segmentMarkers = segmentMarkers.shape(0) ? segmentMarkers.data() : nullptr;
  if (vertexAttributes.shape(0) != 0)
  {
    if (vertexAttributes.shape(0) != n || meshAttributes.shape(0) != meshPoints.shape(0) ||
      meshAttributes.shape(1) != vertexAttributes.shape(1))
    {
      throw nb::value_error("triangle_output: attribute arrays of mismatched shapes");
    }
    in.vertexAttributes = vertexAttributes.data();
    in.meshAttributes = meshAttributes.data();
    in.attributeCount = vertexAttributes.shape(1);
  }
  in.meshPoints = meshPoints.data();
  in.meshPointCount = meshPoints.shape(0);
  in.meshTriangles = meshTriangles.data();
  in.triangleCount = meshTriangles.shape(0);
  in.segmentEdges = segmentEdges.data();
  in.segmentEdgeInput = segmentEdgeInput.data();
  in.segmentEdgeCount = segmentEdges.shape(0);
  in.inputPointToVertex = inputPointToVertex.data();
  in.outputSegmentCount = outputSegmentCount;
  in.hullSegments = hullSegments;
  in.wantEdges = wantEdges;
  in.quadratic = quadratic;
  in.wantNeighbors = wantNeighbors;

  TriangleOutput out;
  {
    nb::gil_scoped_release release;
    out = makeTriangleOutput(in);
  }
  const std::size_t count = out.vertices.size() / 2, m = in.triangleCount, k = in.attributeCount;
  const std::size_t s = out.segments.size() / 2, e = out.edges.size() / 2;
  nb::dict dict;
  dict["vertices"] = toNumpy(std::move(out.vertices), { count, 2 });
  if (in.vertexAttributes)
  {
    dict["vertex_attributes"] = toNumpy(std::move(out.vertexAttributes), { count, k });
  }
  dict["vertex_markers"] = toNumpy(std::move(out.vertexMarkers), { count, 1 });
  dict["triangles"] = toNumpy(std::move(out.triangles), { m, quadratic ? 6u : 3u });
  if (!triangleAttributes.is_none())
  {
    dict["triangle_attributes"] = triangleAttributes;
  }
  if (wantNeighbors)
  {
    dict["neighbors"] = toNumpy(std::move(out.neighbors), { m, 3 });
  }
  if (wantSegments)
  {
    dict["segments"] = toNumpy(std::move(out.segments), { s, 2 });
    dict["segment_markers"] = toNumpy(std::move(out.segmentMarkers), { s, 1 });
  }
  if (wantEdges)
  {
    dict["edges"] = toNumpy(std::move(out.edges), { e, 2 });
    dict["edge_markers"] = toNumpy(std::move(out.edgeMarkers), { e, 1 });
  }
  return dict;
}

// delaunay(): the engine's triangles in triangulate's numbering, int32.
nb::ndarray<nb::numpy, std::int32_t> delaunayTriangles(const IndexArray& inputPointToVertex,
  const PointArray& meshPoints, const TripleArray& meshTriangles)
{
  std::vector<std::int32_t> triangles = renumberedTriangles(inputPointToVertex.data(), inputPointToVertex.shape(0),
    meshPoints.shape(0), meshTriangles.data(), meshTriangles.shape(0));
  return toNumpy(std::move(triangles), { meshTriangles.shape(0), 3 });
}

// For each of `count` engine vertices the first input point that became it, -1 for none.
nb::ndarray<nb::numpy, std::int64_t> firstInputPointsArray(const IndexArray& inputPointToVertex, std::size_t count)
{
  for (std::size_t i = 0; i < inputPointToVertex.shape(0); ++i)
  {
    if (inputPointToVertex.data()[i] != 0xffffffffu && inputPointToVertex.data()[i] >= count)
    {
      throw nb::value_error("first_input_points: a vertex index is out of range");
    }
  }
  return toNumpy(firstInputPoints(inputPointToVertex.data(), inputPointToVertex.shape(0), count), { count });
}

using FirstArray = nb::ndarray<const std::int64_t, nb::shape<-1>, nb::c_contig, nb::device::cpu>;

// The mesh vertices' attributes from the input points' (AttributeInterpolation.h).
nb::ndarray<nb::numpy, double> interpolateAttributesArray(const TableArray& attributes, const FirstArray& first,
  const PointArray& points, const PointArray& coarsePoints, const TripleArray& coarseTriangles,
  const IndexArray& coarseFirst)
{
  const std::size_t n = attributes.shape(0), k = attributes.shape(1), m = points.shape(0);
  const std::size_t coarseCount = coarsePoints.shape(0);
  bool inRange = first.shape(0) == m && coarseFirst.shape(0) == coarseCount;
  for (std::size_t v = 0; inRange && v < m; ++v)
  {
    inRange = first.data()[v] < std::int64_t(n);
  }
  for (std::size_t v = 0; inRange && v < coarseCount; ++v)
  {
    inRange = coarseFirst.data()[v] < n; // kNoVertex (a crossing) is not
  }
  for (std::size_t i = 0; inRange && i < 3 * coarseTriangles.shape(0); ++i)
  {
    inRange = coarseTriangles.data()[i] < coarseCount;
  }
  if (!inRange)
  {
    throw nb::value_error("interpolate_attributes: arrays of mismatched lengths or indices out of range");
  }
  CoarseTriangulation coarse;
  coarse.points = coarsePoints.data();
  coarse.pointCount = coarseCount;
  coarse.triangles = coarseTriangles.data();
  coarse.triangleCount = coarseTriangles.shape(0);
  coarse.firstInput = coarseFirst.data();
  std::vector<double> values;
  {
    nb::gil_scoped_release release;
    values = interpolateAttributes(attributes.data(), k, first.data(), points.data(), m, coarse);
  }
  return toNumpy(std::move(values), { m, k });
}

// A mesh's edges, sides' edges, edge uses and neighbours (TriangleOutput.h's meshEdges).
nb::tuple meshEdgesArrays(const TripleArray& triangles, std::size_t vertexCount)
{
  const std::size_t m = triangles.shape(0);
  if (vertexCount >= 0x80000000u)
  {
    throw nb::value_error("mesh_edges: more than 2^31 vertices");
  }
  for (std::size_t i = 0; i < 3 * m; ++i)
  {
    if (triangles.data()[i] >= vertexCount)
    {
      throw nb::value_error("mesh_edges: a vertex index is out of range");
    }
  }
  MeshEdges edges = meshEdges(triangles.data(), m, vertexCount);
  const std::size_t count = edges.uses.size();
  return nb::make_tuple(toNumpy(std::move(edges.ends), { count, 2 }), toNumpy(std::move(edges.sideEdge), { m, 3 }),
    toNumpy(std::move(edges.uses), { count }), toNumpy(std::move(edges.neighbors), { m, 3 }));
}

} // namespace

void defineTriangleFunctions(nb::module_& m)
{
  m.def("triangle_output", &triangleOutput, nb::arg("vertices"), nb::arg("segments"), nb::arg("vertex_markers"),
    nb::arg("segment_markers"), nb::arg("vertex_attributes"), nb::arg("mesh_attributes"), nb::arg("points"),
    nb::arg("triangles"), nb::arg("segment_edges"), nb::arg("segment_edge_input"), nb::arg("input_point_to_vertex"),
    nb::arg("output_segment_count"), nb::arg("want_segments"), nb::arg("hull_segments"), nb::arg("want_edges"),
    nb::arg("quadratic"), nb::arg("want_neighbors"), nb::arg("triangle_attributes").none(),
    "triangulate's dictionary (vertices ... edge_markers) from generate_mesh's arrays (TriangleOutput.h).");
  m.def("first_input_points", &firstInputPointsArray, nb::arg("input_point_to_vertex"), nb::arg("count"),
    "For each of count engine vertices, the first input point that became it (-1: a Steiner point), int64.");
  m.def("interpolate_attributes", &interpolateAttributesArray, nb::arg("attributes"), nb::arg("first"),
    nb::arg("points"), nb::arg("coarse_points"), nb::arg("coarse_triangles"), nb::arg("coarse_first"),
    "The mesh vertices' attributes: an input vertex's own, a Steiner point's interpolated in the coarse "
    "triangulation (every coarse vertex an input point: coarse_first uint32, none 0xffffffff), float64.");
  m.def("mesh_edges", &meshEdgesArrays, nb::arg("triangles"), nb::arg("vertex_count"),
    "A triangle mesh's edge table: (edges (e, 2) int64 as (low, high) in that order, side_edge (m, 3) int64 "
    "(side i opposite corner i), uses (e,) int64, neighbors (m, 3) int32, -1 at the boundary).");
  m.def("delaunay_triangles", &delaunayTriangles, nb::arg("input_point_to_vertex"), nb::arg("points"),
    nb::arg("triangles"), "generate_mesh's triangles in triangulate's vertex numbering, int32.");
}

} // namespace python
} // namespace ruppert
