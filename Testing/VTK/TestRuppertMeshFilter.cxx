// TestRuppertMeshFilter.cxx — vtkRuppertMeshFilter as a VTK pipeline sees it.
//
// The meshes are checked by the independent verifier (Testing/Verifier) on
// the points and triangles read back from the vtkUnstructuredGrid, and the
// filter's own arrays are checked against what they claim to measure.
#include "vtkRuppertMeshFilter.h"
#include "vtkTrianglePolyReader.h"

#include "MeshVerifier.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace
{

// Counts the ErrorEvent / WarningEvent a VTK object fires (observing them
// also keeps the messages off the terminal) and keeps the last text.
class MessageCounter
{
public:
  explicit MessageCounter(vtkObject* object)
  {
    this->Command->SetCallback(&MessageCounter::onMessage);
    this->Command->SetClientData(this);
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
    object->AddObserver(vtkCommand::WarningEvent, this->Command);
  }
  int errors = 0;
  int warnings = 0;
  std::string lastError;
  std::string lastWarning;

private:
  static void onMessage(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<MessageCounter*>(clientData);
    const std::string text = callData ? static_cast<const char*>(callData) : "";
    if (event == vtkCommand::ErrorEvent)
    {
      ++self->errors;
      self->lastError = text;
    }
    else
    {
      ++self->warnings;
      self->lastWarning = text;
    }
  }
  vtkNew<vtkCallbackCommand> Command;
};

// Builds a vtkPolyData and, alongside, the PSLG the verifier should see.
struct PolyBuilder
{
  vtkNew<vtkPolyData> polyData;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts, lines, polys;
  meshcheck::Pslg pslg;
  double z = 0.0;

  PolyBuilder()
  {
    points->SetDataTypeToDouble();
    polyData->SetPoints(points);
    polyData->SetVerts(verts);
    polyData->SetLines(lines);
    polyData->SetPolys(polys);
  }

  vtkIdType point(double x, double y)
  {
    pslg.points.push_back(x);
    pslg.points.push_back(y);
    return points->InsertNextPoint(x, y, z);
  }

  void segmentsOf(const std::vector<vtkIdType>& ids, bool closed)
  {
    for (std::size_t i = 0; i + 1 < ids.size(); ++i)
    {
      pslg.segments.push_back(static_cast<std::uint32_t>(ids[i]));
      pslg.segments.push_back(static_cast<std::uint32_t>(ids[i + 1]));
    }
    if (closed)
    {
      pslg.segments.push_back(static_cast<std::uint32_t>(ids.back()));
      pslg.segments.push_back(static_cast<std::uint32_t>(ids.front()));
    }
  }

  void polyline(const std::vector<vtkIdType>& ids)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    segmentsOf(ids, false);
  }

  void polygon(const std::vector<vtkIdType>& ids)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    segmentsOf(ids, true);
  }

  void vertex(vtkIdType id) { verts->InsertNextCell(1, &id); }

  void hole(double x, double y)
  {
    auto holes = vtkDoubleArray::SafeDownCast(polyData->GetFieldData()->GetArray("HolePoints"));
    if (!holes)
    {
      auto array = vtkSmartPointer<vtkDoubleArray>::New();
      array->SetName("HolePoints");
      array->SetNumberOfComponents(2);
      polyData->GetFieldData()->AddArray(array);
      holes = array;
    }
    const double xy[2] = { x, y };
    holes->InsertNextTuple(xy);
    pslg.holes.push_back(x);
    pslg.holes.push_back(y);
  }

  vtkIdType square(double x0, double y0, double x1, double y1, std::vector<vtkIdType>& ids)
  {
    ids = { point(x0, y0), point(x1, y0), point(x1, y1), point(x0, y1) };
    return ids.front();
  }
};

// The outer square [0,4]^2 as a closed polyline, the square hole
// [1.5,2.5]^2 as a polygon (a hole by nesting), one vtkLine cell inside the
// domain and one isolated vertex: area 16 - 1 = 15.
constexpr double kSquareWithHoleArea = 15.0;

void buildSquareWithHole(PolyBuilder& input)
{
  std::vector<vtkIdType> outer;
  input.square(0.0, 0.0, 4.0, 4.0, outer);
  input.polyline({ outer[0], outer[1], outer[2], outer[3], outer[0] });
  std::vector<vtkIdType> hole;
  input.square(1.5, 1.5, 2.5, 2.5, hole);
  input.polygon(hole);
  const vtkIdType a = input.point(0.5, 0.5);
  const vtkIdType b = input.point(1.0, 3.5);
  input.polyline({ a, b });
  input.vertex(input.point(3.2, 0.8));
}

struct ExtractedMesh
{
  std::vector<double> points;
  std::vector<std::uint32_t> triangles;
};

ExtractedMesh extract(vtkUnstructuredGrid* grid)
{
  ExtractedMesh mesh;
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    double p[3];
    grid->GetPoint(i, p);
    mesh.points.push_back(p[0]);
    mesh.points.push_back(p[1]);
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      mesh.triangles.push_back(static_cast<std::uint32_t>(ids->GetId(k)));
    }
  }
  return mesh;
}

std::string failuresOf(const meshcheck::Report& report)
{
  std::ostringstream text;
  text << report.summary() << "\n";
  for (const std::string& line : report.failures)
  {
    text << "  " << line << "\n";
  }
  return text.str();
}

double fieldValue(vtkUnstructuredGrid* grid, const char* name)
{
  vtkDataArray* array = grid->GetFieldData()->GetArray(name);
  if (!array || array->GetNumberOfTuples() != 1)
  {
    ADD_FAILURE() << "field data array " << name << " missing or not a single value";
    return std::numeric_limits<double>::quiet_NaN();
  }
  return array->GetComponent(0, 0);
}

double arrayMinimum(vtkDataArray* array)
{
  double low = std::numeric_limits<double>::infinity();
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    low = std::min(low, array->GetComponent(i, 0));
  }
  return low;
}

double arraySum(vtkDataArray* array)
{
  double sum = 0.0;
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    sum += array->GetComponent(i, 0);
  }
  return sum;
}

double polygonArea(vtkUnstructuredGrid* grid)
{
  double sum = 0.0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    double a[3], b[3], d[3];
    grid->GetPoint(ids->GetId(0), a);
    grid->GetPoint(ids->GetId(1), b);
    grid->GetPoint(ids->GetId(2), d);
    sum += 0.5 * ((b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]));
  }
  return sum;
}

TEST(RuppertMeshFilter, OutputPortIsAnUnstructuredGrid)
{
  vtkNew<vtkRuppertMeshFilter> filter;
  PolyBuilder input;
  buildSquareWithHole(input);
  filter->SetInputData(input.polyData);
  filter->Update();
  ASSERT_NE(filter->GetOutput(), nullptr);
  EXPECT_EQ(filter->GetOutput(), filter->GetOutput(0));
  EXPECT_EQ(filter->GetOutput(), filter->GetOutputDataObject(0));
  EXPECT_STREQ(filter->GetOutputDataObject(0)->GetClassName(), "vtkUnstructuredGrid");
}

TEST(RuppertMeshFilter, SquareWithSquareHole)
{
  PolyBuilder input;
  input.z = 2.5; // the mesh must stay in the input's plane
  buildSquareWithHole(input);

  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(input.polyData);
  filter->SetMinimumAngle(25.0);
  filter->SetMaximumArea(0.05);
  filter->Update();
  EXPECT_EQ(messages.errors, 0) << messages.lastError;
  EXPECT_EQ(messages.warnings, 0) << messages.lastWarning;

  vtkUnstructuredGrid* grid = filter->GetOutput();
  ASSERT_GT(grid->GetNumberOfCells(), 0);
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    ASSERT_EQ(grid->GetCellType(c), VTK_TRIANGLE) << "cell " << c;
  }
  EXPECT_EQ(grid->GetPoints()->GetDataType(), VTK_DOUBLE);
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    ASSERT_EQ(grid->GetPoint(i)[2], 2.5) << "point " << i;
  }

  // The cell arrays say what they measure.
  for (const char* name : { "MinAngle", "MaxAngle", "Area", "RadiusEdgeRatio", "Region" })
  {
    vtkDataArray* array = grid->GetCellData()->GetArray(name);
    ASSERT_NE(array, nullptr) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), grid->GetNumberOfCells()) << name;
  }
  vtkDataArray* minAngle = grid->GetCellData()->GetArray("MinAngle");
  vtkDataArray* maxAngle = grid->GetCellData()->GetArray("MaxAngle");
  vtkDataArray* area = grid->GetCellData()->GetArray("Area");
  vtkDataArray* ratio = grid->GetCellData()->GetArray("RadiusEdgeRatio");
  EXPECT_GE(arrayMinimum(minAngle), 25.0 - 1e-9);
  EXPECT_NEAR(arraySum(area), kSquareWithHoleArea, 1e-9 * kSquareWithHoleArea);
  EXPECT_NEAR(polygonArea(grid), kSquareWithHoleArea, 1e-9 * kSquareWithHoleArea);
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const double smallest = minAngle->GetComponent(c, 0);
    ASSERT_LE(area->GetComponent(c, 0), 0.05 * (1 + 1e-12)) << "cell " << c;
    ASSERT_GE(maxAngle->GetComponent(c, 0), 60.0 - 1e-9);
    ASSERT_LE(smallest, 60.0 + 1e-9);
    // R / l_min = 1 / (2 sin(smallest angle)) in every triangle.
    const double expected = 1.0 / (2.0 * std::sin(smallest * 3.14159265358979323846 / 180.0));
    ASSERT_NEAR(ratio->GetComponent(c, 0), expected, 1e-9 * expected) << "cell " << c;
  }

  // Point data: the kinds, and input points coming through exactly.
  vtkDataArray* kinds = grid->GetPointData()->GetArray("VertexKind");
  ASSERT_NE(kinds, nullptr);
  vtkIdTypeArray* inputIds =
    vtkIdTypeArray::SafeDownCast(grid->GetPointData()->GetArray("InputPointId"));
  ASSERT_NE(inputIds, nullptr);
  std::set<vtkIdType> inputPointsSeen;
  for (vtkIdType v = 0; v < grid->GetNumberOfPoints(); ++v)
  {
    const vtkIdType inputId = inputIds->GetValue(v);
    if (inputId >= 0)
    {
      EXPECT_EQ(kinds->GetComponent(v, 0), 0.0) << "an input point must have kind Input";
      double in[3], out[3];
      input.polyData->GetPoint(inputId, in);
      grid->GetPoint(v, out);
      EXPECT_EQ(in[0], out[0]);
      EXPECT_EQ(in[1], out[1]);
      inputPointsSeen.insert(inputId);
    }
    else
    {
      EXPECT_GE(kinds->GetComponent(v, 0), 1.0);
      EXPECT_LE(kinds->GetComponent(v, 0), 4.0);
    }
  }
  EXPECT_EQ(inputPointsSeen.size(), static_cast<std::size_t>(input.polyData->GetNumberOfPoints()))
    << "every input point (including the isolated vertex) is a mesh vertex";

  // Field data: the statistics agree with the grid.
  EXPECT_EQ(fieldValue(grid, "Triangles"), static_cast<double>(grid->GetNumberOfCells()));
  EXPECT_EQ(fieldValue(grid, "OutputVertices"), static_cast<double>(grid->GetNumberOfPoints()));
  EXPECT_EQ(fieldValue(grid, "InputVertices"), 11.0);
  EXPECT_EQ(fieldValue(grid, "InputSegments"), 9.0);
  EXPECT_EQ(fieldValue(grid, "SteinerPoints"),
    fieldValue(grid, "SegmentSplitVertices") + fieldValue(grid, "TriangleSplitVertices"));
  EXPECT_EQ(fieldValue(grid, "Converged"), 1.0);
  EXPECT_NEAR(fieldValue(grid, "MinAngleReached"), arrayMinimum(minAngle), 1e-9);
  for (const char* name : { "MergedDuplicatePoints", "DroppedZeroLengthSegments",
         "DroppedRepeatedSegments", "SegmentIntersections", "PointsSplittingSegments",
         "ClosedLoopFaces", "HolesFromNesting", "HolesFromSeeds", "IntersectionVertices",
         "MaxAngleReached", "TrianglesBelowBoundAtSmallInputAngles", "Seconds" })
  {
    fieldValue(grid, name);
  }
  EXPECT_GE(fieldValue(grid, "HolesFromNesting"), 1.0);

  // SegmentEdges: mesh edges, covering the input segments' total length.
  vtkDataArray* segmentEdges = grid->GetFieldData()->GetArray("SegmentEdges");
  ASSERT_NE(segmentEdges, nullptr);
  EXPECT_EQ(segmentEdges->GetNumberOfComponents(), 2);
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    for (int k = 0; k < 3; ++k)
    {
      vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % 3);
      edges.insert({ std::min(a, b), std::max(a, b) });
    }
  }
  double segmentLength = 0.0;
  for (vtkIdType e = 0; e < segmentEdges->GetNumberOfTuples(); ++e)
  {
    const vtkIdType a = static_cast<vtkIdType>(segmentEdges->GetComponent(e, 0));
    const vtkIdType b = static_cast<vtkIdType>(segmentEdges->GetComponent(e, 1));
    EXPECT_TRUE(edges.count({ std::min(a, b), std::max(a, b) })) << "segment edge " << e;
    double p[3], q[3];
    grid->GetPoint(a, p);
    grid->GetPoint(b, q);
    segmentLength += std::hypot(q[0] - p[0], q[1] - p[1]);
  }
  const double inputLength = 16.0 + 4.0 + std::hypot(0.5, 3.0);
  EXPECT_NEAR(segmentLength, inputLength, 1e-9 * inputLength);

  // And the independent verifier agrees on everything.
  const ExtractedMesh mesh = extract(grid);
  meshcheck::Criteria criteria;
  criteria.minAngleDegrees = 25.0;
  criteria.maxArea = 0.05;
  criteria.expectedArea = kSquareWithHoleArea;
  criteria.checkDomainByParity = true;
  const meshcheck::Report report = meshcheck::verifyMesh(mesh.points, mesh.triangles, input.pslg, criteria);
  EXPECT_TRUE(report.ok) << failuresOf(report);
}

TEST(RuppertMeshFilter, PointsSharedByCoordinatesAreOneVertex)
{
  // The unit square as four vtkLine cells, each with its own two points.
  PolyBuilder input;
  const double corners[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  for (int i = 0; i < 4; ++i)
  {
    const vtkIdType a = input.point(corners[i][0], corners[i][1]);
    const vtkIdType b = input.point(corners[(i + 1) % 4][0], corners[(i + 1) % 4][1]);
    input.polyline({ a, b });
  }
  input.pslg.points = { 0, 0, 1, 0, 1, 1, 0, 1 };
  input.pslg.segments = { 0, 1, 1, 2, 2, 3, 3, 0 };

  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(input.polyData);
  filter->Update();
  EXPECT_EQ(messages.errors, 0) << messages.lastError;
  vtkUnstructuredGrid* grid = filter->GetOutput();
  ASSERT_GT(grid->GetNumberOfCells(), 0);
  EXPECT_EQ(fieldValue(grid, "MergedDuplicatePoints"), 4.0);
  EXPECT_NEAR(polygonArea(grid), 1.0, 1e-12);

  const ExtractedMesh mesh = extract(grid);
  meshcheck::Criteria criteria;
  criteria.minAngleDegrees = 20.0;
  criteria.expectedArea = 1.0;
  criteria.checkDomainByParity = true;
  const meshcheck::Report report = meshcheck::verifyMesh(mesh.points, mesh.triangles, input.pslg, criteria);
  EXPECT_TRUE(report.ok) << failuresOf(report);
}

TEST(RuppertMeshFilter, HolePointsAndRegionSeedsFromFieldData)
{
  // Outer square [0,4]^2 and inner square [1,3]^2: by nesting alone the
  // ring would be kept and the inner square (depth 2) be a hole. A hole point
  // in the ring removes the ring; a region seed in the inner square keeps it
  // and gives it attribute 7.
  PolyBuilder input;
  std::vector<vtkIdType> outer, inner;
  input.square(0, 0, 4, 4, outer);
  input.polygon(outer);
  input.square(1, 1, 3, 3, inner);
  input.polygon(inner);
  input.hole(0.5, 0.5);
  vtkNew<vtkDoubleArray> regions;
  regions->SetName("RegionSeeds");
  regions->SetNumberOfComponents(4);
  const double seed[4] = { 2.0, 2.0, 7.0, 0.0 };
  regions->InsertNextTuple(seed);
  input.polyData->GetFieldData()->AddArray(regions);

  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(input.polyData);
  filter->Update();
  EXPECT_EQ(messages.errors, 0) << messages.lastError;
  vtkUnstructuredGrid* grid = filter->GetOutput();
  ASSERT_GT(grid->GetNumberOfCells(), 0);
  EXPECT_NEAR(polygonArea(grid), 4.0, 1e-12) << "only the inner square is left";
  vtkDataArray* region = grid->GetCellData()->GetArray("Region");
  ASSERT_NE(region, nullptr);
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    ASSERT_EQ(region->GetComponent(c, 0), 7.0) << "cell " << c;
  }
  EXPECT_GE(fieldValue(grid, "HolesFromSeeds"), 1.0);
}

TEST(RuppertMeshFilter, NonFiniteCoordinateIsAnErrorWithEmptyOutput)
{
  PolyBuilder input;
  std::vector<vtkIdType> outer;
  input.square(0, 0, 1, 1, outer);
  input.polygon(outer);
  input.points->SetPoint(2, std::numeric_limits<double>::quiet_NaN(), 1.0, 0.0);

  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(input.polyData);
  filter->Update();
  EXPECT_EQ(messages.errors, 1);
  EXPECT_NE(messages.lastError.find("point 2"), std::string::npos) << messages.lastError;
  ASSERT_NE(filter->GetOutput(), nullptr);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);

  // The pipeline recovers once the input is fixed.
  input.points->SetPoint(2, 1.0, 1.0, 0.0);
  input.points->Modified();
  filter->Update();
  EXPECT_EQ(messages.errors, 1);
  EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(RuppertMeshFilter, EngineInputErrorIsAnErrorWithEmptyOutput)
{
  // All points on one line: there is no triangle to make.
  PolyBuilder input;
  const vtkIdType a = input.point(0, 0);
  const vtkIdType b = input.point(1, 1);
  const vtkIdType c = input.point(2, 2);
  input.polyline({ a, b, c });

  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(input.polyData);
  filter->Update();
  EXPECT_EQ(messages.errors, 1);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(RuppertMeshFilter, MalformedSeedArrayIsAnError)
{
  PolyBuilder input;
  std::vector<vtkIdType> outer;
  input.square(0, 0, 1, 1, outer);
  input.polygon(outer);
  vtkNew<vtkDoubleArray> regions;
  regions->SetName("RegionSeeds");
  regions->SetNumberOfComponents(3);
  const double seed[3] = { 0.5, 0.5, 1.0 };
  regions->InsertNextTuple(seed);
  input.polyData->GetFieldData()->AddArray(regions);

  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(input.polyData);
  filter->Update();
  EXPECT_EQ(messages.errors, 1);
  EXPECT_NE(messages.lastError.find("RegionSeeds"), std::string::npos) << messages.lastError;
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(RuppertMeshFilter, EmptyInputGivesEmptyOutputSilently)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(empty);
  filter->Update();
  EXPECT_EQ(messages.errors, 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(RuppertMeshFilter, AbortGivesEmptyOutput)
{
  PolyBuilder input;
  std::vector<vtkIdType> outer;
  input.square(0, 0, 1, 1, outer);
  input.polygon(outer);

  // Ask to stop at the first progress report: refinement to a tiny area
  // bound (about 10^6 triangles) must then give up early.
  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(input.polyData);
  filter->SetMaximumArea(1e-6);
  int progressEvents = 0;
  vtkNew<vtkCallbackCommand> stop;
  stop->SetClientData(&progressEvents);
  stop->SetCallback([](vtkObject* caller, unsigned long, void* clientData, void*) {
    ++*static_cast<int*>(clientData);
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  });
  filter->AddObserver(vtkCommand::ProgressEvent, stop);
  filter->Update();
  EXPECT_GT(progressEvents, 0);
  EXPECT_EQ(messages.errors, 0) << messages.lastError;
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);

  // Without the observer the same filter meshes again.
  filter->RemoveObserver(stop);
  filter->SetAbortExecute(0);
  filter->SetMaximumArea(0.01);
  filter->Update();
  EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(RuppertMeshFilter, DomainModes)
{
  // The unit square's four points as isolated vertices (no closed loop).
  PolyBuilder input;
  for (const auto& corner : { std::make_pair(0.0, 0.0), std::make_pair(1.0, 0.0),
         std::make_pair(1.0, 1.0), std::make_pair(0.0, 1.0) })
  {
    input.vertex(input.point(corner.first, corner.second));
  }
  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(input.polyData);

  filter->SetDomainToConvexHull();
  EXPECT_EQ(filter->GetDomain(), vtkRuppertMeshFilter::CONVEX_HULL);
  filter->Update();
  EXPECT_EQ(messages.errors, 0) << messages.lastError;
  EXPECT_NEAR(polygonArea(filter->GetOutput()), 1.0, 1e-12);

  // The paper's bounding square: side 3x the span, centred on the input.
  filter->SetDomainToBoundingBox();
  filter->Update();
  EXPECT_EQ(messages.errors, 0) << messages.lastError;
  EXPECT_NEAR(polygonArea(filter->GetOutput()), 9.0, 1e-9);
  vtkDataArray* kinds = filter->GetOutput()->GetPointData()->GetArray("VertexKind");
  ASSERT_NE(kinds, nullptr);
  int corners = 0;
  for (vtkIdType v = 0; v < kinds->GetNumberOfTuples(); ++v)
  {
    corners += kinds->GetComponent(v, 0) == 4.0 ? 1 : 0;
  }
  EXPECT_EQ(corners, 4);

  filter->SetDomainToInterior();
  EXPECT_EQ(filter->GetDomain(), vtkRuppertMeshFilter::INTERIOR);
}

TEST(RuppertMeshFilter, RefineOffGivesTheTriangulationOfTheInput)
{
  PolyBuilder input;
  std::vector<vtkIdType> outer;
  input.square(0, 0, 3, 1, outer);
  input.polygon(outer);
  vtkNew<vtkRuppertMeshFilter> filter;
  filter->SetInputData(input.polyData);
  filter->SetRefine(false);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 2);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 4);
  EXPECT_EQ(fieldValue(filter->GetOutput(), "SteinerPoints"), 0.0);

  filter->RefineOn();
  filter->Update();
  EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 2);
}

TEST(RuppertMeshFilter, SteinerBudgetIsHonoured)
{
  PolyBuilder input;
  std::vector<vtkIdType> outer;
  input.square(0, 0, 1, 1, outer);
  input.polygon(outer);
  vtkNew<vtkRuppertMeshFilter> filter;
  filter->SetInputData(input.polyData);
  filter->SetMaximumArea(1e-3);
  filter->SetMaximumSteinerPoints(10);
  filter->Update();
  EXPECT_LE(fieldValue(filter->GetOutput(), "SteinerPoints"), 10.0);
  EXPECT_EQ(fieldValue(filter->GetOutput(), "Converged"), 0.0);
}

TEST(RuppertMeshFilter, NonPlanarInputWarns)
{
  PolyBuilder input;
  std::vector<vtkIdType> outer;
  input.square(0, 0, 1, 1, outer);
  input.polygon(outer);
  input.points->SetPoint(1, 1.0, 0.0, 0.5);
  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(input.polyData);
  filter->Update();
  EXPECT_EQ(messages.errors, 0) << messages.lastError;
  EXPECT_GE(messages.warnings, 1);
  EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(RuppertMeshFilter, PropertiesAreClampedAndPrinted)
{
  vtkNew<vtkRuppertMeshFilter> filter;
  EXPECT_EQ(filter->GetMinimumAngle(), 20.0);
  EXPECT_EQ(filter->GetMaximumArea(), 0.0);
  EXPECT_EQ(filter->GetMaximumEdgeLength(), 0.0);
  EXPECT_EQ(filter->GetMaximumSteinerPoints(), -1);
  EXPECT_EQ(filter->GetDomain(), vtkRuppertMeshFilter::INTERIOR);
  EXPECT_FALSE(filter->GetConformingSegments());
  EXPECT_TRUE(filter->GetRefine());
  filter->SetMinimumAngle(50.0);
  EXPECT_EQ(filter->GetMinimumAngle(), 34.0);
  filter->SetMinimumAngle(-1.0);
  EXPECT_EQ(filter->GetMinimumAngle(), 0.0);
  filter->SetMaximumArea(-2.0);
  EXPECT_EQ(filter->GetMaximumArea(), 0.0);
  filter->SetMaximumSteinerPoints(-7);
  EXPECT_EQ(filter->GetMaximumSteinerPoints(), -1);
  filter->SetDomain(9);
  EXPECT_EQ(filter->GetDomain(), vtkRuppertMeshFilter::BOUNDING_BOX);
  filter->ConformingSegmentsOn();
  std::ostringstream printed;
  filter->Print(printed);
  for (const char* word :
    { "MinimumAngle: 0", "MaximumArea", "MaximumEdgeLength", "MaximumSteinerPoints: -1",
      "Domain", "ConformingSegments: On", "Refine: On" })
  {
    EXPECT_NE(printed.str().find(word), std::string::npos) << word << " in\n" << printed.str();
  }
}

TEST(RuppertMeshFilter, ConformingSegmentsGiveAValidMesh)
{
  PolyBuilder input;
  buildSquareWithHole(input);
  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(input.polyData);
  filter->ConformingSegmentsOn();
  filter->Update();
  EXPECT_EQ(messages.errors, 0) << messages.lastError;
  const ExtractedMesh mesh = extract(filter->GetOutput());
  meshcheck::Criteria criteria;
  criteria.minAngleDegrees = 20.0;
  criteria.expectedArea = kSquareWithHoleArea;
  criteria.checkDomainByParity = true;
  const meshcheck::Report report = meshcheck::verifyMesh(mesh.points, mesh.triangles, input.pslg, criteria);
  EXPECT_TRUE(report.ok) << failuresOf(report);
}

// Data/*.poly through the reader and the filter, checked against the area
// the data generator wrote into each file's "# area:" comment.
class DataFiles : public ::testing::TestWithParam<std::string>
{
};

double areaComment(const std::string& path)
{
  std::ifstream file(path);
  std::string line;
  while (std::getline(file, line) && !line.empty() && line[0] == '#')
  {
    const std::string key = "# area:";
    if (line.rfind(key, 0) == 0)
    {
      return std::stod(line.substr(key.size()));
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

TEST_P(DataFiles, MeshIsValid)
{
  const std::string path = std::string(RUPPERT_DATA_DIR) + "/" + GetParam();
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << path << " does not exist";
  }
  vtkNew<vtkTrianglePolyReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter readerMessages(reader);
  MessageCounter messages(filter);
  filter->SetInputConnection(reader->GetOutputPort());
  filter->Update();
  ASSERT_EQ(readerMessages.errors, 0) << readerMessages.lastError;
  ASSERT_EQ(messages.errors, 0) << messages.lastError;

  vtkPolyData* polyData = reader->GetOutput();
  meshcheck::Pslg pslg;
  for (vtkIdType i = 0; i < polyData->GetNumberOfPoints(); ++i)
  {
    pslg.points.push_back(polyData->GetPoint(i)[0]);
    pslg.points.push_back(polyData->GetPoint(i)[1]);
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < polyData->GetNumberOfCells(); ++c)
  {
    polyData->GetCellPoints(c, ids);
    if (ids->GetNumberOfIds() == 2)
    {
      pslg.segments.push_back(static_cast<std::uint32_t>(ids->GetId(0)));
      pslg.segments.push_back(static_cast<std::uint32_t>(ids->GetId(1)));
    }
  }
  vtkDataArray* holes = polyData->GetFieldData()->GetArray("HolePoints");
  ASSERT_NE(holes, nullptr);
  for (vtkIdType h = 0; h < holes->GetNumberOfTuples(); ++h)
  {
    pslg.holes.push_back(holes->GetComponent(h, 0));
    pslg.holes.push_back(holes->GetComponent(h, 1));
  }

  const ExtractedMesh mesh = extract(filter->GetOutput());
  meshcheck::Criteria criteria;
  criteria.minAngleDegrees = 20.0;
  criteria.expectedArea = areaComment(path);
  const meshcheck::Report report = meshcheck::verifyMesh(mesh.points, mesh.triangles, pslg, criteria);
  EXPECT_TRUE(report.ok) << failuresOf(report);
  EXPECT_EQ(fieldValue(filter->GetOutput(), "Converged"), 1.0);
}

INSTANTIATE_TEST_SUITE_P(RuppertMeshFilter, DataFiles,
  ::testing::Values("square-with-holes.poly", "letter-a.poly", "letter-r.poly",
    "fig3-polygon.poly", "square-nested-holes.poly"),
  [](const ::testing::TestParamInfo<std::string>& info) {
    std::string name = info.param.substr(0, info.param.find('.'));
    for (char& c : name)
    {
      if (!std::isalnum(static_cast<unsigned char>(c)))
      {
        c = '_';
      }
    }
    return name;
  });

} // namespace
