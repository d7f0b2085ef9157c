// TriangleMeshFiles.cxx — see the header.
#include "TriangleMeshFiles.h"

#include "ToolFailure.h"

#include "TrianglePolyFile.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <vector>

namespace ruppert_mesh
{

namespace
{

// The lines of a Triangle file with comments and blank lines dropped, each
// with its line number.
class Lines
{
public:
  explicit Lines(const std::string& path)
    : Path(path)
    , In(path)
  {
    if (!this->In)
    {
      throw Failure{ "cannot open " + path, kExitInput };
    }
  }

  // The next non-empty line's words; false at the end of the file.
  bool next(std::istringstream& words)
  {
    std::string line;
    while (std::getline(this->In, line))
    {
      ++this->Number;
      const std::size_t hash = line.find('#');
      if (hash != std::string::npos)
      {
        line.erase(hash);
      }
      if (line.find_first_not_of(" \t\r") != std::string::npos)
      {
        words.clear();
        words.str(line);
        return true;
      }
    }
    return false;
  }

  [[noreturn]] void fail(const std::string& reason) const
  {
    throw Failure{ this->Path + ":" + std::to_string(this->Number) + ": " + reason, kExitInput };
  }

private:
  std::string Path;
  std::ifstream In;
  std::size_t Number = 0;
};

// The .node file's vertices as the grid's points (and NodeAttribute<i>
// arrays); returns the index of each node id.
std::unordered_map<std::int64_t, vtkIdType> readNodes(const std::string& base, vtkUnstructuredGrid* grid)
{
  ruppert::PolyFile nodes;
  try
  {
    nodes = ruppert::readPolyFile(base + ".node");
  }
  catch (const std::exception& error)
  {
    throw Failure{ error.what(), kExitInput };
  }
  const std::size_t vertexCount = nodes.mesh.points.size() / 2;
  std::unordered_map<std::int64_t, vtkIdType> indexOfId;
  indexOfId.reserve(vertexCount);
  for (std::size_t i = 0; i < vertexCount; ++i)
  {
    indexOfId.emplace(nodes.vertexIds[i], static_cast<vtkIdType>(i));
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(vertexCount));
  for (std::size_t i = 0; i < vertexCount; ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), nodes.mesh.points[2 * i], nodes.mesh.points[2 * i + 1], 0.0);
  }
  grid->SetPoints(points);
  for (std::uint32_t a = 0; a < nodes.vertexAttributeCount; ++a)
  {
    vtkNew<vtkDoubleArray> attribute;
    attribute->SetName(("NodeAttribute" + std::to_string(a)).c_str());
    attribute->SetNumberOfValues(static_cast<vtkIdType>(vertexCount));
    for (std::size_t i = 0; i < vertexCount; ++i)
    {
      attribute->SetValue(static_cast<vtkIdType>(i), nodes.vertexAttributes[i * nodes.vertexAttributeCount + a]);
    }
    grid->GetPointData()->AddArray(attribute);
  }
  return indexOfId;
}

// The .ele file's triangles as the grid's cells (and TriangleAttribute<i>
// arrays); returns the cell of each triangle id.
std::unordered_map<std::int64_t, vtkIdType> readTriangles(const std::string& elePath, const std::string& base,
  const std::unordered_map<std::int64_t, vtkIdType>& indexOfId, vtkUnstructuredGrid* grid)
{
  Lines ele(elePath);
  std::istringstream words;
  long long triangleCount = 0, corners = 0, attributeCount = 0;
  if (!ele.next(words) || !(words >> triangleCount >> corners))
  {
    ele.fail("expected '<#triangles> <nodes per triangle> [<#attributes>]'");
  }
  if (!(words >> attributeCount))
  {
    attributeCount = 0;
  }
  if (triangleCount < 0 || (corners != 3 && corners != 6) || attributeCount < 0 || attributeCount > 1000)
  {
    ele.fail("expected a triangle count, 3 or 6 nodes per triangle and an attribute count");
  }
  std::vector<vtkSmartPointer<vtkDoubleArray>> attributes;
  for (long long a = 0; a < attributeCount; ++a)
  {
    attributes.push_back(vtkSmartPointer<vtkDoubleArray>::New());
    attributes.back()->SetName(("TriangleAttribute" + std::to_string(a)).c_str());
  }
  std::unordered_map<std::int64_t, vtkIdType> cellOfId;
  grid->AllocateExact(triangleCount, 3 * triangleCount);
  for (long long t = 0; t < triangleCount; ++t)
  {
    if (!ele.next(words))
    {
      ele.fail("the file ends after " + std::to_string(t) + " of " + std::to_string(triangleCount) + " triangles");
    }
    long long id;
    vtkIdType cell[3];
    if (!(words >> id))
    {
      ele.fail("expected a triangle id");
    }
    for (long long c = 0; c < corners; ++c)
    {
      long long node;
      if (!(words >> node))
      {
        ele.fail("expected " + std::to_string(corners) + " node ids");
      }
      if (c < 3)
      {
        const auto found = indexOfId.find(node);
        if (found == indexOfId.end())
        {
          ele.fail("node " + std::to_string(node) + " is not in " + base + ".node");
        }
        cell[c] = found->second;
      }
    }
    for (auto& attribute : attributes)
    {
      double value;
      if (!(words >> value))
      {
        ele.fail("expected " + std::to_string(attributeCount) + " attribute(s)");
      }
      attribute->InsertNextValue(value);
    }
    cellOfId.emplace(id, grid->InsertNextCell(VTK_TRIANGLE, 3, cell));
  }
  for (auto& attribute : attributes)
  {
    grid->GetCellData()->AddArray(attribute);
  }
  return cellOfId;
}

// The optional .area file: a bound per triangle, by triangle id, as the
// cell array TriangleMaxArea.
void readAreas(const std::string& areaPath, const std::string& elePath,
  const std::unordered_map<std::int64_t, vtkIdType>& cellOfId, vtkUnstructuredGrid* grid)
{
  const vtkIdType triangleCount = grid->GetNumberOfCells();
  std::istringstream words;
  Lines area(areaPath);
  long long count = 0;
  if (!area.next(words) || !(words >> count) || count != triangleCount)
  {
    area.fail("expected the triangle count of " + elePath + " (" + std::to_string(triangleCount) + ")");
  }
  vtkNew<vtkDoubleArray> bounds;
  bounds->SetName(kTriangleMaxArea);
  bounds->SetNumberOfValues(triangleCount);
  bounds->Fill(-1.0);
  for (long long t = 0; t < count; ++t)
  {
    long long id;
    double value;
    if (!area.next(words) || !(words >> id >> value))
    {
      area.fail("expected '<triangle id> <maximum area>'");
    }
    const auto found = cellOfId.find(id);
    if (found == cellOfId.end() || !std::isfinite(value))
    {
      area.fail("triangle " + std::to_string(id) + " is not in " + elePath + " or its bound is not finite");
    }
    bounds->SetValue(found->second, value);
  }
  grid->GetCellData()->AddArray(bounds);
}

} // namespace

vtkSmartPointer<vtkUnstructuredGrid> readTriangleMesh(const std::string& elePath)
{
  const std::string base = elePath.substr(0, elePath.size() - 4);
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  const auto indexOfId = readNodes(base, grid);
  const auto cellOfId = readTriangles(elePath, base, indexOfId, grid);
  if (std::ifstream(base + ".area"))
  {
    readAreas(base + ".area", elePath, cellOfId, grid);
  }
  return grid;
}

} // namespace ruppert_mesh
