// vtkRuppertMeshInput.cxx — see the header for the geometry.
#include "vtkRuppertMeshInput.h"

#include "vtkRuppertMeshFilter.h"

#include "TriangleValueLookup.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkUnsignedCharArray.h"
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

// Points at exactly equal coordinates are one point: a mesh whose cells
// each bring their own copies of their corners (a reader's, or the pieces of
// a distributed mesh gathered under MPI, which repeat the points along the
// parts' borders) shares its edges only through the coordinates. Every cell
// is read with the first of each set of equal points, so the edge keys see a
// shared edge as shared, not as two boundaries on top of each other.
static void mergeCoincidentPoints(vtkPointSet* input, InputCells& cells)
{
  const auto n = static_cast<std::size_t>(input->GetNumberOfPoints());
  std::vector<double> xyz(3 * n);
  for (std::size_t i = 0; i < n; ++i)
  {
    input->GetPoint(static_cast<vtkIdType>(i), &xyz[3 * i]);
  }
  const auto at = [&xyz](std::uint32_t i) { return &xyz[3 * std::size_t(i)]; };
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&at](std::uint32_t a, std::uint32_t b) {
    return std::lexicographical_compare(at(a), at(a) + 3, at(b), at(b) + 3) ||
      (std::equal(at(a), at(a) + 3, at(b)) && a < b);
  });
  std::vector<std::uint32_t> first(n);
  bool merged = false;
  for (std::size_t k = 0; k < n; ++k)
  {
    const bool same = k > 0 && std::equal(at(order[k]), at(order[k]) + 3, at(order[k - 1]));
    first[order[k]] = same ? first[order[k - 1]] : order[k];
    merged = merged || same;
  }
  if (!merged)
  {
    return;
  }
  for (CellList* list : { &cells.faces, &cells.lines, &cells.vertices, &cells.strips })
  {
    for (std::uint32_t& point : list->points)
    {
      point = first[point];
    }
  }
}

InputCells readCells(vtkPointSet* input)
{
  const vtkIdType pointCount = input->GetNumberOfPoints();
  if (pointCount >= static_cast<vtkIdType>(kNone) || input->GetNumberOfCells() >= static_cast<vtkIdType>(kNone))
  {
    throw GraphError{ "more than 4294967294 points or cells" };
  }
  InputCells cells;
  vtkNew<vtkIdList> scratch;
  // A distributed piece's ghost cells are another rank's cells: the gathered
  // whole has them once, from their owner.
  vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
  for (vtkIdType id = 0; id < input->GetNumberOfCells(); ++id)
  {
    if (ghosts && (ghosts->GetValue(id) & vtkDataSetAttributes::DUPLICATECELL))
    {
      continue;
    }
    vtkIdType count;
    const vtkIdType* ids;
    input->GetCellPoints(id, count, ids, scratch);
    for (vtkIdType i = 0; i < count; ++i)
    {
      if (ids[i] < 0 || ids[i] >= pointCount)
      {
        throw GraphError{ "cell " + std::to_string(id) + " refers to point " + std::to_string(ids[i]) +
          ", but the input has " + std::to_string(pointCount) + " points" };
      }
    }
    const int type = input->GetCellType(id);
    const int ring = ringCorners(type, count);
    if (ring >= 3)
    {
      cells.faces.add(id, ids, ring);
      if (type == VTK_PIXEL)
      {
        std::uint32_t* corners = cells.faces.points.data() + cells.faces.start[cells.faces.size() - 1];
        std::swap(corners[2], corners[3]);
      }
      cells.allTriangles = cells.allTriangles && type == VTK_TRIANGLE;
    }
    else if (type == VTK_LINE || type == VTK_POLY_LINE)
    {
      cells.lines.add(id, ids, count);
    }
    else if (type == VTK_VERTEX || type == VTK_POLY_VERTEX)
    {
      cells.vertices.add(id, ids, count);
    }
    else if (type == VTK_TRIANGLE_STRIP)
    {
      cells.strips.add(id, ids, count);
    }
    else if (vtkCellTypes::GetDimension(static_cast<unsigned char>(type)) == 3)
    {
      throw GraphError{ "cell " + std::to_string(id) + " is a " + cellTypeName(type) +
        ", a 3D cell: only 2D cells (triangles, quads, polygons), lines and vertices can be meshed" };
    }
    else if (type != VTK_EMPTY_CELL && ring == 0)
    {
      throw GraphError{ "cell " + std::to_string(id) + " is a " + cellTypeName(type) +
        ": only triangles, quads, polygons, lines and vertices can be meshed" };
    }
  }
  mergeCoincidentPoints(input, cells);
  return cells;
}

int resolveMode(const InputCells& cells, vtkPointSet* input, int meshInput, bool gridInput)
{
  if (cells.faces.size() == 0)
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
  return grid || cells.allTriangles ? vtkRuppertMeshFilter::REFINE_MESH : vtkRuppertMeshFilter::CONSTRAIN_EDGES;
}

vtkSmartPointer<vtkPolyData> asPolyData(vtkPointSet* input, const InputCells& cells)
{
  if (auto* poly = vtkPolyData::SafeDownCast(input))
  {
    return poly;
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(input->GetPoints());
  poly->GetPointData()->ShallowCopy(input->GetPointData());
  poly->GetFieldData()->ShallowCopy(input->GetFieldData());
  // Polydata order: vertices, lines, polygons, strips; the grid's cell data
  // carried over in that order.
  const CellList* lists[4] = { &cells.vertices, &cells.lines, &cells.faces, &cells.strips };
  vtkNew<vtkCellArray> arrays[4];
  std::vector<vtkIdType> ids;
  for (int k = 0; k < 4; ++k)
  {
    for (std::size_t c = 0; c < lists[k]->size(); ++c)
    {
      ids.assign(lists[k]->of(c), lists[k]->of(c) + lists[k]->count(c));
      arrays[k]->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
  }
  poly->SetVerts(arrays[0]);
  poly->SetLines(arrays[1]);
  poly->SetPolys(arrays[2]);
  poly->SetStrips(arrays[3]);
  vtkCellData* from = input->GetCellData();
  if (from->GetNumberOfArrays() > 0)
  {
    vtkCellData* to = poly->GetCellData();
    to->CopyAllocate(from, input->GetNumberOfCells());
    vtkIdType next = 0;
    for (const CellList* list : lists)
    {
      for (const std::uint32_t id : list->cell)
      {
        to->CopyData(from, id, next++);
      }
    }
  }
  return poly;
}

namespace
{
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

  void split(const CellList& faces, Conversion& out, std::vector<EdgeRecord>& edges)
  {
    out.triangles.reserve(3 * faces.size());
    out.triangleCell.reserve(faces.size());
    edges.reserve(faces.points.size());
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      const std::uint32_t* c = faces.of(f);
      const int n = faces.count(f);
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
        out.triangleCell.push_back(faces.cell[f]);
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

// The input's lines as segments (point pairs, zero-length ones dropped).
std::vector<std::uint32_t> lineSegmentsOf(const CellList& lines)
{
  std::vector<std::uint32_t> segments;
  for (std::size_t c = 0; c < lines.size(); ++c)
  {
    const std::uint32_t* ids = lines.of(c);
    for (int i = 0; i + 1 < lines.count(c); ++i)
    {
      if (ids[i] != ids[i + 1])
      {
        segments.insert(segments.end(), { ids[i], ids[i + 1] });
      }
    }
  }
  return segments;
}

// The PSLG: the input's points, its vertices (every cell point when
// refining; a line of one point is a vertex), the constraints and the
// input's line segments as lines.
vtkSmartPointer<vtkPolyData> planarGraph(vtkPointSet* input, const InputCells& cells,
  const std::vector<std::uint32_t>& constraints, const std::vector<std::uint32_t>& lineSegments,
  bool keepCellPoints)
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
    for (const std::uint32_t id : cells.faces.points)
    {
      vertex(id);
    }
  }
  for (const std::uint32_t id : cells.vertices.points)
  {
    vertex(id);
  }
  for (std::size_t c = 0; c < cells.lines.size(); ++c)
  {
    if (cells.lines.count(c) == 1)
    {
      vertex(cells.lines.of(c)[0]);
    }
  }
  for (const std::vector<std::uint32_t>* pairs : { &constraints, &lineSegments })
  {
    for (std::size_t i = 0; i < pairs->size(); i += 2)
    {
      const vtkIdType line[2] = { (*pairs)[i], (*pairs)[i + 1] };
      lines->InsertNextCell(2, line);
    }
  }
  pslg->SetVerts(verts);
  pslg->SetLines(lines);
  if (cells.strips.size() > 0)
  {
    vtkNew<vtkCellArray> strips; // counted by the PSLG reading's warning
    for (std::size_t i = 0; i < cells.strips.size(); ++i)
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

Conversion convert(vtkPointSet* input, const InputCells& cells, int mode, const char* regionArray,
  const char* areaArray)
{
  // RegionArrayName empty: the cell array Region when there is one.
  const bool regionNamed = regionArray && *regionArray;
  vtkDataArray* region = cellArray(input, regionNamed ? regionArray : "Region", "RegionArrayName", !regionNamed);
  vtkDataArray* area = cellArray(input, areaArray, "AreaArrayName", false);

  Conversion out;
  out.cells2d = cells.faces.size();
  if (cells.faces.size() == 0)
  {
    throw GraphError{ "MeshInput Refine/Remesh: the input has no 2D cells (triangles, quads, polygons)" };
  }
  std::vector<EdgeRecord> edges;
  CellSplitter(input->GetPoints()).split(cells.faces, out, edges);
  // The area bounds are not regions: the engine's area field (the filter
  // builds it from triangleBound once the plane is known).
  const RegionKey key{ region, cells.faces.cell };
  std::vector<std::uint32_t> parent(cells.faces.size());
  std::iota(parent.begin(), parent.end(), 0u);
  const std::vector<std::uint32_t> constraints = constraintsOf(edges, key, parent, out);
  const std::vector<std::uint32_t> lineSegments = lineSegmentsOf(cells.lines);
  out.constraints = constraints.size() / 2 + lineSegments.size() / 2;
  out.seeds = regionSeeds(input->GetPoints(), out, key, parent);
  out.regions = static_cast<std::size_t>(out.seeds->GetNumberOfPoints());
  out.pslg = planarGraph(input, cells, constraints, lineSegments, mode == vtkRuppertMeshFilter::REFINE_MESH);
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

double triangleArea(const std::vector<double>& uv, const std::vector<std::uint32_t>& triangles)
{
  double total = 0.0;
  for (std::size_t i = 0; i < triangles.size(); i += 3)
  {
    const double* a = &uv[2 * static_cast<std::size_t>(triangles[i])];
    const double* b = &uv[2 * static_cast<std::size_t>(triangles[i + 1])];
    const double* c = &uv[2 * static_cast<std::size_t>(triangles[i + 2])];
    total += 0.5 * std::abs(orient(a, b, c));
  }
  return total;
}

double checkCells(const Conversion& conversion, const std::vector<double>& uv)
{
  auto at = [&uv](std::uint32_t id) { return uv.data() + 2 * static_cast<std::size_t>(id); };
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
  return triangleArea(uv, conversion.triangles);
}

namespace
{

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
std::size_t transferPoints(vtkPointSet* input, const Conversion& conversion,
  const ruppert::TriangleValueLookup& triangles, const vtkRuppertPlanarInput::PlaneFrame& frame,
  vtkUnstructuredGrid* output)
{
  vtkPointData* inPoints = input->GetPointData();
  vtkPointData* outPoints = output->GetPointData();
  const vtkIdType vertexCount = output->GetNumberOfPoints();
  if (inPoints->GetNumberOfArrays() == 0 || vertexCount == 0)
  {
    return 0;
  }
  auto* inputIds = vtkIdTypeArray::SafeDownCast(outPoints->GetArray("InputPointId"));
  vtkNew<vtkPointData> carried;
  carried->InterpolateAllocate(inPoints, vertexCount);
  vtkNew<vtkIdList> corners;
  corners->SetNumberOfIds(3);
  vtkNew<vtkIdList> one;
  one->SetNumberOfIds(1);
  double unit[1] = { 1.0 };
  std::size_t missed = 0;
  for (vtkIdType v = 0; v < vertexCount; ++v)
  {
    const vtkIdType inputId = inputIds ? inputIds->GetValue(v) : -1;
    if (inputId >= 0)
    {
      one->SetId(0, inputId);
      carried->InterpolatePoint(inPoints, v, one, unit); // weight 1: the value itself
      continue;
    }
    double p[3], u, w;
    output->GetPoint(v, p);
    frame.project(p, u, w);
    ruppert::TriangleValueLookup::Location at = triangles.locate(u, w);
    missed += at.inside ? 0 : 1;
    for (int i = 0; i < 3; ++i)
    {
      corners->SetId(i, at.triangle < 0 ? 0 : conversion.triangles[3 * static_cast<std::size_t>(at.triangle) + i]);
    }
    carried->InterpolatePoint(inPoints, v, corners, at.weights);
  }
  addMissingArrays(carried, outPoints);
  return missed;
}

// Cell data and InputCellId: the input cell holding each centroid.
std::size_t transferCells(vtkPointSet* input, const Conversion& conversion,
  const ruppert::TriangleValueLookup& triangles, const vtkRuppertPlanarInput::PlaneFrame& frame,
  vtkUnstructuredGrid* output)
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
  std::size_t missed = 0;
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    output->GetCellPoints(c, cellPoints);
    double x[2] = { 0, 0 };
    const vtkIdType corners = std::min<vtkIdType>(3, cellPoints->GetNumberOfIds());
    for (vtkIdType i = 0; i < corners; ++i)
    {
      double p[3], u, v;
      output->GetPoint(cellPoints->GetId(i), p);
      frame.project(p, u, v);
      x[0] += u / static_cast<double>(corners);
      x[1] += v / static_cast<double>(corners);
    }
    const ruppert::TriangleValueLookup::Location at = triangles.locate(x[0], x[1]);
    missed += at.inside ? 0 : 1;
    const vtkIdType source = at.triangle < 0 ? -1 : conversion.triangleCell[static_cast<std::size_t>(at.triangle)];
    inputCellIds->SetValue(c, source);
    if (copyCells)
    {
      copied->CopyData(inCells, source < 0 ? 0 : source, c);
    }
  }
  addMissingArrays(copied, output->GetCellData());
  output->GetCellData()->AddArray(inputCellIds);
  return missed;
}

} // namespace

std::size_t transferFields(vtkPointSet* input, const Conversion& conversion,
  const ruppert::TriangleValueLookup& triangles, const vtkRuppertPlanarInput::PlaneFrame& frame,
  vtkUnstructuredGrid* output)
{
  return transferPoints(input, conversion, triangles, frame, output) +
    transferCells(input, conversion, triangles, frame, output);
}

} // namespace vtkRuppertMeshInput

