// vtkRuppertQuadraticTriangles.cxx — see the header for the contract.
#include "vtkRuppertQuadraticTriangles.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace vtkRuppertQuadraticTriangles
{

namespace
{

// The steps of Convert.

// The corners, cell by cell, as a flat array: slot 3c + k holds corner k of
// cell c, and is also the edge (corner k, corner k+1 mod 3). False when a
// cell is not a VTK_TRIANGLE or names a point the grid does not have.
bool triangleCorners(vtkUnstructuredGrid* grid, std::vector<vtkIdType>& corners)
{
  const vtkIdType cellCount = grid->GetNumberOfCells();
  const vtkIdType pointCount = grid->GetNumberOfPoints();
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    if (grid->GetCellType(c) != VTK_TRIANGLE)
    {
      return false;
    }
  }
  corners.assign(static_cast<std::size_t>(3 * cellCount), 0);
  vtkCellArray* cells = grid->GetCells();
  vtkNew<vtkIdList> scratch;
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    cells->GetCellAtId(c, size, ids, scratch);
    for (int k = 0; k < 3; ++k)
    {
      if (ids[k] < 0 || ids[k] >= pointCount)
      {
        return false;
      }
      corners[static_cast<std::size_t>(3 * c + k)] = ids[k];
    }
  }
  return true;
}

// The mesh edges: mid-edge node e (id pointCount + e) is on the edge
// (low[e], high[e]), low < high.
struct Edges
{
  std::vector<vtkIdType> low;
  std::vector<vtkIdType> high;
};

// Numbers the edges of the triangles `corners` and gives the quadratic
// cells' connectivity: 3 corners, then the mid-edge nodes of the edges
// (0,1), (1,2), (2,0). The edge map files every slot under the smaller id
// of its edge (a counting sort into one flat array) and sorts each vertex's
// bucket by the larger id: equal (smaller, larger) pairs are one edge, and
// the edges come numbered by smaller, then larger id. The buckets are freed
// on return, before the caller builds the new arrays.
Edges numberEdges(const std::vector<vtkIdType>& corners, vtkIdType pointCount, vtkIdTypeArray* connectivity)
{
  const std::size_t slots = corners.size();
  const vtkIdType cellCount = static_cast<vtkIdType>(slots / 3);
  auto edgeEnds = [&](std::size_t slot) {
    const std::size_t cell = slot / 3;
    const vtkIdType a = corners[slot];
    const vtkIdType b = corners[3 * cell + (slot % 3 + 1) % 3];
    return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
  };
  std::vector<vtkIdType> bucketStart(static_cast<std::size_t>(pointCount) + 1, 0);
  for (std::size_t s = 0; s < slots; ++s)
  {
    ++bucketStart[static_cast<std::size_t>(edgeEnds(s).first) + 1];
  }
  for (std::size_t v = 0; v < static_cast<std::size_t>(pointCount); ++v)
  {
    bucketStart[v + 1] += bucketStart[v];
  }
  // (larger id, slot) per slot, bucketed by the smaller id.
  std::vector<std::pair<vtkIdType, vtkIdType>> bucketed(slots);
  {
    std::vector<vtkIdType> cursor(bucketStart.begin(), bucketStart.end() - 1);
    for (std::size_t s = 0; s < slots; ++s)
    {
      const auto ends = edgeEnds(s);
      bucketed[static_cast<std::size_t>(cursor[static_cast<std::size_t>(ends.first)]++)] = {
        ends.second, static_cast<vtkIdType>(s)
      };
    }
  }

  connectivity->SetNumberOfValues(6 * cellCount);
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    for (int k = 0; k < 3; ++k)
    {
      connectivity->SetValue(6 * c + k, corners[static_cast<std::size_t>(3 * c + k)]);
    }
  }
  Edges edges;
  edges.low.reserve(slots / 2 + 2);
  edges.high.reserve(slots / 2 + 2);
  for (std::size_t v = 0; v < static_cast<std::size_t>(pointCount); ++v)
  {
    const auto first = bucketed.begin() + bucketStart[v];
    const auto last = bucketed.begin() + bucketStart[v + 1];
    std::sort(first, last);
    for (auto entry = first; entry != last; ++entry)
    {
      if (entry == first || entry->first != (entry - 1)->first)
      {
        edges.low.push_back(static_cast<vtkIdType>(v));
        edges.high.push_back(entry->first);
      }
      const vtkIdType slot = entry->second;
      const vtkIdType node = pointCount + static_cast<vtkIdType>(edges.low.size()) - 1;
      connectivity->SetValue(6 * (slot / 3) + 3 + slot % 3, node);
    }
  }
  return edges;
}

// Points: the corners as they were, then the edge midpoints.
vtkSmartPointer<vtkPoints> withMidEdgePoints(vtkPoints* oldPoints, vtkIdType pointCount, const Edges& edges)
{
  const vtkIdType edgeCount = static_cast<vtkIdType>(edges.low.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(pointCount + edgeCount);
  for (vtkIdType v = 0; v < pointCount; ++v)
  {
    double p[3];
    oldPoints->GetPoint(v, p);
    points->SetPoint(v, p);
  }
  for (vtkIdType e = 0; e < edgeCount; ++e)
  {
    double a[3];
    double b[3];
    oldPoints->GetPoint(edges.low[static_cast<std::size_t>(e)], a);
    oldPoints->GetPoint(edges.high[static_cast<std::size_t>(e)], b);
    const double mid[3] = { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) };
    points->SetPoint(pointCount + e, mid);
  }
  return points;
}

// Point data: the corners copied, the mid-edge nodes halfway along their
// edge; then the arrays VTK does not interpolate and the filter's VertexKind
// get their mid-edge values.
vtkSmartPointer<vtkPointData> withMidEdgeValues(vtkPointData* oldPointData, vtkIdType pointCount, const Edges& edges)
{
  const vtkIdType edgeCount = static_cast<vtkIdType>(edges.low.size());
  const vtkIdType nodeCount = pointCount + edgeCount;
  auto pointData = vtkSmartPointer<vtkPointData>::New();
  pointData->InterpolateAllocate(oldPointData, nodeCount);
  pointData->CopyData(oldPointData, 0, pointCount, 0);
  for (vtkIdType e = 0; e < edgeCount; ++e)
  {
    pointData->InterpolateEdge(oldPointData, pointCount + e, edges.low[static_cast<std::size_t>(e)],
      edges.high[static_cast<std::size_t>(e)], 0.5);
  }
  // Arrays VTK does not interpolate (vtkIdTypeArray, such as the filter's
  // InputPointId, and global or pedigree ids): the corners' values, and -1.
  for (int i = 0; i < oldPointData->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* from = oldPointData->GetArray(i);
    if (!from || (from->GetName() && pointData->GetAbstractArray(from->GetName())))
    {
      continue;
    }
    vtkSmartPointer<vtkDataArray> to = vtk::TakeSmartPointer(from->NewInstance());
    to->SetName(from->GetName());
    to->SetNumberOfComponents(from->GetNumberOfComponents());
    to->SetNumberOfTuples(nodeCount);
    to->InsertTuples(0, pointCount, 0, from);
    for (vtkIdType e = 0; e < edgeCount; ++e)
    {
      for (int k = 0; k < to->GetNumberOfComponents(); ++k)
      {
        to->SetComponent(pointCount + e, k, -1.0);
      }
    }
    pointData->AddArray(to);
  }
  vtkDataArray* kinds = pointData->GetArray("VertexKind");
  if (kinds && kinds->GetNumberOfComponents() == 1)
  {
    for (vtkIdType e = 0; e < edgeCount; ++e)
    {
      kinds->SetTuple1(pointCount + e, static_cast<double>(MidEdgeVertexKind));
    }
  }
  return pointData;
}

} // namespace

vtkIdType Convert(vtkUnstructuredGrid* grid)
{
  std::vector<vtkIdType> corners;
  if (!grid || !triangleCorners(grid, corners))
  {
    return -1;
  }
  if (corners.empty())
  {
    return 0;
  }
  const vtkIdType pointCount = grid->GetNumberOfPoints();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  const Edges edges = numberEdges(corners, pointCount, connectivity);
  std::vector<vtkIdType>().swap(corners); // not needed any more: freed before the new arrays
  vtkSmartPointer<vtkPoints> points = withMidEdgePoints(grid->GetPoints(), pointCount, edges);
  vtkSmartPointer<vtkPointData> pointData = withMidEdgeValues(grid->GetPointData(), pointCount, edges);

  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(6, connectivity);
  grid->SetPoints(points);
  grid->SetCells(VTK_QUADRATIC_TRIANGLE, cells);
  grid->GetPointData()->ShallowCopy(pointData);
  return static_cast<vtkIdType>(edges.low.size());
}

} // namespace vtkRuppertQuadraticTriangles
