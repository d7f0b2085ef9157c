// TestMeshInput.cxx — mesh input through the C++ filter (issue 21): a
// vtkDelaunay2D triangulation refined at 30 degrees and the filter's own
// output refined again with a quarter of the area bound, every mesh through
// the independent verifier with the input's points as points that must be
// vertices; a size field on mesh input; one error line for a 3D cell and a
// folded cell. (Testing/MeshInput compares with Triangle and runs the plugin
// and the tool.)
#include "FilterTestSupport.h"
#include "MeshInputTestSupport.h"

#include "vtkRuppertMeshFilter.h"

#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkPointData.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

namespace
{

using filtertest::MessageCounter;

// 200 random points in the unit square (fixed seed), triangulated by
// vtkDelaunay2D, with a point array Size.
vtkSmartPointer<vtkPolyData> delaunayOfRandomPoints()
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(1234);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> size;
  size->SetName("Size");
  for (int i = 0; i < 200; ++i)
  {
    const double x = random->GetNextValue();
    const double y = random->GetNextValue();
    points->InsertNextPoint(x, y, 0.0);
    size->InsertNextValue(x < 0.5 ? 0.02 : 0.2);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(size);
  return filtertest::delaunayOf(cloud);
}

// The dataset's points and its boundary edges (edges of one 2D cell): the
// PSLG the verifier checks a refinement of it against.
meshcheck::Pslg boundaryPslg(vtkDataSet* data)
{
  meshcheck::Pslg pslg;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    pslg.points.insert(pslg.points.end(), { p[0], p[1] });
  }
  std::map<std::pair<vtkIdType, vtkIdType>, int> count;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
  {
    data->GetCellPoints(c, ids);
    const vtkIdType n = ids->GetNumberOfIds();
    for (vtkIdType k = 0; n >= 3 && k < n; ++k)
    {
      const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % n);
      ++count[{ std::min(a, b), std::max(a, b) }];
    }
  }
  for (const auto& [edge, cells] : count)
  {
    if (cells == 1)
    {
      pslg.segments.insert(
        pslg.segments.end(), { static_cast<std::uint32_t>(edge.first), static_cast<std::uint32_t>(edge.second) });
    }
  }
  return pslg;
}

double totalArea(vtkUnstructuredGrid* mesh)
{
  double total = 0.0;
  vtkDataArray* area = mesh->GetCellData()->GetArray("Area");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    total += area->GetComponent(c, 0);
  }
  return total;
}

double largestArea(vtkUnstructuredGrid* mesh)
{
  double range[2];
  mesh->GetCellData()->GetArray("Area")->GetRange(range);
  return range[1];
}

std::set<vtkIdType> keptInputPoints(vtkUnstructuredGrid* mesh)
{
  std::set<vtkIdType> kept;
  auto* ids = vtkIdTypeArray::SafeDownCast(mesh->GetPointData()->GetArray("InputPointId"));
  for (vtkIdType v = 0; ids && v < ids->GetNumberOfValues(); ++v)
  {
    if (ids->GetValue(v) >= 0)
    {
      kept.insert(ids->GetValue(v));
    }
  }
  return kept;
}

vtkSmartPointer<vtkUnstructuredGrid> meshOf(vtkDataObject* input, double minAngle, double maxArea, int* errors)
{
  const filtertest::FilterRun run = filtertest::runFilter(input, minAngle, maxArea);
  *errors = run.errors;
  return run.mesh;
}

TEST(MeshInput, DelaunayRefinedAndRefinedAgainWithAQuarterOfTheAreaBound)
{
  vtkSmartPointer<vtkPolyData> triangulation = delaunayOfRandomPoints();
  int errors = 0;
  vtkSmartPointer<vtkUnstructuredGrid> first = meshOf(triangulation, 30.0, 0.0, &errors);
  ASSERT_EQ(errors, 0);
  ASSERT_GT(first->GetNumberOfCells(), triangulation->GetNumberOfCells());
  EXPECT_EQ(keptInputPoints(first).size(), 200u) << "every input vertex stays a vertex";
  meshcheck::Criteria criteria;
  criteria.minAngleDegrees = 30.0;
  const meshcheck::Pslg hull = boundaryPslg(triangulation);
  filtertest::ExtractedMesh extracted = filtertest::extract(first);
  meshcheck::Report report = meshcheck::verifyMesh(extracted.points, extracted.triangles, hull, criteria);
  EXPECT_TRUE(report.ok) << filtertest::failuresOf(report);
  EXPECT_EQ(report.inputPointsOutsideMesh, 0u);

  // The filter's own output (a vtkUnstructuredGrid) refined again.
  const double bound = largestArea(first) / 4.0;
  vtkSmartPointer<vtkUnstructuredGrid> second = meshOf(first, 30.0, bound, &errors);
  ASSERT_EQ(errors, 0);
  EXPECT_GT(second->GetNumberOfCells(), first->GetNumberOfCells());
  EXPECT_LE(largestArea(second), bound * (1.0 + 1e-12));
  EXPECT_NEAR(totalArea(second), totalArea(first), 1e-12 * totalArea(first));
  double before[6], after[6];
  first->GetBounds(before);
  second->GetBounds(after);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(before[i], after[i]) << "bound " << i;
  }
  EXPECT_EQ(keptInputPoints(second).size(), static_cast<std::size_t>(first->GetNumberOfPoints()));
  criteria.maxArea = bound;
  extracted = filtertest::extract(second);
  report = meshcheck::verifyMesh(extracted.points, extracted.triangles, boundaryPslg(first), criteria);
  EXPECT_TRUE(report.ok) << filtertest::failuresOf(report);
  // The first mesh's fields came along: its Size point array.
  EXPECT_NE(second->GetPointData()->GetArray("Size"), nullptr);
}

TEST(MeshInput, SizeArrayWorksOnMeshInput)
{
  vtkSmartPointer<vtkPolyData> triangulation = delaunayOfRandomPoints();
  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetController(nullptr);
  filter->SetInputData(triangulation);
  filter->SetMinimumAngle(25.0);
  filter->SetSizeArrayName("Size");
  filter->Update();
  ASSERT_EQ(messages.errors, 0) << messages.lastError;
  vtkUnstructuredGrid* mesh = filter->GetOutput();
  // The size is 0.02 left of x = 0.5 (linear in the input triangles across
  // it): triangles well inside the left part have short edges, the right
  // part is much coarser.
  vtkNew<vtkIdList> ids;
  double longestLeft = 0.0, longestRight = 0.0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(ids->GetId(k), p[k]);
    }
    double longest = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      longest = std::max(longest, std::hypot(p[k][0] - p[(k + 1) % 3][0], p[k][1] - p[(k + 1) % 3][1]));
    }
    const double cx = (p[0][0] + p[1][0] + p[2][0]) / 3.0;
    (cx < 0.3 ? longestLeft : longestRight) =
      std::max(cx < 0.3 ? longestLeft : longestRight, cx < 0.3 || cx > 0.7 ? longest : 0.0);
  }
  EXPECT_LE(longestLeft, 0.02 * (1 + 1e-9));
  EXPECT_GT(longestRight, 0.05);
}

TEST(MeshInput, FoldedCellAndThreeDimensionalCellAreOneError)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(0.3, 0.3, 0);
  vtkNew<vtkUnstructuredGrid> folded;
  folded->SetPoints(points);
  const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 1, 2, 3 };
  folded->InsertNextCell(VTK_TRIANGLE, 3, a);
  folded->InsertNextCell(VTK_TRIANGLE, 3, b);
  int errors = 0;
  EXPECT_EQ(meshOf(folded, 20.0, 0.0, &errors)->GetNumberOfCells(), 0);
  EXPECT_EQ(errors, 1);

  EXPECT_EQ(meshOf(filtertest::unitTetra(), 20.0, 0.0, &errors)->GetNumberOfCells(), 0);
  EXPECT_EQ(errors, 1);
}

} // namespace
