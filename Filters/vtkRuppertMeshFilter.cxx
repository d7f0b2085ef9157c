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
#include "vtkRuppertDistributed.h"
#include "vtkRuppertOutputGrid.h"
#include "vtkRuppertPlanarInput.h"
#include "vtkRuppertPointData.h"
#include "vtkRuppertQuadraticTriangles.h"
#include "vtkRuppertSizeField.h"
#include "vtkRuppertTraceFile.h"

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
  this->OffCenters = option::OffCenters.defaultValue != 0.0;
  this->QuadraticTriangles = option::Quadratic.defaultValue != 0.0;
  this->Refine = option::Refine.defaultValue != 0.0;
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

vtkRuppertMeshFilter::~vtkRuppertMeshFilter()
{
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
  options.placement = static_cast<ruppert::SteinerPlacement>(this->GetAppliedSteinerPlacement());
  options.relocateSteinerPoints = this->RelocateSteinerPoints;
  options.maxAngleDegrees = this->MaximumAngle; // the engine refuses (0, 60] with one line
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

  // TraceFile: the serial engine's samples as CSV rows. Under MPI every rank
  // meshes the same input, so the first rank alone writes the file.
  vtkRuppertTraceFile trace;
  const bool traced = this->TraceFile && *this->TraceFile &&
    (!this->Controller || this->Controller->GetLocalProcessId() == 0);
  if (traced)
  {
    const std::string problem = trace.Open(this->TraceFile);
    if (!problem.empty())
    {
      vtkErrorMacro(<< problem);
      return false;
    }
    options.trace = trace.Callback();
  }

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
  options.trace = nullptr; // the trace is the refinement's; nothing below adds to it
  if (traced)
  {
    const std::string problem = trace.Close();
    if (!problem.empty())
    {
      vtkErrorMacro(<< problem);
      return false;
    }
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
  const bool filled = meshOrReport([&] { vtkRuppertOutputGrid::fillGrid(mesh, graph, input, options, output); });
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
  os << indent << "SteinerPlacement: " << this->GetSteinerPlacementAsString() << "\n";
  os << indent << "RelocateSteinerPoints: " << (this->RelocateSteinerPoints ? "On" : "Off") << "\n";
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
