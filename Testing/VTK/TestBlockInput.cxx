// TestBlockInput.cxx — composite input through the C++ filter (issue 21):
// a vtkMultiBlockDataSet (and a vtkPartitionedDataSetCollection) of two
// triangulated squares that share a border, meshed as one conforming mesh,
// a region a block (its index, or its own Region array); one error line for
// a leaf of another type and for a 3D cell in a leaf; and a clockwise mesh
// refined as its counter-clockwise twin. Every mesh through the independent
// verifier: the blocks' boundary edges (the shared border among them) must
// be chains of mesh edges, the area the union's.
#include "FilterTestSupport.h"
#include "MeshInputTestSupport.h"

#include "vtkRuppertMeshFilter.h"

#include "vtkCellData.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

namespace
{

// The square [x0, x0 + 1] x [0, 1] sampled on a 5 x 5 grid (plus a few
// inner points off the grid), triangulated by vtkDelaunay2D: two squares
// side by side share the points of their common border exactly.
vtkSmartPointer<vtkPolyData> triangulatedSquare(double x0)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i <= 4; ++i)
  {
    for (int j = 0; j <= 4; ++j)
    {
      points->InsertNextPoint(x0 + 0.25 * i, 0.25 * j, 0.0);
    }
  }
  points->InsertNextPoint(x0 + 0.31, 0.43, 0.0);
  points->InsertNextPoint(x0 + 0.62, 0.71, 0.0);
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  return filtertest::delaunayOf(cloud);
}

// The blocks' points (each coordinate once) and every block's boundary
// edges (the edges of one of its cells), each once: the PSLG a conforming
// mesh of the blocks must hold, their shared border included.
meshcheck::Pslg blockBorders(const std::vector<vtkPolyData*>& blocks)
{
  meshcheck::Pslg pslg;
  std::map<std::pair<double, double>, std::uint32_t> index;
  std::set<std::pair<std::uint32_t, std::uint32_t>> segments;
  vtkNew<vtkIdList> ids;
  for (vtkPolyData* block : blocks)
  {
    std::vector<std::uint32_t> global(static_cast<std::size_t>(block->GetNumberOfPoints()));
    for (vtkIdType i = 0; i < block->GetNumberOfPoints(); ++i)
    {
      double p[3];
      block->GetPoint(i, p);
      const auto [at, added] = index.emplace(std::make_pair(p[0], p[1]), static_cast<std::uint32_t>(index.size()));
      if (added)
      {
        pslg.points.insert(pslg.points.end(), { p[0], p[1] });
      }
      global[static_cast<std::size_t>(i)] = at->second;
    }
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (vtkIdType c = 0; c < block->GetNumberOfCells(); ++c)
    {
      block->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        const std::uint32_t a = global[ids->GetId(k)], b = global[ids->GetId((k + 1) % ids->GetNumberOfIds())];
        ++uses[{ std::min(a, b), std::max(a, b) }];
      }
    }
    for (const auto& [edge, count] : uses)
    {
      if (count == 1)
      {
        segments.insert(edge);
      }
    }
  }
  for (const auto& [a, b] : segments)
  {
    pslg.segments.insert(pslg.segments.end(), { a, b });
  }
  return pslg;
}

using Meshed = filtertest::FilterRun;

Meshed meshOf(vtkDataObject* input, double minAngle, double maxArea)
{
  return filtertest::runFilter(input, minAngle, maxArea);
}

// The verifier on `mesh` against the blocks' borders, at `minAngle` and
// `maxArea`, the area that of the union (`area`).
void expectVerified(vtkUnstructuredGrid* mesh, const meshcheck::Pslg& borders, double minAngle, double maxArea,
  double area)
{
  meshcheck::Criteria criteria;
  criteria.minAngleDegrees = minAngle;
  criteria.maxArea = maxArea;
  criteria.expectedArea = area;
  const filtertest::ExtractedMesh extracted = filtertest::extract(mesh);
  const meshcheck::Report report = meshcheck::verifyMesh(extracted.points, extracted.triangles, borders, criteria);
  EXPECT_TRUE(report.ok) << filtertest::failuresOf(report);
  EXPECT_EQ(report.inputPointsOutsideMesh, 0u);
}

// The region of every triangle whose centroid is left (x < 1) and right of
// the border.
std::pair<std::set<double>, std::set<double>> regionsBySide(vtkUnstructuredGrid* mesh)
{
  std::pair<std::set<double>, std::set<double>> sides;
  vtkDataArray* region = mesh->GetCellData()->GetArray("Region");
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; region && c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    double x = 0.0;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      x += mesh->GetPoint(ids->GetId(k))[0] / static_cast<double>(ids->GetNumberOfIds());
    }
    (x < 1.0 ? sides.first : sides.second).insert(region->GetComponent(c, 0));
  }
  return sides;
}

TEST(BlockInput, TwoAdjoiningSquaresMeshAsOneConformingMeshARegionEach)
{
  vtkSmartPointer<vtkPolyData> left = triangulatedSquare(0.0), right = triangulatedSquare(1.0);
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(2);
  blocks->SetBlock(0, left);
  blocks->SetBlock(1, right);
  const Meshed meshed = meshOf(blocks, 30.0, 0.01);
  ASSERT_EQ(meshed.errors, 0) << meshed.lastError;
  ASSERT_GT(meshed.mesh->GetNumberOfCells(), left->GetNumberOfCells() + right->GetNumberOfCells());
  expectVerified(meshed.mesh, blockBorders({ left, right }), 30.0, 0.01, 2.0);
  const auto [leftRegions, rightRegions] = regionsBySide(meshed.mesh);
  EXPECT_EQ(leftRegions, std::set<double>{ 0.0 });
  EXPECT_EQ(rightRegions, std::set<double>{ 1.0 });
  // The border's points are one set: the mesh's vertices on x = 1 are
  // shared by triangles of both regions (no seam of doubled points).
  std::set<std::pair<double, double>> borderPoints;
  for (vtkIdType v = 0; v < meshed.mesh->GetNumberOfPoints(); ++v)
  {
    const double* p = meshed.mesh->GetPoint(v);
    if (p[0] == 1.0)
    {
      EXPECT_TRUE(borderPoints.insert({ p[0], p[1] }).second) << "a doubled point at y = " << p[1];
    }
  }
  EXPECT_GE(borderPoints.size(), 5u);
}

TEST(BlockInput, ABlockWithItsOwnRegionArrayKeepsItsValues)
{
  vtkSmartPointer<vtkPolyData> left = triangulatedSquare(0.0), right = triangulatedSquare(1.0);
  vtkNew<vtkDoubleArray> own;
  own->SetName("Region");
  own->SetNumberOfValues(right->GetNumberOfCells());
  own->Fill(7.0);
  right->GetCellData()->AddArray(own);
  vtkNew<vtkPartitionedDataSetCollection> collection;
  for (vtkPolyData* square : { left.Get(), right.Get() })
  {
    vtkNew<vtkPartitionedDataSet> partitioned;
    partitioned->SetPartition(0, square);
    collection->SetPartitionedDataSet(collection->GetNumberOfPartitionedDataSets(), partitioned);
  }
  const Meshed meshed = meshOf(collection, 25.0, 0.02);
  ASSERT_EQ(meshed.errors, 0) << meshed.lastError;
  expectVerified(meshed.mesh, blockBorders({ left, right }), 25.0, 0.02, 2.0);
  const auto [leftRegions, rightRegions] = regionsBySide(meshed.mesh);
  EXPECT_EQ(leftRegions, std::set<double>{ 0.0 });
  EXPECT_EQ(rightRegions, std::set<double>{ 7.0 });
}

TEST(BlockInput, ALeafOfAnotherTypeOrWithA3DCellIsOneError)
{
  vtkNew<vtkMultiBlockDataSet> withImage;
  withImage->SetNumberOfBlocks(2);
  withImage->SetBlock(0, triangulatedSquare(0.0));
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 2, 1);
  withImage->SetBlock(1, image);
  Meshed meshed = meshOf(withImage, 20.0, 0.0);
  EXPECT_EQ(meshed.errors, 1);
  EXPECT_EQ(meshed.mesh->GetNumberOfCells(), 0);
  EXPECT_NE(meshed.lastError.find("block 1 is a vtkImageData"), std::string::npos) << meshed.lastError;

  vtkNew<vtkMultiBlockDataSet> withTetra;
  withTetra->SetNumberOfBlocks(2);
  withTetra->SetBlock(0, triangulatedSquare(0.0));
  withTetra->SetBlock(1, filtertest::unitTetra());
  meshed = meshOf(withTetra, 20.0, 0.0);
  EXPECT_EQ(meshed.errors, 1);
  EXPECT_EQ(meshed.mesh->GetNumberOfCells(), 0);
  EXPECT_NE(meshed.lastError.find("block 1: cell 0 is a vtkTetra, a 3D cell"), std::string::npos)
    << meshed.lastError;
}

TEST(MeshOrientation, AClockwiseMeshRefinesAsItsCounterClockwiseTwin)
{
  vtkSmartPointer<vtkPolyData> square = triangulatedSquare(0.0);
  vtkNew<vtkPolyData> turned;
  turned->DeepCopy(square);
  turned->ReverseCell(0); // one clockwise triangle beside counter-clockwise ones
  const Meshed mixed = meshOf(turned, 30.0, 0.01);
  ASSERT_EQ(mixed.errors, 0) << mixed.lastError;
  for (vtkIdType c = 1; c < turned->GetNumberOfCells(); ++c)
  {
    turned->ReverseCell(c); // now every triangle clockwise
  }
  const Meshed clockwise = meshOf(turned, 30.0, 0.01);
  const Meshed counterClockwise = meshOf(square, 30.0, 0.01);
  ASSERT_EQ(clockwise.errors, 0) << clockwise.lastError;
  ASSERT_EQ(counterClockwise.errors, 0) << counterClockwise.lastError;
  EXPECT_EQ(clockwise.mesh->GetNumberOfCells(), counterClockwise.mesh->GetNumberOfCells());
  EXPECT_EQ(mixed.mesh->GetNumberOfCells(), counterClockwise.mesh->GetNumberOfCells());
  for (const Meshed* meshed : { &clockwise, &mixed })
  {
    expectVerified(meshed->mesh, blockBorders({ square }), 30.0, 0.01, 1.0);
  }
}

} // namespace
