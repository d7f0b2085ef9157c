// vtkRuppertPointData.cxx — see the header for the contract.
#include "vtkRuppertPointData.h"

#include "vtkCellArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>

namespace vtkRuppertPointData
{

using vtkRuppertPlanarInput::PlanarGraph;

std::vector<vtkIdType> inputIdsOfVertices(const ruppert::MeshOutput& mesh, const PlanarGraph& graph)
{
  std::vector<vtkIdType> inputIds(mesh.points.size() / 2, -1);
  for (std::size_t i = 0; i < mesh.inputPointToVertex.size() && i < graph.engineToPointId.size();
       ++i)
  {
    const std::uint32_t v = mesh.inputPointToVertex[i];
    if (v != ruppert::kNoVertex && v < inputIds.size() && inputIds[v] < 0)
    {
      inputIds[v] = graph.engineToPointId[i];
    }
  }
  return inputIds;
}

namespace
{

// A vertex's point data as a combination of input points' values.
struct Stencil
{
  std::vector<vtkIdType> ids;
  std::vector<double> weights;
};

// The two rules that need no search:
//   * an input vertex is its input point;
//   * a vertex on an input segment a-b (it ends a mesh edge lying on it) is
//     its projection onto a-b, a + t (b - a) with t = (p - a).(b - a) / |b - a|^2
//     clamped to [0, 1], so its data is (1 - t) f(a) + t f(b).
// Every other vertex gets an empty stencil.
std::vector<Stencil> directStencils(const ruppert::MeshOutput& mesh, const PlanarGraph& graph,
  const std::vector<vtkIdType>& vertexInputIds)
{
  std::vector<Stencil> stencils(vertexInputIds.size());
  for (std::size_t v = 0; v < vertexInputIds.size(); ++v)
  {
    if (vertexInputIds[v] >= 0)
    {
      stencils[v].ids = { vertexInputIds[v] };
      stencils[v].weights = { 1.0 };
    }
  }
  const std::vector<double>& planar = graph.input.points;
  const std::size_t edgeCount =
    std::min(mesh.segmentEdgeInputSegment.size(), mesh.segmentEdges.size() / 2);
  for (std::size_t e = 0; e < edgeCount; ++e)
  {
    const std::size_t segment = mesh.segmentEdgeInputSegment[e];
    if (2 * segment + 1 >= graph.input.segments.size())
    {
      continue;
    }
    const std::uint32_t a = graph.input.segments[2 * segment];
    const std::uint32_t b = graph.input.segments[2 * segment + 1];
    const double ax = planar[2 * a], ay = planar[2 * a + 1];
    const double dx = planar[2 * b] - ax, dy = planar[2 * b + 1] - ay;
    const double lengthSquared = dx * dx + dy * dy;
    for (int end = 0; end < 2; ++end)
    {
      const std::uint32_t v = mesh.segmentEdges[2 * e + end];
      if (v >= stencils.size() || !stencils[v].ids.empty() || lengthSquared <= 0.0)
      {
        continue;
      }
      const double px = mesh.points[2 * v] - ax, py = mesh.points[2 * v + 1] - ay;
      const double t = std::min(1.0, std::max(0.0, (px * dx + py * dy) / lengthSquared));
      stencils[v].ids = { graph.engineToPointId[a], graph.engineToPointId[b] };
      stencils[v].weights = { 1.0 - t, t };
    }
  }
  return stencils;
}

// Point location in a triangulation in the plane: a uniform grid of buckets
// over its bounding box, about one triangle per bucket, each bucket listing
// the triangles whose bounding boxes overlap it (compressed-row storage).
class TriangleBuckets
{
public:
  TriangleBuckets(const std::vector<double>& points, const std::vector<std::uint32_t>& triangles)
    : Points(points)
    , Triangles(triangles)
  {
    const std::size_t triangleCount = triangles.size() / 3;
    this->Low[0] = this->Low[1] = std::numeric_limits<double>::infinity();
    double high[2] = { -this->Low[0], -this->Low[1] };
    for (std::uint32_t v : triangles)
    {
      for (int i = 0; i < 2; ++i)
      {
        this->Low[i] = std::min(this->Low[i], points[2 * v + i]);
        high[i] = std::max(high[i], points[2 * v + i]);
      }
    }
    const double width = std::max(high[0] - this->Low[0], 0.0);
    const double height = std::max(high[1] - this->Low[1], 0.0);
    const double side =
      std::sqrt(std::max(width * height, 1e-300) / static_cast<double>(triangleCount));
    for (int i = 0; i < 2; ++i)
    {
      const double extent = i == 0 ? width : height;
      this->Count[i] = static_cast<int>(std::min(2048.0, std::max(1.0, std::ceil(extent / side))));
      this->Scale[i] = extent > 0.0 ? this->Count[i] / extent : 0.0;
    }
    // Two passes over the triangles: count per bucket, then fill.
    this->Offsets.assign(static_cast<std::size_t>(this->Count[0]) * this->Count[1] + 1, 0);
    for (int pass = 0; pass < 2; ++pass)
    {
      std::vector<std::uint32_t> filled;
      if (pass == 1)
      {
        for (std::size_t b = 1; b < this->Offsets.size(); ++b)
        {
          this->Offsets[b] += this->Offsets[b - 1];
        }
        this->Entries.resize(this->Offsets.back());
        filled.assign(this->Offsets.begin(), this->Offsets.end() - 1);
      }
      for (std::uint32_t t = 0; t < triangleCount; ++t)
      {
        int from[2], to[2];
        for (int i = 0; i < 2; ++i)
        {
          double lowT = std::numeric_limits<double>::infinity(), highT = -lowT;
          for (int k = 0; k < 3; ++k)
          {
            const double c = points[2 * triangles[3 * t + k] + i];
            lowT = std::min(lowT, c);
            highT = std::max(highT, c);
          }
          from[i] = this->bucketOf(lowT, i);
          to[i] = this->bucketOf(highT, i);
        }
        for (int by = from[1]; by <= to[1]; ++by)
        {
          for (int bx = from[0]; bx <= to[0]; ++bx)
          {
            const std::size_t bucket = static_cast<std::size_t>(by) * this->Count[0] + bx;
            if (pass == 0)
            {
              ++this->Offsets[bucket + 1];
            }
            else
            {
              this->Entries[filled[bucket]++] = t;
            }
          }
        }
      }
    }
  }

  // The triangle holding (x, y), with the barycentric coordinates of the
  // point in it (weights of its corners in order), or -1 when none does.
  // Barycentric coordinates are ratios of signed areas, e.g.
  //   w0 = area(p, b, c) / area(a, b, c);
  // of the candidates the one whose smallest coordinate is largest wins, so
  // a point on a shared edge (coordinate 0 in both) is found either way, and
  // one rounding-off a boundary edge by 1e-12 still counts as inside.
  std::int64_t locate(double x, double y, double weights[3]) const
  {
    const int bx = this->bucketOf(x, 0), by = this->bucketOf(y, 1);
    const std::size_t bucket = static_cast<std::size_t>(by) * this->Count[0] + bx;
    std::int64_t best = -1;
    double bestMinimum = -1e-12;
    for (std::uint32_t e = this->Offsets[bucket]; e < this->Offsets[bucket + 1]; ++e)
    {
      const std::uint32_t t = this->Entries[e];
      const double* a = &this->Points[2 * this->Triangles[3 * t]];
      const double* b = &this->Points[2 * this->Triangles[3 * t + 1]];
      const double* c = &this->Points[2 * this->Triangles[3 * t + 2]];
      const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      if (area == 0.0)
      {
        continue;
      }
      const double w0 = ((b[0] - x) * (c[1] - y) - (b[1] - y) * (c[0] - x)) / area;
      const double w1 = ((c[0] - x) * (a[1] - y) - (c[1] - y) * (a[0] - x)) / area;
      const double w2 = 1.0 - w0 - w1;
      const double minimum = std::min({ w0, w1, w2 });
      if (minimum > bestMinimum)
      {
        best = t;
        bestMinimum = minimum;
        weights[0] = w0;
        weights[1] = w1;
        weights[2] = w2;
      }
    }
    return best;
  }

private:
  int bucketOf(double coordinate, int axis) const
  {
    const double position = (coordinate - this->Low[axis]) * this->Scale[axis];
    return static_cast<int>(std::min(static_cast<double>(this->Count[axis] - 1),
      std::max(0.0, std::floor(position))));
  }

  const std::vector<double>& Points;
  const std::vector<std::uint32_t>& Triangles;
  double Low[2];
  double Scale[2];
  int Count[2];
  std::vector<std::uint32_t> Offsets;
  std::vector<std::uint32_t> Entries;
};

// The third rule, for vertices inside the domain (circumcenters) and outside
// the input's hull (bounding box corners): barycentric interpolation in the
// triangle of the input's own constrained Delaunay triangulation holding the
// vertex, or at the closest point of that triangulation when none holds it.
// The triangulation is the engine's, run again on the same points and
// segments with refinement off, over the convex hull and without seeds, so
// that it covers every point the Interior and ConvexHull domains produce;
// its own vertices are input points and segment crossings, whose stencils
// the first two rules give. An input whose points are all on a line has no
// such triangulation (only the bounding box domain meshes it): the nearest
// input point then.
//
// One vertex at a time (find()), so that no stencil is stored per output
// vertex: at 10 M triangles those (two small vectors each) cost more memory
// than the whole grid.
class InteriorStencils
{
public:
  InteriorStencils(const PlanarGraph& graph, const ruppert::MeshOptions& options)
    : Graph(graph)
  {
    ruppert::MeshInput unseeded = graph.input;
    unseeded.holes.clear();
    unseeded.regions.clear();
    ruppert::MeshOptions triangulationOptions = options;
    triangulationOptions.refine = false;
    triangulationOptions.domain = ruppert::DomainMode::ConvexHull;
    triangulationOptions.segmentMode = ruppert::SegmentMode::Constrained;
    triangulationOptions.trace = nullptr; // the filter's TraceFile traces the refinement only
    // The mesh is done: this run must not move the progress bar back, only
    // keep honouring an abort.
    const ruppert::ProgressCallback& report = options.progress;
    triangulationOptions.progress = [&report](double, const char*) {
      return !report || report(1.0, "interpolating point data");
    };
    try
    {
      this->Triangulation = ruppert::generateMesh(unseeded, triangulationOptions);
    }
    catch (const ruppert::InputError&)
    {
      this->Triangulation = ruppert::MeshOutput();
    }
    if (!this->Triangulation.triangles.empty())
    {
      this->CornerStencils = directStencils(
        this->Triangulation, graph, inputIdsOfVertices(this->Triangulation, graph));
      this->Buckets.reset(new TriangleBuckets(this->Triangulation.points, this->Triangulation.triangles));
    }
  }

  // Appends the stencil of the vertex at (x, y) to `stencil` (empty on entry);
  // leaves it empty when nothing is found.
  void find(double x, double y, Stencil& stencil)
  {
    if (this->Buckets)
    {
      double weights[3];
      const std::int64_t t = this->Buckets->locate(x, y, weights);
      if (t >= 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          append(this->CornerStencils[this->Triangulation.triangles[3 * t + k]], weights[k], stencil);
        }
        return;
      }
    }
    this->findClosest(x, y, stencil);
  }

private:
  static void append(const Stencil& corner, double weight, Stencil& stencil)
  {
    for (std::size_t j = 0; j < corner.ids.size(); ++j)
    {
      stencil.ids.push_back(corner.ids[j]);
      stencil.weights.push_back(weight * corner.weights[j]);
    }
  }

  // Points outside: the closest point of the triangulation (or the nearest
  // input point), found with a VTK cell locator over the same cells, built
  // when the first such point comes.
  void findClosest(double x, double y, Stencil& stencil)
  {
    if (!this->Locator)
    {
      this->buildLocator();
    }
    const double position[3] = { x, y, 0.0 };
    double closest[3], onCell[3], pcoords[3], weights[8], distance2;
    int subId = 0;
    vtkIdType cellId = -1;
    this->Locator->FindClosestPoint(position, closest, this->Cell, cellId, subId, distance2);
    if (cellId < 0)
    {
      return;
    }
    this->Cell->EvaluatePosition(closest, onCell, subId, pcoords, distance2, weights);
    for (vtkIdType k = 0; k < this->Cell->GetNumberOfPoints(); ++k)
    {
      append(this->SupportStencils[static_cast<std::size_t>(this->Cell->GetPointId(k))], weights[k], stencil);
    }
  }

  void buildLocator()
  {
    const ruppert::MeshOutput& triangulation = this->Triangulation;
    auto support = vtkSmartPointer<vtkPolyData>::New();
    auto supportPoints = vtkSmartPointer<vtkPoints>::New();
    supportPoints->SetDataTypeToDouble();
    auto supportCells = vtkSmartPointer<vtkCellArray>::New();
    if (!triangulation.triangles.empty())
    {
      for (std::size_t v = 0; v < triangulation.points.size() / 2; ++v)
      {
        supportPoints->InsertNextPoint(
          triangulation.points[2 * v], triangulation.points[2 * v + 1], 0.0);
      }
      for (std::size_t t = 0; t < triangulation.triangles.size(); t += 3)
      {
        const vtkIdType corners[3] = { triangulation.triangles[t], triangulation.triangles[t + 1],
          triangulation.triangles[t + 2] };
        supportCells->InsertNextCell(3, corners);
      }
      support->SetPolys(supportCells);
      this->SupportStencils = this->CornerStencils;
    }
    else
    {
      for (std::size_t p = 0; p < this->Graph.engineToPointId.size(); ++p)
      {
        const vtkIdType id = supportPoints->InsertNextPoint(
          this->Graph.input.points[2 * p], this->Graph.input.points[2 * p + 1], 0.0);
        supportCells->InsertNextCell(1, &id);
        this->SupportStencils.push_back(Stencil{ { this->Graph.engineToPointId[p] }, { 1.0 } });
      }
      support->SetVerts(supportCells);
    }
    support->SetPoints(supportPoints);
    this->Support = support;
    this->Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    this->Locator->SetDataSet(support);
    this->Locator->BuildLocator();
    this->Cell = vtkSmartPointer<vtkGenericCell>::New();
  }

  const PlanarGraph& Graph;
  ruppert::MeshOutput Triangulation;
  std::vector<Stencil> CornerStencils; // per vertex of Triangulation
  std::unique_ptr<TriangleBuckets> Buckets;
  vtkSmartPointer<vtkPolyData> Support;
  vtkSmartPointer<vtkStaticCellLocator> Locator;
  vtkSmartPointer<vtkGenericCell> Cell;
  std::vector<Stencil> SupportStencils; // per point of Support
};

} // namespace

void transferPointData(vtkPointData* inputData, const PlanarGraph& graph,
  const ruppert::MeshOptions& options, const ruppert::MeshOutput& mesh,
  const std::vector<vtkIdType>& vertexInputIds, vtkPointData* outputData)
{
  if (!inputData)
  {
    return;
  }
  // The seeds' marks (SeedKind, RegionAttribute, RegionMaxArea) describe the
  // seed vertices, which are not mesh vertices: they are not carried.
  vtkNew<vtkPointData> carried;
  carried->ShallowCopy(inputData);
  for (const char* name : { "SeedKind", "RegionAttribute", "RegionMaxArea" })
  {
    carried->RemoveArray(name);
  }
  inputData = carried;
  if (inputData->GetNumberOfArrays() == 0)
  {
    return;
  }
  const vtkIdType vertexCount = static_cast<vtkIdType>(vertexInputIds.size());
  // VTK leaves some arrays out of an interpolation (vtkIdTypeArrays such as
  // the .poly reader's VertexId, global and pedigree ids): when none is left
  // to carry, there is nothing to look up per vertex either.
  outputData->InterpolateAllocate(inputData, vertexCount);
  if (outputData->GetNumberOfArrays() == 0)
  {
    return;
  }
  // For the second rule: the first mesh edge on an input segment ending at
  // each vertex (the same edge directStencils() takes).
  std::vector<std::uint32_t> segmentEdgeOf(vertexInputIds.size(), ruppert::kNoVertex);
  const std::size_t edgeCount =
    std::min(mesh.segmentEdgeInputSegment.size(), mesh.segmentEdges.size() / 2);
  for (std::size_t e = 0; e < edgeCount; ++e)
  {
    for (int end = 0; end < 2; ++end)
    {
      const std::uint32_t v = mesh.segmentEdges[2 * e + end];
      if (v < segmentEdgeOf.size() && segmentEdgeOf[v] == ruppert::kNoVertex && vertexInputIds[v] < 0)
      {
        const std::size_t segment = mesh.segmentEdgeInputSegment[e];
        if (2 * segment + 1 >= graph.input.segments.size())
        {
          continue;
        }
        const std::uint32_t a = graph.input.segments[2 * segment];
        const std::uint32_t b = graph.input.segments[2 * segment + 1];
        const double dx = graph.input.points[2 * b] - graph.input.points[2 * a];
        const double dy = graph.input.points[2 * b + 1] - graph.input.points[2 * a + 1];
        if (dx * dx + dy * dy > 0.0)
        {
          segmentEdgeOf[v] = static_cast<std::uint32_t>(e);
        }
      }
    }
  }

  std::unique_ptr<InteriorStencils> interior;
  auto ids = vtkSmartPointer<vtkIdList>::New();
  Stencil stencil;
  const std::vector<double>& planar = graph.input.points;
  for (vtkIdType v = 0; v < vertexCount; ++v)
  {
    const std::size_t vertex = static_cast<std::size_t>(v);
    if (vertexInputIds[vertex] >= 0)
    {
      outputData->CopyData(inputData, vertexInputIds[vertex], v);
      continue;
    }
    stencil.ids.clear();
    stencil.weights.clear();
    const double px = mesh.points[2 * vertex], py = mesh.points[2 * vertex + 1];
    if (segmentEdgeOf[vertex] != ruppert::kNoVertex)
    {
      const std::size_t segment = mesh.segmentEdgeInputSegment[segmentEdgeOf[vertex]];
      const std::uint32_t a = graph.input.segments[2 * segment];
      const std::uint32_t b = graph.input.segments[2 * segment + 1];
      const double ax = planar[2 * a], ay = planar[2 * a + 1];
      const double dx = planar[2 * b] - ax, dy = planar[2 * b + 1] - ay;
      const double t =
        std::min(1.0, std::max(0.0, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)));
      stencil.ids = { graph.engineToPointId[a], graph.engineToPointId[b] };
      stencil.weights = { 1.0 - t, t };
    }
    else
    {
      if (!interior)
      {
        interior.reset(new InteriorStencils(graph, options));
      }
      interior->find(px, py, stencil);
    }
    ids->SetNumberOfIds(static_cast<vtkIdType>(stencil.ids.size()));
    for (std::size_t j = 0; j < stencil.ids.size(); ++j)
    {
      ids->SetId(static_cast<vtkIdType>(j), stencil.ids[j]);
    }
    outputData->InterpolatePoint(inputData, v, ids, stencil.weights.data());
  }
}

} // namespace vtkRuppertPointData
