// vtkRuppertOutputGrid.cxx — see the header.
#include "vtkRuppertOutputGrid.h"

#include "vtkRuppertPointData.h"

#include "MeshStatisticTable.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace vtkRuppertOutputGrid
{

namespace
{

// Quality of one triangle (a, b, c), from the same formulas the refinement
// criteria use:
//   * the angle at a vertex is atan2(|u x v|, u . v) for its two edge vectors
//     u, v — accurate for angles near 0 and 180 degrees, unlike acos;
//   * area = |u x v| / 2;
//   * circumradius R = (product of edge lengths) / (4 area), so the
//     radius-edge ratio R / shortest edge equals 1 / (2 sin(smallest angle)):
//     Ruppert's bound B = sqrt(2) is the 20.7 degree angle bound.
struct TriangleQuality
{
  double minAngle;
  double maxAngle;
  double area;
  double radiusEdgeRatio;
};

// The angle in degrees at corner i of (corner[0], corner[1], corner[2]), as
// atan2(|u x v|, u . v) for the edge vectors u, v leaving it (computed as atan
// of the ratio where u . v != 0: half atan2's time in glibc). twiceArea
// becomes at least |u x v|.
double angleAtCorner(const double* const corner[3], int i, double& twiceArea)
{
  const double* p = corner[i];
  const double* q = corner[(i + 1) % 3];
  const double* r = corner[(i + 2) % 3];
  const double ux = q[0] - p[0], uy = q[1] - p[1];
  const double vx = r[0] - p[0], vy = r[1] - p[1];
  const double cross = std::abs(ux * vy - uy * vx);
  const double dot = ux * vx + uy * vy;
  twiceArea = std::max(twiceArea, cross);
  constexpr double kPi = 3.14159265358979323846;
  const double radians = dot > 0.0 ? std::atan(cross / dot)
    : (dot < 0.0 ? kPi - std::atan(cross / -dot) : std::atan2(cross, dot));
  return radians * (180.0 / kPi);
}

TriangleQuality measureTriangleAnyScale(const double* a, const double* b, const double* c)
{
  const double* const corner[3] = { a, b, c };
  double angle[3];
  double edgeLength[3]; // edgeLength[i]: the edge opposite corner i
  double twiceArea = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    angle[i] = angleAtCorner(corner, i, twiceArea);
    const double* q = corner[(i + 1) % 3];
    const double* r = corner[(i + 2) % 3];
    edgeLength[i] = std::hypot(r[0] - q[0], r[1] - q[1]);
  }
  TriangleQuality quality;
  quality.minAngle = std::min({ angle[0], angle[1], angle[2] });
  quality.maxAngle = std::max({ angle[0], angle[1], angle[2] });
  quality.area = 0.5 * twiceArea;
  const double shortest = std::min({ edgeLength[0], edgeLength[1], edgeLength[2] });
  const double circumradius =
    edgeLength[0] * edgeLength[1] * edgeLength[2] / (2.0 * twiceArea);
  quality.radiusEdgeRatio = (twiceArea > 0.0 && shortest > 0.0)
    ? circumradius / shortest
    : std::numeric_limits<double>::infinity();
  return quality;
}

// The same measures with two arctangents instead of three and no hypot: the
// smallest angle is the one opposite the shortest edge, the largest the one
// opposite the longest, and R / shortest edge = (product of the two other
// edges) / (2 |u x v|). Squared edge lengths are used directly while they can
// neither overflow nor underflow; other triangles take the hypot path above.
TriangleQuality measureTriangle(const double* a, const double* b, const double* c)
{
  const double* const corner[3] = { a, b, c };
  double lengthSquared[3]; // opposite corner i
  for (int i = 0; i < 3; ++i)
  {
    const double* q = corner[(i + 1) % 3];
    const double* r = corner[(i + 2) % 3];
    lengthSquared[i] = (r[0] - q[0]) * (r[0] - q[0]) + (r[1] - q[1]) * (r[1] - q[1]);
  }
  int shortest = 0, longest = 0;
  for (int i = 1; i < 3; ++i)
  {
    shortest = lengthSquared[i] < lengthSquared[shortest] ? i : shortest;
    longest = lengthSquared[i] > lengthSquared[longest] ? i : longest;
  }
  if (!(lengthSquared[shortest] > 1e-280) || !(lengthSquared[longest] < 1e280))
  {
    return measureTriangleAnyScale(a, b, c);
  }
  double twiceArea = 0.0;
  TriangleQuality quality;
  quality.minAngle = angleAtCorner(corner, shortest, twiceArea);
  quality.maxAngle = longest == shortest ? quality.minAngle : angleAtCorner(corner, longest, twiceArea);
  quality.area = 0.5 * twiceArea;
  const double others =
    std::sqrt(lengthSquared[(shortest + 1) % 3]) * std::sqrt(lengthSquared[(shortest + 2) % 3]);
  quality.radiusEdgeRatio =
    twiceArea > 0.0 ? others / (2.0 * twiceArea) : std::numeric_limits<double>::infinity();
  return quality;
}

vtkSmartPointer<vtkDoubleArray> namedDoubleArray(const char* name, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(tuples);
  return array;
}

void addCount(vtkFieldData* fieldData, const char* name, std::uint64_t value)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->InsertNextValue(static_cast<vtkIdType>(value));
  fieldData->AddArray(array);
}

void addReal(vtkFieldData* fieldData, const char* name, double value)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  fieldData->AddArray(array);
}

void addText(vtkFieldData* fieldData, const char* name, const char* value)
{
  auto array = vtkSmartPointer<vtkStringArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  fieldData->AddArray(array);
}

// Every statistic of MeshStatisticTable.h as a field data array of its
// name (the smoothing ones when smoothing ran); the first refusals' places
// are addRefusalPlaces's, in 3D.
void addStatistics(vtkFieldData* fieldData, const ruppert::MeshStats& stats, const ruppert::MeshOptions& options)
{
  for (const ruppert::StatisticSpec& spec : ruppert::statisticTable())
  {
    if (spec.onlyWithSmoothing && stats.smoothingSweeps == 0)
    {
      continue;
    }
    const ruppert::StatisticValue value = spec.read(stats, options);
    switch (spec.kind)
    {
      case ruppert::StatisticKind::Count:
        addCount(fieldData, spec.vtkArray, static_cast<std::uint64_t>(value.number));
        break;
      case ruppert::StatisticKind::Real:
        addReal(fieldData, spec.vtkArray, value.number);
        break;
      case ruppert::StatisticKind::Flag:
      {
        auto flag = vtkSmartPointer<vtkIntArray>::New();
        flag->SetName(spec.vtkArray);
        flag->InsertNextValue(value.number != 0.0 ? 1 : 0);
        fieldData->AddArray(flag);
        break;
      }
      case ruppert::StatisticKind::Text:
        addText(fieldData, spec.vtkArray, value.text);
        break;
      case ruppert::StatisticKind::Histogram:
      {
        // One tuple per 5-degree bin: [0, 5), [5, 10), ..., [55, 60].
        auto histogram = vtkSmartPointer<vtkIdTypeArray>::New();
        histogram->SetName(spec.vtkArray);
        for (std::size_t i = 0; i < value.binCount; ++i)
        {
          histogram->InsertNextValue(static_cast<vtkIdType>(value.bins[i]));
        }
        fieldData->AddArray(histogram);
        break;
      }
      case ruppert::StatisticKind::Places:
        break;
    }
  }
}

// Where the first refusals happened: the engine gives plane coordinates
// (u, v); users see the input's 3D space, so the places are lifted onto the
// plane there as Steiner points are (x, y for an input in z = const).
void addRefusalPlaces(
  vtkFieldData* fieldData, const ruppert::MeshStats& stats, const vtkRuppertPlanarInput::PlaneFrame& frame)
{
  auto places = vtkSmartPointer<vtkDoubleArray>::New();
  places->SetName("FirstRefusals");
  places->SetNumberOfComponents(3);
  auto causes = vtkSmartPointer<vtkStringArray>::New();
  causes->SetName("FirstRefusalCauses");
  for (const ruppert::Refusal& refusal : stats.firstRefusals)
  {
    double p[3];
    frame.lift(refusal.x, refusal.y, p);
    places->InsertNextTuple(p);
    causes->InsertNextValue(ruppert::toString(refusal.cause));
  }
  fieldData->AddArray(places);
  fieldData->AddArray(causes);
}

void addVector(vtkFieldData* fieldData, const char* name, const std::array<double, 3>& value)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->InsertNextTuple(value.data());
  fieldData->AddArray(array);
}

template <typename T>
void release(std::vector<T>& v)
{
  std::vector<T>().swap(v);
}

// The triangles as a vtkCellArray: 32-bit offsets and connectivity when the
// ids fit (half the memory of vtkIdType's), 64-bit otherwise.
template <typename IdArray>
vtkSmartPointer<vtkCellArray> triangleCells(const std::vector<std::uint32_t>& triangles)
{
  using Id = typename IdArray::ValueType;
  const vtkIdType count = static_cast<vtkIdType>(triangles.size() / 3);
  auto offsets = vtkSmartPointer<IdArray>::New();
  offsets->SetNumberOfValues(count + 1);
  Id* offset = offsets->GetPointer(0);
  for (vtkIdType t = 0; t <= count; ++t)
  {
    offset[t] = static_cast<Id>(3 * t);
  }
  auto connectivity = vtkSmartPointer<IdArray>::New();
  connectivity->SetNumberOfValues(3 * count);
  std::copy(triangles.begin(), triangles.end(), connectivity->GetPointer(0));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

// The per-triangle arrays, reading the corners from the cell array just made.
template <typename IdArray>
void measureTriangles(vtkCellArray* cells, const std::vector<double>& points, vtkDoubleArray* minAngle,
  vtkDoubleArray* maxAngle, vtkDoubleArray* area, vtkDoubleArray* radiusEdge)
{
  const auto* corner = IdArray::FastDownCast(cells->GetConnectivityArray())->GetPointer(0);
  const vtkIdType count = cells->GetNumberOfCells();
  for (vtkIdType t = 0; t < count; ++t)
  {
    const double* p[3];
    for (int k = 0; k < 3; ++k)
    {
      p[k] = &points[2 * static_cast<std::size_t>(corner[3 * t + k])];
    }
    const TriangleQuality quality = measureTriangle(p[0], p[1], p[2]);
    minAngle->SetValue(t, quality.minAngle);
    maxAngle->SetValue(t, quality.maxAngle);
    area->SetValue(t, quality.area);
    radiusEdge->SetValue(t, quality.radiusEdgeRatio);
  }
}

} // namespace

// Step 4: the mesh as a vtkUnstructuredGrid of triangles with its arrays,
// back in the input's plane in 3D. The engine's arrays are released as soon
// as they are copied, so the grid does not come on top of the whole output.
void fillGrid(ruppert::MeshOutput& mesh, const vtkRuppertPlanarInput::PlanarGraph& graph,
  vtkPolyData* input, const ruppert::MeshOptions& options, vtkUnstructuredGrid* grid)
{
  const vtkIdType vertexCount = static_cast<vtkIdType>(mesh.points.size() / 2);
  const vtkIdType triangleCount = static_cast<vtkIdType>(mesh.triangles.size() / 3);
  const std::vector<vtkIdType> vertexInputIds =
    vtkRuppertPointData::inputIdsOfVertices(mesh, graph);

  // Input vertices are the input's points themselves (no round trip through
  // the plane coordinates); Steiner points are lifted from the plane.
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(vertexCount);
  double* xyz = coordinates->GetPointer(0);
  for (vtkIdType v = 0; v < vertexCount; ++v)
  {
    double* p = xyz + 3 * v;
    const vtkIdType inputId = vertexInputIds[static_cast<std::size_t>(v)];
    if (inputId >= 0)
    {
      input->GetPoint(inputId, p);
    }
    else
    {
      graph.frame.lift(mesh.points[2 * v], mesh.points[2 * v + 1], p);
    }
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  grid->SetPoints(points);

  const bool ids32 = 3 * triangleCount < static_cast<vtkIdType>(std::numeric_limits<std::int32_t>::max());
  vtkSmartPointer<vtkCellArray> cells =
    ids32 ? triangleCells<vtkTypeInt32Array>(mesh.triangles) : triangleCells<vtkTypeInt64Array>(mesh.triangles);
  release(mesh.triangles);
  grid->SetCells(VTK_TRIANGLE, cells);

  // Measured in the plane coordinates, which the orthonormal frame makes the
  // same as in 3D.
  auto minAngle = namedDoubleArray("MinAngle", triangleCount);
  auto maxAngle = namedDoubleArray("MaxAngle", triangleCount);
  auto area = namedDoubleArray("Area", triangleCount);
  auto radiusEdge = namedDoubleArray("RadiusEdgeRatio", triangleCount);
  if (ids32)
  {
    measureTriangles<vtkTypeInt32Array>(cells, mesh.points, minAngle, maxAngle, area, radiusEdge);
  }
  else
  {
    measureTriangles<vtkTypeInt64Array>(cells, mesh.points, minAngle, maxAngle, area, radiusEdge);
  }
  auto region = namedDoubleArray("Region", triangleCount);
  for (vtkIdType t = 0; t < triangleCount; ++t)
  {
    region->SetValue(t,
      static_cast<std::size_t>(t) < mesh.triangleRegion.size() ? mesh.triangleRegion[t] : 0.0);
  }
  release(mesh.triangleRegion);
  grid->GetCellData()->AddArray(minAngle);
  grid->GetCellData()->AddArray(maxAngle);
  grid->GetCellData()->AddArray(area);
  grid->GetCellData()->AddArray(radiusEdge);
  grid->GetCellData()->AddArray(region);

  // The input's arrays first: the filter's own (added after) win a name clash.
  vtkRuppertPointData::transferPointData(
    input->GetPointData(), graph, options, mesh, vertexInputIds, grid->GetPointData());

  auto kinds = vtkSmartPointer<vtkUnsignedCharArray>::New();
  kinds->SetName("VertexKind");
  kinds->SetNumberOfValues(vertexCount);
  for (vtkIdType v = 0; v < vertexCount; ++v)
  {
    kinds->SetValue(v,
      static_cast<std::size_t>(v) < mesh.vertexKinds.size()
        ? static_cast<unsigned char>(mesh.vertexKinds[v])
        : static_cast<unsigned char>(ruppert::VertexKind::Input));
  }
  grid->GetPointData()->AddArray(kinds);
  release(mesh.points);
  release(mesh.vertexKinds);

  // Merged duplicates map to one vertex; it records the first input point.
  auto inputIds = vtkSmartPointer<vtkIdTypeArray>::New();
  inputIds->SetName("InputPointId");
  inputIds->SetNumberOfValues(vertexCount);
  for (vtkIdType v = 0; v < vertexCount; ++v)
  {
    inputIds->SetValue(v, vertexInputIds[static_cast<std::size_t>(v)]);
  }
  grid->GetPointData()->AddArray(inputIds);

  vtkFieldData* fieldData = grid->GetFieldData();
  addStatistics(fieldData, mesh.stats, options);
  addRefusalPlaces(fieldData, mesh.stats, graph.frame);
  auto segmentEdges = vtkSmartPointer<vtkIdTypeArray>::New();
  segmentEdges->SetName("SegmentEdges");
  segmentEdges->SetNumberOfComponents(2);
  segmentEdges->SetNumberOfTuples(static_cast<vtkIdType>(mesh.segmentEdges.size() / 2));
  for (std::size_t i = 0; i + 1 < mesh.segmentEdges.size(); i += 2)
  {
    segmentEdges->SetTypedComponent(static_cast<vtkIdType>(i / 2), 0, mesh.segmentEdges[i]);
    segmentEdges->SetTypedComponent(static_cast<vtkIdType>(i / 2), 1, mesh.segmentEdges[i + 1]);
  }
  fieldData->AddArray(segmentEdges);
  addVector(fieldData, "PlaneOrigin", graph.frame.origin);
  addVector(fieldData, "PlaneAxisU", graph.frame.axisU);
  addVector(fieldData, "PlaneAxisV", graph.frame.axisV);
  addVector(fieldData, "PlaneNormal", graph.frame.normal);
}


} // namespace vtkRuppertOutputGrid
