// TestQuadraticTriangles.cxx — vtkRuppertMeshFilter's QuadraticTriangles
// option and the conversion behind it (Filters/vtkRuppertQuadraticTriangles).
//
// Every quadratic mesh is compared with the linear mesh of the same input and
// settings: the same triangles as corners, one shared node per linear edge at
// its exact midpoint, VTK's node order (checked against the parametric
// coordinates vtkQuadraticTriangle itself declares), point data interpolated
// halfway, cell and field data unchanged.
#include "vtkRuppertMeshFilter.h"
#include "vtkRuppertQuadraticTriangles.h"
#include "vtkTrianglePolyReader.h"

#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkQuadraticTriangle.h"
#include "vtkUnsignedCharArray.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace
{

using Edge = std::pair<vtkIdType, vtkIdType>;

Edge edgeOf(vtkIdType a, vtkIdType b)
{
  return a < b ? Edge(a, b) : Edge(b, a);
}

double field(const double p[3])
{
  return p[0] + 2.0 * p[1];
}

// The input: a Data/ file through vtkTrianglePolyReader, with point arrays
// f = x + 2y (double) and Label = 10 * input index (int) added.
vtkSmartPointer<vtkPolyData> readInput(const std::string& name)
{
  vtkNew<vtkTrianglePolyReader> reader;
  const std::string path = std::string(RUPPERT_DATA_DIR) + "/" + name;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto input = vtkSmartPointer<vtkPolyData>::New();
  input->DeepCopy(reader->GetOutput());
  vtkNew<vtkDoubleArray> f;
  f->SetName("f");
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    f->InsertNextValue(field(input->GetPoint(i)));
    label->InsertNextValue(static_cast<int>(10 * i));
  }
  input->GetPointData()->AddArray(f);
  input->GetPointData()->AddArray(label);
  return input;
}

vtkSmartPointer<vtkUnstructuredGrid> mesh(vtkPolyData* input, bool quadratic, double minAngle,
  double maxArea)
{
  vtkNew<vtkRuppertMeshFilter> filter;
  filter->SetInputData(input);
  filter->SetMinimumAngle(minAngle);
  filter->SetMaximumArea(maxArea);
  filter->SetQuadraticTriangles(quadratic);
  filter->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->ShallowCopy(filter->GetOutput());
  return grid;
}

std::array<vtkIdType, 6> cellIds(vtkUnstructuredGrid* grid, vtkIdType c, vtkIdList* scratch)
{
  std::array<vtkIdType, 6> ids{ -1, -1, -1, -1, -1, -1 };
  grid->GetCellPoints(c, scratch);
  for (vtkIdType k = 0; k < std::min<vtkIdType>(6, scratch->GetNumberOfIds()); ++k)
  {
    ids[static_cast<std::size_t>(k)] = scratch->GetId(k);
  }
  return ids;
}

double cornerArea(vtkUnstructuredGrid* grid, const std::array<vtkIdType, 6>& ids)
{
  double a[3], b[3], d[3];
  grid->GetPoint(ids[0], a);
  grid->GetPoint(ids[1], b);
  grid->GetPoint(ids[2], d);
  return 0.5 * ((b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]));
}

bool samePoint(const double a[3], const double b[3])
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

// Compares a quadratic mesh with the linear mesh of the same run.
void expectQuadraticOf(vtkUnstructuredGrid* linear, vtkUnstructuredGrid* quadratic)
{
  const vtkIdType cells = linear->GetNumberOfCells();
  const vtkIdType vertices = linear->GetNumberOfPoints();
  ASSERT_GT(cells, 0);
  ASSERT_EQ(quadratic->GetNumberOfCells(), cells) << "the same triangles";

  vtkNew<vtkIdList> scratch;
  std::set<Edge> linearEdges;
  double linearArea = 0.0;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    ASSERT_EQ(linear->GetCellType(c), VTK_TRIANGLE) << "QuadraticTriangles off: linear cells";
    const auto ids = cellIds(linear, c, scratch);
    linearArea += cornerArea(linear, ids);
    for (int k = 0; k < 3; ++k)
    {
      linearEdges.insert(edgeOf(ids[k], ids[(k + 1) % 3]));
    }
  }
  const vtkIdType edges = static_cast<vtkIdType>(linearEdges.size());
  ASSERT_EQ(quadratic->GetNumberOfPoints(), vertices + edges)
    << "one node per linear vertex and one per unique linear edge";

  // VTK's own parametric coordinates of the six nodes: node i must sit at
  // corner0 + r (corner1 - corner0) + s (corner2 - corner0).
  vtkNew<vtkQuadraticTriangle> reference;
  const double* pcoords = reference->GetParametricCoords();

  std::map<Edge, vtkIdType> nodeOfEdge;
  std::set<vtkIdType> midNodes;
  double quadraticArea = 0.0;
  double scale = 0.0;
  for (vtkIdType v = 0; v < vertices; ++v)
  {
    const double* p = linear->GetPoint(v);
    scale = std::max({ scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) });
  }
  for (vtkIdType c = 0; c < cells; ++c)
  {
    ASSERT_EQ(quadratic->GetCellType(c), VTK_QUADRATIC_TRIANGLE) << "cell " << c;
    const auto lin = cellIds(linear, c, scratch);
    ASSERT_EQ(scratch->GetNumberOfIds(), 3);
    const auto quad = cellIds(quadratic, c, scratch);
    ASSERT_EQ(scratch->GetNumberOfIds(), 6) << "cell " << c;
    double corner[3][3];
    for (int k = 0; k < 3; ++k)
    {
      double p[3];
      linear->GetPoint(lin[k], corner[k]);
      quadratic->GetPoint(quad[k], p);
      ASSERT_TRUE(samePoint(p, corner[k])) << "cell " << c << " corner " << k
                                           << ": the linear triangle's point, bit for bit";
      ASSERT_EQ(quad[k], lin[k]) << "corner ids are kept";
    }
    quadraticArea += cornerArea(quadratic, quad);
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType node = quad[3 + k];
      ASSERT_GE(node, vertices) << "cell " << c << " mid-edge node " << k << " is a new point";
      ASSERT_LT(node, vertices + edges);
      // Edge (k, k+1): VTK's order (0,1), (1,2), (2,0).
      const double* a = corner[k];
      const double* b = corner[(k + 1) % 3];
      const double midpoint[3] = { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) };
      double p[3];
      quadratic->GetPoint(node, p);
      ASSERT_TRUE(samePoint(p, midpoint))
        << "cell " << c << " node " << 3 + k << " is the exact midpoint of corners " << k
        << " and " << (k + 1) % 3;
      const auto inserted = nodeOfEdge.emplace(edgeOf(lin[k], lin[(k + 1) % 3]), node);
      ASSERT_EQ(inserted.first->second, node)
        << "the two triangles on edge (" << lin[k] << ", " << lin[(k + 1) % 3]
        << ") share its node";
      midNodes.insert(node);
    }
    for (int i = 0; i < 6; ++i)
    {
      const double r = pcoords[3 * i];
      const double s = pcoords[3 * i + 1];
      double p[3];
      quadratic->GetPoint(quad[i], p);
      for (int x = 0; x < 3; ++x)
      {
        const double expected =
          corner[0][x] + r * (corner[1][x] - corner[0][x]) + s * (corner[2][x] - corner[0][x]);
        ASSERT_NEAR(p[x], expected, 1e-14 * std::max(1.0, scale))
          << "cell " << c << " node " << i << " is where VTK's quadratic triangle puts it";
      }
    }
  }
  EXPECT_EQ(static_cast<vtkIdType>(midNodes.size()), edges)
    << "distinct edges have distinct nodes, and every new point is a mid-edge node";
  EXPECT_EQ(nodeOfEdge.size(), linearEdges.size());
  EXPECT_NEAR(quadraticArea, linearArea, 1e-12 * linearArea) << "total area unchanged";

  // Point data: the corners keep every value; mid-edge nodes are halfway.
  vtkPointData* linearData = linear->GetPointData();
  vtkPointData* quadraticData = quadratic->GetPointData();
  auto namesOf = [](vtkPointData* data) {
    std::string names;
    for (int i = 0; i < data->GetNumberOfArrays(); ++i)
    {
      names += std::string(" ") + (data->GetArrayName(i) ? data->GetArrayName(i) : "(unnamed)");
    }
    return names;
  };
  ASSERT_EQ(quadraticData->GetNumberOfArrays(), linearData->GetNumberOfArrays())
    << "linear:" << namesOf(linearData) << "; quadratic:" << namesOf(quadraticData);
  for (int i = 0; i < linearData->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* from = linearData->GetArray(i);
    ASSERT_NE(from, nullptr);
    vtkDataArray* to = quadraticData->GetArray(from->GetName());
    ASSERT_NE(to, nullptr) << from->GetName();
    EXPECT_EQ(to->GetDataType(), from->GetDataType()) << from->GetName();
    ASSERT_EQ(to->GetNumberOfComponents(), from->GetNumberOfComponents());
    ASSERT_EQ(to->GetNumberOfTuples(), vertices + edges) << from->GetName();
    for (vtkIdType v = 0; v < vertices; ++v)
    {
      for (int k = 0; k < from->GetNumberOfComponents(); ++k)
      {
        ASSERT_EQ(to->GetComponent(v, k), from->GetComponent(v, k))
          << from->GetName() << " at corner " << v;
      }
    }
  }
  vtkDataArray* f = quadraticData->GetArray("f");
  vtkDataArray* label = quadraticData->GetArray("Label");
  vtkDataArray* kinds = quadraticData->GetArray("VertexKind");
  vtkDataArray* inputIds = quadraticData->GetArray("InputPointId");
  ASSERT_NE(f, nullptr);
  ASSERT_NE(label, nullptr);
  ASSERT_NE(kinds, nullptr);
  ASSERT_NE(inputIds, nullptr);
  EXPECT_EQ(kinds->GetDataType(), VTK_UNSIGNED_CHAR);
  for (const auto& [edge, node] : nodeOfEdge)
  {
    const double* p = quadratic->GetPoint(node);
    EXPECT_NEAR(f->GetComponent(node, 0), field(p), 1e-12 * std::max(1.0, 3.0 * scale))
      << "the linear field x + 2y is exact at mid-edge node " << node;
    EXPECT_NEAR(f->GetComponent(node, 0),
      0.5 * (f->GetComponent(edge.first, 0) + f->GetComponent(edge.second, 0)),
      1e-12 * std::max(1.0, 3.0 * scale));
    const double la = label->GetComponent(edge.first, 0);
    const double lb = label->GetComponent(edge.second, 0);
    EXPECT_GE(label->GetComponent(node, 0), std::min(la, lb));
    EXPECT_LE(label->GetComponent(node, 0), std::max(la, lb));
    EXPECT_EQ(label->GetComponent(node, 0), std::round(label->GetComponent(node, 0)));
    EXPECT_EQ(kinds->GetComponent(node, 0), vtkRuppertQuadraticTriangles::MidEdgeVertexKind);
    EXPECT_EQ(inputIds->GetComponent(node, 0), -1.0);
  }

  // Cell data and field data: those of the linear mesh, value for value
  // (except the run time).
  vtkCellData* linearCells = linear->GetCellData();
  ASSERT_EQ(quadratic->GetCellData()->GetNumberOfArrays(), linearCells->GetNumberOfArrays());
  for (int i = 0; i < linearCells->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* from = linearCells->GetArray(i);
    vtkDataArray* to = quadratic->GetCellData()->GetArray(from->GetName());
    ASSERT_NE(to, nullptr) << from->GetName();
    ASSERT_EQ(to->GetNumberOfTuples(), cells);
    for (vtkIdType c = 0; c < cells; ++c)
    {
      ASSERT_EQ(to->GetComponent(c, 0), from->GetComponent(c, 0)) << from->GetName() << " " << c;
    }
  }
  vtkFieldData* linearFields = linear->GetFieldData();
  ASSERT_EQ(quadratic->GetFieldData()->GetNumberOfArrays(), linearFields->GetNumberOfArrays());
  for (int i = 0; i < linearFields->GetNumberOfArrays(); ++i)
  {
    if (auto* text = vtkStringArray::SafeDownCast(linearFields->GetAbstractArray(i)))
    {
      auto* copy = vtkStringArray::SafeDownCast(quadratic->GetFieldData()->GetAbstractArray(text->GetName()));
      ASSERT_NE(copy, nullptr) << text->GetName();
      // Every value (FirstRefusalCauses has one per refusal, possibly none).
      ASSERT_EQ(copy->GetNumberOfValues(), text->GetNumberOfValues()) << text->GetName();
      for (vtkIdType j = 0; j < text->GetNumberOfValues(); ++j)
      {
        ASSERT_EQ(copy->GetValue(j), text->GetValue(j)) << text->GetName() << " " << j;
      }
      continue;
    }
    vtkDataArray* from = linearFields->GetArray(i);
    ASSERT_NE(from, nullptr);
    vtkDataArray* to = quadratic->GetFieldData()->GetArray(from->GetName());
    ASSERT_NE(to, nullptr) << from->GetName();
    if (std::strcmp(from->GetName(), "Seconds") == 0)
    {
      continue;
    }
    ASSERT_EQ(to->GetNumberOfValues(), from->GetNumberOfValues()) << from->GetName();
    for (vtkIdType j = 0; j < from->GetNumberOfValues(); ++j)
    {
      ASSERT_EQ(to->GetComponent(j / from->GetNumberOfComponents(),
                  static_cast<int>(j % from->GetNumberOfComponents())),
        from->GetComponent(j / from->GetNumberOfComponents(),
          static_cast<int>(j % from->GetNumberOfComponents())))
        << from->GetName();
    }
  }
}

class QuadraticDataFiles : public ::testing::TestWithParam<std::string>
{
};

TEST_P(QuadraticDataFiles, QuadraticMeshIsTheLinearMeshWithMidEdgeNodes)
{
  const std::string path = std::string(RUPPERT_DATA_DIR) + "/" + GetParam();
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << path << " does not exist";
  }
  const auto input = readInput(GetParam());
  const auto linear = mesh(input, false, 25.0, 0.5);
  const auto quadratic = mesh(input, true, 25.0, 0.5);
  expectQuadraticOf(linear, quadratic);
  std::cout << GetParam() << " at 25 degrees, area <= 0.5: " << linear->GetNumberOfCells()
            << " triangles, " << linear->GetNumberOfPoints() << " vertices -> "
            << quadratic->GetNumberOfPoints() << " quadratic nodes\n";
}

INSTANTIATE_TEST_SUITE_P(RuppertMeshFilter, QuadraticDataFiles,
  ::testing::Values("letter-a.poly", "square-with-holes.poly", "letter-r.poly"),
  [](const ::testing::TestParamInfo<std::string>& info) {
    std::string name = info.param.substr(0, info.param.find('.'));
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
  });

// letter-a (one connected piece with one hole, its counter): Euler's formula
// V - E + F = 2 with F = T + 2 faces (the outside and the hole) gives
// E = V + T, so the quadratic mesh has 2V + T nodes.
TEST(RuppertMeshFilterQuadratic, LetterAObeysEulersFormula)
{
  const auto input = readInput("letter-a.poly");
  const auto linear = mesh(input, false, 20.0, 0.0);
  const auto quadratic = mesh(input, true, 20.0, 0.0);
  const vtkIdType v = linear->GetNumberOfPoints();
  const vtkIdType t = linear->GetNumberOfCells();
  EXPECT_EQ(quadratic->GetNumberOfPoints(), 2 * v + t);
  EXPECT_EQ(quadratic->GetNumberOfCells(), t);
  std::cout << "letter-a at the defaults: " << t << " triangles, " << v << " vertices -> "
            << quadratic->GetNumberOfPoints() << " quadratic nodes\n";
}

TEST(RuppertMeshFilterQuadratic, PropertyDefaultsOffAndIsPrinted)
{
  vtkNew<vtkRuppertMeshFilter> filter;
  EXPECT_FALSE(filter->GetQuadraticTriangles());
  std::ostringstream off;
  filter->Print(off);
  EXPECT_NE(off.str().find("QuadraticTriangles: Off"), std::string::npos) << off.str();
  filter->QuadraticTrianglesOn();
  EXPECT_TRUE(filter->GetQuadraticTriangles());
  std::ostringstream on;
  filter->Print(on);
  EXPECT_NE(on.str().find("QuadraticTriangles: On"), std::string::npos) << on.str();
}

// Turning the option on and off again re-executes the filter each time.
// The grid's distinct cell types (which the filter records for linear
// meshes, in VTK's cache) follow each time.
TEST(RuppertMeshFilterQuadratic, TogglingReExecutes)
{
  const auto input = readInput("letter-a.poly");
  vtkNew<vtkRuppertMeshFilter> filter;
  auto expectOnlyType = [&](int type) {
    vtkUnsignedCharArray* distinct = filter->GetOutput()->GetDistinctCellTypesArray();
    ASSERT_EQ(distinct->GetNumberOfValues(), 1);
    EXPECT_EQ(distinct->GetValue(0), type);
  };
  filter->SetInputData(input);
  filter->Update();
  const vtkIdType cells = filter->GetOutput()->GetNumberOfCells();
  const vtkIdType points = filter->GetOutput()->GetNumberOfPoints();
  ASSERT_GT(cells, 0);
  EXPECT_EQ(filter->GetOutput()->GetCellType(0), VTK_TRIANGLE);
  expectOnlyType(VTK_TRIANGLE);
  filter->QuadraticTrianglesOn();
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), cells);
  EXPECT_GT(filter->GetOutput()->GetNumberOfPoints(), points);
  EXPECT_EQ(filter->GetOutput()->GetCellType(cells - 1), VTK_QUADRATIC_TRIANGLE);
  expectOnlyType(VTK_QUADRATIC_TRIANGLE);
  filter->QuadraticTrianglesOff();
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), cells);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), points);
  expectOnlyType(VTK_TRIANGLE);
  for (vtkIdType c = 0; c < cells; ++c)
  {
    ASSERT_EQ(filter->GetOutput()->GetCellType(c), VTK_TRIANGLE);
  }
}

// The conversion on its own, on two triangles of the unit square sharing
// the diagonal: 4 vertices and 5 edges give 9 nodes, the diagonal's shared.
TEST(RuppertQuadraticTriangles, TwoTrianglesShareTheDiagonalNode)
{
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(0, 1, 0);
  grid->SetPoints(points);
  const vtkIdType first[3] = { 0, 1, 2 };
  const vtkIdType second[3] = { 0, 2, 3 };
  grid->Allocate(2);
  grid->InsertNextCell(VTK_TRIANGLE, 3, first);
  grid->InsertNextCell(VTK_TRIANGLE, 3, second);
  vtkNew<vtkUnsignedCharArray> kinds;
  kinds->SetName("VertexKind");
  vtkNew<vtkIdTypeArray> inputIds;
  inputIds->SetName("InputPointId");
  vtkNew<vtkDoubleArray> vectors;
  vectors->SetName("xy");
  vectors->SetNumberOfComponents(2);
  for (vtkIdType v = 0; v < 4; ++v)
  {
    kinds->InsertNextValue(static_cast<unsigned char>(v));
    inputIds->InsertNextValue(v);
    const double* p = points->GetPoint(v);
    vectors->InsertNextTuple2(p[0], p[1]);
  }
  grid->GetPointData()->AddArray(kinds);
  grid->GetPointData()->AddArray(inputIds);
  grid->GetPointData()->AddArray(vectors);
  vtkNew<vtkDoubleArray> cellValue;
  cellValue->SetName("c");
  cellValue->InsertNextValue(7.0);
  cellValue->InsertNextValue(8.0);
  grid->GetCellData()->AddArray(cellValue);

  ASSERT_EQ(vtkRuppertQuadraticTriangles::Convert(grid), 5);
  ASSERT_EQ(grid->GetNumberOfPoints(), 9);
  ASSERT_EQ(grid->GetNumberOfCells(), 2);
  vtkNew<vtkIdList> ids;
  grid->GetCellPoints(0, ids);
  ASSERT_EQ(ids->GetNumberOfIds(), 6);
  const vtkIdType diagonalInFirst = ids->GetId(5); // edge (2, 0)
  grid->GetCellPoints(1, ids);
  EXPECT_EQ(ids->GetId(3), diagonalInFirst) << "edge (0, 2) of the second triangle";
  const double* d = grid->GetPoint(diagonalInFirst);
  EXPECT_EQ(d[0], 0.5);
  EXPECT_EQ(d[1], 0.5);
  vtkDataArray* xy = grid->GetPointData()->GetArray("xy");
  ASSERT_NE(xy, nullptr);
  for (vtkIdType v = 0; v < 9; ++v)
  {
    EXPECT_EQ(xy->GetComponent(v, 0), grid->GetPoint(v)[0]) << "a 2-component array at " << v;
    EXPECT_EQ(xy->GetComponent(v, 1), grid->GetPoint(v)[1]);
    const double kind = grid->GetPointData()->GetArray("VertexKind")->GetComponent(v, 0);
    const double inputId = grid->GetPointData()->GetArray("InputPointId")->GetComponent(v, 0);
    EXPECT_EQ(kind, v < 4 ? static_cast<double>(v) : 5.0);
    EXPECT_EQ(inputId, v < 4 ? static_cast<double>(v) : -1.0);
  }
  EXPECT_EQ(grid->GetCellData()->GetArray("c")->GetComponent(1, 0), 8.0);
  EXPECT_EQ(grid->GetCellType(1), VTK_QUADRATIC_TRIANGLE);
}

TEST(RuppertQuadraticTriangles, NonTriangleCellsAreRefusedAndLeftAlone)
{
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 4; ++i)
  {
    points->InsertNextPoint(i % 2, i / 2, 0);
  }
  grid->SetPoints(points);
  const vtkIdType quad[4] = { 0, 1, 3, 2 };
  grid->Allocate(1);
  grid->InsertNextCell(VTK_QUAD, 4, quad);
  EXPECT_EQ(vtkRuppertQuadraticTriangles::Convert(grid), -1);
  EXPECT_EQ(grid->GetNumberOfPoints(), 4);
  EXPECT_EQ(grid->GetCellType(0), VTK_QUAD);

  vtkNew<vtkUnstructuredGrid> empty;
  EXPECT_EQ(vtkRuppertQuadraticTriangles::Convert(empty), 0);
  EXPECT_EQ(vtkRuppertQuadraticTriangles::Convert(nullptr), -1);
}

} // namespace
