// vtkRuppertOutputGrid.cxx — see the header.
#include "vtkRuppertOutputGrid.h"

#include "vtkRuppertAdoptedArrays.h"
#include "vtkRuppertPointData.h"
#include "vtkRuppertTriangleQuality.h"

#include "MeshStatisticTable.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellTypes.h"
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
#include "vtkVersionMacros.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace vtkRuppertOutputGrid
{

namespace
{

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

template <typename IdArray>
vtkSmartPointer<IdArray> triangleOffsets(vtkIdType count)
{
  using Id = typename IdArray::ValueType;
  auto offsets = vtkSmartPointer<IdArray>::New();
  offsets->SetNumberOfValues(count + 1);
  Id* offset = offsets->GetPointer(0);
  for (vtkIdType t = 0; t <= count; ++t)
  {
    offset[t] = static_cast<Id>(3 * t);
  }
  return offsets;
}

// The triangles as a vtkCellArray, offsets 0, 3, 6, ... When the ids fit in
// 32 bits (half the memory of vtkIdType's) the engine's triangles are the
// connectivity as they are: the array adopts their buffer, no copy. Larger
// meshes get 64-bit ids. `triangles` is left empty.
vtkSmartPointer<vtkCellArray> triangleCells(std::vector<std::uint32_t>& triangles)
{
  const vtkIdType count = static_cast<vtkIdType>(triangles.size() / 3);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  if (3 * count < static_cast<vtkIdType>(std::numeric_limits<std::int32_t>::max()))
  {
    auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
    vtkRuppertAdoptedArrays::adopt(triangles, connectivity.Get());
    cells->SetData(triangleOffsets<vtkTypeInt32Array>(count), connectivity);
    return cells;
  }
  auto connectivity = vtkSmartPointer<vtkTypeInt64Array>::New();
  connectivity->SetNumberOfValues(3 * count);
  std::copy(triangles.begin(), triangles.end(), connectivity->GetPointer(0));
  release(triangles);
  cells->SetData(triangleOffsets<vtkTypeInt64Array>(count), connectivity);
  return cells;
}

// The grid's distinct cell types, known to be triangles only, recorded as
// VTK 9.2 caches them (until its types array next changes): it works them
// out on the first GetDistinctCellTypesArray() by inserting every cell's
// type into a std::set, about 1000 instructions a cell — which its XML
// writer, among others, asks for (14% of ruppert-mesh's instructions for a
// .vtu of 100 k triangles). The cache is protected; a pointer to the
// members, formed in a derived class, reaches them on any grid.
struct DistinctCellTypesCache : vtkUnstructuredGrid
{
  static void setAllOfType(vtkUnstructuredGrid* grid, unsigned char type)
  {
#if VTK_MAJOR_VERSION == 9 && VTK_MINOR_VERSION == 2
    vtkSmartPointer<vtkCellTypes> vtkUnstructuredGrid::*distinct = &DistinctCellTypesCache::DistinctCellTypes;
    vtkMTimeType vtkUnstructuredGrid::*updated = &DistinctCellTypesCache::DistinctCellTypesUpdateMTime;
    vtkUnsignedCharArray* types = grid->GetCellTypesArray();
    if (!types || types->GetNumberOfValues() == 0)
    {
      return;
    }
    auto cellTypes = vtkSmartPointer<vtkCellTypes>::New();
    cellTypes->InsertNextType(type);
    grid->*distinct = cellTypes;
    grid->*updated = types->GetMTime();
#else
    (void)grid;
    (void)type;
#endif
  }
};

// The per-triangle measures (vtkRuppertTriangleQuality.h), reading the
// corners from the cell array just made and the engine's plane coordinates,
// each array written once.
void addQualityArrays(vtkCellArray* cells, const std::vector<double>& points, vtkCellData* cellData)
{
  const vtkIdType count = cells->GetNumberOfCells();
  auto minAngle = namedDoubleArray("MinAngle", count);
  auto maxAngle = namedDoubleArray("MaxAngle", count);
  auto area = namedDoubleArray("Area", count);
  auto radiusEdge = namedDoubleArray("RadiusEdgeRatio", count);
  const vtkRuppertTriangleQuality::Measures out{ minAngle->GetPointer(0), maxAngle->GetPointer(0),
    area->GetPointer(0), radiusEdge->GetPointer(0) };
  if (auto* ids32 = vtkTypeInt32Array::FastDownCast(cells->GetConnectivityArray()))
  {
    vtkRuppertTriangleQuality::measureTriangles(ids32->GetPointer(0), count, points.data(), out);
  }
  else
  {
    auto* ids64 = vtkTypeInt64Array::FastDownCast(cells->GetConnectivityArray());
    vtkRuppertTriangleQuality::measureTriangles(ids64->GetPointer(0), count, points.data(), out);
  }
  cellData->AddArray(minAngle);
  cellData->AddArray(maxAngle);
  cellData->AddArray(area);
  cellData->AddArray(radiusEdge);
}

// Region: the engine's attribute per triangle (0 past its array's end). The
// engine's array is adopted when it holds any other value than +0. Without
// regions every value is +0: the array is then calloc's, whose pages the
// kernel backs with memory only when they are written (reading them maps one
// shared page of zeros), so the 8 bytes per triangle cost no memory.
vtkSmartPointer<vtkDoubleArray> regionArray(std::vector<double>& region, vtkIdType count)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName("Region");
  const bool zeros = std::all_of(
    region.begin(), region.end(), [](double value) { return value == 0.0 && !std::signbit(value); });
  if (!zeros && region.size() == static_cast<std::size_t>(count))
  {
    vtkRuppertAdoptedArrays::adopt(region, array.Get());
    return array;
  }
  if (count == 0)
  {
    return array;
  }
  void* values = std::calloc(static_cast<std::size_t>(count), sizeof(double));
  if (!values)
  {
    throw std::bad_alloc();
  }
  if (!zeros)
  {
    std::copy(region.begin(), region.begin() + std::min(region.size(), static_cast<std::size_t>(count)),
      static_cast<double*>(values));
  }
  array->SetArray(static_cast<double*>(values), count, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  release(region);
  return array;
}

// VertexKind: the engine's kinds adopted (an 8-bit enum, the unsigned chars
// VTK writes), VertexKind::Input past their end.
vtkSmartPointer<vtkUnsignedCharArray> vertexKindArray(std::vector<ruppert::VertexKind>& kinds, vtkIdType count)
{
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetName("VertexKind");
  kinds.resize(static_cast<std::size_t>(count), ruppert::VertexKind::Input);
  vtkRuppertAdoptedArrays::adopt(kinds, array.Get());
  return array;
}

// The engine's working memory, freed when it returned, back to the system
// before the grid is allocated (glibc keeps freed blocks below its mmap
// threshold in its heap: about 10 bytes per triangle after a run).
void returnFreedMemory()
{
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

// Gives the memory of the whole pages of `values` before `end` back to the
// system while the vector lives on (Linux: madvise; those values then read
// as 0). For a large vector read once, front to back, whose memory should
// not wait for the end of the pass to be reused.
void releasePagesBefore(std::vector<double>& values, std::size_t end)
{
#if defined(__linux__)
  static const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const std::uintptr_t from = (reinterpret_cast<std::uintptr_t>(values.data()) + page - 1) / page * page;
  const std::uintptr_t to = reinterpret_cast<std::uintptr_t>(values.data() + end) / page * page;
  if (to > from)
  {
    madvise(reinterpret_cast<void*>(from), to - from, MADV_DONTNEED);
  }
#else
  (void)values;
  (void)end;
#endif
}

// The vertices in 3D: input vertices are the input's points themselves (no
// round trip through the plane coordinates); Steiner points are lifted from
// the plane. `planar` is consumed: its pages are given back as the pass goes
// (every 1 MB), so that the 3D points do not come on top of the 2D ones.
vtkSmartPointer<vtkPoints> liftedPoints(std::vector<double>& planar,
  const vtkRuppertPlanarInput::PlaneFrame& frame, vtkPolyData* input, const vtkIdType* vertexInputIds)
{
  const vtkIdType vertexCount = static_cast<vtkIdType>(planar.size() / 2);
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(vertexCount);
  double* xyz = coordinates->GetPointer(0);
  constexpr vtkIdType kVerticesPerRelease = 65536; // 1 MB of plane coordinates
  for (vtkIdType v = 0; v < vertexCount; ++v)
  {
    double* p = xyz + 3 * v;
    if (vertexInputIds[v] >= 0)
    {
      input->GetPoint(vertexInputIds[v], p);
    }
    else
    {
      frame.lift(planar[2 * v], planar[2 * v + 1], p);
    }
    if ((v + 1) % kVerticesPerRelease == 0)
    {
      releasePagesBefore(planar, 2 * static_cast<std::size_t>(v + 1));
    }
  }
  release(planar);
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  return points;
}

void addPlaneAndEdges(vtkFieldData* fieldData, const ruppert::MeshOutput& mesh,
  const vtkRuppertPlanarInput::PlaneFrame& frame)
{
  auto segmentEdges = vtkSmartPointer<vtkIdTypeArray>::New();
  segmentEdges->SetName("SegmentEdges");
  segmentEdges->SetNumberOfComponents(2);
  segmentEdges->SetNumberOfTuples(static_cast<vtkIdType>(mesh.segmentEdges.size() / 2));
  std::copy(mesh.segmentEdges.begin(), mesh.segmentEdges.begin() + 2 * segmentEdges->GetNumberOfTuples(),
    segmentEdges->GetPointer(0));
  fieldData->AddArray(segmentEdges);
  addVector(fieldData, "PlaneOrigin", frame.origin);
  addVector(fieldData, "PlaneAxisU", frame.axisU);
  addVector(fieldData, "PlaneAxisV", frame.axisV);
  addVector(fieldData, "PlaneNormal", frame.normal);
}

} // namespace

// Step 4: the mesh as a vtkUnstructuredGrid of triangles with its arrays,
// back in the input's plane in 3D. Each array is written once, straight into
// the VTK array that keeps it; the engine's triangles, regions and vertex
// kinds are adopted (no copy), and its plane coordinates are released after
// the last reader, so the grid comes on top of little more than itself.
void fillGrid(ruppert::MeshOutput& mesh, const vtkRuppertPlanarInput::PlanarGraph& graph,
  vtkPolyData* input, const ruppert::MeshOptions& options, vtkUnstructuredGrid* grid)
{
  returnFreedMemory();
  const vtkIdType vertexCount = static_cast<vtkIdType>(mesh.points.size() / 2);
  const vtkIdType triangleCount = static_cast<vtkIdType>(mesh.triangles.size() / 3);
  std::vector<vtkIdType> vertexInputIds = vtkRuppertPointData::inputIdsOfVertices(mesh, graph);

  const vtkSmartPointer<vtkCellArray> cells = triangleCells(mesh.triangles);
  grid->SetCells(VTK_TRIANGLE, cells);
  DistinctCellTypesCache::setAllOfType(grid, VTK_TRIANGLE);
  addQualityArrays(cells, mesh.points, grid->GetCellData());
  grid->GetCellData()->AddArray(regionArray(mesh.triangleRegion, triangleCount));

  // The input's arrays first: the filter's own (added after) win a name clash.
  vtkRuppertPointData::transferPointData(
    input->GetPointData(), graph, options, mesh, vertexInputIds, grid->GetPointData());
  grid->GetPointData()->AddArray(vertexKindArray(mesh.vertexKinds, vertexCount));
  grid->SetPoints(liftedPoints(mesh.points, graph.frame, input, vertexInputIds.data()));

  // Merged duplicates map to one vertex; it records the first input point.
  auto inputIds = vtkSmartPointer<vtkIdTypeArray>::New();
  inputIds->SetName("InputPointId");
  vtkRuppertAdoptedArrays::adopt(vertexInputIds, inputIds.Get());
  grid->GetPointData()->AddArray(inputIds);

  vtkFieldData* fieldData = grid->GetFieldData();
  // Room for every array at once (AddArray grows the list one by one).
  fieldData->AllocateArrays(static_cast<int>(ruppert::statisticTable().count) + 8);
  addStatistics(fieldData, mesh.stats, options);
  addRefusalPlaces(fieldData, mesh.stats, graph.frame);
  addPlaneAndEdges(fieldData, mesh, graph.frame);
}

} // namespace vtkRuppertOutputGrid
