// vtkRuppertMeshInput.cxx — see the header for the geometry.
#include "vtkRuppertMeshInput.h"

#include "vtkRuppertMeshFilter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>

namespace vtkRuppertMeshInput
{

using vtkRuppertPlanarInput::GraphError;

namespace
{

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

std::string cellTypeName(int type)
{
  const char* name = vtkCellTypes::GetClassNameFromTypeId(type);
  return name ? name : ("cell type " + std::to_string(type));
}

// The corners of a 2D cell in ring order (how many of `ids` to take, and
// whether a pixel's 0 1 3 2 order must be undone); 0 when not a 2D cell this
// reading takes.
int ringCorners(int type, vtkIdType count)
{
  switch (type)
  {
    case VTK_TRIANGLE:
    case VTK_QUADRATIC_TRIANGLE:
      return count >= 3 ? 3 : 0;
    case VTK_QUAD:
    case VTK_PIXEL:
    case VTK_QUADRATIC_QUAD:
      return count >= 4 ? 4 : 0;
    case VTK_POLYGON:
      return static_cast<int>(count);
    default:
      return 0;
  }
}

// A one-component cell array named `name` with one value per cell; null when
// `name` is empty (or, `optional`, absent).
vtkDataArray* cellArray(vtkPointSet* input, const char* name, const char* property, bool optional)
{
  if (!name || !*name)
  {
    return nullptr;
  }
  vtkDataArray* array = input->GetCellData()->GetArray(name);
  if (!array)
  {
    if (optional)
    {
      return nullptr;
    }
    throw GraphError{ std::string("the input has no cell array '") + name + "' (" + property + ")" };
  }
  if (array->GetNumberOfComponents() != 1)
  {
    throw GraphError{ std::string("cell array '") + name + "' (" + property + ") needs 1 component, it has " +
      std::to_string(array->GetNumberOfComponents()) };
  }
  if (array->GetNumberOfTuples() != input->GetNumberOfCells())
  {
    throw GraphError{ std::string("cell array '") + name + "' (" + property + ") has " +
      std::to_string(array->GetNumberOfTuples()) + " values; the input has " +
      std::to_string(input->GetNumberOfCells()) + " cells" };
  }
  return array;
}

// Twice the signed area of (a, b, c) in the plane (u, v).
double orient(const double* a, const double* b, const double* c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// Union-find over the 2D cells, with path halving.
std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t f)
{
  while (parent[f] != f)
  {
    parent[f] = parent[parent[f]];
    f = parent[f];
  }
  return f;
}

// One cell edge: its key (low << 32 | high point id), the 2D cell it
// belongs to and the corner opposite it in that cell's split.
struct EdgeRecord
{
  std::uint64_t key;
  std::uint32_t face;
  std::uint32_t opposite;
};

} // namespace

int resolveMode(vtkPointSet* input, int meshInput, bool gridInput)
{
  bool any2d = false;
  bool allTriangles = true;
  const vtkIdType cells = input->GetNumberOfCells();
  for (vtkIdType id = 0; id < cells; ++id)
  {
    const int type = input->GetCellType(id);
    const int dimension = vtkCellTypes::GetDimension(static_cast<unsigned char>(type));
    if (dimension == 3)
    {
      throw GraphError{ "cell " + std::to_string(id) + " is a " + cellTypeName(type) +
        ", a 3D cell: only 2D cells (triangles, quads, polygons), lines and vertices can be meshed" };
    }
    if (dimension == 2 && type != VTK_TRIANGLE_STRIP)
    {
      any2d = true;
      allTriangles = allTriangles && type == VTK_TRIANGLE;
    }
  }
  if (!any2d)
  {
    // Lines and vertices only: every mode reads them the same way (lines are
    // constraints, vertices points), as a PSLG.
    return vtkRuppertMeshFilter::CONSTRAIN_EDGES;
  }
  if (meshInput != vtkRuppertMeshFilter::AUTO_MESH_INPUT)
  {
    return meshInput;
  }
  const bool grid = gridInput || vtkUnstructuredGrid::SafeDownCast(input) != nullptr;
  return grid || allTriangles ? vtkRuppertMeshFilter::REFINE_MESH : vtkRuppertMeshFilter::CONSTRAIN_EDGES;
}

vtkSmartPointer<vtkPolyData> asPolyData(vtkPointSet* input)
{
  if (auto* poly = vtkPolyData::SafeDownCast(input))
  {
    return poly;
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(input->GetPoints());
  poly->GetPointData()->ShallowCopy(input->GetPointData());
  poly->GetFieldData()->ShallowCopy(input->GetFieldData());
  vtkNew<vtkCellArray> verts, lines, polys, strips;
  vtkNew<vtkIdList> scratch;
  std::vector<vtkIdType> ring;
  // The grid's cell ids in polydata order (vertices, lines, polygons,
  // strips), to carry its cell data over in that order.
  std::vector<vtkIdType> order[4];
  for (vtkIdType id = 0; id < input->GetNumberOfCells(); ++id)
  {
    vtkIdType count;
    const vtkIdType* ids;
    input->GetCellPoints(id, count, ids, scratch);
    const int type = input->GetCellType(id);
    const int corners = ringCorners(type, count);
    if (corners > 0)
    {
      ring.assign(ids, ids + corners);
      if (type == VTK_PIXEL)
      {
        std::swap(ring[2], ring[3]);
      }
      polys->InsertNextCell(corners, ring.data());
      order[2].push_back(id);
    }
    else if (type == VTK_VERTEX || type == VTK_POLY_VERTEX)
    {
      verts->InsertNextCell(count, ids);
      order[0].push_back(id);
    }
    else if (type == VTK_LINE || type == VTK_POLY_LINE)
    {
      lines->InsertNextCell(count, ids);
      order[1].push_back(id);
    }
    else if (type == VTK_TRIANGLE_STRIP)
    {
      strips->InsertNextCell(count, ids);
      order[3].push_back(id);
    }
    else if (type != VTK_EMPTY_CELL)
    {
      throw GraphError{ "cell " + std::to_string(id) + " is a " + cellTypeName(type) +
        ": only triangles, quads, polygons, lines and vertices can be meshed" };
    }
  }
  poly->SetVerts(verts);
  poly->SetLines(lines);
  poly->SetPolys(polys);
  poly->SetStrips(strips);
  vtkCellData* from = input->GetCellData();
  if (from->GetNumberOfArrays() > 0)
  {
    vtkCellData* to = poly->GetCellData();
    to->CopyAllocate(from, input->GetNumberOfCells());
    vtkIdType next = 0;
    for (const std::vector<vtkIdType>& ids : order)
    {
      for (const vtkIdType id : ids)
      {
        to->CopyData(from, id, next++);
      }
    }
  }
  return poly;
}

Conversion convert(vtkPointSet* input, int mode, const char* regionArray, const char* areaArray)
{
  Conversion out;
  const vtkIdType pointCount = input->GetNumberOfPoints();
  const vtkIdType cellCount = input->GetNumberOfCells();
  if (pointCount >= static_cast<vtkIdType>(kNone) || cellCount >= static_cast<vtkIdType>(kNone))
  {
    throw GraphError{ "mesh input: more than 4294967294 points or cells" };
  }
  // RegionArrayName empty: the cell array Region when there is one.
  const bool regionNamed = regionArray && *regionArray;
  vtkDataArray* region =
    cellArray(input, regionNamed ? regionArray : "Region", "RegionArrayName", !regionNamed);
  vtkDataArray* area = cellArray(input, areaArray, "AreaArrayName", false);

  // The cells: the 2D ones as rings of corners (flat, with offsets), lines as
  // segments, vertices as points.
  std::vector<std::uint32_t> faceCell;   // 2D cell index -> VTK cell id
  std::vector<std::uint32_t> ringStart{ 0 };
  std::vector<std::uint32_t> corners;
  std::vector<std::uint32_t> lineSegments;
  std::vector<std::uint32_t> vertexPoints;
  vtkNew<vtkIdList> scratch;
  vtkIdType ignoredStrips = 0;
  auto checked = [&](vtkIdType cell, vtkIdType point) {
    if (point < 0 || point >= pointCount)
    {
      throw GraphError{ "cell " + std::to_string(cell) + " refers to point " + std::to_string(point) +
        ", but the input has " + std::to_string(pointCount) + " points" };
    }
    return static_cast<std::uint32_t>(point);
  };
  for (vtkIdType id = 0; id < cellCount; ++id)
  {
    vtkIdType count;
    const vtkIdType* ids;
    input->GetCellPoints(id, count, ids, scratch);
    const int type = input->GetCellType(id);
    const int ring = ringCorners(type, count);
    if (ring >= 3)
    {
      const std::size_t first = corners.size();
      for (int i = 0; i < ring; ++i)
      {
        corners.push_back(checked(id, ids[i]));
      }
      if (type == VTK_PIXEL)
      {
        std::swap(corners[first + 2], corners[first + 3]);
      }
      ringStart.push_back(static_cast<std::uint32_t>(corners.size()));
      faceCell.push_back(static_cast<std::uint32_t>(id));
    }
    else if (type == VTK_LINE || type == VTK_POLY_LINE)
    {
      for (vtkIdType i = 0; i + 1 < count; ++i)
      {
        const std::uint32_t a = checked(id, ids[i]), b = checked(id, ids[i + 1]);
        if (a != b)
        {
          lineSegments.push_back(a);
          lineSegments.push_back(b);
        }
      }
      if (count == 1)
      {
        vertexPoints.push_back(checked(id, ids[0]));
      }
    }
    else if (type == VTK_VERTEX || type == VTK_POLY_VERTEX)
    {
      for (vtkIdType i = 0; i < count; ++i)
      {
        vertexPoints.push_back(checked(id, ids[i]));
      }
    }
    else if (type == VTK_TRIANGLE_STRIP)
    {
      ++ignoredStrips;
    }
    else if (type != VTK_EMPTY_CELL && !(ring > 0 && ring < 3))
    {
      throw GraphError{ "cell " + std::to_string(id) + " is a " + cellTypeName(type) +
        ": only triangles, quads, polygons, lines and vertices can be meshed" };
    }
  }
  const std::size_t faces = faceCell.size();
  out.cells2d = faces;
  if (faces == 0)
  {
    throw GraphError{ "MeshInput Refine/Remesh: the input has no 2D cells (triangles, quads, polygons)" };
  }

  // Each 2D cell split into triangles (see the header), and for every cell
  // edge the corner opposite it in the split.
  vtkPoints* points = input->GetPoints();
  out.triangles.reserve(3 * faces);
  out.triangleCell.reserve(faces);
  std::vector<EdgeRecord> edges;
  edges.reserve(corners.size());
  std::vector<std::uint32_t> opposite;
  std::vector<int> local;
  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> earTriangles;
  auto point = [&](std::uint32_t id, double p[3]) { points->GetPoint(id, p); };
  for (std::size_t f = 0; f < faces; ++f)
  {
    const std::uint32_t* c = corners.data() + ringStart[f];
    const int n = static_cast<int>(ringStart[f + 1] - ringStart[f]);
    local.clear();
    if (n == 3)
    {
      local = { 0, 1, 2 };
    }
    else if (n == 4)
    {
      // The diagonal 0-2 unless a half then turns against the quad (Newell
      // normal): a non-convex quad at corner 1 or 3.
      double p[4][3];
      for (int i = 0; i < 4; ++i)
      {
        point(c[i], p[i]);
      }
      double normal[3] = { 0, 0, 0 };
      for (int i = 0; i < 4; ++i)
      {
        const double* a = p[i];
        const double* b = p[(i + 1) % 4];
        normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
        normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
        normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
      }
      auto turns = [&](int i, int j, int k) {
        double u[3], v[3], w[3];
        for (int d = 0; d < 3; ++d)
        {
          u[d] = p[j][d] - p[i][d];
          v[d] = p[k][d] - p[i][d];
        }
        w[0] = u[1] * v[2] - u[2] * v[1];
        w[1] = u[2] * v[0] - u[0] * v[2];
        w[2] = u[0] * v[1] - u[1] * v[0];
        return w[0] * normal[0] + w[1] * normal[1] + w[2] * normal[2] > 0.0;
      };
      if (turns(0, 1, 2) && turns(0, 2, 3))
      {
        local = { 0, 1, 2, 0, 2, 3 };
      }
      else
      {
        local = { 1, 2, 3, 1, 3, 0 };
      }
    }
    else
    {
      polygon->PointIds->SetNumberOfIds(n);
      polygon->Points->SetNumberOfPoints(n);
      for (int i = 0; i < n; ++i)
      {
        double p[3];
        point(c[i], p);
        polygon->PointIds->SetId(i, i);
        polygon->Points->SetPoint(i, p);
      }
      earTriangles->Reset();
      if (polygon->Triangulate(earTriangles) && earTriangles->GetNumberOfIds() == 3 * (n - 2))
      {
        for (vtkIdType i = 0; i < earTriangles->GetNumberOfIds(); ++i)
        {
          local.push_back(static_cast<int>(earTriangles->GetId(i)));
        }
      }
      else
      {
        for (int i = 1; i + 1 < n; ++i) // a degenerate polygon: a fan
        {
          local.insert(local.end(), { 0, i, i + 1 });
        }
      }
    }
    opposite.assign(static_cast<std::size_t>(n), kNone);
    for (std::size_t t = 0; t < local.size(); t += 3)
    {
      for (int e = 0; e < 3; ++e)
      {
        const int i = local[t + e], j = local[t + (e + 1) % 3], k = local[t + (e + 2) % 3];
        if (j == (i + 1) % n)
        {
          opposite[static_cast<std::size_t>(i)] = c[k];
        }
        else if (i == (j + 1) % n)
        {
          opposite[static_cast<std::size_t>(j)] = c[k];
        }
      }
      out.triangles.insert(out.triangles.end(), { c[local[t]], c[local[t + 1]], c[local[t + 2]] });
      out.triangleCell.push_back(faceCell[f]);
    }
    for (int e = 0; e < n; ++e)
    {
      const std::uint32_t a = c[e], b = c[(e + 1) % n];
      if (a == b)
      {
        continue;
      }
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      edges.push_back({ key, static_cast<std::uint32_t>(f), opposite[static_cast<std::size_t>(e)] });
    }
  }

  // The edge table: runs of equal keys are one edge and its cells.
  std::sort(edges.begin(), edges.end(), [](const EdgeRecord& x, const EdgeRecord& y) {
    return x.key < y.key || (x.key == y.key && x.face < y.face);
  });
  auto regionOf = [&](std::uint32_t f) { return region ? region->GetComponent(faceCell[f], 0) : 0.0; };
  auto boundOf = [&](std::uint32_t f) {
    const double bound = area ? area->GetComponent(faceCell[f], 0) : 0.0;
    return bound > 0.0 ? bound : 0.0; // <= 0 (or NaN): no bound of its own
  };
  std::vector<std::uint32_t> parent(faces);
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<std::uint32_t> constraints;
  for (std::size_t r = 0; r < edges.size();)
  {
    std::size_t end = r + 1;
    while (end < edges.size() && edges[end].key == edges[r].key)
    {
      ++end;
    }
    const std::uint32_t a = static_cast<std::uint32_t>(edges[r].key >> 32);
    const std::uint32_t b = static_cast<std::uint32_t>(edges[r].key & 0xffffffffu);
    if (end - r > 2)
    {
      std::ostringstream message;
      message << "cells overlap: the edge between points " << a << " and " << b << " is shared by " << end - r
              << " cells (";
      for (std::size_t i = r; i < end && i < r + 4; ++i)
      {
        message << (i > r ? ", " : "") << faceCell[edges[i].face];
      }
      message << (end - r > 4 ? ", ...)" : ")");
      throw GraphError{ message.str() };
    }
    if (end - r == 2)
    {
      const std::uint32_t f = edges[r].face, g = edges[r + 1].face;
      out.sharedEdges.insert(
        out.sharedEdges.end(), { a, b, edges[r].opposite, edges[r + 1].opposite, faceCell[f], faceCell[g] });
      const double rf = regionOf(f), rg = regionOf(g);
      const bool sameRegion = (rf == rg || (std::isnan(rf) && std::isnan(rg))) && boundOf(f) == boundOf(g);
      if (sameRegion)
      {
        parent[findRoot(parent, f)] = findRoot(parent, g);
      }
      else
      {
        constraints.insert(constraints.end(), { a, b });
      }
    }
    else
    {
      constraints.insert(constraints.end(), { a, b }); // a boundary edge
    }
    r = end;
  }
  out.constraints = constraints.size() / 2 + lineSegments.size() / 2;

  // One seed per connected set: the centroid of its largest triangle.
  std::vector<std::uint32_t> component(faces, kNone);
  std::vector<std::uint32_t> best;     // per component: its largest triangle
  std::vector<double> bestArea;
  std::vector<std::uint32_t> firstFace; // per component: a cell of it (region, bound)
  std::vector<std::uint32_t> faceOfTriangle(out.triangleCell.size());
  {
    std::size_t t = 0;
    for (std::size_t f = 0; f < faces; ++f)
    {
      const std::size_t n = ringStart[f + 1] - ringStart[f];
      for (std::size_t i = 0; i < n - 2; ++i)
      {
        faceOfTriangle[t++] = static_cast<std::uint32_t>(f);
      }
    }
  }
  for (std::size_t t = 0; t < out.triangleCell.size(); ++t)
  {
    const std::uint32_t f = faceOfTriangle[t];
    const std::uint32_t root = findRoot(parent, f);
    if (component[root] == kNone)
    {
      component[root] = static_cast<std::uint32_t>(best.size());
      best.push_back(static_cast<std::uint32_t>(t));
      bestArea.push_back(-1.0);
      firstFace.push_back(f);
    }
    const std::uint32_t k = component[root];
    double p[3][3];
    for (int i = 0; i < 3; ++i)
    {
      point(out.triangles[3 * t + static_cast<std::size_t>(i)], p[i]);
    }
    double u[3], v[3];
    for (int d = 0; d < 3; ++d)
    {
      u[d] = p[1][d] - p[0][d];
      v[d] = p[2][d] - p[0][d];
    }
    const double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2], cz = u[0] * v[1] - u[1] * v[0];
    const double twiceArea = std::sqrt(cx * cx + cy * cy + cz * cz);
    if (twiceArea > bestArea[k])
    {
      bestArea[k] = twiceArea;
      best[k] = static_cast<std::uint32_t>(t);
    }
  }
  out.regions = best.size();

  out.seeds = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> seedPoints;
  seedPoints->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> seedRegion, seedArea;
  seedRegion->SetName("Region");
  seedArea->SetName("MaxArea");
  for (std::size_t k = 0; k < best.size(); ++k)
  {
    double centroid[3] = { 0, 0, 0 };
    for (int i = 0; i < 3; ++i)
    {
      double p[3];
      point(out.triangles[3 * best[k] + static_cast<std::size_t>(i)], p);
      for (int d = 0; d < 3; ++d)
      {
        centroid[d] += p[d] / 3.0;
      }
    }
    seedPoints->InsertNextPoint(centroid);
    const double value = region ? regionOf(firstFace[k]) : static_cast<double>(k);
    seedRegion->InsertNextValue(std::isnan(value) ? 0.0 : value);
    seedArea->InsertNextValue(boundOf(firstFace[k]));
  }
  out.seeds->SetPoints(seedPoints);
  out.seeds->GetPointData()->AddArray(seedRegion);
  out.seeds->GetPointData()->AddArray(seedArea);

  // The PSLG: the input's points, its vertices (every cell point when
  // refining), the constraints as lines.
  out.pslg = vtkSmartPointer<vtkPolyData>::New();
  out.pslg->SetPoints(points);
  out.pslg->GetFieldData()->ShallowCopy(input->GetFieldData());
  vtkNew<vtkCellArray> verts, lines;
  std::vector<std::uint8_t> used(static_cast<std::size_t>(pointCount), 0);
  auto vertex = [&](std::uint32_t id) {
    if (!used[id])
    {
      used[id] = 1;
      verts->InsertNextCell(1);
      verts->InsertCellPoint(id);
    }
  };
  if (mode == vtkRuppertMeshFilter::REFINE_MESH)
  {
    for (const std::uint32_t id : corners)
    {
      vertex(id);
    }
  }
  for (const std::uint32_t id : vertexPoints)
  {
    vertex(id);
  }
  auto addLines = [&](const std::vector<std::uint32_t>& pairs) {
    for (std::size_t i = 0; i < pairs.size(); i += 2)
    {
      const vtkIdType line[2] = { pairs[i], pairs[i + 1] };
      lines->InsertNextCell(2, line);
    }
  };
  addLines(constraints);
  addLines(lineSegments);
  out.pslg->SetVerts(verts);
  out.pslg->SetLines(lines);
  if (ignoredStrips > 0)
  {
    vtkNew<vtkCellArray> strips;
    for (vtkIdType i = 0; i < ignoredStrips; ++i)
    {
      strips->InsertNextCell(0); // counted by the PSLG reading's warning
    }
    out.pslg->SetStrips(strips);
  }

  // The split triangles in 3D with the input's point data: the size field's
  // background.
  out.triangulated = vtkSmartPointer<vtkPolyData>::New();
  out.triangulated->SetPoints(points);
  out.triangulated->GetPointData()->ShallowCopy(input->GetPointData());
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(static_cast<vtkIdType>(out.triangleCell.size()), static_cast<vtkIdType>(out.triangles.size()));
  for (std::size_t t = 0; t < out.triangles.size(); t += 3)
  {
    const vtkIdType tri[3] = { out.triangles[t], out.triangles[t + 1], out.triangles[t + 2] };
    triangles->InsertNextCell(3, tri);
  }
  out.triangulated->SetPolys(triangles);
  return out;
}

namespace
{

// The input's points in the plane (u, v, 0), all of them.
vtkSmartPointer<vtkPoints> planePoints(vtkPointSet* input, const vtkRuppertPlanarInput::PlaneFrame& frame)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  const vtkIdType count = input->GetNumberOfPoints();
  points->SetNumberOfPoints(count);
  auto* uv = vtkDoubleArray::SafeDownCast(points->GetData());
  double* out = uv->GetPointer(0);
  for (vtkIdType i = 0; i < count; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    frame.project(p, out[3 * i], out[3 * i + 1]);
    out[3 * i + 2] = 0.0;
  }
  return points;
}

} // namespace

double checkCells(const Conversion& conversion, vtkPointSet* input, const vtkRuppertPlanarInput::PlaneFrame& frame)
{
  const vtkSmartPointer<vtkPoints> uv = planePoints(input, frame);
  const double* p = vtkDoubleArray::SafeDownCast(uv->GetData())->GetPointer(0);
  auto at = [p](std::uint32_t id) { return p + 3 * static_cast<std::size_t>(id); };
  const std::vector<std::uint32_t>& shared = conversion.sharedEdges;
  for (std::size_t i = 0; i < shared.size(); i += 6)
  {
    if (shared[i + 2] == kNone || shared[i + 3] == kNone)
    {
      continue;
    }
    const double sc = orient(at(shared[i]), at(shared[i + 1]), at(shared[i + 2]));
    const double sd = orient(at(shared[i]), at(shared[i + 1]), at(shared[i + 3]));
    if ((sc > 0.0 && sd > 0.0) || (sc < 0.0 && sd < 0.0))
    {
      std::ostringstream message;
      message << "cells " << shared[i + 4] << " and " << shared[i + 5]
              << " overlap: both lie on the same side of their shared edge (points " << shared[i] << " and "
              << shared[i + 1] << "), an inverted or folded cell";
      throw GraphError{ message.str() };
    }
  }
  double total = 0.0;
  const std::vector<std::uint32_t>& t = conversion.triangles;
  for (std::size_t i = 0; i < t.size(); i += 3)
  {
    total += 0.5 * std::abs(orient(at(t[i]), at(t[i + 1]), at(t[i + 2])));
  }
  return total;
}

std::size_t transferFields(vtkPointSet* input, const Conversion& conversion,
  const vtkRuppertPlanarInput::PlaneFrame& frame, vtkUnstructuredGrid* output)
{
  const vtkIdType vertexCount = output->GetNumberOfPoints();
  const vtkIdType cellCount = output->GetNumberOfCells();
  // The input triangles in the plane, located by a static cell locator.
  vtkNew<vtkPolyData> flat;
  flat->SetPoints(planePoints(input, frame));
  flat->SetPolys(conversion.triangulated->GetPolys());
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(flat);
  locator->BuildLocator();
  const double* bounds = flat->GetBounds();
  const double diagonal = std::hypot(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  const double tol2 = (1e-9 * diagonal) * (1e-9 * diagonal);
  const double* uv = vtkDoubleArray::SafeDownCast(flat->GetPoints()->GetData())->GetPointer(0);
  const std::vector<std::uint32_t>& tri = conversion.triangles;

  // The input triangle holding (u, v), and the barycentric weights there
  // (clamped to the triangle when it is only the closest one).
  vtkNew<vtkGenericCell> cell;
  std::size_t missed = 0;
  auto locate = [&](double x[3], double weights[3]) -> vtkIdType {
    int subId;
    double pcoords[3];
    vtkIdType t = locator->FindCell(x, tol2, cell, subId, pcoords, weights);
    if (t < 0)
    {
      double closest[3], dist2;
      locator->FindClosestPoint(x, closest, cell, t, subId, dist2);
      ++missed;
      if (t < 0)
      {
        return -1;
      }
      x[0] = closest[0];
      x[1] = closest[1];
    }
    const double* a = uv + 3 * static_cast<std::size_t>(tri[3 * t]);
    const double* b = uv + 3 * static_cast<std::size_t>(tri[3 * t + 1]);
    const double* c = uv + 3 * static_cast<std::size_t>(tri[3 * t + 2]);
    const double whole = orient(a, b, c);
    if (whole != 0.0)
    {
      weights[0] = std::max(0.0, orient(x, b, c) / whole);
      weights[1] = std::max(0.0, orient(a, x, c) / whole);
      weights[2] = std::max(0.0, orient(a, b, x) / whole);
      const double sum = weights[0] + weights[1] + weights[2];
      for (int i = 0; i < 3; ++i)
      {
        weights[i] = sum > 0.0 ? weights[i] / sum : 1.0 / 3.0;
      }
    }
    else
    {
      weights[0] = weights[1] = weights[2] = 1.0 / 3.0;
    }
    return t;
  };

  // Point data: exact at the input's vertices, linear in its triangles
  // elsewhere.
  vtkPointData* inPoints = input->GetPointData();
  vtkPointData* outPoints = output->GetPointData();
  if (inPoints->GetNumberOfArrays() > 0 && vertexCount > 0)
  {
    auto* inputIds = vtkIdTypeArray::SafeDownCast(outPoints->GetArray("InputPointId"));
    vtkNew<vtkPointData> carried;
    carried->InterpolateAllocate(inPoints, vertexCount);
    vtkNew<vtkIdList> corners;
    corners->SetNumberOfIds(3);
    vtkNew<vtkIdList> one;
    one->SetNumberOfIds(1);
    const double unit[1] = { 1.0 };
    for (vtkIdType v = 0; v < vertexCount; ++v)
    {
      const vtkIdType inputId = inputIds ? inputIds->GetValue(v) : -1;
      if (inputId >= 0)
      {
        one->SetId(0, inputId);
        carried->InterpolatePoint(inPoints, v, one, const_cast<double*>(unit));
        continue;
      }
      double p[3], x[3] = { 0, 0, 0 }, weights[3];
      output->GetPoint(v, p);
      frame.project(p, x[0], x[1]);
      const vtkIdType t = locate(x, weights);
      for (int i = 0; i < 3; ++i)
      {
        corners->SetId(i, t < 0 ? 0 : tri[3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(i)]);
      }
      carried->InterpolatePoint(inPoints, v, corners, weights);
    }
    for (int i = 0; i < carried->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* array = carried->GetAbstractArray(i);
      if (array->GetName() && !outPoints->GetAbstractArray(array->GetName()))
      {
        outPoints->AddArray(array); // the filter's own arrays win a name clash
      }
    }
  }

  // Cell data and InputCellId: the input cell holding each centroid.
  vtkCellData* inCells = input->GetCellData();
  vtkCellData* outCells = output->GetCellData();
  vtkNew<vtkIdTypeArray> inputCellIds;
  inputCellIds->SetName("InputCellId");
  inputCellIds->SetNumberOfValues(cellCount);
  vtkNew<vtkCellData> copied;
  const bool copyCells = inCells->GetNumberOfArrays() > 0;
  if (copyCells)
  {
    copied->CopyAllocate(inCells, cellCount);
  }
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    output->GetCellPoints(c, cellPoints);
    double x[3] = { 0, 0, 0 };
    const vtkIdType corners = std::min<vtkIdType>(3, cellPoints->GetNumberOfIds());
    for (vtkIdType i = 0; i < corners; ++i)
    {
      double p[3], u, v;
      output->GetPoint(cellPoints->GetId(i), p);
      frame.project(p, u, v);
      x[0] += u / static_cast<double>(corners);
      x[1] += v / static_cast<double>(corners);
    }
    double weights[3];
    const vtkIdType t = locate(x, weights);
    const vtkIdType source = t < 0 ? -1 : conversion.triangleCell[static_cast<std::size_t>(t)];
    inputCellIds->SetValue(c, source);
    if (copyCells)
    {
      copied->CopyData(inCells, source < 0 ? 0 : source, c);
    }
  }
  for (int i = 0; i < copied->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = copied->GetAbstractArray(i);
    if (array->GetName() && !outCells->GetAbstractArray(array->GetName()))
    {
      outCells->AddArray(array);
    }
  }
  outCells->AddArray(inputCellIds);
  return missed;
}

} // namespace vtkRuppertMeshInput
