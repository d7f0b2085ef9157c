// vtkRuppertMeshFilter.cxx — vtkPolyData -> PSLG -> engine -> vtkUnstructuredGrid.
//
// The steps, each in its own function:
//   1. collectPlanarGraph (vtkRuppertPlanarInput.cxx): the input's cells
//      become the engine's points and segments (VTK point ids compacted to
//      the points cells use); fitPlane chooses the plane and projects the
//      points into it;
//   2. collectSeeds / collectSeedPoints (vtkRuppertPlanarInput.cxx): holes
//      and regions, projected too;
//   3. ruppert::generateMesh (the engine, Filters/Engine) does all the
//      geometry;
//   4. fillGrid (below): the mesh becomes triangles back in 3D, annotated
//      with their quality measures and the engine's statistics (both below);
//      transferPointData (vtkRuppertPointData.cxx) carries the input's point
//      data over.
// The size field is vtkRuppertSizeField.cxx and the QuadraticTriangles
// conversion vtkRuppertQuadraticTriangles.cxx; this file keeps the class.
#include "vtkRuppertMeshFilter.h"

#include "ParallelMesher.h"
#include "RuppertMesher.h"
#include "vtkRuppertDistributed.h"
#include "vtkRuppertPlanarInput.h"
#include "vtkRuppertPointData.h"
#include "vtkRuppertQuadraticTriangles.h"
#include "vtkRuppertSizeField.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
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
#include <new>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkRuppertMeshFilter);

namespace
{

// Peak bytes per output triangle of a whole run through the filter (engine,
// output grid and its arrays, point data, and in ruppert-mesh the writer),
// measured with /usr/bin/time -v on ruppert-mesh (lake-like, 30 degrees):
// 1.55 M triangles 170 MB, 3.10 M 307 MB: 93 bytes per triangle added
// (the first ~28 MB are the process itself, already in use); 94 at 10.5 M
// (README). QuadraticTriangles adds the mid-edge nodes, their point data and
// the conversion's copies: 278 per triangle added (429 MB to 841 MB).
constexpr double kBytesPerTriangle = 95.0;
constexpr double kQuadraticBytesPerTriangle = 280.0;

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

void addStatistics(vtkFieldData* fieldData, const ruppert::MeshStats& stats)
{
  addCount(fieldData, "InputVertices", stats.inputVertices);
  addCount(fieldData, "InputSegments", stats.inputSegments);
  addCount(fieldData, "MergedDuplicatePoints", stats.mergedDuplicatePoints);
  addCount(fieldData, "DroppedZeroLengthSegments", stats.droppedZeroLengthSegments);
  addCount(fieldData, "DroppedRepeatedSegments", stats.droppedRepeatedSegments);
  addCount(fieldData, "SegmentIntersections", stats.segmentIntersections);
  addCount(fieldData, "PointsSplittingSegments", stats.pointsSplittingSegments);
  addCount(fieldData, "ClosedLoopFaces", stats.closedLoopFaces);
  addCount(fieldData, "HolesFromNesting", stats.holesFromNesting);
  addCount(fieldData, "HolesFromSeeds", stats.holesFromSeeds);
  auto rule = vtkSmartPointer<vtkStringArray>::New();
  rule->SetName("HoleRule");
  rule->InsertNextValue(ruppert::toString(stats.holeRule));
  fieldData->AddArray(rule);
  addCount(fieldData, "OutputVertices", stats.outputVertices);
  addCount(fieldData, "Triangles", stats.triangles);
  addCount(fieldData, "SegmentSplitVertices", stats.segmentSplitVertices);
  addCount(fieldData, "TriangleSplitVertices", stats.triangleSplitVertices);
  addCount(fieldData, "IntersectionVertices", stats.intersectionVertices);
  addCount(fieldData, "SteinerPoints", stats.steinerPoints);
  addReal(fieldData, "MinAngleReached", stats.minAngleDegrees);
  addReal(fieldData, "MaxAngleReached", stats.maxAngleDegrees);
  addCount(fieldData, "TrianglesBelowBoundAtSmallInputAngles",
    stats.trianglesBelowBoundAtSmallInputAngles);
  addCount(fieldData, "PointsRefusedAtProtectedSegments", stats.pointsRefusedAtProtectedSegments);
  auto converged = vtkSmartPointer<vtkIntArray>::New();
  converged->SetName("Converged");
  converged->InsertNextValue(stats.converged ? 1 : 0);
  fieldData->AddArray(converged);
  addReal(fieldData, "Seconds", stats.seconds);
  if (stats.smoothingSweeps > 0)
  {
    addCount(fieldData, "SmoothingFreeVertices", stats.smoothingFreeVertices);
    addCount(fieldData, "SmoothedVertices", stats.smoothedVertices);
    addCount(fieldData, "SmoothingMoves", stats.smoothingMoves);
    addCount(fieldData, "SmoothingSweeps", stats.smoothingSweeps);
    addReal(fieldData, "SmoothingSeconds", stats.smoothingSeconds);
    addReal(fieldData, "MinAngleBeforeSmoothing", stats.anglesBeforeSmoothing.minAngleDegrees);
    addReal(fieldData, "MinAngleAfterSmoothing", stats.anglesAfterSmoothing.minAngleDegrees);
    addReal(fieldData, "MeanMinAngleBeforeSmoothing", stats.anglesBeforeSmoothing.meanMinAngleDegrees);
    addReal(fieldData, "MeanMinAngleAfterSmoothing", stats.anglesAfterSmoothing.meanMinAngleDegrees);
    for (const auto& [name, distribution] :
      { std::pair<const char*, const ruppert::AngleDistribution*>{ "MinAngleHistogramBeforeSmoothing",
          &stats.anglesBeforeSmoothing },
        { "MinAngleHistogramAfterSmoothing", &stats.anglesAfterSmoothing } })
    {
      // One tuple per 5-degree bin: [0, 5), [5, 10), ..., [55, 60].
      auto histogram = vtkSmartPointer<vtkIdTypeArray>::New();
      histogram->SetName(name);
      for (const std::uint32_t count : distribution->histogram)
      {
        histogram->InsertNextValue(static_cast<vtkIdType>(count));
      }
      fieldData->AddArray(histogram);
    }
  }
}

// HoleDetection, with Auto decided by the input's field data InputFormat.
ruppert::HoleRule holeRuleFor(int holeDetection, vtkPolyData* input)
{
  if (holeDetection == vtkRuppertMeshFilter::NESTING_HOLES)
  {
    return ruppert::HoleRule::Nesting;
  }
  if (holeDetection == vtkRuppertMeshFilter::SEEDS_HOLES)
  {
    return ruppert::HoleRule::Seeds;
  }
  // Auto: a Triangle file means what Triangle's -p makes of it.
  vtkAbstractArray* format = input->GetFieldData()->GetAbstractArray("InputFormat");
  auto* names = vtkStringArray::SafeDownCast(format);
  const bool fromTriangleFile =
    names && names->GetNumberOfValues() > 0 && names->GetValue(0).rfind("triangle-", 0) == 0;
  return fromTriangleFile ? ruppert::HoleRule::Seeds : ruppert::HoleRule::Nesting;
}

// The piece of the output the pipeline asks for (one piece, no ghosts when
// it says nothing).
struct RequestedPiece
{
  explicit RequestedPiece(vtkInformation* outInfo)
  {
    using Pipeline = vtkStreamingDemandDrivenPipeline;
    pieces = outInfo->Has(Pipeline::UPDATE_NUMBER_OF_PIECES()) ? outInfo->Get(Pipeline::UPDATE_NUMBER_OF_PIECES()) : 1;
    piece = outInfo->Has(Pipeline::UPDATE_PIECE_NUMBER()) ? outInfo->Get(Pipeline::UPDATE_PIECE_NUMBER()) : 0;
    ghostLevels = outInfo->Has(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
      ? outInfo->Get(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
      : 0;
  }
  int pieces, piece, ghostLevels;
};

// The message of a vtkErrorMacro's ErrorEvent without the "ERROR: In file,
// line N / class (address): " header and the trailing blank lines.
std::string errorText(const std::string& event)
{
  const std::size_t start = event.find("): ");
  std::string text = start == std::string::npos ? event : event.substr(start + 3);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  return text;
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
  addStatistics(fieldData, mesh.stats);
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

} // namespace

vtkCxxSetObjectMacro(vtkRuppertMeshFilter, Controller, vtkMultiProcessController);

vtkRuppertMeshFilter::vtkRuppertMeshFilter()
{
  this->SetNumberOfInputPorts(3);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkRuppertMeshFilter::~vtkRuppertMeshFilter()
{
  this->SetSizeArrayName(nullptr);
  this->SetController(nullptr);
}

int vtkRuppertMeshFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Any piece of the mesh can be given, whatever pieces the input comes in.
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkRuppertMeshFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Under MPI each rank asks upstream for its own piece and gathers them
  // (vtkRuppertDistributed.h); with one process the whole input is asked
  // for, whatever piece of the output is. Never ghost levels upstream: the
  // mesh makes its own.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const RequestedPiece requested(outInfo);
  const int pieces = requested.pieces, piece = requested.piece;
  const bool distributed = vtkRuppertDistributed::isDistributed(this->Controller, pieces);
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
  {
    for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* inInfo = inputVector[port]->GetInformationObject(i);
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), distributed ? piece : 0);
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), distributed ? pieces : 1);
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    }
  }
  return 1;
}

void vtkRuppertMeshFilter::SetSeedsConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkRuppertMeshFilter::SetSeedsData(vtkDataObject* seeds)
{
  this->SetInputData(1, seeds);
}

const char* vtkRuppertMeshFilter::GetPlaneAsString()
{
  if (this->Plane >= XY_PLANE && this->Plane <= XZ_PLANE)
  {
    return vtkRuppertPlanarInput::kAxisPlanes[this->Plane - XY_PLANE].name;
  }
  return "Auto";
}

const char* vtkRuppertMeshFilter::GetHoleDetectionAsString()
{
  switch (this->HoleDetection)
  {
    case NESTING_HOLES:
      return "Nesting";
    case SEEDS_HOLES:
      return "Seeds";
    default:
      return "Auto";
  }
}

const char* vtkRuppertMeshFilter::GetDomainAsString()
{
  return ruppert::toString(static_cast<ruppert::DomainMode>(this->Domain));
}

vtkUnstructuredGrid* vtkRuppertMeshFilter::GetOutput()
{
  return this->GetOutput(0);
}

vtkUnstructuredGrid* vtkRuppertMeshFilter::GetOutput(int port)
{
  return vtkUnstructuredGrid::SafeDownCast(this->GetOutputDataObject(port));
}

int vtkRuppertMeshFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkRuppertMeshFilter::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkUnstructuredGrid");
  return 1;
}

vtkTypeBool vtkRuppertMeshFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkRuppertMeshFilter::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!vtkUnstructuredGrid::GetData(outInfo))
  {
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    outInfo->Set(vtkDataObject::DATA_OBJECT(), grid);
  }
  return 1;
}

int vtkRuppertMeshFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outInfo);
  if (!output)
  {
    vtkErrorMacro("needs a vtkUnstructuredGrid output");
    return 0;
  }
  output->Initialize();
  // Whatever happens below, an empty output is a valid empty grid (points and
  // cell arrays allocated): VTK's XML writers crash on a grid without them
  // under pvbatch, so SaveData of a failed mesh would take ParaView down.
  struct ValidWhenEmpty
  {
    vtkUnstructuredGrid* grid;
    ~ValidWhenEmpty()
    {
      if (!this->grid->GetPoints())
      {
        vtkNew<vtkPoints> none;
        none->SetDataTypeToDouble();
        this->grid->SetPoints(none);
        this->grid->Allocate(1);
      }
    }
  } validWhenEmpty{ output };
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPointSet* seeds = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkPointSet::GetData(inputVector[1], 0)
    : nullptr;
  vtkDataSet* sizeInput = inputVector[2]->GetNumberOfInformationObjects() > 0
    ? vtkDataSet::GetData(inputVector[2], 0)
    : nullptr;
  const RequestedPiece requested(outInfo);
  const int pieces = requested.pieces, piece = requested.piece, ghostLevels = requested.ghostLevels;

  if (!vtkRuppertDistributed::isDistributed(this->Controller, pieces))
  {
    // One process: the whole input came in (RequestUpdateExtent asked for
    // it); a piece request on the output gets its part of the whole mesh.
    if (!input)
    {
      vtkErrorMacro("needs a vtkPolyData input");
      return 1;
    }
    if (pieces <= 1)
    {
      this->MeshWhole(input, seeds, sizeInput, output);
      return 1;
    }
    vtkNew<vtkUnstructuredGrid> whole;
    if (this->MeshWhole(input, seeds, sizeInput, whole))
    {
      vtkRuppertDistributed::keepPiece(whole, piece, pieces, ghostLevels, output);
    }
    return 1;
  }

  // Under MPI (see vtkRuppertDistributed.h): gather the pieces, mesh the
  // same whole input on every rank, agree on success, keep this rank's part.
  // Every rank makes the same collective calls in the same order whatever
  // happens, so an error on one rank cannot leave the others waiting.
  vtkSmartPointer<vtkPolyData> wholeInput = vtkRuppertDistributed::gatherPolyData(this->Controller, input);
  vtkSmartPointer<vtkDataSet> wholeSeeds = vtkRuppertDistributed::gatherDataSet(this->Controller, seeds);
  vtkSmartPointer<vtkDataSet> wholeSize = vtkRuppertDistributed::gatherDataSet(this->Controller, sizeInput);
  vtkPointSet* seedPoints = vtkPointSet::SafeDownCast(wholeSeeds);
  if (wholeSeeds && !seedPoints)
  {
    // Pieces of several types were appended into an unstructured grid,
    // which is a point set; anything else has no points to seed with.
    wholeSeeds = nullptr;
  }
  vtkNew<vtkUnstructuredGrid> whole;
  std::string failure;
  bool meshedInParts = false;
  {
    // The error text of this rank, to tell the others.
    vtkNew<vtkCallbackCommand> capture;
    capture->SetClientData(&failure);
    capture->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
      *static_cast<std::string*>(clientData) = errorText(callData ? static_cast<const char*>(callData) : "error");
    });
    // First in line and the last to see it: the message is reported once,
    // below, when every rank knows how the others did.
    capture->AbortFlagOnExecuteOn();
    const unsigned long tag = this->AddObserver(vtkCommand::ErrorEvent, capture, 1000.0f);
    bool inParts = false;
    const bool ok = this->MeshWhole(wholeInput, seedPoints, wholeSize, whole, this->Controller, ghostLevels, &inParts);
    meshedInParts = inParts;
    this->RemoveObserver(tag);
    if (!ok && failure.empty())
    {
      failure = "aborted";
    }
  }
  const std::string first = vtkRuppertDistributed::firstFailure(this->Controller, failure);
  if (!failure.empty())
  {
    vtkErrorMacro(<< failure);
    return 1;
  }
  if (!first.empty())
  {
    vtkErrorMacro("meshing failed on " << first);
    return 1;
  }
  if (meshedInParts)
  {
    output->ShallowCopy(whole); // this rank's part already
  }
  else
  {
    vtkRuppertDistributed::keepPiece(whole, piece, pieces, ghostLevels, output);
  }
  return 1;
}

bool vtkRuppertMeshFilter::MeshWhole(vtkPolyData* input, vtkPointSet* seeds, vtkDataSet* sizeInput,
  vtkUnstructuredGrid* output, vtkMultiProcessController* partsController, int ghostLevels, bool* meshedInParts)
{
  output->Initialize();

  vtkRuppertPlanarInput::PlanarGraph graph;
  try
  {
    graph = vtkRuppertPlanarInput::collectPlanarGraph(input, this->Plane, this->PlanarityTolerance);
    if (!graph.seedsAsPoints)
    {
      // Field data seeds of earlier readers: plane coordinates that no
      // transform of the input has moved.
      const std::size_t before = graph.input.holes.size() + graph.input.regions.size();
      vtkRuppertPlanarInput::collectSeeds(input->GetFieldData(), graph.input);
      if (graph.input.holes.size() + graph.input.regions.size() > before)
      {
        vtkWarningMacro("hole/region seeds taken from field data HolePoints/RegionSeeds as plane "
                        "coordinates: they do not follow a transform of the input (seeds as "
                        "vertices marked by the point array SeedKind do)");
      }
    }
    vtkRuppertPlanarInput::collectSeedPoints(seeds, graph.frame, graph.input);
  }
  catch (const vtkRuppertPlanarInput::GraphError& error)
  {
    vtkErrorMacro(<< error.message);
    return false;
  }
  if (graph.input.points.empty())
  {
    vtkDebugMacro("empty input, empty output");
    return true;
  }
  if (graph.ignoredStrips > 0)
  {
    vtkWarningMacro(<< graph.ignoredStrips << " triangle strip(s) ignored: only vertices, lines "
                    "and polygons describe a PSLG");
  }

  ruppert::MeshOptions options;
  options.minAngleDegrees = this->MinimumAngle;
  options.maxArea = this->MaximumArea;
  options.maxEdgeLength = this->MaximumEdgeLength;
  options.maxSteinerPoints = static_cast<std::int64_t>(this->MaximumSteinerPoints);
  options.domain = static_cast<ruppert::DomainMode>(this->Domain);
  options.holes = holeRuleFor(this->HoleDetection, input);
  options.segmentMode =
    this->ConformingSegments ? ruppert::SegmentMode::Conforming : ruppert::SegmentMode::Constrained;
  options.refine = this->Refine;
  options.smoothingIterations = this->SmoothingIterations;
  options.threads = this->NumberOfThreads;
  options.placement =
    this->OffCenters ? ruppert::SteinerPlacement::OffCenter : ruppert::SteinerPlacement::Circumcenter;
  options.splitting = static_cast<ruppert::SegmentSplitting>(this->SegmentSplitting);
  // MaximumMemory in MB; the check counts what the whole filter holds at its
  // peak per triangle, the output grid with its arrays included.
  const double megabytes = std::min(this->MaximumMemory, 8.0e12); // 8e12 MB still fits int64 bytes
  options.maxMemoryBytes = megabytes < 0.0 ? -1
    : megabytes == 0.0 ? 0
                       : std::max<std::int64_t>(1, std::llround(megabytes * 1048576.0));
  options.bytesPerTriangle = this->QuadraticTriangles ? kQuadraticBytesPerTriangle : kBytesPerTriangle;
  // The size field: a background dataset (the third input, or the input's
  // own triangulation carrying the array) probed at each triangle's centroid.
  vtkRuppertSizeField sizeField;
  const bool sized = this->SizeArrayName && *this->SizeArrayName && this->Refine;
  if (sizeInput && !(this->SizeArrayName && *this->SizeArrayName))
  {
    vtkErrorMacro("a SizeField dataset is connected but SizeArrayName names none of its arrays");
    return false;
  }
  if (sized)
  {
    vtkSmartPointer<vtkDataSet> background = sizeInput;
    if (!background)
    {
      if (!input->GetPointData()->GetArray(this->SizeArrayName))
      {
        vtkErrorMacro("the input has no point array '" << this->SizeArrayName << "' for the size field");
        return false;
      }
      // The input's constrained Delaunay triangulation over its convex hull,
      // the size array interpolated along and between the input lines.
      auto copy = vtkSmartPointer<vtkPolyData>::New();
      copy->ShallowCopy(input);
      auto triangulation = vtkSmartPointer<vtkRuppertMeshFilter>::New();
      triangulation->SetInputData(copy);
      triangulation->SetRefine(false);
      triangulation->SetDomain(CONVEX_HULL);
      triangulation->SetController(nullptr); // the input is whole already
      triangulation->SetPlane(this->Plane);
      triangulation->SetPlanarityTolerance(this->PlanarityTolerance);
      triangulation->Update();
      background = triangulation->GetOutput();
    }
    const std::string problem = sizeField.Build(background, this->SizeArrayName);
    if (!problem.empty())
    {
      vtkErrorMacro(<< problem);
      return false;
    }
    options.sizeField = [&sizeField, &graph](double u, double v) {
      double p[3];
      graph.frame.lift(u, v, p);
      return sizeField.Evaluate(p);
    };
  }
  options.progress = [this](double fraction, const char* phase) {
    this->SetProgressText(phase);
    this->UpdateProgress(std::min(1.0, std::max(0.0, fraction)));
    return !this->CheckAbort();
  };
  auto meshOrReport = [this](auto&& work) {
    try
    {
      work();
      return true;
    }
    catch (const ruppert::InputError& error)
    {
      vtkErrorMacro(<< error.what());
    }
    catch (const ruppert::Aborted&)
    {
      vtkDebugMacro("aborted, empty output");
    }
    catch (const std::bad_alloc&)
    {
      // Building the output grid (the engine reports its own).
      vtkErrorMacro("out of memory while building the output grid; ask for fewer triangles (larger area or edge "
                    "bounds, a lower angle bound) or free memory");
    }
    catch (const std::exception& error)
    {
      vtkErrorMacro("meshing failed: " << error.what());
    }
    this->SetProgressText(nullptr);
    return false;
  };

  ruppert::MeshOutput mesh;
  ruppert::RankPart rankPart;
  bool inParts = false;
  if (!meshOrReport([&] {
        // Under MPI, a large mesh in parts: every rank refines its own
        // (ParallelMesher.h); the engine's exchanges run on the controller.
        if (partsController && !this->QuadraticTriangles)
        {
          inParts = ruppert::generateMeshOfRank(
            graph.input, options, vtkRuppertDistributed::partExchange(partsController), rankPart);
        }
        if (inParts)
        {
          mesh = std::move(rankPart.mesh);
        }
        else
        {
          mesh = ruppert::generateMesh(graph.input, options);
        }
      }))
  {
    return false;
  }
  if (meshedInParts)
  {
    *meshedInParts = inParts;
  }
  for (const std::string& warning : mesh.warnings)
  {
    vtkWarningMacro(<< warning);
  }
  // Carrying point data over may run the engine once more (the input's own
  // triangulation); an abort there also leaves an empty output.
  const bool filled = meshOrReport([&] { fillGrid(mesh, graph, input, options, output); });
  if (!filled)
  {
    output->Initialize();
  }
  if (inParts)
  {
    // Collective, so every rank takes part, filled or not.
    vtkRuppertDistributed::finishRankPart(partsController, rankPart, ghostLevels, output);
  }
  if (!filled)
  {
    return false;
  }
  if (this->QuadraticTriangles && vtkRuppertQuadraticTriangles::Convert(output) < 0)
  {
    vtkErrorMacro("internal error: the mesh has a cell that is not a triangle");
    output->Initialize();
    return false;
  }
  this->SetProgressText(nullptr);
  return true;
}

void vtkRuppertMeshFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "MaximumArea: " << this->MaximumArea << "\n";
  os << indent << "MaximumEdgeLength: " << this->MaximumEdgeLength << "\n";
  os << indent << "MaximumSteinerPoints: " << this->MaximumSteinerPoints << "\n";
  os << indent << "Domain: " << this->GetDomainAsString() << "\n";
  os << indent << "HoleDetection: " << this->GetHoleDetectionAsString() << "\n";
  os << indent << "ConformingSegments: " << (this->ConformingSegments ? "On" : "Off") << "\n";
  os << indent << "OffCenters: " << (this->OffCenters ? "On" : "Off") << "\n";
  os << indent << "SizeArrayName: " << (this->SizeArrayName && *this->SizeArrayName ? this->SizeArrayName : "(none)")
     << "\n";
  os << indent << "SegmentSplitting: "
     << (this->SegmentSplitting == SPLIT_SEGMENTS
           ? "Allowed"
           : (this->SegmentSplitting == NO_BOUNDARY_STEINER_POINTS ? "NoBoundary" : "NoSegment"))
     << "\n";
  os << indent << "Refine: " << (this->Refine ? "On" : "Off") << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "QuadraticTriangles: " << (this->QuadraticTriangles ? "On" : "Off") << "\n";
  os << indent << "Plane: " << this->GetPlaneAsString() << "\n";
  os << indent << "PlanarityTolerance: " << this->PlanarityTolerance << "\n";
  os << indent << "MaximumMemory: ";
  if (this->MaximumMemory < 0.0)
  {
    os << "-1 (no check)\n";
  }
  else if (this->MaximumMemory == 0.0)
  {
    os << "0 (the available memory)\n";
  }
  else
  {
    os << this->MaximumMemory << " MB\n";
  }
}
