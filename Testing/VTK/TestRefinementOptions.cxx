// TestRefinementOptions.cxx — issue 14's engine options and reports through
// vtkRuppertMeshFilter: SteinerPlacement (with the older OffCenters),
// MaximumAngle, TraceFile, and the refusal statistics in the field data.
//
// The engine may not act on every option yet; these tests check what the
// filter owns: the property reaches the engine (the field data records what
// the engine was given, and the engine's own check of a maximum angle
// answers), the trace file is the documented CSV, and the refusal arrays are
// consistent and in the input's coordinates. Every mesh passes the
// independent verifier.
#include "vtkRuppertMeshFilter.h"

#include "FilterTestSupport.h"
#include "MeshVerifier.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace filtertest;

namespace
{

namespace fs = std::filesystem;

// The square [0,4]^2 with the square hole [1.5,2.5]^2 (a hole by nesting)
// and a short segment inside, in the plane z = `z`: area 15.
void buildSquareWithHole(PolyBuilder& input)
{
  std::vector<vtkIdType> outer, hole;
  input.square(0.0, 0.0, 4.0, 4.0, outer);
  input.polygon(outer);
  input.square(1.5, 1.5, 2.5, 2.5, hole);
  input.polygon(hole);
  input.polyline({ input.point(0.5, 0.5), input.point(1.0, 3.5) });
}

std::string fieldString(vtkUnstructuredGrid* grid, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray(name));
  if (!array || array->GetNumberOfValues() != 1)
  {
    ADD_FAILURE() << "field data string array " << name << " missing or not a single value";
    return std::string();
  }
  return array->GetValue(0);
}

void expectVerified(vtkUnstructuredGrid* grid, const PolyBuilder& input, double minAngle)
{
  const ExtractedMesh mesh = extract(grid);
  meshcheck::Criteria criteria;
  criteria.minAngleDegrees = minAngle;
  criteria.expectedArea = 15.0;
  const meshcheck::Report report = meshcheck::verifyMesh(mesh.points, mesh.triangles, input.pslg, criteria);
  EXPECT_TRUE(report.ok) << failuresOf(report);
}

fs::path outputDir()
{
  const fs::path dir = fs::path(RUPPERT_TEST_OUTPUT_DIR) / "refinement-options";
  fs::create_directories(dir);
  return dir;
}

struct PlacementCase
{
  int placement;
  bool offCenters;
  int applied;             // GetAppliedSteinerPlacement()
  const char* appliedName; // the field data SteinerPlacement
};

TEST(RefinementOptions, SteinerPlacementAndOffCentersNeverOverwriteEachOther)
{
  // OffCenters Off means CIRCUMCENTER whatever SteinerPlacement says (what
  // it always meant); the result does not depend on the order the two are
  // set in.
  const PlacementCase cases[] = {
    { vtkRuppertMeshFilter::OFF_CENTER, true, vtkRuppertMeshFilter::OFF_CENTER, "off-center" },
    { vtkRuppertMeshFilter::OFF_CENTER, false, vtkRuppertMeshFilter::CIRCUMCENTER, "circumcenter" },
    { vtkRuppertMeshFilter::CIRCUMCENTER, true, vtkRuppertMeshFilter::CIRCUMCENTER, "circumcenter" },
    { vtkRuppertMeshFilter::CIRCUMCENTER, false, vtkRuppertMeshFilter::CIRCUMCENTER, "circumcenter" },
    { vtkRuppertMeshFilter::LOCALLY_OPTIMAL, true, vtkRuppertMeshFilter::LOCALLY_OPTIMAL, "locally-optimal" },
    { vtkRuppertMeshFilter::LOCALLY_OPTIMAL, false, vtkRuppertMeshFilter::CIRCUMCENTER, "circumcenter" },
  };
  PolyBuilder input;
  buildSquareWithHole(input);
  for (const PlacementCase& c : cases)
  {
    for (const bool placementFirst : { true, false })
    {
      vtkNew<vtkRuppertMeshFilter> filter;
      MessageCounter messages(filter);
      filter->SetInputData(input.polyData);
      filter->SetMinimumAngle(25.0);
      if (placementFirst)
      {
        filter->SetSteinerPlacement(c.placement);
        filter->SetOffCenters(c.offCenters);
      }
      else
      {
        filter->SetOffCenters(c.offCenters);
        filter->SetSteinerPlacement(c.placement);
      }
      filter->Update();
      SCOPED_TRACE(std::string("placement ") + std::to_string(c.placement) + ", OffCenters " +
        (c.offCenters ? "On" : "Off") + (placementFirst ? ", placement set first" : ", OffCenters set first"));
      EXPECT_EQ(messages.errors, 0) << messages.lastError;
      EXPECT_EQ(filter->GetSteinerPlacement(), c.placement);
      EXPECT_EQ(filter->GetOffCenters(), c.offCenters);
      EXPECT_EQ(filter->GetAppliedSteinerPlacement(), c.applied);
      ASSERT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
      EXPECT_EQ(fieldString(filter->GetOutput(), "SteinerPlacement"), c.appliedName);
      expectVerified(filter->GetOutput(), input, 25.0);
    }
  }
}

TEST(RefinementOptions, CircumcenterPlacementIsTheOldOffCentersOff)
{
  // Old scripts' SetOffCenters(false) and the new SetSteinerPlacementToCircumcenter()
  // give the engine the same options: the same mesh, point for point.
  PolyBuilder input;
  buildSquareWithHole(input);
  vtkNew<vtkRuppertMeshFilter> old, placed;
  for (vtkRuppertMeshFilter* filter : { old.Get(), placed.Get() })
  {
    filter->SetInputData(input.polyData);
    filter->SetMinimumAngle(30.0);
    filter->SetMaximumArea(0.05);
  }
  old->OffCentersOff();
  placed->SetSteinerPlacementToCircumcenter();
  old->Update();
  placed->Update();
  const ExtractedMesh a = extract(old->GetOutput());
  const ExtractedMesh b = extract(placed->GetOutput());
  ASSERT_FALSE(a.triangles.empty());
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.triangles, b.triangles);
  expectVerified(placed->GetOutput(), input, 30.0);
}

TEST(RefinementOptions, MaximumAngleReachesTheEngine)
{
  PolyBuilder input;
  buildSquareWithHole(input);
  struct Case
  {
    double set;
    double property; // after the clamp to [0, 180]
    double bound;    // the field data MaximumAngleBound: 0 for none
  };
  for (const Case& c : { Case{ 0.0, 0.0, 0.0 }, Case{ 120.0, 120.0, 120.0 }, Case{ 90.0, 90.0, 90.0 },
         Case{ 180.0, 180.0, 0.0 }, Case{ 500.0, 180.0, 0.0 }, Case{ -3.0, 0.0, 0.0 } })
  {
    SCOPED_TRACE("MaximumAngle " + std::to_string(c.set));
    vtkNew<vtkRuppertMeshFilter> filter;
    MessageCounter messages(filter);
    filter->SetInputData(input.polyData);
    filter->SetMinimumAngle(20.0);
    filter->SetMaximumAngle(c.set);
    EXPECT_EQ(filter->GetMaximumAngle(), c.property);
    filter->Update();
    EXPECT_EQ(messages.errors, 0) << messages.lastError;
    ASSERT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
    EXPECT_EQ(fieldValue(filter->GetOutput(), "MaximumAngleBound"), c.bound);
    EXPECT_GE(fieldValue(filter->GetOutput(), "TrianglesAboveMaxAngleAtInputAngles"), 0.0);
    expectVerified(filter->GetOutput(), input, 20.0);
  }
}

TEST(RefinementOptions, MaximumAngleAtOrBelowSixtyIsTheEnginesOneLineError)
{
  // Every triangle has an angle of 60 degrees or more: the engine refuses
  // such a bound, and the filter reports its message and an empty output.
  PolyBuilder input;
  buildSquareWithHole(input);
  for (const double bound : { 50.0, 60.0 })
  {
    vtkNew<vtkRuppertMeshFilter> filter;
    MessageCounter messages(filter);
    filter->SetInputData(input.polyData);
    filter->SetMaximumAngle(bound);
    filter->Update();
    EXPECT_EQ(messages.errors, 1) << "MaximumAngle " << bound;
    EXPECT_NE(messages.lastError.find("maximum angle must be above 60 degrees"), std::string::npos)
      << messages.lastError;
    EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
  }
}

// The trace file's rows, each checked against the documented format.
std::vector<std::vector<double>> readTrace(const fs::path& path)
{
  std::ifstream file(path);
  std::string line;
  EXPECT_TRUE(std::getline(file, line)) << path << " is empty";
  EXPECT_EQ(line, "steiner_points,triangles,min_angle_deg,encroached_queue,bad_queue");
  std::vector<std::vector<double>> rows;
  while (std::getline(file, line))
  {
    std::vector<double> row;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ','))
    {
      std::size_t used = 0;
      row.push_back(std::stod(field, &used));
      EXPECT_EQ(used, field.size()) << "not a number: '" << field << "' in '" << line << "'";
    }
    EXPECT_EQ(row.size(), 5u) << line;
    rows.push_back(row);
  }
  return rows;
}

TEST(RefinementOptions, TraceFileIsTheDocumentedCsv)
{
  PolyBuilder input;
  buildSquareWithHole(input);
  const fs::path path = outputDir() / "trace.csv";
  fs::remove(path);
  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(input.polyData);
  filter->SetMinimumAngle(30.0);
  filter->SetMaximumArea(0.01);
  filter->SetTraceFile(path.string().c_str());
  filter->Update();
  EXPECT_EQ(messages.errors, 0) << messages.lastError;
  ASSERT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
  expectVerified(filter->GetOutput(), input, 30.0);
  ASSERT_TRUE(fs::exists(path));
  const std::vector<std::vector<double>> rows = readTrace(path);
  // Once the engine samples: whole counts, Steiner points growing up to the
  // mesh's, angles of a triangle.
  // The trace counts points inserted; coarsening after refinement removes
  // some (RemovedSteinerPoints) from the mesh the output has.
  const double steinerPoints = fieldValue(filter->GetOutput(), "SteinerPoints") +
    fieldValue(filter->GetOutput(), "RemovedSteinerPoints");
  double previous = 0.0;
  for (const std::vector<double>& row : rows)
  {
    ASSERT_EQ(row.size(), 5u);
    for (const int count : { 0, 1, 3, 4 })
    {
      EXPECT_EQ(row[count], std::floor(row[count]));
      EXPECT_GE(row[count], 0.0);
    }
    EXPECT_GE(row[0], previous);
    EXPECT_LE(row[0], steinerPoints);
    EXPECT_GE(row[2], 0.0);
    EXPECT_LE(row[2], 60.0);
    previous = row[0];
  }

  // Empty: no trace; the file of the last run is left alone.
  const auto written = fs::last_write_time(path);
  filter->SetTraceFile("");
  filter->SetMinimumAngle(25.0);
  filter->Update();
  EXPECT_EQ(messages.errors, 0) << messages.lastError;
  EXPECT_EQ(fs::last_write_time(path), written);
}

TEST(RefinementOptions, UnwritableTraceFileIsOneErrorAndAnEmptyOutput)
{
  PolyBuilder input;
  buildSquareWithHole(input);
  const fs::path path = outputDir() / "no-such-directory" / "trace.csv";
  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(input.polyData);
  filter->SetTraceFile(path.string().c_str());
  filter->Update();
  EXPECT_EQ(messages.errors, 1);
  EXPECT_NE(messages.lastError.find("cannot write the trace file " + path.string()), std::string::npos)
    << messages.lastError;
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_FALSE(fs::exists(path));
}

TEST(RefinementOptions, RefusalsAreCountedByCauseAndPlacedInTheInputsSpace)
{
  // An input in the plane z = 2.5 at a demanding bound: whatever the engine
  // refuses, the counts and places agree with each other and the places lie
  // on the input's plane (lifted back from the engine's plane coordinates).
  PolyBuilder input;
  input.z = 2.5;
  buildSquareWithHole(input);
  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(input.polyData);
  filter->SetMinimumAngle(33.0);
  filter->SetMaximumArea(0.002);
  filter->Update();
  EXPECT_EQ(messages.errors, 0) << messages.lastError;
  vtkUnstructuredGrid* grid = filter->GetOutput();
  ASSERT_GT(grid->GetNumberOfCells(), 0);
  expectVerified(grid, input, 33.0);

  const double total = fieldValue(grid, "RefusedAtResolutionLimit") + fieldValue(grid, "RefusedThinFan") +
    fieldValue(grid, "RefusedBoundaryRounding");
  vtkDataArray* places = grid->GetFieldData()->GetArray("FirstRefusals");
  auto* causes = vtkStringArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray("FirstRefusalCauses"));
  ASSERT_NE(places, nullptr);
  ASSERT_NE(causes, nullptr);
  EXPECT_EQ(places->GetNumberOfComponents(), 3);
  ASSERT_EQ(places->GetNumberOfTuples(), causes->GetNumberOfValues());
  // The engine records the first 8 refusals (MeshStats::kRecordedRefusals).
  EXPECT_EQ(static_cast<double>(places->GetNumberOfTuples()), std::min(total, 8.0));
  const std::set<std::string> names = { "resolution-limit", "thin-fan", "boundary-rounding" };
  for (vtkIdType i = 0; i < places->GetNumberOfTuples(); ++i)
  {
    double p[3];
    places->GetTuple(i, p);
    EXPECT_EQ(p[2], 2.5) << "refusal " << i;
    EXPECT_TRUE(p[0] >= 0.0 && p[0] <= 4.0 && p[1] >= 0.0 && p[1] <= 4.0) << "refusal " << i;
    EXPECT_TRUE(names.count(causes->GetValue(i))) << causes->GetValue(i);
  }
}

} // namespace
