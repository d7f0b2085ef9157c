// TestSizeField.cxx — vtkRuppertMeshFilter's size field (SizeArrayName, and
// the optional third input SizeField): the mesh honours the field at every
// triangle's centroid and grades with it.
#include "vtkRuppertMeshFilter.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace
{

// The unit square as one closed polyline, with a point array "size".
vtkSmartPointer<vtkPolyData> square(const double sizes[4])
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  const double xy[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  vtkNew<vtkDoubleArray> size;
  size->SetName("size");
  for (int i = 0; i < 4; ++i)
  {
    points->InsertNextPoint(xy[i][0], xy[i][1], 0.0);
    size->InsertNextValue(sizes[i]);
  }
  vtkNew<vtkCellArray> lines;
  const vtkIdType loop[5] = { 0, 1, 2, 3, 0 };
  lines->InsertNextCell(5, loop);
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->GetPointData()->AddArray(size);
  return poly;
}

struct Grading
{
  vtkIdType triangles = 0, tooLong = 0, fineHalf = 0;
  double minAngle = 180.0;
};

Grading measure(vtkUnstructuredGrid* mesh, const std::function<double(double, double)>& field)
{
  Grading g;
  g.triangles = mesh->GetNumberOfCells();
  for (vtkIdType c = 0; c < g.triangles; ++c)
  {
    double p[3][3];
    for (int i = 0; i < 3; ++i)
    {
      mesh->GetPoint(mesh->GetCell(c)->GetPointId(i), p[i]);
    }
    const double cx = (p[0][0] + p[1][0] + p[2][0]) / 3.0, cy = (p[0][1] + p[1][1] + p[2][1]) / 3.0;
    double longest = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      const double* a = p[i];
      const double* b = p[(i + 1) % 3];
      const double* o = p[(i + 2) % 3];
      longest = std::max(longest, std::hypot(a[0] - b[0], a[1] - b[1]));
      const double u[2] = { b[0] - a[0], b[1] - a[1] }, v[2] = { o[0] - a[0], o[1] - a[1] };
      const double angle = std::atan2(std::fabs(u[0] * v[1] - u[1] * v[0]), u[0] * v[0] + u[1] * v[1]);
      g.minAngle = std::min(g.minAngle, angle * 180.0 / 3.14159265358979323846);
    }
    g.tooLong += longest > field(cx, cy) * (1.0 + 1e-9) ? 1 : 0;
    g.fineHalf += cx < 0.5 ? 1 : 0;
  }
  return g;
}

} // namespace

// Sizes at the square's corners (0.02 at x = 0, 0.2 at x = 1), interpolated
// between the input lines: the field is 0.02 + 0.18 x everywhere (linear in
// each triangle of the square's triangulation, and the corners agree).
TEST(SizeField, FromAnInputPointArrayInterpolatedBetweenTheLines)
{
  const double sizes[4] = { 0.02, 0.2, 0.2, 0.02 };
  vtkNew<vtkRuppertMeshFilter> mesher;
  mesher->SetInputData(square(sizes));
  mesher->SetMinimumAngle(25.0);
  mesher->SetSizeArrayName("size");
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  const Grading g = measure(mesh, [](double x, double) { return 0.02 + 0.18 * x; });
  EXPECT_GT(g.triangles, 100);
  EXPECT_EQ(g.tooLong, 0) << "triangles longer than the field at their centroid";
  EXPECT_GE(g.minAngle, 25.0 - 1e-9);
  EXPECT_GT(double(g.fineHalf), 0.75 * double(g.triangles)) << g.fineHalf << " of " << g.triangles;

  // Without the size field: the angle bound alone, far fewer triangles.
  mesher->SetSizeArrayName(nullptr);
  mesher->Update();
  EXPECT_LT(mesher->GetOutput()->GetNumberOfCells() * 10, g.triangles);

  // A name the input does not have is an error, not a silent mesh.
  mesher->SetSizeArrayName("no-such-array");
  mesher->Update();
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfCells(), 0);
}

// A background image with its own size array, finer toward y = 1.
TEST(SizeField, FromABackgroundImage)
{
  const double sizes[4] = { 1, 1, 1, 1 };
  vtkNew<vtkImageData> image;
  image->SetDimensions(11, 11, 1);
  image->SetOrigin(-0.05, -0.05, 0.0);
  image->SetSpacing(0.11, 0.11, 1.0);
  vtkNew<vtkDoubleArray> size;
  size->SetName("h");
  for (int j = 0; j < 11; ++j)
  {
    for (int i = 0; i < 11; ++i)
    {
      const double y = -0.05 + 0.11 * j;
      size->InsertNextValue(0.25 - 0.22 * y);
    }
  }
  image->GetPointData()->AddArray(size);

  vtkNew<vtkRuppertMeshFilter> mesher;
  mesher->SetInputData(square(sizes));
  mesher->SetInputData(2, image);
  mesher->SetMinimumAngle(28.0);
  mesher->SetSizeArrayName("h");
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  // The image field is linear in y (bilinear interpolation of a linear function).
  Grading g = measure(mesh, [](double, double y) { return 0.25 - 0.22 * y; });
  EXPECT_GT(g.triangles, 50);
  EXPECT_EQ(g.tooLong, 0);
  EXPECT_GE(g.minAngle, 28.0 - 1e-9);
  // More triangles in the upper (fine) half.
  vtkIdType upper = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double p[3], centroidY = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      mesh->GetPoint(mesh->GetCell(c)->GetPointId(i), p);
      centroidY += p[1] / 3.0;
    }
    upper += centroidY > 0.5 ? 1 : 0;
  }
  EXPECT_GT(double(upper), 0.65 * double(g.triangles)) << upper << " of " << g.triangles;
}
