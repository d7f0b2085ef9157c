// TestTrianglePolyReader.cxx — vtkTrianglePolyReader lays out .poly/.node files
// as documented: exact values from hand-written files, agreement with the
// engine's parser on every Data/*.poly, and one error line for bad files.
#include "vtkTrianglePolyReader.h"

#include "TrianglePolyFile.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace
{

namespace fs = std::filesystem;

struct ErrorCounter
{
  explicit ErrorCounter(vtkObject* object)
  {
    this->Command->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
      auto* self = static_cast<ErrorCounter*>(clientData);
      ++self->errors;
      self->lastError = callData ? static_cast<const char*>(callData) : "";
    });
    this->Command->SetClientData(this);
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
  int errors = 0;
  std::string lastError;
  vtkNew<vtkCallbackCommand> Command;
};

fs::path scratchDirectory()
{
  const fs::path dir = fs::path(RUPPERT_TEST_OUTPUT_DIR) / "reader-scratch";
  fs::create_directories(dir);
  return dir;
}

fs::path writeText(const std::string& name, const std::string& text)
{
  const fs::path path = scratchDirectory() / name;
  std::ofstream(path) << text;
  return path;
}

TEST(TrianglePolyReader, HandWrittenFileWithEverything)
{
  // 1-based ids, two attributes, vertex and segment markers, an isolated
  // point (id 5), one hole and two regions.
  const fs::path path = writeText("everything.poly",
    "# a unit square with an isolated point\n"
    "5 2 2 1\n"
    "1 0.0 0.0   10 11   1\n"
    "2 1.0 0.0   20 21   2\n"
    "3 1.0 1.0   30 31   3\n"
    "4 0.0 1.0   40 41   4\n"
    "5 0.25 0.75 50 51   0\n"
    "4 1\n"
    "1 1 2 7\n"
    "2 2 3 8\n"
    "3 3 4 9\n"
    "4 4 1 10\n"
    "1\n"
    "1 0.5 0.125\n"
    "2\n"
    "1 0.5 0.5 3.0 0.01\n"
    "2 0.75 0.25 -1.5 0\n");
  vtkNew<vtkTrianglePolyReader> reader;
  ErrorCounter errors(reader);
  reader->SetFileName(path.string().c_str());
  reader->Update();
  ASSERT_EQ(errors.errors, 0) << errors.lastError;
  vtkPolyData* output = reader->GetOutput();

  // The five vertices, then the hole point, then the two region seeds.
  ASSERT_EQ(output->GetNumberOfPoints(), 8);
  EXPECT_EQ(output->GetPoints()->GetDataType(), VTK_DOUBLE);
  const double expected[8][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }, { 0.25, 0.75 }, { 0.5, 0.125 },
    { 0.5, 0.5 }, { 0.75, 0.25 } };
  for (vtkIdType i = 0; i < 8; ++i)
  {
    double p[3];
    output->GetPoint(i, p);
    EXPECT_EQ(p[0], expected[i][0]);
    EXPECT_EQ(p[1], expected[i][1]);
    EXPECT_EQ(p[2], 0.0);
  }

  // Vertex cells for the isolated point and the three seeds, then the four
  // segments.
  ASSERT_EQ(output->GetNumberOfVerts(), 4);
  ASSERT_EQ(output->GetNumberOfLines(), 4);
  ASSERT_EQ(output->GetNumberOfCells(), 8);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < 4; ++c)
  {
    EXPECT_EQ(output->GetCellType(c), VTK_VERTEX);
    output->GetCellPoints(c, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 1);
    EXPECT_EQ(ids->GetId(0), 4 + c);
  }
  const vtkIdType segments[4][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 } };
  for (vtkIdType s = 0; s < 4; ++s)
  {
    EXPECT_EQ(output->GetCellType(4 + s), VTK_LINE);
    output->GetCellPoints(4 + s, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 2);
    EXPECT_EQ(ids->GetId(0), segments[s][0]);
    EXPECT_EQ(ids->GetId(1), segments[s][1]);
  }

  vtkDataArray* vertexIds = output->GetPointData()->GetArray("VertexId");
  vtkDataArray* markers = output->GetPointData()->GetArray("BoundaryMarker");
  vtkDataArray* attribute0 = output->GetPointData()->GetArray("Attribute0");
  vtkDataArray* attribute1 = output->GetPointData()->GetArray("Attribute1");
  ASSERT_NE(vertexIds, nullptr);
  ASSERT_NE(markers, nullptr);
  ASSERT_NE(attribute0, nullptr);
  ASSERT_NE(attribute1, nullptr);
  EXPECT_EQ(markers->GetDataType(), VTK_INT);
  EXPECT_EQ(output->GetPointData()->GetArray("Attribute2"), nullptr);
  const int expectedMarkers[5] = { 1, 2, 3, 4, 0 };
  for (vtkIdType i = 0; i < 5; ++i)
  {
    EXPECT_EQ(vertexIds->GetComponent(i, 0), i + 1.0);
    EXPECT_EQ(markers->GetComponent(i, 0), expectedMarkers[i]);
    EXPECT_EQ(attribute0->GetComponent(i, 0), 10.0 * (i + 1));
    EXPECT_EQ(attribute1->GetComponent(i, 0), 10.0 * (i + 1) + 1);
  }
  for (vtkIdType i = 5; i < 8; ++i)
  {
    EXPECT_EQ(vertexIds->GetComponent(i, 0), -1.0) << "seeds have no file vertex id";
    EXPECT_EQ(markers->GetComponent(i, 0), 0.0);
  }

  // Seeds as geometry: SeedKind 0 / 1 / 2, the region's attribute and area.
  vtkDataArray* seedKind = output->GetPointData()->GetArray("SeedKind");
  vtkDataArray* regionAttribute = output->GetPointData()->GetArray("RegionAttribute");
  vtkDataArray* regionMaxArea = output->GetPointData()->GetArray("RegionMaxArea");
  ASSERT_NE(seedKind, nullptr);
  ASSERT_NE(regionAttribute, nullptr);
  ASSERT_NE(regionMaxArea, nullptr);
  const int expectedKinds[8] = { 0, 0, 0, 0, 0, 1, 2, 2 };
  const double expectedAttributes[8] = { 0, 0, 0, 0, 0, 0, 3.0, -1.5 };
  const double expectedMaxAreas[8] = { 0, 0, 0, 0, 0, 0, 0.01, 0.0 };
  for (vtkIdType i = 0; i < 8; ++i)
  {
    EXPECT_EQ(seedKind->GetComponent(i, 0), expectedKinds[i]) << i;
    EXPECT_EQ(regionAttribute->GetComponent(i, 0), expectedAttributes[i]) << i;
    EXPECT_EQ(regionMaxArea->GetComponent(i, 0), expectedMaxAreas[i]) << i;
  }
  auto* format = vtkStringArray::SafeDownCast(output->GetFieldData()->GetAbstractArray("InputFormat"));
  ASSERT_NE(format, nullptr);
  EXPECT_EQ(format->GetValue(0), "triangle-poly");

  vtkDataArray* segmentMarkers = output->GetCellData()->GetArray("SegmentMarker");
  ASSERT_NE(segmentMarkers, nullptr);
  EXPECT_EQ(segmentMarkers->GetDataType(), VTK_INT);
  ASSERT_EQ(segmentMarkers->GetNumberOfTuples(), 8);
  for (vtkIdType c = 0; c < 4; ++c)
  {
    EXPECT_EQ(segmentMarkers->GetComponent(c, 0), 0.0) << "vertex cells carry marker 0";
  }
  for (vtkIdType s = 0; s < 4; ++s)
  {
    EXPECT_EQ(segmentMarkers->GetComponent(4 + s, 0), 7.0 + s);
  }

  vtkDataArray* holes = output->GetFieldData()->GetArray("HolePoints");
  ASSERT_NE(holes, nullptr);
  ASSERT_EQ(holes->GetNumberOfTuples(), 1);
  ASSERT_EQ(holes->GetNumberOfComponents(), 2);
  EXPECT_EQ(holes->GetComponent(0, 0), 0.5);
  EXPECT_EQ(holes->GetComponent(0, 1), 0.125);

  vtkDataArray* regions = output->GetFieldData()->GetArray("RegionSeeds");
  ASSERT_NE(regions, nullptr);
  ASSERT_EQ(regions->GetNumberOfTuples(), 2);
  ASSERT_EQ(regions->GetNumberOfComponents(), 4);
  const double expectedRegions[2][4] = { { 0.5, 0.5, 3.0, 0.01 }, { 0.75, 0.25, -1.5, 0.0 } };
  for (vtkIdType r = 0; r < 2; ++r)
  {
    for (int k = 0; k < 4; ++k)
    {
      EXPECT_EQ(regions->GetComponent(r, k), expectedRegions[r][k]) << r << "," << k;
    }
  }
}

TEST(TrianglePolyReader, FileWithoutMarkersHasNoMarkerArrays)
{
  const fs::path path = writeText("plain.poly",
    "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 0\n0 0 1\n1 1 2\n2 2 0\n0\n");
  vtkNew<vtkTrianglePolyReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkPolyData* output = reader->GetOutput();
  EXPECT_EQ(output->GetNumberOfPoints(), 3);
  EXPECT_EQ(output->GetNumberOfVerts(), 0);
  EXPECT_EQ(output->GetNumberOfLines(), 3);
  EXPECT_EQ(output->GetPointData()->GetArray("BoundaryMarker"), nullptr);
  EXPECT_EQ(output->GetPointData()->GetArray("Attribute0"), nullptr);
  EXPECT_EQ(output->GetCellData()->GetArray("SegmentMarker"), nullptr);
  ASSERT_NE(output->GetFieldData()->GetArray("HolePoints"), nullptr);
  EXPECT_EQ(output->GetFieldData()->GetArray("HolePoints")->GetNumberOfTuples(), 0);
  ASSERT_NE(output->GetFieldData()->GetArray("RegionSeeds"), nullptr);
  EXPECT_EQ(output->GetFieldData()->GetArray("RegionSeeds")->GetNumberOfTuples(), 0);
}

TEST(TrianglePolyReader, NodeFileIsIsolatedPoints)
{
  const fs::path path = writeText("points.node", "3 2 0 0\n0 0 0\n1 2 0\n2 0 3\n");
  vtkNew<vtkTrianglePolyReader> reader;
  ErrorCounter errors(reader);
  reader->SetFileName(path.string().c_str());
  reader->Update();
  ASSERT_EQ(errors.errors, 0) << errors.lastError;
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 3);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfVerts(), 3);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfLines(), 0);
}

TEST(TrianglePolyReader, PolyTakesVerticesFromNodeFile)
{
  writeText("split.node", "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n");
  const fs::path path =
    writeText("split.poly", "0 2 0 0\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n0\n");
  vtkNew<vtkTrianglePolyReader> reader;
  ErrorCounter errors(reader);
  reader->SetFileName(path.string().c_str());
  reader->Update();
  ASSERT_EQ(errors.errors, 0) << errors.lastError;
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 4);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfLines(), 4);
}

TEST(TrianglePolyReader, WrittenByTheEngineReadsBack)
{
  ruppert::MeshInput input;
  input.points = { 0.1, 0.2, 3.0, 0.2, 3.0, 2.7, 0.1, 2.7, 1.0 / 3.0, 1.0 / 7.0 };
  input.segments = { 0, 1, 1, 2, 2, 3, 3, 0 };
  input.holes = { 2.0, 2.0 };
  input.regions.push_back({ 1.0, 1.0, 5.0, 0.25 });
  const fs::path path = scratchDirectory() / "roundtrip.poly";
  ruppert::writePolyFile(path.string(), input);

  vtkNew<vtkTrianglePolyReader> reader;
  ErrorCounter errors(reader);
  reader->SetFileName(path.string().c_str());
  reader->Update();
  ASSERT_EQ(errors.errors, 0) << errors.lastError;
  vtkPolyData* output = reader->GetOutput();
  ASSERT_EQ(output->GetNumberOfPoints(), 7); // 5 vertices, a hole point, a region seed
  for (vtkIdType i = 0; i < 5; ++i)
  {
    EXPECT_EQ(output->GetPoint(i)[0], input.points[2 * i]);
    EXPECT_EQ(output->GetPoint(i)[1], input.points[2 * i + 1]);
  }
  EXPECT_EQ(output->GetPoint(5)[1], 2.0);
  EXPECT_EQ(output->GetPoint(6)[0], 1.0);
  EXPECT_EQ(output->GetNumberOfLines(), 4);
  EXPECT_EQ(output->GetNumberOfVerts(), 3);
  EXPECT_EQ(output->GetFieldData()->GetArray("HolePoints")->GetComponent(0, 1), 2.0);
  EXPECT_EQ(output->GetFieldData()->GetArray("RegionSeeds")->GetComponent(0, 3), 0.25);
}

TEST(TrianglePolyReader, MalformedFileIsOneErrorWithEmptyOutput)
{
  const fs::path path = writeText("broken.poly", "3 2 0 0\n0 0 0\n1 1 zero\n2 0 1\n0 0\n0\n");
  vtkNew<vtkTrianglePolyReader> reader;
  ErrorCounter errors(reader);
  reader->SetFileName(path.string().c_str());
  reader->Update();
  EXPECT_EQ(errors.errors, 1);
  // The parser's message: "<file>:<line>: <reason>", line 3 holding "zero".
  EXPECT_NE(errors.lastError.find("broken.poly:3:"), std::string::npos) << errors.lastError;
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 0);
}

TEST(TrianglePolyReader, MissingFileAndNoFileNameAreErrors)
{
  vtkNew<vtkTrianglePolyReader> reader;
  ErrorCounter errors(reader);
  reader->Update();
  EXPECT_EQ(errors.errors, 1);
  const std::string missing = (scratchDirectory() / "does-not-exist.poly").string();
  reader->SetFileName(missing.c_str());
  reader->Update();
  EXPECT_EQ(errors.errors, 2);
  EXPECT_NE(errors.lastError.find("does-not-exist.poly"), std::string::npos) << errors.lastError;
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(TrianglePolyReader, CanReadFileByExtension)
{
  EXPECT_EQ(vtkTrianglePolyReader::CanReadFile("a.poly"), 1);
  EXPECT_EQ(vtkTrianglePolyReader::CanReadFile("dir.x/A.NODE"), 1);
  EXPECT_EQ(vtkTrianglePolyReader::CanReadFile("a.vtp"), 0);
  EXPECT_EQ(vtkTrianglePolyReader::CanReadFile("poly"), 0);
  EXPECT_EQ(vtkTrianglePolyReader::CanReadFile(nullptr), 0);
}

// Every Data/*.poly: the reader's output is the engine parser's PolyFile.
TEST(TrianglePolyReader, AgreesWithTheParserOnEveryDataFile)
{
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(RUPPERT_DATA_DIR))
  {
    if (entry.path().extension() == ".poly")
    {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty()) << "no .poly files in " << RUPPERT_DATA_DIR;
  for (const fs::path& path : files)
  {
    SCOPED_TRACE(path.string());
    const ruppert::PolyFile parsed = ruppert::readPolyFile(path.string());
    vtkNew<vtkTrianglePolyReader> reader;
    ErrorCounter errors(reader);
    reader->SetFileName(path.string().c_str());
    reader->Update();
    ASSERT_EQ(errors.errors, 0) << errors.lastError;
    vtkPolyData* output = reader->GetOutput();

    const vtkIdType pointCount = static_cast<vtkIdType>(parsed.mesh.points.size() / 2);
    const vtkIdType holeCount = static_cast<vtkIdType>(parsed.mesh.holes.size() / 2);
    const vtkIdType regionCount = static_cast<vtkIdType>(parsed.mesh.regions.size());
    ASSERT_EQ(output->GetNumberOfPoints(), pointCount + holeCount + regionCount);
    for (vtkIdType i = 0; i < pointCount; ++i)
    {
      ASSERT_EQ(output->GetPoint(i)[0], parsed.mesh.points[2 * i]);
      ASSERT_EQ(output->GetPoint(i)[1], parsed.mesh.points[2 * i + 1]);
    }
    const vtkIdType segmentCount = static_cast<vtkIdType>(parsed.mesh.segments.size() / 2);
    ASSERT_EQ(output->GetNumberOfLines(), segmentCount);
    std::vector<bool> used(static_cast<std::size_t>(pointCount), false);
    const vtkIdType firstLine = output->GetNumberOfVerts();
    vtkNew<vtkIdList> ids;
    for (vtkIdType s = 0; s < segmentCount; ++s)
    {
      output->GetCellPoints(firstLine + s, ids);
      ASSERT_EQ(ids->GetNumberOfIds(), 2);
      ASSERT_EQ(ids->GetId(0), static_cast<vtkIdType>(parsed.mesh.segments[2 * s]));
      ASSERT_EQ(ids->GetId(1), static_cast<vtkIdType>(parsed.mesh.segments[2 * s + 1]));
      used[ids->GetId(0)] = used[ids->GetId(1)] = true;
    }
    EXPECT_EQ(output->GetNumberOfVerts(), std::count(used.begin(), used.end(), false) + holeCount + regionCount);
    vtkDataArray* seedKind = output->GetPointData()->GetArray("SeedKind");
    ASSERT_NE(seedKind, nullptr);
    for (vtkIdType h = 0; h < holeCount; ++h)
    {
      EXPECT_EQ(seedKind->GetComponent(pointCount + h, 0), 1.0);
      EXPECT_EQ(output->GetPoint(pointCount + h)[0], parsed.mesh.holes[2 * h]);
      EXPECT_EQ(output->GetPoint(pointCount + h)[1], parsed.mesh.holes[2 * h + 1]);
    }
    for (vtkIdType r = 0; r < regionCount; ++r)
    {
      EXPECT_EQ(seedKind->GetComponent(pointCount + holeCount + r, 0), 2.0);
      EXPECT_EQ(output->GetPoint(pointCount + holeCount + r)[0], parsed.mesh.regions[r].x);
    }
    vtkDataArray* holes = output->GetFieldData()->GetArray("HolePoints");
    ASSERT_NE(holes, nullptr);
    ASSERT_EQ(holes->GetNumberOfTuples(), static_cast<vtkIdType>(parsed.mesh.holes.size() / 2));
    for (vtkIdType h = 0; h < holes->GetNumberOfTuples(); ++h)
    {
      EXPECT_EQ(holes->GetComponent(h, 0), parsed.mesh.holes[2 * h]);
      EXPECT_EQ(holes->GetComponent(h, 1), parsed.mesh.holes[2 * h + 1]);
    }
    vtkDataArray* regions = output->GetFieldData()->GetArray("RegionSeeds");
    ASSERT_NE(regions, nullptr);
    EXPECT_EQ(regions->GetNumberOfTuples(), static_cast<vtkIdType>(parsed.mesh.regions.size()));
  }
}

TEST(TrianglePolyReader, NamedDataFilesAreRead)
{
  for (const char* name : { "square-with-holes.poly", "letter-a.poly" })
  {
    const std::string path = std::string(RUPPERT_DATA_DIR) + "/" + name;
    if (!fs::exists(path))
    {
      ADD_FAILURE() << path << " is missing";
      continue;
    }
    vtkNew<vtkTrianglePolyReader> reader;
    ErrorCounter errors(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    EXPECT_EQ(errors.errors, 0) << errors.lastError;
    EXPECT_GT(reader->GetOutput()->GetNumberOfLines(), 2) << name;
    EXPECT_GE(reader->GetOutput()->GetFieldData()->GetArray("HolePoints")->GetNumberOfTuples(), 1)
      << name;
  }
}

} // namespace
