// main.cxx — an outside program using the installed RuppertMesh package.
//
// It meshes one planar straight-line graph twice: a 4 x 4 square with a 1 x 1
// square hole in its middle (the hole is found from the nesting of the two
// loops). Once through a VTK pipeline (vtkPolyData -> vtkRuppertMeshFilter ->
// vtkUnstructuredGrid), once through the engine's own API
// (ruppert::generateMesh). Each mesh must
//   - consist of triangles only, at least area / maxArea of them;
//   - have every angle >= the bound, hence every angle <= 180 - 2 * bound
//     (the other two angles of a triangle are each at least the bound); all
//     input corners are 90 degrees, so no triangle is exempt;
//   - cover exactly the domain: triangle areas add up to 16 - 1, and no
//     triangle's centroid lies inside the hole.
// Exit status 0 when every check holds; each failed check prints one line.
#include "RuppertMesher.h"
#include "vtkRuppertMeshFilter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

namespace
{

constexpr double kMinAngle = 25.0;
constexpr double kMaxArea = 0.05;
// The outer square [0, 4]^2 and the hole [1.5, 2.5]^2.
constexpr double kOuter = 4.0;
constexpr double kHoleLow = 1.5;
constexpr double kHoleHigh = 2.5;
const double kDegreesPerRadian = 180.0 / std::acos(-1.0);
constexpr double kDomainArea = kOuter * kOuter - (kHoleHigh - kHoleLow) * (kHoleHigh - kHoleLow);

int failures = 0;

void check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

// The two loops as corner lists, counter-clockwise.
std::vector<std::vector<double>> squareLoops()
{
  return {
    { 0.0, 0.0, kOuter, 0.0, kOuter, kOuter, 0.0, kOuter },
    { kHoleLow, kHoleLow, kHoleHigh, kHoleLow, kHoleHigh, kHoleHigh, kHoleLow, kHoleHigh },
  };
}

// Checks shared by both meshes, on triangles given by their corners.
struct MeshSummary
{
  std::size_t triangles = 0;
  double area = 0.0;
  double smallestAngle = 180.0;
  double largestAngle = 0.0;
  std::size_t centroidsInHole = 0;

  void addTriangle(const double a[2], const double b[2], const double c[2])
  {
    const double* corners[3] = { a, b, c };
    for (int i = 0; i < 3; ++i)
    {
      // The angle at corner i, between the edges to the two other corners.
      const double* p = corners[i];
      const double* q = corners[(i + 1) % 3];
      const double* r = corners[(i + 2) % 3];
      const double ux = q[0] - p[0], uy = q[1] - p[1];
      const double vx = r[0] - p[0], vy = r[1] - p[1];
      const double angle =
        std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * kDegreesPerRadian;
      smallestAngle = std::min(smallestAngle, angle);
      largestAngle = std::max(largestAngle, angle);
    }
    area += 0.5 * std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    const double cx = (a[0] + b[0] + c[0]) / 3.0;
    const double cy = (a[1] + b[1] + c[1]) / 3.0;
    if (cx > kHoleLow && cx < kHoleHigh && cy > kHoleLow && cy < kHoleHigh)
    {
      ++centroidsInHole;
    }
    ++triangles;
  }

  void checkAll(const std::string& name) const
  {
    check(triangles >= static_cast<std::size_t>(kDomainArea / kMaxArea),
      name + ": " + std::to_string(triangles) + " triangles, fewer than area / maxArea");
    check(std::abs(area - kDomainArea) <= 1e-9 * kDomainArea,
      name + ": triangle areas add up to " + std::to_string(area) + ", not " +
        std::to_string(kDomainArea));
    check(smallestAngle >= kMinAngle - 1e-9,
      name + ": smallest angle " + std::to_string(smallestAngle) + " below the bound");
    check(largestAngle <= 180.0 - 2.0 * kMinAngle + 1e-9,
      name + ": largest angle " + std::to_string(largestAngle) + " above 180 - 2 * bound");
    check(centroidsInHole == 0, name + ": " + std::to_string(centroidsInHole) + " triangles in the hole");
    std::cout << name << ": " << triangles << " triangles, angles " << smallestAngle << " to "
              << largestAngle << " degrees, area " << area << "\n";
  }
};

// Through VTK: the loops as two polygons of one vtkPolyData (a polygon's
// edges, the closing one included, are the filter's segments).
void meshWithVtkFilter()
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polygons;
  for (const auto& loop : squareLoops())
  {
    vtkNew<vtkIdList> ids;
    for (std::size_t i = 0; i < loop.size(); i += 2)
    {
      ids->InsertNextId(points->InsertNextPoint(loop[i], loop[i + 1], 0.0));
    }
    polygons->InsertNextCell(ids);
  }
  vtkNew<vtkPolyData> pslg;
  pslg->SetPoints(points);
  pslg->SetPolys(polygons);

  vtkNew<vtkRuppertMeshFilter> mesher;
  mesher->SetInputData(pslg);
  mesher->SetMinimumAngle(kMinAngle);
  mesher->SetMaximumArea(kMaxArea);
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();

  check(mesh != nullptr && mesh->GetNumberOfCells() > 0, "vtkRuppertMeshFilter: no cells");
  if (mesh == nullptr || mesh->GetNumberOfCells() == 0)
  {
    return;
  }
  MeshSummary summary;
  vtkIdType nonTriangles = 0;
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    if (mesh->GetCellType(cell) != VTK_TRIANGLE)
    {
      ++nonTriangles;
      continue;
    }
    vtkNew<vtkIdList> ids;
    mesh->GetCellPoints(cell, ids);
    double corners[3][3];
    for (int i = 0; i < 3; ++i)
    {
      mesh->GetPoint(ids->GetId(i), corners[i]);
    }
    summary.addTriangle(corners[0], corners[1], corners[2]);
  }
  check(nonTriangles == 0, "vtkRuppertMeshFilter: " + std::to_string(nonTriangles) + " cells are not triangles");
  summary.checkAll("vtkRuppertMeshFilter");

  // The filter's own MinAngle cell array must say what the corners say.
  vtkDataArray* minAngle = mesh->GetCellData()->GetArray("MinAngle");
  check(minAngle != nullptr, "vtkRuppertMeshFilter: no MinAngle cell array");
  if (minAngle != nullptr)
  {
    double range[2];
    minAngle->GetRange(range, 0);
    std::cout << "vtkRuppertMeshFilter: MinAngle range " << range[0] << " to " << range[1] << "\n";
    check(range[0] >= kMinAngle - 1e-9, "MinAngle range starts below the bound");
    check(range[1] <= 60.0 + 1e-9, "MinAngle above 60 degrees, impossible for a triangle");
    check(std::abs(range[0] - summary.smallestAngle) <= 1e-6,
      "MinAngle's smallest value differs from the smallest angle of the corners");
  }
}

// The engine alone: points and segments as flat arrays.
void meshWithEngine()
{
  ruppert::MeshInput input;
  for (const auto& loop : squareLoops())
  {
    const auto first = static_cast<std::uint32_t>(input.points.size() / 2);
    const auto corners = static_cast<std::uint32_t>(loop.size() / 2);
    input.points.insert(input.points.end(), loop.begin(), loop.end());
    for (std::uint32_t i = 0; i < corners; ++i)
    {
      input.segments.push_back(first + i);
      input.segments.push_back(first + (i + 1) % corners);
    }
  }
  ruppert::MeshOptions options;
  options.minAngleDegrees = kMinAngle;
  options.maxArea = kMaxArea;
  const ruppert::MeshOutput mesh = ruppert::generateMesh(input, options);

  MeshSummary summary;
  for (std::size_t t = 0; t + 2 < mesh.triangles.size(); t += 3)
  {
    summary.addTriangle(&mesh.points[2 * mesh.triangles[t]], &mesh.points[2 * mesh.triangles[t + 1]],
      &mesh.points[2 * mesh.triangles[t + 2]]);
  }
  check(summary.triangles == mesh.stats.triangles, "ruppert::generateMesh: stats.triangles disagrees");
  check(mesh.stats.converged, "ruppert::generateMesh: did not converge");
  check(mesh.stats.holesFromNesting >= 1, "ruppert::generateMesh: the inner loop was not a hole");
  summary.checkAll("ruppert::generateMesh");
}

} // namespace

int main()
{
  meshWithVtkFilter();
  meshWithEngine();
  if (failures != 0)
  {
    std::cerr << failures << " check(s) failed\n";
    return 1;
  }
  std::cout << "all checks passed\n";
  return 0;
}
