// vtkRuppertMeshFilter.cxx — vtkPolyData -> PSLG -> engine -> vtkUnstructuredGrid.
//
// Three steps, each in its own function below:
//   1. collectPlanarGraph: the input's cells become the engine's points and
//      segments (VTK point ids compacted to the points cells use);
//   2. ruppert::generateMesh does all the geometry;
//   3. the mesh becomes triangles, annotated with their quality measures and
//      the engine's statistics.
#include "vtkRuppertMeshFilter.h"

#include "RuppertMesher.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRuppertMeshFilter);

namespace
{

constexpr std::uint32_t kUnusedPoint = std::numeric_limits<std::uint32_t>::max();

// The PSLG read off a vtkPolyData, plus what is needed to map the mesh back.
struct PlanarGraph
{
  ruppert::MeshInput input;
  std::vector<vtkIdType> engineToPointId; // engine input point -> VTK point id
  double planeZ = 0.0;
  bool planar = true;
  vtkIdType ignoredStrips = 0;
};

// Thrown while collecting the graph; becomes the filter's one error line.
struct GraphError
{
  std::string message;
};

// Builds the engine's point list lazily: a VTK point enters the PSLG the
// first time a cell uses it, so points no cell refers to stay out of the mesh.
class PointCompactor
{
public:
  PointCompactor(vtkPoints* points, PlanarGraph& graph)
    : Points(points)
    , Graph(graph)
    , PointToEngine(static_cast<std::size_t>(points->GetNumberOfPoints()), kUnusedPoint)
  {
  }

  std::uint32_t use(vtkIdType pointId)
  {
    if (pointId < 0 || pointId >= this->Points->GetNumberOfPoints())
    {
      throw GraphError{ "a cell refers to point " + std::to_string(pointId) +
        ", but the input has " + std::to_string(this->Points->GetNumberOfPoints()) + " points" };
    }
    std::uint32_t& engineIndex = this->PointToEngine[static_cast<std::size_t>(pointId)];
    if (engineIndex != kUnusedPoint)
    {
      return engineIndex;
    }
    double p[3];
    this->Points->GetPoint(pointId, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream message;
      message << "point " << pointId << " has a non-finite coordinate (" << p[0] << ", " << p[1]
              << ", " << p[2] << ")";
      throw GraphError{ message.str() };
    }
    if (this->Graph.engineToPointId.size() >= kUnusedPoint)
    {
      throw GraphError{ "the input uses more than 4294967294 points" };
    }
    engineIndex = static_cast<std::uint32_t>(this->Graph.engineToPointId.size());
    this->Graph.engineToPointId.push_back(pointId);
    this->Graph.input.points.push_back(p[0]);
    this->Graph.input.points.push_back(p[1]);
    this->ZMin = std::min(this->ZMin, p[2]);
    this->ZMax = std::max(this->ZMax, p[2]);
    return engineIndex;
  }

  void segment(vtkIdType a, vtkIdType b)
  {
    const std::uint32_t ea = this->use(a);
    const std::uint32_t eb = this->use(b);
    this->Graph.input.segments.push_back(ea);
    this->Graph.input.segments.push_back(eb);
  }

  // The mesh lies in the plane z = const of the input. "Planar" allows the
  // round-off of a transform: a z spread below 1e-9 of the point set's size.
  void finishPlane()
  {
    if (this->Graph.engineToPointId.empty())
    {
      return;
    }
    const std::vector<double>& xy = this->Graph.input.points;
    double span = std::abs(this->ZMin);
    for (std::size_t i = 0; i < xy.size(); ++i)
    {
      span = std::max(span, std::abs(xy[i]));
    }
    this->Graph.planar = (this->ZMax - this->ZMin) <= 1e-9 * std::max(1.0, span);
    this->Graph.planeZ = this->Graph.planar ? this->ZMin : 0.0;
  }

private:
  vtkPoints* Points;
  PlanarGraph& Graph;
  std::vector<std::uint32_t> PointToEngine;
  double ZMin = std::numeric_limits<double>::infinity();
  double ZMax = -std::numeric_limits<double>::infinity();
};

// Step 1: lines and polylines give a segment per consecutive pair of points,
// polygons a segment per edge including the one closing the loop, vertices
// and polyvertices isolated points.
PlanarGraph collectPlanarGraph(vtkPolyData* input)
{
  PlanarGraph graph;
  vtkPoints* points = input->GetPoints();
  if (!points || points->GetNumberOfPoints() == 0)
  {
    return graph;
  }
  PointCompactor compactor(points, graph);

  const bool hasCells = input->GetNumberOfCells() > 0;
  if (!hasCells)
  {
    // A bare point set: every point is an isolated vertex.
    for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
    {
      compactor.use(id);
    }
  }

  auto forEachCell = [](vtkCellArray* cells, auto&& visit) {
    if (!cells || cells->GetNumberOfCells() == 0)
    {
      return;
    }
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType count;
      const vtkIdType* ids;
      it->GetCurrentCell(count, ids);
      visit(count, ids);
    }
  };

  forEachCell(input->GetVerts(), [&](vtkIdType count, const vtkIdType* ids) {
    for (vtkIdType i = 0; i < count; ++i)
    {
      compactor.use(ids[i]);
    }
  });
  forEachCell(input->GetLines(), [&](vtkIdType count, const vtkIdType* ids) {
    if (count == 1)
    {
      compactor.use(ids[0]);
    }
    for (vtkIdType i = 0; i + 1 < count; ++i)
    {
      compactor.segment(ids[i], ids[i + 1]);
    }
  });
  forEachCell(input->GetPolys(), [&](vtkIdType count, const vtkIdType* ids) {
    if (count == 1)
    {
      compactor.use(ids[0]);
    }
    // Two points make one edge; its "closing edge" would repeat it.
    const vtkIdType edges = count > 2 ? count : count - 1;
    for (vtkIdType i = 0; i < edges; ++i)
    {
      compactor.segment(ids[i], ids[(i + 1) % count]);
    }
  });
  if (input->GetStrips())
  {
    graph.ignoredStrips = input->GetStrips()->GetNumberOfCells();
  }
  if (graph.input.segments.size() / 2 >= kUnusedPoint)
  {
    throw GraphError{ "the input has more than 4294967294 segments" };
  }
  compactor.finishPlane();
  return graph;
}

// Hole points (x, y[, z]) and region seeds (x, y, attribute, maximum area)
// come as field data arrays, as vtkTrianglePolyReader writes them.
void collectSeeds(vtkFieldData* fieldData, ruppert::MeshInput& input)
{
  if (!fieldData)
  {
    return;
  }
  if (vtkDataArray* holes = fieldData->GetArray("HolePoints"))
  {
    if (holes->GetNumberOfComponents() < 2)
    {
      throw GraphError{ "field data array HolePoints needs 2 or 3 components (x, y[, z]), it has " +
        std::to_string(holes->GetNumberOfComponents()) };
    }
    for (vtkIdType i = 0; i < holes->GetNumberOfTuples(); ++i)
    {
      input.holes.push_back(holes->GetComponent(i, 0));
      input.holes.push_back(holes->GetComponent(i, 1));
    }
  }
  if (vtkDataArray* regions = fieldData->GetArray("RegionSeeds"))
  {
    if (regions->GetNumberOfComponents() != 4)
    {
      throw GraphError{
        "field data array RegionSeeds needs 4 components (x, y, attribute, maximum area), it has " +
        std::to_string(regions->GetNumberOfComponents())
      };
    }
    for (vtkIdType i = 0; i < regions->GetNumberOfTuples(); ++i)
    {
      ruppert::RegionSeed seed;
      seed.x = regions->GetComponent(i, 0);
      seed.y = regions->GetComponent(i, 1);
      seed.attribute = regions->GetComponent(i, 2);
      seed.maxArea = regions->GetComponent(i, 3);
      input.regions.push_back(seed);
    }
  }
}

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

TriangleQuality measureTriangle(const double* a, const double* b, const double* c)
{
  const double* corner[3] = { a, b, c };
  double angle[3];
  double edgeLength[3]; // edgeLength[i]: the edge opposite corner i
  double twiceArea = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const double* p = corner[i];
    const double* q = corner[(i + 1) % 3];
    const double* r = corner[(i + 2) % 3];
    const double ux = q[0] - p[0], uy = q[1] - p[1];
    const double vx = r[0] - p[0], vy = r[1] - p[1];
    const double cross = std::abs(ux * vy - uy * vx);
    angle[i] = std::atan2(cross, ux * vx + uy * vy) * (180.0 / 3.14159265358979323846);
    edgeLength[i] = std::hypot(r[0] - q[0], r[1] - q[1]);
    twiceArea = std::max(twiceArea, cross);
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
  auto converged = vtkSmartPointer<vtkIntArray>::New();
  converged->SetName("Converged");
  converged->InsertNextValue(stats.converged ? 1 : 0);
  fieldData->AddArray(converged);
  addReal(fieldData, "Seconds", stats.seconds);
}

// Step 3: the mesh as a vtkUnstructuredGrid of triangles with its arrays.
void fillGrid(const ruppert::MeshOutput& mesh, const PlanarGraph& graph, vtkUnstructuredGrid* grid)
{
  const vtkIdType vertexCount = static_cast<vtkIdType>(mesh.points.size() / 2);
  const vtkIdType triangleCount = static_cast<vtkIdType>(mesh.triangles.size() / 3);

  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vertexCount);
  for (vtkIdType v = 0; v < vertexCount; ++v)
  {
    points->SetPoint(v, mesh.points[2 * v], mesh.points[2 * v + 1], graph.planeZ);
  }
  grid->SetPoints(points);

  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfValues(3 * triangleCount);
  for (vtkIdType i = 0; i < 3 * triangleCount; ++i)
  {
    connectivity->SetValue(i, static_cast<vtkIdType>(mesh.triangles[i]));
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(3, connectivity);
  grid->SetCells(VTK_TRIANGLE, cells);

  auto minAngle = namedDoubleArray("MinAngle", triangleCount);
  auto maxAngle = namedDoubleArray("MaxAngle", triangleCount);
  auto area = namedDoubleArray("Area", triangleCount);
  auto radiusEdge = namedDoubleArray("RadiusEdgeRatio", triangleCount);
  auto region = namedDoubleArray("Region", triangleCount);
  for (vtkIdType t = 0; t < triangleCount; ++t)
  {
    const double* p[3];
    for (int k = 0; k < 3; ++k)
    {
      p[k] = &mesh.points[2 * static_cast<std::size_t>(mesh.triangles[3 * t + k])];
    }
    const TriangleQuality quality = measureTriangle(p[0], p[1], p[2]);
    minAngle->SetValue(t, quality.minAngle);
    maxAngle->SetValue(t, quality.maxAngle);
    area->SetValue(t, quality.area);
    radiusEdge->SetValue(t, quality.radiusEdgeRatio);
    region->SetValue(t,
      static_cast<std::size_t>(t) < mesh.triangleRegion.size() ? mesh.triangleRegion[t] : 0.0);
  }
  grid->GetCellData()->AddArray(minAngle);
  grid->GetCellData()->AddArray(maxAngle);
  grid->GetCellData()->AddArray(area);
  grid->GetCellData()->AddArray(radiusEdge);
  grid->GetCellData()->AddArray(region);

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

  // Merged duplicates map to one vertex; it records the first input point.
  auto inputIds = vtkSmartPointer<vtkIdTypeArray>::New();
  inputIds->SetName("InputPointId");
  inputIds->SetNumberOfValues(vertexCount);
  inputIds->FillValue(-1);
  for (std::size_t i = 0; i < mesh.inputPointToVertex.size() && i < graph.engineToPointId.size();
       ++i)
  {
    const std::uint32_t v = mesh.inputPointToVertex[i];
    if (v != ruppert::kNoVertex && static_cast<vtkIdType>(v) < vertexCount &&
      inputIds->GetValue(v) < 0)
    {
      inputIds->SetValue(v, graph.engineToPointId[i]);
    }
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
}

} // namespace

vtkRuppertMeshFilter::vtkRuppertMeshFilter() = default;
vtkRuppertMeshFilter::~vtkRuppertMeshFilter() = default;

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
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("needs a vtkPolyData input and a vtkUnstructuredGrid output");
    return 0;
  }
  output->Initialize();

  PlanarGraph graph;
  try
  {
    graph = collectPlanarGraph(input);
    collectSeeds(input->GetFieldData(), graph.input);
  }
  catch (const GraphError& error)
  {
    vtkErrorMacro(<< error.message);
    return 1;
  }
  if (graph.input.points.empty())
  {
    vtkDebugMacro("empty input, empty output");
    return 1;
  }
  if (!graph.planar)
  {
    vtkWarningMacro("the input is not in a plane z = const: z is ignored and the mesh is built "
                    "in the plane z = 0");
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
  options.segmentMode =
    this->ConformingSegments ? ruppert::SegmentMode::Conforming : ruppert::SegmentMode::Constrained;
  options.refine = this->Refine;
  options.progress = [this](double fraction, const char* phase) {
    this->SetProgressText(phase);
    this->UpdateProgress(std::min(1.0, std::max(0.0, fraction)));
    return !this->CheckAbort();
  };

  ruppert::MeshOutput mesh;
  try
  {
    mesh = ruppert::generateMesh(graph.input, options);
  }
  catch (const ruppert::InputError& error)
  {
    vtkErrorMacro(<< error.what());
    return 1;
  }
  catch (const ruppert::Aborted&)
  {
    vtkDebugMacro("aborted, empty output");
    this->SetProgressText(nullptr);
    return 1;
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro("meshing failed: " << error.what());
    return 1;
  }
  this->SetProgressText(nullptr);

  for (const std::string& warning : mesh.warnings)
  {
    vtkWarningMacro(<< warning);
  }
  fillGrid(mesh, graph, output);
  return 1;
}

void vtkRuppertMeshFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "MaximumArea: " << this->MaximumArea << "\n";
  os << indent << "MaximumEdgeLength: " << this->MaximumEdgeLength << "\n";
  os << indent << "MaximumSteinerPoints: " << this->MaximumSteinerPoints << "\n";
  os << indent << "Domain: " << this->GetDomainAsString() << "\n";
  os << indent << "ConformingSegments: " << (this->ConformingSegments ? "On" : "Off") << "\n";
  os << indent << "Refine: " << (this->Refine ? "On" : "Off") << "\n";
}
