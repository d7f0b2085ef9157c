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

// An edge's key, the same whichever way it is walked: low << 32 | high point id.
inline std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b)
{
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

// One cell edge: its key (edgeKey of its ends), the 2D cell it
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

namespace
{

// The input's cells: the 2D ones as rings of corners (flat, with offsets),
// lines as segments, vertices as points.
struct CellRings
{
  std::vector<std::uint32_t> faceCell; // 2D cell index -> VTK cell id
  std::vector<std::uint32_t> ringStart{ 0 };
  std::vector<std::uint32_t> corners;
  std::vector<std::uint32_t> lineSegments;
  std::vector<std::uint32_t> vertexPoints;
  vtkIdType ignoredStrips = 0;

  std::size_t faces() const { return this->faceCell.size(); }
  const std::uint32_t* ring(std::size_t f) const { return this->corners.data() + this->ringStart[f]; }
  int size(std::size_t f) const { return static_cast<int>(this->ringStart[f + 1] - this->ringStart[f]); }
};

CellRings readCells(vtkPointSet* input)
{
  CellRings rings;
  const vtkIdType pointCount = input->GetNumberOfPoints();
  vtkNew<vtkIdList> scratch;
  auto checked = [&](vtkIdType cell, vtkIdType point) {
    if (point < 0 || point >= pointCount)
    {
      throw GraphError{ "cell " + std::to_string(cell) + " refers to point " + std::to_string(point) +
        ", but the input has " + std::to_string(pointCount) + " points" };
    }
    return static_cast<std::uint32_t>(point);
  };
  for (vtkIdType id = 0; id < input->GetNumberOfCells(); ++id)
  {
    vtkIdType count;
    const vtkIdType* ids;
    input->GetCellPoints(id, count, ids, scratch);
    const int type = input->GetCellType(id);
    const int ring = ringCorners(type, count);
    if (ring >= 3)
    {
      const std::size_t first = rings.corners.size();
      for (int i = 0; i < ring; ++i)
      {
        rings.corners.push_back(checked(id, ids[i]));
      }
      if (type == VTK_PIXEL)
      {
        std::swap(rings.corners[first + 2], rings.corners[first + 3]);
      }
      rings.ringStart.push_back(static_cast<std::uint32_t>(rings.corners.size()));
      rings.faceCell.push_back(static_cast<std::uint32_t>(id));
    }
    else if (type == VTK_LINE || type == VTK_POLY_LINE)
    {
      for (vtkIdType i = 0; i + 1 < count; ++i)
      {
        const std::uint32_t a = checked(id, ids[i]), b = checked(id, ids[i + 1]);
        if (a != b)
        {
          rings.lineSegments.insert(rings.lineSegments.end(), { a, b });
        }
      }
      if (count == 1)
      {
        rings.vertexPoints.push_back(checked(id, ids[0]));
      }
    }
    else if (type == VTK_VERTEX || type == VTK_POLY_VERTEX)
    {
      for (vtkIdType i = 0; i < count; ++i)
      {
        rings.vertexPoints.push_back(checked(id, ids[i]));
      }
    }
    else if (type == VTK_TRIANGLE_STRIP)
    {
      ++rings.ignoredStrips;
    }
    else if (type != VTK_EMPTY_CELL && !(ring > 0 && ring < 3))
    {
      throw GraphError{ "cell " + std::to_string(id) + " is a " + cellTypeName(type) +
        ": only triangles, quads, polygons, lines and vertices can be meshed" };
    }
  }
  return rings;
}

// A quad's split (local corner indices, two triangles): the diagonal 0-2
// unless a half then turns against the quad (its Newell normal), as at a
// non-convex corner 1 or 3.
void splitQuad(const double p[4][3], std::vector<int>& local)
{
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
    double u[3], v[3];
    for (int d = 0; d < 3; ++d)
    {
      u[d] = p[j][d] - p[i][d];
      v[d] = p[k][d] - p[i][d];
    }
    const double w[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
    return w[0] * normal[0] + w[1] * normal[1] + w[2] * normal[2] > 0.0;
  };
  local = turns(0, 1, 2) && turns(0, 2, 3) ? std::vector<int>{ 0, 1, 2, 0, 2, 3 }
                                           : std::vector<int>{ 1, 2, 3, 1, 3, 0 };
}

// Splits the 2D cells into triangles (see the header) and lists every cell
// edge with the corner opposite it in the split.
class CellSplitter
{
public:
  explicit CellSplitter(vtkPoints* points)
    : Points(points)
  {
  }

  void split(const CellRings& rings, Conversion& out, std::vector<EdgeRecord>& edges)
  {
    out.triangles.reserve(3 * rings.faces());
    out.triangleCell.reserve(rings.faces());
    edges.reserve(rings.corners.size());
    for (std::size_t f = 0; f < rings.faces(); ++f)
    {
      const std::uint32_t* c = rings.ring(f);
      const int n = rings.size(f);
      this->splitRing(c, n);
      this->Opposite.assign(static_cast<std::size_t>(n), kNone);
      for (std::size_t t = 0; t < this->Local.size(); t += 3)
      {
        for (int e = 0; e < 3; ++e)
        {
          const int i = this->Local[t + e], j = this->Local[t + (e + 1) % 3], k = this->Local[t + (e + 2) % 3];
          if (j == (i + 1) % n)
          {
            this->Opposite[static_cast<std::size_t>(i)] = c[k];
          }
          else if (i == (j + 1) % n)
          {
            this->Opposite[static_cast<std::size_t>(j)] = c[k];
          }
        }
        out.triangles.insert(out.triangles.end(), { c[this->Local[t]], c[this->Local[t + 1]], c[this->Local[t + 2]] });
        out.triangleCell.push_back(rings.faceCell[f]);
        out.triangleFace.push_back(static_cast<std::uint32_t>(f));
      }
      for (int e = 0; e < n; ++e)
      {
        const std::uint32_t a = c[e], b = c[(e + 1) % n];
        if (a != b)
        {
          const std::uint64_t key = edgeKey(a, b);
          edges.push_back({ key, static_cast<std::uint32_t>(f), this->Opposite[static_cast<std::size_t>(e)] });
        }
      }
    }
  }

private:
  // this->Local: the ring's triangles as local corner indices.
  void splitRing(const std::uint32_t* c, int n)
  {
    this->Local.clear();
    if (n == 3)
    {
      this->Local = { 0, 1, 2 };
      return;
    }
    if (n == 4)
    {
      double p[4][3];
      for (int i = 0; i < 4; ++i)
      {
        this->Points->GetPoint(c[i], p[i]);
      }
      splitQuad(p, this->Local);
      return;
    }
    this->Polygon->PointIds->SetNumberOfIds(n);
    this->Polygon->Points->SetNumberOfPoints(n);
    for (int i = 0; i < n; ++i)
    {
      this->Polygon->PointIds->SetId(i, i);
      this->Polygon->Points->SetPoint(i, this->Points->GetPoint(c[i]));
    }
    this->Ears->Reset();
    if (this->Polygon->Triangulate(this->Ears) && this->Ears->GetNumberOfIds() == 3 * (n - 2))
    {
      for (vtkIdType i = 0; i < this->Ears->GetNumberOfIds(); ++i)
      {
        this->Local.push_back(static_cast<int>(this->Ears->GetId(i)));
      }
      return;
    }
    for (int i = 1; i + 1 < n; ++i) // a degenerate polygon: a fan
    {
      this->Local.insert(this->Local.end(), { 0, i, i + 1 });
    }
  }

  vtkPoints* Points;
  vtkNew<vtkPolygon> Polygon;
  vtkNew<vtkIdList> Ears;
  std::vector<int> Local;
  std::vector<std::uint32_t> Opposite;
};

// What makes two cells one region: the RegionArray value (the AreaArray
// bounds are the engine's area field, not regions: Conversion::triangleBound).
struct RegionKey
{
  vtkDataArray* region;
  const std::vector<std::uint32_t>& faceCell;

  double regionOf(std::uint32_t f) const { return this->region ? this->region->GetComponent(this->faceCell[f], 0) : 0.0; }
  bool same(std::uint32_t f, std::uint32_t g) const
  {
    const double rf = this->regionOf(f), rg = this->regionOf(g);
    return rf == rg || (std::isnan(rf) && std::isnan(rg));
  }
};

// The edge table: sorted, runs of equal keys are one edge and its cells. A
// boundary edge or one between regions is a constraint; cells across any
// other are joined (`parent`, a union-find). Shared edges are kept for the
// fold check.
std::vector<std::uint32_t> constraintsOf(std::vector<EdgeRecord>& edges, const RegionKey& key,
  std::vector<std::uint32_t>& parent, Conversion& out)
{
  std::sort(edges.begin(), edges.end(), [](const EdgeRecord& x, const EdgeRecord& y) {
    return x.key < y.key || (x.key == y.key && x.face < y.face);
  });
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
        message << (i > r ? ", " : "") << key.faceCell[edges[i].face];
      }
      message << (end - r > 4 ? ", ...)" : ")");
      throw GraphError{ message.str() };
    }
    const std::uint32_t f = edges[r].face;
    if (end - r == 2)
    {
      const std::uint32_t g = edges[r + 1].face;
      out.sharedEdges.insert(out.sharedEdges.end(),
        { a, b, edges[r].opposite, edges[r + 1].opposite, key.faceCell[f], key.faceCell[g] });
    }
    if (end - r == 2 && key.same(f, edges[r + 1].face))
    {
      parent[findRoot(parent, f)] = findRoot(parent, edges[r + 1].face);
    }
    else
    {
      constraints.insert(constraints.end(), { a, b }); // a boundary edge, or a region border
    }
    r = end;
  }
  return constraints;
}

// One seed per connected set of cells: the centroid of its largest
// triangle, with the set's region value (else its index).
vtkSmartPointer<vtkPolyData> regionSeeds(
  vtkPoints* points, const Conversion& out, const RegionKey& key, std::vector<std::uint32_t>& parent)
{
  std::vector<std::uint32_t> component(parent.size(), kNone);
  std::vector<std::uint32_t> best;      // per component: its largest triangle
  std::vector<double> bestArea;
  std::vector<std::uint32_t> firstFace; // per component: a cell of it (its region)
  for (std::size_t t = 0; t < out.triangleCell.size(); ++t)
  {
    const std::uint32_t f = out.triangleFace[t];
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
      points->GetPoint(out.triangles[3 * t + static_cast<std::size_t>(i)], p[i]);
    }
    const double u[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
    const double v[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
    const double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2], cz = u[0] * v[1] - u[1] * v[0];
    const double twiceArea = std::sqrt(cx * cx + cy * cy + cz * cz);
    if (twiceArea > bestArea[k])
    {
      bestArea[k] = twiceArea;
      best[k] = static_cast<std::uint32_t>(t);
    }
  }
  auto seeds = vtkSmartPointer<vtkPolyData>::New();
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
      points->GetPoint(out.triangles[3 * best[k] + static_cast<std::size_t>(i)], p);
      for (int d = 0; d < 3; ++d)
      {
        centroid[d] += p[d] / 3.0;
      }
    }
    seedPoints->InsertNextPoint(centroid);
    const double value = key.region ? key.regionOf(firstFace[k]) : static_cast<double>(k);
    seedRegion->InsertNextValue(std::isnan(value) ? 0.0 : value);
    seedArea->InsertNextValue(0.0); // the area bounds are the area field
  }
  seeds->SetPoints(seedPoints);
  seeds->GetPointData()->AddArray(seedRegion);
  seeds->GetPointData()->AddArray(seedArea);
  return seeds;
}

// The PSLG: the input's points, its vertices (every cell point when
// refining), the constraints and the input's lines as lines.
vtkSmartPointer<vtkPolyData> planarGraph(vtkPointSet* input, const CellRings& rings,
  const std::vector<std::uint32_t>& constraints, bool keepCellPoints)
{
  auto pslg = vtkSmartPointer<vtkPolyData>::New();
  pslg->SetPoints(input->GetPoints());
  pslg->GetFieldData()->ShallowCopy(input->GetFieldData());
  vtkNew<vtkCellArray> verts, lines;
  std::vector<std::uint8_t> used(static_cast<std::size_t>(input->GetNumberOfPoints()), 0);
  auto vertex = [&](std::uint32_t id) {
    if (!used[id])
    {
      used[id] = 1;
      verts->InsertNextCell(1);
      verts->InsertCellPoint(id);
    }
  };
  if (keepCellPoints)
  {
    for (const std::uint32_t id : rings.corners)
    {
      vertex(id);
    }
  }
  for (const std::uint32_t id : rings.vertexPoints)
  {
    vertex(id);
  }
  for (const std::vector<std::uint32_t>* pairs : { &constraints, &rings.lineSegments })
  {
    for (std::size_t i = 0; i < pairs->size(); i += 2)
    {
      const vtkIdType line[2] = { (*pairs)[i], (*pairs)[i + 1] };
      lines->InsertNextCell(2, line);
    }
  }
  pslg->SetVerts(verts);
  pslg->SetLines(lines);
  if (rings.ignoredStrips > 0)
  {
    vtkNew<vtkCellArray> strips; // counted by the PSLG reading's warning
    for (vtkIdType i = 0; i < rings.ignoredStrips; ++i)
    {
      strips->InsertNextCell(0);
    }
    pslg->SetStrips(strips);
  }
  return pslg;
}

// The split triangles in 3D with the input's point data: the size field's
// background.
vtkSmartPointer<vtkPolyData> triangulation(vtkPointSet* input, const std::vector<std::uint32_t>& triangles)
{
  auto triangulated = vtkSmartPointer<vtkPolyData>::New();
  triangulated->SetPoints(input->GetPoints());
  triangulated->GetPointData()->ShallowCopy(input->GetPointData());
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(triangles.size() / 3), static_cast<vtkIdType>(triangles.size()));
  for (std::size_t t = 0; t < triangles.size(); t += 3)
  {
    const vtkIdType tri[3] = { triangles[t], triangles[t + 1], triangles[t + 2] };
    cells->InsertNextCell(3, tri);
  }
  triangulated->SetPolys(cells);
  return triangulated;
}

} // namespace

Conversion convert(vtkPointSet* input, int mode, const char* regionArray, const char* areaArray)
{
  if (input->GetNumberOfPoints() >= static_cast<vtkIdType>(kNone) ||
    input->GetNumberOfCells() >= static_cast<vtkIdType>(kNone))
  {
    throw GraphError{ "mesh input: more than 4294967294 points or cells" };
  }
  // RegionArrayName empty: the cell array Region when there is one.
  const bool regionNamed = regionArray && *regionArray;
  vtkDataArray* region = cellArray(input, regionNamed ? regionArray : "Region", "RegionArrayName", !regionNamed);
  vtkDataArray* area = cellArray(input, areaArray, "AreaArrayName", false);

  const CellRings rings = readCells(input);
  Conversion out;
  out.cells2d = rings.faces();
  if (rings.faces() == 0)
  {
    throw GraphError{ "MeshInput Refine/Remesh: the input has no 2D cells (triangles, quads, polygons)" };
  }
  std::vector<EdgeRecord> edges;
  CellSplitter(input->GetPoints()).split(rings, out, edges);
  // The area bounds are not regions: the engine's area field (the filter
  // builds it from triangleBound once the plane is known).
  const RegionKey key{ region, rings.faceCell };
  std::vector<std::uint32_t> parent(rings.faces());
  std::iota(parent.begin(), parent.end(), 0u);
  const std::vector<std::uint32_t> constraints = constraintsOf(edges, key, parent, out);
  out.constraints = constraints.size() / 2 + rings.lineSegments.size() / 2;
  out.seeds = regionSeeds(input->GetPoints(), out, key, parent);
  out.regions = static_cast<std::size_t>(out.seeds->GetNumberOfPoints());
  out.pslg = planarGraph(input, rings, constraints, mode == vtkRuppertMeshFilter::REFINE_MESH);
  out.triangulated = triangulation(input, out.triangles);
  if (area)
  {
    out.triangleBound.resize(out.triangleCell.size());
    for (std::size_t t = 0; t < out.triangleCell.size(); ++t)
    {
      const double bound = area->GetComponent(out.triangleCell[t], 0);
      out.triangleBound[t] = bound > 0.0 ? bound : 0.0;
    }
  }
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

std::vector<double> planeCoordinates(vtkPointSet* input, const vtkRuppertPlanarInput::PlaneFrame& frame)
{
  std::vector<double> uv(2 * static_cast<std::size_t>(input->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    frame.project(p, uv[2 * i], uv[2 * i + 1]);
  }
  return uv;
}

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

namespace
{

// The input triangles in the plane: the one holding (u, v) and the
// barycentric weights there (clamped to the triangle when it is only the
// closest one). First a walk across the triangles' shared edges from the
// last one found (consecutive queries are near each other: the output's
// vertices and triangles come in spatial order), at most kWalkSteps steps;
// where it leaves the triangles or runs long, a vtkStaticCellLocator, built
// on first use.
class TriangleLocator
{
public:
  TriangleLocator(vtkPointSet* input, const Conversion& conversion, const vtkRuppertPlanarInput::PlaneFrame& frame)
    : Triangles(conversion.triangles)
  {
    this->Flat->SetPoints(planePoints(input, frame));
    this->Flat->SetPolys(conversion.triangulated->GetPolys());
    this->buildNeighbours();
    const double* bounds = this->Flat->GetBounds();
    const double diagonal = std::hypot(bounds[1] - bounds[0], bounds[3] - bounds[2]);
    this->Tolerance2 = (1e-9 * diagonal) * (1e-9 * diagonal);
    this->UV = vtkDoubleArray::SafeDownCast(this->Flat->GetPoints()->GetData())->GetPointer(0);
  }

  vtkIdType locate(double x[3], double weights[3])
  {
    vtkIdType t = this->walk(x);
    if (t >= 0)
    {
      this->Last = static_cast<std::uint32_t>(t);
      return this->weigh(t, x, weights);
    }
    if (!this->Built)
    {
      this->Locator->SetDataSet(this->Flat);
      this->Locator->BuildLocator();
      this->Built = true;
    }
    int subId;
    double pcoords[3];
    t = this->Locator->FindCell(x, this->Tolerance2, this->Cell, subId, pcoords, weights);
    if (t < 0)
    {
      double closest[3], dist2;
      this->Locator->FindClosestPoint(x, closest, this->Cell, t, subId, dist2);
      ++this->Missed;
      if (t < 0)
      {
        return -1;
      }
      x[0] = closest[0];
      x[1] = closest[1];
    }
    this->Last = static_cast<std::uint32_t>(t);
    return this->weigh(t, x, weights);
  }

  std::size_t Missed = 0;
  std::size_t Walked = 0; // queries the walk answered

private:
  static constexpr int kWalkSteps = 4096;

  // The triangle across each edge (edge e from corner e to e + 1), by the
  // same sorted edge keys as the edge table; kNone on the boundary.
  void buildNeighbours()
  {
    const std::size_t count = this->Triangles.size() / 3;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> edges(3 * count);
    for (std::size_t i = 0; i < 3 * count; ++i)
    {
      const std::uint32_t a = this->Triangles[i], b = this->Triangles[i - i % 3 + (i % 3 + 1) % 3];
      edges[i] = { edgeKey(a, b), static_cast<std::uint32_t>(i) };
    }
    std::sort(edges.begin(), edges.end());
    this->Across.assign(3 * count, kNone);
    for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    {
      if (edges[i].first == edges[i + 1].first && (i + 2 == edges.size() || edges[i + 2].first != edges[i].first))
      {
        this->Across[edges[i].second] = edges[i + 1].second / 3;
        this->Across[edges[i + 1].second] = edges[i].second / 3;
        ++i;
      }
    }
  }

  // The triangle holding x reached by walking from the last one, or -1.
  vtkIdType walk(const double x[3])
  {
    if (this->Across.empty())
    {
      return -1;
    }
    std::uint32_t t = this->Last;
    for (int step = 0; step < kWalkSteps; ++step)
    {
      const double* p[3] = { this->corner(t, 0), this->corner(t, 1), this->corner(t, 2) };
      const double whole = orient(p[0], p[1], p[2]);
      if (whole == 0.0)
      {
        return -1;
      }
      int out = -1;
      for (int k = 0; k < 3 && out < 0; ++k)
      {
        const int e = (k + step) % 3; // a rotating first edge: no cycle between two triangles
        if (orient(p[e], p[(e + 1) % 3], x) * whole < 0.0)
        {
          out = e;
        }
      }
      if (out < 0)
      {
        ++this->Walked;
        return t;
      }
      t = this->Across[3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(out)];
      if (t == kNone)
      {
        return -1;
      }
    }
    return -1;
  }

  vtkIdType weigh(vtkIdType t, const double x[3], double weights[3]) const
  {
    const double* a = this->corner(t, 0);
    const double* b = this->corner(t, 1);
    const double* c = this->corner(t, 2);
    const double whole = orient(a, b, c);
    weights[0] = weights[1] = weights[2] = 1.0 / 3.0;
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
    return t;
  }

  const double* corner(vtkIdType t, int i) const
  {
    return this->UV + 3 * static_cast<std::size_t>(this->Triangles[3 * static_cast<std::size_t>(t) + i]);
  }

  const std::vector<std::uint32_t>& Triangles;
  vtkNew<vtkPolyData> Flat;
  vtkNew<vtkStaticCellLocator> Locator;
  bool Built = false;
  std::vector<std::uint32_t> Across;
  std::uint32_t Last = 0;
  vtkNew<vtkGenericCell> Cell;
  double Tolerance2 = 0.0;
  const double* UV = nullptr;
};

// Adds `from`'s arrays to `to` but those whose name `to` has (the filter's
// own arrays win a name clash).
void addMissingArrays(vtkDataSetAttributes* from, vtkDataSetAttributes* to)
{
  for (int i = 0; i < from->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = from->GetAbstractArray(i);
    if (array->GetName() && !to->GetAbstractArray(array->GetName()))
    {
      to->AddArray(array);
    }
  }
}

// Point data: exact at the input's vertices (InputPointId), linear in its
// triangles elsewhere.
void transferPoints(vtkPointSet* input, const Conversion& conversion, const vtkRuppertPlanarInput::PlaneFrame& frame,
  TriangleLocator& locator, vtkUnstructuredGrid* output)
{
  vtkPointData* inPoints = input->GetPointData();
  vtkPointData* outPoints = output->GetPointData();
  const vtkIdType vertexCount = output->GetNumberOfPoints();
  if (inPoints->GetNumberOfArrays() == 0 || vertexCount == 0)
  {
    return;
  }
  auto* inputIds = vtkIdTypeArray::SafeDownCast(outPoints->GetArray("InputPointId"));
  vtkNew<vtkPointData> carried;
  carried->InterpolateAllocate(inPoints, vertexCount);
  vtkNew<vtkIdList> corners;
  corners->SetNumberOfIds(3);
  vtkNew<vtkIdList> one;
  one->SetNumberOfIds(1);
  double unit[1] = { 1.0 };
  for (vtkIdType v = 0; v < vertexCount; ++v)
  {
    const vtkIdType inputId = inputIds ? inputIds->GetValue(v) : -1;
    if (inputId >= 0)
    {
      one->SetId(0, inputId);
      carried->InterpolatePoint(inPoints, v, one, unit); // weight 1: the value itself
      continue;
    }
    double p[3], x[3] = { 0, 0, 0 }, weights[3];
    output->GetPoint(v, p);
    frame.project(p, x[0], x[1]);
    const vtkIdType t = locator.locate(x, weights);
    for (int i = 0; i < 3; ++i)
    {
      corners->SetId(i, t < 0 ? 0 : conversion.triangles[3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(i)]);
    }
    carried->InterpolatePoint(inPoints, v, corners, weights);
  }
  addMissingArrays(carried, outPoints);
}

// Cell data and InputCellId: the input cell holding each centroid.
void transferCells(vtkPointSet* input, const Conversion& conversion, const vtkRuppertPlanarInput::PlaneFrame& frame,
  TriangleLocator& locator, vtkUnstructuredGrid* output)
{
  vtkCellData* inCells = input->GetCellData();
  const vtkIdType cellCount = output->GetNumberOfCells();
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
    const vtkIdType t = locator.locate(x, weights);
    const vtkIdType source = t < 0 ? -1 : conversion.triangleCell[static_cast<std::size_t>(t)];
    inputCellIds->SetValue(c, source);
    if (copyCells)
    {
      copied->CopyData(inCells, source < 0 ? 0 : source, c);
    }
  }
  addMissingArrays(copied, output->GetCellData());
  output->GetCellData()->AddArray(inputCellIds);
}

} // namespace

std::size_t transferFields(vtkPointSet* input, const Conversion& conversion,
  const vtkRuppertPlanarInput::PlaneFrame& frame, vtkUnstructuredGrid* output)
{
  TriangleLocator locator(input, conversion, frame);
  transferPoints(input, conversion, frame, locator, output);
  transferCells(input, conversion, frame, locator, output);
  return locator.Missed;
}

} // namespace vtkRuppertMeshInput
