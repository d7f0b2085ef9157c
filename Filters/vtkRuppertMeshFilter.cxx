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
//   4. fillGrid (vtkRuppertOutputGrid.cxx): the mesh becomes triangles back
//      in 3D, annotated with their quality measures and the engine's
//      statistics; transferPointData (vtkRuppertPointData.cxx) carries the
//      input's point data over;
//   5. under MPI, vtkRuppertDistributed.cxx gathers the input pieces and
//      spreads or joins the parts of the mesh.
// The size field is vtkRuppertSizeField.cxx, the TraceFile CSV
// vtkRuppertTraceFile.cxx and the QuadraticTriangles conversion
// vtkRuppertQuadraticTriangles.cxx; this file keeps the class.
#include "vtkRuppertMeshFilter.h"

#include "MeshOptionTable.h"

#include "ParallelMesher.h"
#include "RuppertMesher.h"
#include "vtkRuppertBlockInput.h"
#include "vtkRuppertDistributed.h"
#include "vtkRuppertMeshInput.h"
#include "vtkRuppertOutputGrid.h"
#include "vtkRuppertPlanarInput.h"
#include "vtkRuppertPointData.h"
#include "vtkRuppertQuadraticTriangles.h"
#include "vtkRuppertSizeField.h"
#include "vtkRuppertTraceFile.h"
#include "TriangleValueLookup.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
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
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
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

// Whatever happens in RequestData, an empty output is a valid empty grid
// (points and cell arrays allocated): VTK's XML writers crash on a grid
// without them under pvbatch, so SaveData of a failed mesh would take
// ParaView down. Checked when RequestData returns, on every path.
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
};

// The optional input on `port` (Seeds, SizeField), or null when nothing is
// connected there.
template <class Data>
Data* optionalInput(vtkInformationVector** inputVector, int port)
{
  return inputVector[port]->GetNumberOfInformationObjects() > 0 ? Data::GetData(inputVector[port], 0) : nullptr;
}

// Runs `work` (a reading of the input), turning the GraphError it throws
// into the filter's one error line. False when it threw.
template <class Work>
bool reportGraphErrors(vtkRuppertMeshFilter* filter, Work&& work)
{
  try
  {
    work();
  }
  catch (const vtkRuppertPlanarInput::GraphError& error)
  {
    vtkErrorWithObjectMacro(filter, << error.message);
    return false;
  }
  return true;
}

// The steps of vtkRuppertMeshFilter::MeshWhole, in the order it takes them.
// Each reports its own error on `filter` (the same vtkErrorMacro line the
// filter reports) and returns false then.

// 1. The input's cells as the engine's points and segments in the plane,
// with the seeds: marked vertices, the field data of earlier readers, and
// the Seeds port.
bool collectInput(vtkRuppertMeshFilter* filter, vtkPolyData* input, vtkPointSet* seeds,
  vtkRuppertPlanarInput::PlanarGraph& graph)
{
  return reportGraphErrors(filter, [&] {
    graph = vtkRuppertPlanarInput::collectPlanarGraph(input, filter->GetPlane(), filter->GetPlanarityTolerance());
    if (!graph.seedsAsPoints)
    {
      // Field data seeds of earlier readers: plane coordinates that no
      // transform of the input has moved.
      const std::size_t before = graph.input.holes.size() + graph.input.regions.size();
      vtkRuppertPlanarInput::collectSeeds(input->GetFieldData(), graph.input);
      if (graph.input.holes.size() + graph.input.regions.size() > before)
      {
        vtkWarningWithObjectMacro(filter,
          "hole/region seeds taken from field data HolePoints/RegionSeeds as plane "
          "coordinates: they do not follow a transform of the input (seeds as "
          "vertices marked by the point array SeedKind do)");
      }
    }
    vtkRuppertPlanarInput::collectSeedPoints(seeds, graph.frame, graph.input);
  });
}

// 2. The properties as the engine's options (all but the size field, the
// progress and the trace, which the steps below add).
ruppert::MeshOptions engineOptions(vtkRuppertMeshFilter* filter, vtkPolyData* input)
{
  ruppert::MeshOptions options;
  options.minAngleDegrees = filter->GetMinimumAngle();
  options.maxArea = filter->GetMaximumArea();
  options.maxEdgeLength = filter->GetMaximumEdgeLength();
  options.maxSteinerPoints = static_cast<std::int64_t>(filter->GetMaximumSteinerPoints());
  options.domain = static_cast<ruppert::DomainMode>(filter->GetDomain());
  options.holes = holeRuleFor(filter->GetHoleDetection(), input);
  options.segmentMode =
    filter->GetConformingSegments() ? ruppert::SegmentMode::Conforming : ruppert::SegmentMode::Constrained;
  options.refine = filter->GetRefine();
  options.smoothingIterations = filter->GetSmoothingIterations();
  options.threads = filter->GetNumberOfThreads();
  options.placement = static_cast<ruppert::SteinerPlacement>(filter->GetAppliedSteinerPlacement());
  options.relocateSteinerPoints = filter->GetRelocateSteinerPoints();
  options.coarsen = filter->GetCoarsen();
  options.maxAngleDegrees = filter->GetMaximumAngle(); // the engine refuses (0, 60] with one line
  options.splitting = static_cast<ruppert::SegmentSplitting>(filter->GetSegmentSplitting());
  // MaximumMemory in MB; the check counts what the whole filter holds at its
  // peak per triangle, the output grid with its arrays included.
  const double megabytes = std::min(filter->GetMaximumMemory(), 8.0e12); // 8e12 MB still fits int64 bytes
  options.maxMemoryBytes = megabytes < 0.0 ? -1
    : megabytes == 0.0 ? 0
                       : std::max<std::int64_t>(1, std::llround(megabytes * 1048576.0));
  options.bytesPerTriangle = filter->GetQuadraticTriangles() ? kQuadraticBytesPerTriangle : kBytesPerTriangle;
  return options;
}

// 3. The size field: a background dataset (the third input, or the input's
// own triangulation carrying the array) probed at each triangle's centroid.
// `sizeField` and `graph` must outlive the options' use of them.
bool setUpSizeField(vtkRuppertMeshFilter* filter, vtkPolyData* input, vtkDataSet* sizeInput,
  const vtkRuppertPlanarInput::PlanarGraph& graph, vtkRuppertSizeField& sizeField, ruppert::MeshOptions& options)
{
  const char* arrayName = filter->GetSizeArrayName();
  const bool named = arrayName && *arrayName;
  if (sizeInput && !named)
  {
    vtkErrorWithObjectMacro(filter, "a SizeField dataset is connected but SizeArrayName names none of its arrays");
    return false;
  }
  if (!named || !filter->GetRefine())
  {
    return true; // no size field (without refinement it would ask for nothing)
  }
  vtkSmartPointer<vtkDataSet> background = sizeInput;
  if (!background)
  {
    if (!input->GetPointData()->GetArray(arrayName))
    {
      vtkErrorWithObjectMacro(filter, "the input has no point array '" << arrayName << "' for the size field");
      return false;
    }
    // The input's constrained Delaunay triangulation over its convex hull,
    // the size array interpolated along and between the input lines.
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(input);
    auto triangulation = vtkSmartPointer<vtkRuppertMeshFilter>::New();
    triangulation->SetInputData(copy);
    triangulation->SetRefine(false);
    triangulation->SetDomain(vtkRuppertMeshFilter::CONVEX_HULL);
    triangulation->SetController(nullptr); // the input is whole already
    triangulation->SetPlane(filter->GetPlane());
    triangulation->SetPlanarityTolerance(filter->GetPlanarityTolerance());
    triangulation->Update();
    background = triangulation->GetOutput();
  }
  const std::string problem = sizeField.Build(background, arrayName);
  if (!problem.empty())
  {
    vtkErrorWithObjectMacro(filter, << problem);
    return false;
  }
  options.sizeField = [&sizeField, &graph](double u, double v) {
    double p[3];
    graph.frame.lift(u, v, p);
    return sizeField.Evaluate(p);
  };
  return true;
}

// Runs `work` (the engine, or the output grid), turning what it throws into
// the filter's one error line (an abort: a debug line only). False when it
// threw.
template <class Work>
bool reportFailures(vtkRuppertMeshFilter* filter, Work&& work)
{
  try
  {
    work();
    return true;
  }
  catch (const ruppert::InputError& error)
  {
    vtkErrorWithObjectMacro(filter, << error.what());
  }
  catch (const ruppert::Aborted&)
  {
    vtkDebugWithObjectMacro(filter, "aborted, empty output");
  }
  catch (const std::bad_alloc&)
  {
    // Building the output grid (the engine reports its own).
    vtkErrorWithObjectMacro(filter,
      "out of memory while building the output grid; ask for fewer triangles (larger area or edge "
      "bounds, a lower angle bound) or free memory");
  }
  catch (const std::exception& error)
  {
    vtkErrorWithObjectMacro(filter, "meshing failed: " << error.what());
  }
  filter->SetProgressText(nullptr);
  return false;
}

// What refinement gives: the mesh, and under MPI in parts this rank's part
// (rankPart, inParts set; its mesh moved into `mesh`).
struct Refined
{
  ruppert::MeshOutput mesh;
  ruppert::RankPart rankPart;
  bool inParts = false;
};

// 4. The engine's refinement, with the TraceFile written around it. With
// `partsController` (under MPI) a large mesh is refined in parts, every rank
// its own (ParallelMesher.h), the engine's exchanges on the controller; the
// engine decides whether the mesh is large enough for that.
bool refine(vtkRuppertMeshFilter* filter, const vtkRuppertPlanarInput::PlanarGraph& graph,
  ruppert::MeshOptions& options, vtkMultiProcessController* partsController, Refined& refined)
{
  // TraceFile: the serial engine's samples as CSV rows. Under MPI every rank
  // meshes the same input, so the first rank alone writes the file.
  vtkRuppertTraceFile trace;
  const char* traceFile = filter->GetTraceFile();
  vtkMultiProcessController* controller = filter->GetController();
  const bool traced = traceFile && *traceFile && (!controller || controller->GetLocalProcessId() == 0);
  if (traced)
  {
    const std::string problem = trace.Open(traceFile);
    if (!problem.empty())
    {
      vtkErrorWithObjectMacro(filter, << problem);
      return false;
    }
    options.trace = trace.Callback();
  }
  const bool quadratic = filter->GetQuadraticTriangles();
  if (!reportFailures(filter, [&] {
        if (partsController && !quadratic)
        {
          refined.inParts = ruppert::generateMeshOfRank(
            graph.input, options, vtkRuppertDistributed::partExchange(partsController), refined.rankPart);
        }
        if (refined.inParts)
        {
          refined.mesh = std::move(refined.rankPart.mesh);
        }
        else
        {
          refined.mesh = ruppert::generateMesh(graph.input, options);
        }
      }))
  {
    return false;
  }
  options.trace = nullptr; // the trace is the refinement's; nothing below adds to it
  if (traced)
  {
    const std::string problem = trace.Close();
    if (!problem.empty())
    {
      vtkErrorWithObjectMacro(filter, << problem);
      return false;
    }
  }
  return true;
}

// A mesh input (vtkRuppertMeshInput.h): its conversion to a PSLG, and once
// the plane is known its points there (projected once, for every step
// below), its triangles located there (the area field and the fields'
// transfer) and its area.
struct MeshInputState
{
  vtkRuppertMeshInput::Conversion conversion;
  std::vector<double> uv;
  std::unique_ptr<ruppert::TriangleValueLookup> triangles;
  double area = 0.0;
};

// Mesh input, step 0: what the cells mean (MeshInput) and, for a mesh, its
// PSLG; otherwise the polydata is the PSLG (an unstructured grid's cells as
// polydata). The cells are walked once.
bool readInputCells(vtkRuppertMeshFilter* filter, vtkPointSet* input, bool gridInput, MeshInputState& mesh,
  vtkSmartPointer<vtkPolyData>& pslg, bool& meshInput)
{
  return reportGraphErrors(filter, [&] {
    const auto start = std::chrono::steady_clock::now();
    const vtkRuppertMeshInput::InputCells cells = vtkRuppertMeshInput::readCells(input);
    const int mode = vtkRuppertMeshInput::resolveMode(cells, input, filter->GetMeshInput(), gridInput);
    meshInput = mode != vtkRuppertMeshFilter::CONSTRAIN_EDGES;
    if (!meshInput)
    {
      pslg = vtkRuppertMeshInput::asPolyData(input, cells);
      return;
    }
    mesh.conversion =
      vtkRuppertMeshInput::convert(input, cells, mode, filter->GetRegionArrayName(), filter->GetAreaArrayName());
    pslg = mesh.conversion.pslg;
    vtkDebugWithObjectMacro(filter, "mesh input: " << mesh.conversion.cells2d << " cells, "
      << mesh.conversion.constraints << " constraints, " << mesh.conversion.regions << " regions, read in "
      << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s");
  });
}

// Mesh input, once the plane is known: the region seeds of the cells,
// projected like the points; the input's points in the plane; the fold
// check; the cells' area; their triangles located in the plane.
bool placeMeshInputInPlane(
  vtkRuppertMeshFilter* filter, vtkPointSet* input, vtkRuppertPlanarInput::PlanarGraph& graph, MeshInputState& mesh)
{
  return reportGraphErrors(filter, [&] {
    const vtkRuppertMeshInput::Conversion& conversion = mesh.conversion;
    vtkRuppertPlanarInput::collectSeedPoints(conversion.seeds, graph.frame, graph.input);
    mesh.uv = vtkRuppertMeshInput::planeCoordinates(input, graph.frame);
    mesh.area = vtkRuppertMeshInput::checkCells(conversion, mesh.uv);
    mesh.triangles = std::make_unique<ruppert::TriangleValueLookup>(mesh.uv.data(), mesh.uv.size() / 2,
      conversion.triangles.data(), conversion.triangles.size() / 3,
      conversion.triangleBound.empty() ? nullptr : conversion.triangleBound.data());
  });
}

// Mesh input: the domain is the union of the cells (the faces holding their
// seeds); the size field is linear in the input's own triangles unless a
// SizeField dataset is connected.
bool meshInputOptions(vtkRuppertMeshFilter* filter, vtkPointSet* input,
  const vtkRuppertMeshInput::Conversion& conversion, ruppert::MeshOptions& options, vtkDataSet*& sizeInput)
{
  options.domain = ruppert::DomainMode::Interior;
  options.holes = ruppert::HoleRule::RegionSeedsOnly;
  const char* sizeArray = filter->GetSizeArrayName();
  if (!sizeInput && sizeArray && *sizeArray)
  {
    if (!input->GetPointData()->GetArray(sizeArray))
    {
      vtkErrorWithObjectMacro(filter, "the input has no point array '" << sizeArray << "' for the size field");
      return false;
    }
    sizeInput = conversion.triangulated;
  }
  return true;
}

// Mesh input: the mesh covers the union of the cells; cells that overlap
// without sharing an edge add up to more than that union.
bool coversTheCells(vtkRuppertMeshFilter* filter, const ruppert::MeshOutput& mesh, double inputArea)
{
  const double meshArea = vtkRuppertMeshInput::triangleArea(mesh.points, mesh.triangles);
  if (std::abs(meshArea - inputArea) > 1e-9 * inputArea)
  {
    vtkErrorWithObjectMacro(filter,
      "cells overlap: their areas add up to " << inputArea << " but they cover " << meshArea << " of the plane");
    return false;
  }
  return true;
}

} // namespace

vtkCxxSetObjectMacro(vtkRuppertMeshFilter, Controller, vtkMultiProcessController);

// Every property's default is MeshOptionTable.h's, and every clamped
// setter clamps to its range: the tool, the plugin and ruppertmesh read the
// same table.
vtkRuppertMeshFilter::vtkRuppertMeshFilter()
{
  namespace option = ruppert::option;
  this->Plane = static_cast<int>(option::Plane.defaultValue);
  this->PlanarityTolerance = static_cast<double>(option::PlanarityTolerance.defaultValue);
  this->MinimumAngle = static_cast<double>(option::MinAngle.defaultValue);
  this->MaximumArea = static_cast<double>(option::MaxArea.defaultValue);
  this->MaximumEdgeLength = static_cast<double>(option::MaxEdge.defaultValue);
  this->MaximumSteinerPoints = static_cast<vtkIdType>(option::MaxSteiner.defaultValue);
  this->Domain = static_cast<int>(option::Domain.defaultValue);
  this->HoleDetection = static_cast<int>(option::HoleRule.defaultValue);
  this->SteinerPlacement = static_cast<int>(option::Placement.defaultValue);
  this->MaximumAngle = static_cast<double>(option::MaxAngle.defaultValue);
  this->SegmentSplitting = static_cast<int>(option::SegmentSplitting.defaultValue);
  this->SmoothingIterations = static_cast<int>(option::Smooth.defaultValue);
  this->NumberOfThreads = static_cast<int>(option::Threads.defaultValue);
  this->MaximumMemory = static_cast<double>(option::MaxMemory.defaultValue);
  this->ConformingSegments = option::Conforming.defaultValue != 0.0;
  this->RelocateSteinerPoints = option::Relocate.defaultValue != 0.0;
  this->Coarsen = option::Coarsen.defaultValue != 0.0;
  this->OffCenters = option::OffCenters.defaultValue != 0.0;
  this->QuadraticTriangles = option::Quadratic.defaultValue != 0.0;
  this->Refine = option::Refine.defaultValue != 0.0;
  this->MeshInput = static_cast<int>(option::MeshInput.defaultValue);
  this->SetNumberOfInputPorts(3);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

namespace
{
namespace option = ruppert::option;
} // namespace

template <typename T>
void vtkRuppertMeshFilter::SetClamped(T& property, T value, const ruppert::OptionSpec& spec)
{
  const T clamped = static_cast<T>(option::clampToRange(spec, static_cast<double>(value)));
  if (property != clamped)
  {
    property = clamped;
    this->Modified();
  }
}

void vtkRuppertMeshFilter::SetPlane(int value)
{
  this->SetClamped(this->Plane, value, option::Plane);
}

void vtkRuppertMeshFilter::SetPlanarityTolerance(double value)
{
  this->SetClamped(this->PlanarityTolerance, value, option::PlanarityTolerance);
}

void vtkRuppertMeshFilter::SetMinimumAngle(double value)
{
  this->SetClamped(this->MinimumAngle, value, option::MinAngle);
}

void vtkRuppertMeshFilter::SetMaximumArea(double value)
{
  this->SetClamped(this->MaximumArea, value, option::MaxArea);
}

void vtkRuppertMeshFilter::SetMaximumEdgeLength(double value)
{
  this->SetClamped(this->MaximumEdgeLength, value, option::MaxEdge);
}

void vtkRuppertMeshFilter::SetMaximumSteinerPoints(vtkIdType value)
{
  this->SetClamped(this->MaximumSteinerPoints, value, option::MaxSteiner);
}

void vtkRuppertMeshFilter::SetDomain(int value)
{
  this->SetClamped(this->Domain, value, option::Domain);
}

void vtkRuppertMeshFilter::SetHoleDetection(int value)
{
  this->SetClamped(this->HoleDetection, value, option::HoleRule);
}

void vtkRuppertMeshFilter::SetSteinerPlacement(int value)
{
  this->SetClamped(this->SteinerPlacement, value, option::Placement);
}

void vtkRuppertMeshFilter::SetMaximumAngle(double value)
{
  this->SetClamped(this->MaximumAngle, value, option::MaxAngle);
}

void vtkRuppertMeshFilter::SetSegmentSplitting(int value)
{
  this->SetClamped(this->SegmentSplitting, value, option::SegmentSplitting);
}

void vtkRuppertMeshFilter::SetSmoothingIterations(int value)
{
  this->SetClamped(this->SmoothingIterations, value, option::Smooth);
}

void vtkRuppertMeshFilter::SetNumberOfThreads(int value)
{
  this->SetClamped(this->NumberOfThreads, value, option::Threads);
}

void vtkRuppertMeshFilter::SetMaximumMemory(double value)
{
  this->SetClamped(this->MaximumMemory, value, option::MaxMemory);
}

void vtkRuppertMeshFilter::SetMeshInput(int value)
{
  this->SetClamped(this->MeshInput, value, option::MeshInput);
}

vtkRuppertMeshFilter::~vtkRuppertMeshFilter()
{
  this->SetRegionArrayName(nullptr);
  this->SetAreaArrayName(nullptr);
  this->SetSizeArrayName(nullptr);
  this->SetTraceFile(nullptr);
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

const char* vtkRuppertMeshFilter::GetSteinerPlacementAsString()
{
  return ruppert::toString(static_cast<ruppert::SteinerPlacement>(this->SteinerPlacement));
}

int vtkRuppertMeshFilter::GetAppliedSteinerPlacement()
{
  // OffCenters Off meant "circumcenters instead of off-centers" before
  // SteinerPlacement existed; it still means circumcenters.
  return !this->OffCenters ? CIRCUMCENTER : this->SteinerPlacement;
}

const char* vtkRuppertMeshFilter::GetDomainAsString()
{
  return ruppert::toString(static_cast<ruppert::DomainMode>(this->Domain));
}

int vtkRuppertMeshFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  // The output port needs nothing here: vtkUnstructuredGridAlgorithm declares
  // a vtkUnstructuredGrid, which the executive creates.
  switch (port)
  {
    case 0:
      // The PSLG to mesh (a vtkPolyData's lines, polygons and vertices:
      // vtkRuppertPlanarInput.cxx), or a mesh to refine (a vtkPolyData or
      // vtkUnstructuredGrid: vtkRuppertMeshInput.cxx), or a tree of them,
      // a region a leaf (vtkRuppertBlockInput.h): taken whole, so the
      // executive does not run the filter on each leaf. Required.
      info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
      for (const char* type : { "vtkPolyData", "vtkUnstructuredGrid", "vtkMultiBlockDataSet", "vtkPartitionedDataSet",
             "vtkPartitionedDataSetCollection" })
      {
        info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), type);
      }
      return 1;
    case 1:
      // Seeds: only points are read, so any point set will do.
      info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
      info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
      return 1;
    case 2:
      // SizeField: a background probed at triangle centroids, any dataset.
      info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
      info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
      return 1;
    default:
      return 0;
  }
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
  const ValidWhenEmpty validWhenEmpty{ output };
  // The inputs as FillInputPortInformation declares them; a composite
  // input's leaves as one grid, a region each (a bad leaf is this rank's
  // problem, reported on every rank under MPI).
  vtkSmartPointer<vtkPointSet> input = vtkPointSet::GetData(inputVector[0], 0);
  std::string blockProblem;
  if (auto* blocks = vtkCompositeDataSet::GetData(inputVector[0], 0))
  {
    try
    {
      input = vtkRuppertBlockInput::combineBlocks(blocks, this->RegionArrayName);
    }
    catch (const vtkRuppertPlanarInput::GraphError& error)
    {
      blockProblem = error.message;
      input = nullptr;
    }
  }
  vtkPointSet* seeds = optionalInput<vtkPointSet>(inputVector, 1);
  vtkDataSet* sizeInput = optionalInput<vtkDataSet>(inputVector, 2);
  const RequestedPiece requested(outInfo);
  const int pieces = requested.pieces, piece = requested.piece, ghostLevels = requested.ghostLevels;

  if (vtkRuppertDistributed::isDistributed(this->Controller, pieces))
  {
    this->MeshAcrossRanks(input, seeds, sizeInput, piece, pieces, ghostLevels, output, blockProblem);
    return 1;
  }
  if (!blockProblem.empty())
  {
    vtkErrorMacro(<< blockProblem);
    return 1;
  }
  // One process: the whole input came in (RequestUpdateExtent asked for
  // it); a piece request on the output gets its part of the whole mesh.
  if (!input)
  {
    vtkErrorMacro("needs a vtkPolyData, vtkUnstructuredGrid or composite (multiblock) input of them");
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

void vtkRuppertMeshFilter::MeshAcrossRanks(vtkPointSet* input, vtkPointSet* seeds, vtkDataSet* sizeInput,
  int piece, int pieces, int ghostLevels, vtkUnstructuredGrid* output, const std::string& inputProblem)
{
  // Under MPI (see vtkRuppertDistributed.h): gather the pieces, mesh the
  // same whole input on every rank, agree on success, keep this rank's part.
  // Every rank makes the same collective calls in the same order whatever
  // happens, so an error on one rank cannot leave the others waiting.
  // An unstructured grid piece is gathered as polydata (its 2D cells as
  // polygons); whether any rank had one is agreed on, so that MeshInput Auto
  // refines the whole as it would one grid. A 3D cell is one rank's error,
  // reported on every rank below.
  std::string pieceProblem = inputProblem;
  vtkSmartPointer<vtkPolyData> piecePoly;
  if (input && pieceProblem.empty())
  {
    try
    {
      // readCells is the 3D cell check too.
      piecePoly = vtkRuppertMeshInput::asPolyData(input, vtkRuppertMeshInput::readCells(input));
    }
    catch (const vtkRuppertPlanarInput::GraphError& error)
    {
      pieceProblem = error.message;
      piecePoly = nullptr;
    }
  }
  const bool gridPiece = vtkUnstructuredGrid::SafeDownCast(input) && input->GetNumberOfCells() > 0;
  const bool gridInput = !vtkRuppertDistributed::firstFailure(this->Controller, gridPiece ? "grid" : "").empty();
  vtkSmartPointer<vtkPolyData> wholeInput = vtkRuppertDistributed::gatherPolyData(this->Controller, piecePoly);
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
    bool ok = false;
    if (!pieceProblem.empty())
    {
      vtkErrorMacro(<< pieceProblem);
    }
    else
    {
      ok = this->MeshWhole(
        wholeInput, seedPoints, wholeSize, whole, this->Controller, ghostLevels, &meshedInParts, gridInput);
    }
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
    return;
  }
  if (!first.empty())
  {
    vtkErrorMacro("meshing failed on " << first);
    return;
  }
  if (meshedInParts)
  {
    output->ShallowCopy(whole); // this rank's part already
  }
  else
  {
    vtkRuppertDistributed::keepPiece(whole, piece, pieces, ghostLevels, output);
  }
}

namespace
{

// Mesh input with an AreaArray: the area field, the bound of the cell
// holding the point (in the plane, the engine's coordinates), queried by the
// engine's threads at once (TriangleValueLookup.h). No field when no cell
// has a bound. The lookup must outlive the refinement.
void setUpAreaField(const MeshInputState& mesh, ruppert::MeshOptions& options)
{
  const std::vector<double>& bounds = mesh.conversion.triangleBound;
  if (std::none_of(bounds.begin(), bounds.end(), [](double b) { return b > 0.0; }))
  {
    return;
  }
  const ruppert::TriangleValueLookup* field = mesh.triangles.get();
  options.areaField = [field](double u, double v) { return (*field)(u, v); };
}

} // namespace

bool vtkRuppertMeshFilter::MeshWhole(vtkPointSet* input, vtkPointSet* seeds, vtkDataSet* sizeInput,
  vtkUnstructuredGrid* output, vtkMultiProcessController* partsController, int ghostLevels, bool* meshedInParts,
  bool gridInput)
{
  output->Initialize();

  // What the input's 2D cells mean (MeshInput): a mesh becomes a PSLG whose
  // constrained Delaunay triangulation is that mesh (vtkRuppertMeshInput.h);
  // otherwise the polydata is the PSLG.
  MeshInputState mesh;
  vtkSmartPointer<vtkPolyData> pslg;
  bool meshInput = false;
  if (!readInputCells(this, input, gridInput, mesh, pslg, meshInput))
  {
    return false;
  }

  // The input's PSLG and seeds in the plane.
  vtkRuppertPlanarInput::PlanarGraph graph;
  if (!collectInput(this, pslg, seeds, graph))
  {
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
  if (meshInput && !placeMeshInputInPlane(this, input, graph, mesh))
  {
    return false;
  }

  // What the engine is asked for: the properties, the size field, and the
  // pipeline's progress and abort.
  ruppert::MeshOptions options = engineOptions(this, pslg);
  if (meshInput)
  {
    // The whole mesh on every rank (its fields are carried from the whole
    // input), each keeping its piece.
    partsController = nullptr;
    if (!meshInputOptions(this, input, mesh.conversion, options, sizeInput))
    {
      return false;
    }
    setUpAreaField(mesh, options);
  }
  vtkRuppertSizeField sizeField;
  if (!setUpSizeField(this, pslg, sizeInput, graph, sizeField, options))
  {
    return false;
  }
  options.progress = [this](double fraction, const char* phase) {
    this->SetProgressText(phase);
    this->UpdateProgress(std::min(1.0, std::max(0.0, fraction)));
    return !this->CheckAbort();
  };

  // The refinement (the engine does all the geometry).
  Refined refined;
  if (!refine(this, graph, options, partsController, refined))
  {
    return false;
  }
  if (meshedInParts)
  {
    *meshedInParts = refined.inParts;
  }
  for (const std::string& warning : refined.mesh.warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (meshInput && !coversTheCells(this, refined.mesh, mesh.area))
  {
    return false;
  }

  // The output grid. Carrying point data over may run the engine once more
  // (the input's own triangulation); an abort there also leaves an empty
  // output.
  const bool filled = reportFailures(this, [&] {
    vtkRuppertOutputGrid::fillGrid(refined.mesh, graph, pslg, options, output);
    if (meshInput)
    {
      const auto start = std::chrono::steady_clock::now();
      const std::size_t missed =
        vtkRuppertMeshInput::transferFields(input, mesh.conversion, *mesh.triangles, graph.frame, output);
      vtkDebugMacro("mesh input: fields carried over in "
        << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s; " << missed
        << " point(s) or centroid(s) in no input triangle (the closest one used)");
    }
  });
  if (!filled)
  {
    output->Initialize();
  }
  if (refined.inParts)
  {
    // Collective, so every rank takes part, filled or not.
    vtkRuppertDistributed::finishRankPart(partsController, refined.rankPart, ghostLevels, output);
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
  os << indent << "SteinerPlacement: " << this->GetSteinerPlacementAsString() << "\n";
  os << indent << "RelocateSteinerPoints: " << (this->RelocateSteinerPoints ? "On" : "Off") << "\n";
  os << indent << "Coarsen: " << (this->Coarsen ? "On" : "Off") << "\n";
  os << indent << "OffCenters: " << (this->OffCenters ? "On" : "Off") << "\n";
  os << indent << "MaximumAngle: " << this->MaximumAngle << "\n";
  os << indent << "TraceFile: " << (this->TraceFile && *this->TraceFile ? this->TraceFile : "(none)") << "\n";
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
  os << indent << "MeshInput: " << ruppert::option::choiceName(ruppert::option::MeshInput, this->MeshInput) << "\n";
  os << indent << "RegionArrayName: "
     << (this->RegionArrayName && *this->RegionArrayName ? this->RegionArrayName : "(none)") << "\n";
  os << indent << "AreaArrayName: " << (this->AreaArrayName && *this->AreaArrayName ? this->AreaArrayName : "(none)")
     << "\n";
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
