// TestOutputArrays.cxx — how vtkRuppertMeshFilter's output arrays are made
// (issue 22): the triangle measures with their own arctangent
// (Filters/vtkRuppertTriangleQuality.h, a private header) and the engine's
// vectors adopted by VTK arrays (Filters/vtkRuppertAdoptedArrays.h), which
// must behave as any VTK array does: outlive the filter, be shared by
// shallow copies, copied by deep ones, and grow. Every mesh goes through the
// independent verifier.
#include "vtkRuppertMeshFilter.h"
#include "vtkRuppertTriangleQuality.h"

#include "FilterTestSupport.h"
#include "MeshVerifier.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkTypeInt32Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace filtertest;

namespace
{

// Distance in ulps between two finite doubles of the same sign.
std::int64_t ulpsBetween(double a, double b)
{
  std::int64_t ia = 0, ib = 0;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia > ib ? ia - ib : ib - ia;
}

TEST(TriangleQuality, ArctangentIsWithinFourUlps)
{
  using vtkRuppertTriangleQuality::arctangent;
  std::vector<double> xs = { 0.0, 1.0, 1e-300, 1e300, 0.5, 2.0, std::sqrt(3.0), 1.0 / std::sqrt(3.0) };
  for (int k = 0; k <= 16; ++k)
  {
    // Around the sixteenths and half-sixteenths, where the table index changes.
    for (double at : { k / 16.0, (k + 0.5) / 16.0 })
    {
      xs.push_back(at);
      xs.push_back(std::nextafter(at, 0.0));
      xs.push_back(std::nextafter(at, 2.0));
      if (at > 0.0)
      {
        xs.push_back(1.0 / at);
      }
    }
  }
  std::mt19937_64 random(22);
  std::uniform_real_distribution<double> exponent(-30.0, 30.0);
  for (int i = 0; i < 200000; ++i)
  {
    xs.push_back(std::pow(2.0, exponent(random)));
  }
  std::int64_t worst = 0;
  for (double x : xs)
  {
    const std::int64_t ulps = ulpsBetween(arctangent(x), std::atan(x));
    ASSERT_LE(ulps, 4) << "x = " << x;
    worst = std::max(worst, ulps);
  }
  EXPECT_EQ(arctangent(std::numeric_limits<double>::infinity()), std::atan(std::numeric_limits<double>::infinity()));
  std::cout << "arctangent: at most " << worst << " ulp(s) from std::atan over " << xs.size() << " values\n";
}

TEST(TriangleQuality, MeasuresAgreeWithTheirDefinitions)
{
  // Random triangles, each measured against atan2 at all three corners.
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i)
  {
    double p[3][2];
    for (auto& corner : p)
    {
      corner[0] = coordinate(random);
      corner[1] = coordinate(random);
    }
    const auto quality = vtkRuppertTriangleQuality::measureTriangle(p[0], p[1], p[2]);
    double angles[3], lengths[3];
    for (int k = 0; k < 3; ++k)
    {
      const double* a = p[k];
      const double* b = p[(k + 1) % 3];
      const double* c = p[(k + 2) % 3];
      const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
      angles[k] = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / M_PI;
      lengths[k] = std::hypot(c[0] - b[0], c[1] - b[1]);
    }
    const double area =
      0.5 * std::abs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]));
    const double smallest = std::min({ angles[0], angles[1], angles[2] });
    const double ratio = lengths[0] * lengths[1] * lengths[2] / (4.0 * area) /
      std::min({ lengths[0], lengths[1], lengths[2] });
    ASSERT_NEAR(quality.minAngle, smallest, 1e-9 * smallest) << "triangle " << i;
    ASSERT_NEAR(quality.maxAngle, std::max({ angles[0], angles[1], angles[2] }), 1e-9 * 180.0) << "triangle " << i;
    ASSERT_NEAR(quality.area, area, 1e-9 * area) << "triangle " << i;
    ASSERT_NEAR(quality.radiusEdgeRatio, ratio, 1e-8 * ratio) << "triangle " << i;
  }
}

// The unit square with a square hole [0.4, 0.6]^2 by nesting, refined at 30
// degrees; the verifier checks the mesh.
vtkSmartPointer<vtkUnstructuredGrid> meshOfSquareWithHole(PolyBuilder& input, double seedAttribute)
{
  std::vector<vtkIdType> outer, hole;
  input.square(0, 0, 1, 1, outer);
  input.polygon(outer);
  input.square(0.4, 0.4, 0.6, 0.6, hole);
  input.polygon(hole);
  if (seedAttribute != 0.0)
  {
    vtkNew<vtkDoubleArray> regions;
    regions->SetName("RegionSeeds");
    regions->SetNumberOfComponents(4);
    const double seed[4] = { 0.2, 0.2, seedAttribute, 0.0 };
    regions->InsertNextTuple(seed);
    input.polyData->GetFieldData()->AddArray(regions);
  }
  vtkNew<vtkRuppertMeshFilter> filter;
  filter->SetInputData(input.polyData);
  filter->SetMinimumAngle(30.0);
  filter->SetMaximumArea(0.001);
  filter->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->ShallowCopy(filter->GetOutput());
  const ExtractedMesh mesh = extract(grid);
  expectSquareWithHoleMeshVerified(mesh, input.pslg);
  return grid; // the filter, and its output, are gone: the copy holds the arrays
}

TEST(OutputArrays, AdoptedArraysOutliveTheFilterAndGrow)
{
  PolyBuilder input;
  const vtkSmartPointer<vtkUnstructuredGrid> grid = meshOfSquareWithHole(input, 0.0);
  const vtkIdType cells = grid->GetNumberOfCells();
  ASSERT_GT(cells, 500);

  // The connectivity is the engine's 32-bit triangles, read through VTK.
  auto* connectivity = vtkTypeInt32Array::SafeDownCast(grid->GetCells()->GetConnectivityArray());
  ASSERT_NE(connectivity, nullptr);
  ASSERT_EQ(connectivity->GetNumberOfValues(), 3 * cells);
  for (vtkIdType i = 0; i < connectivity->GetNumberOfValues(); ++i)
  {
    ASSERT_GE(connectivity->GetValue(i), 0);
    ASSERT_LT(connectivity->GetValue(i), grid->GetNumberOfPoints());
  }

  // Without region seeds every Region value is 0.
  vtkDataArray* region = grid->GetCellData()->GetArray("Region");
  ASSERT_NE(region, nullptr);
  ASSERT_STREQ(region->GetClassName(), "vtkDoubleArray");
  for (vtkIdType c = 0; c < cells; ++c)
  {
    ASSERT_EQ(region->GetComponent(c, 0), 0.0);
  }

  // A deep copy has its own arrays, equal to these.
  vtkNew<vtkUnstructuredGrid> deep;
  deep->DeepCopy(grid);
  auto* kinds = vtkUnsignedCharArray::SafeDownCast(grid->GetPointData()->GetArray("VertexKind"));
  auto* deepKinds = vtkUnsignedCharArray::SafeDownCast(deep->GetPointData()->GetArray("VertexKind"));
  ASSERT_NE(kinds, nullptr);
  ASSERT_NE(deepKinds, nullptr);
  EXPECT_NE(kinds->GetPointer(0), deepKinds->GetPointer(0));
  for (vtkIdType v = 0; v < grid->GetNumberOfPoints(); ++v)
  {
    ASSERT_EQ(kinds->GetValue(v), deepKinds->GetValue(v));
    ASSERT_LE(kinds->GetValue(v), 4);
  }

  // Growing an adopted array moves it into VTK's own memory, values kept.
  auto* inputIds = vtkIdTypeArray::SafeDownCast(grid->GetPointData()->GetArray("InputPointId"));
  ASSERT_NE(inputIds, nullptr);
  std::vector<vtkIdType> before(inputIds->GetPointer(0), inputIds->GetPointer(0) + inputIds->GetNumberOfValues());
  for (int i = 0; i < 100000; ++i)
  {
    inputIds->InsertNextValue(i);
  }
  for (std::size_t v = 0; v < before.size(); ++v)
  {
    ASSERT_EQ(inputIds->GetValue(static_cast<vtkIdType>(v)), before[v]);
  }
  EXPECT_EQ(inputIds->GetValue(inputIds->GetNumberOfValues() - 1), 99999);
}

TEST(OutputArrays, RegionArrayCarriesTheSeedsAttribute)
{
  PolyBuilder input;
  const vtkSmartPointer<vtkUnstructuredGrid> grid = meshOfSquareWithHole(input, 7.0);
  vtkDataArray* region = grid->GetCellData()->GetArray("Region");
  ASSERT_NE(region, nullptr);
  ASSERT_EQ(region->GetNumberOfTuples(), grid->GetNumberOfCells());
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    ASSERT_EQ(region->GetComponent(c, 0), 7.0) << "cell " << c;
  }
}

} // namespace
