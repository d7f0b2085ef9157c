// TestMaxAngle.cxx — the maximum angle bound (issue 23): an input corner
// above the bound is split like any other obtuse angle (a corner a triangle
// spans is below 180 degrees, so an edge into the domain can always cut it),
// and exact right angles meet a bound of 90 degrees. Every mesh goes through
// the independent verifier with the bounds, and no triangle above the bound
// may be left, not even one the verifier would excuse as an input angle.
#include "EngineTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace ruppert;

namespace
{

// The isosceles triangle (-10, 0), (10, 0), (0, h) with the angle `apex`
// (degrees) at (0, h): one input corner, spanned by the only triangle of its
// constrained Delaunay triangulation.
MeshInput isoscelesTriangle(double apex)
{
  MeshInput in;
  const double h = 10.0 / std::tan(0.5 * apex * 3.14159265358979323846 / 180.0);
  in.points = { -10.0, 0.0, 10.0, 0.0, 0.0, h };
  in.segments = { 0, 1, 1, 2, 2, 0 };
  return in;
}

double triangleArea(double apex)
{
  return 100.0 / std::tan(0.5 * apex * 3.14159265358979323846 / 180.0);
}

} // namespace

// The case: corners of 111.19 degrees at --max-angle 110 were kept as
// "at input angles". Before the fix: one triangle of 111.19 degrees, exempt.
TEST(MaxAngle, InputCornerAboveTheBoundIsSplit)
{
  for (const double apex : { 111.19, 125.0, 150.0, 170.0 })
  {
    const MeshInput in = isoscelesTriangle(apex);
    MeshOptions o;
    o.minAngleDegrees = 30.0;
    o.maxAngleDegrees = 110.0;
    o.maxSteinerPoints = 10000;
    const MeshOutput out = generateMesh(in, o);
    EXPECT_TRUE(out.stats.converged) << apex;
    const meshcheck::Report r = testsupport::verify(out, in, o, triangleArea(apex));
    EXPECT_TRUE(r.ok) << apex << ": " << r.summary();
    EXPECT_EQ(r.trianglesAboveMaxAngle, 0u) << apex << ": " << r.summary();
    EXPECT_EQ(out.stats.trianglesAboveMaxAngleAtInputAngles, 0u) << apex;
    EXPECT_LE(out.stats.maxAngleDegrees, 110.0 + 1e-9) << apex;
  }
}

// Non-obtuse meshes: a bound of 90 degrees on Data polygons whose corners
// are right angles. Before, exact right angles (cosine 0, below the double
// cos(90 degrees)) counted as above the bound and refinement ran to the
// budget (square-nested-holes: 398 339 triangles, 33 551 above 90).
TEST(MaxAngle, NinetyDegreeBoundConvergesOnDataPolygons)
{
  for (const char* file : { "square-nested-holes.poly", "hole-by-point-only.poly", "two-surfaces.poly" })
  {
    const testsupport::DataInput d = testsupport::loadDataInput(file);
    for (const double minAngle : { 20.0, 30.0 })
    {
      MeshOptions o;
      o.minAngleDegrees = minAngle;
      o.maxAngleDegrees = 90.0;
      o.maxSteinerPoints = 20000;
      const MeshOutput out = generateMesh(d.mesh, o);
      EXPECT_TRUE(out.stats.converged) << file << " q" << minAngle;
      EXPECT_LT(out.stats.triangles, 1000u) << file << " q" << minAngle;
      const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area, !d.closed);
      EXPECT_TRUE(r.ok) << file << " q" << minAngle << ": " << r.summary();
      EXPECT_EQ(r.trianglesAboveMaxAngle, 0u) << file << " q" << minAngle << ": " << r.summary();
      EXPECT_EQ(out.stats.trianglesAboveMaxAngleAtInputAngles, 0u) << file << " q" << minAngle;
    }
  }
}

// The altitude foot (SegmentSplitting.cxx): the triangle (0, 0), (3, 0),
// (1, 0.8) is obtuse at its input corner (1, 0.8) (119.5 degrees) and its
// longest edge is an input segment. Split at the foot (1, 0) of the altitude
// it makes two right triangles (38.7-51.3-90 and 21.8-68.2-90) that meet
// both bounds at once. Before: the circumcenter lay outside, the segment was
// split at its middle, and a cascade of near-right triangles followed (32
// triangles, 22 Steiner points).
TEST(MaxAngle, ObtuseCornerOverASegmentIsSplitAtTheAltitudeFoot)
{
  MeshInput in;
  in.points = { 0.0, 0.0, 3.0, 0.0, 1.0, 0.8 };
  in.segments = { 0, 1, 1, 2, 2, 0 };
  MeshOptions o;
  o.maxAngleDegrees = 90.0;
  const MeshOutput out = generateMesh(in, o);
  EXPECT_TRUE(out.stats.converged);
  EXPECT_EQ(out.stats.triangles, 2u);
  ASSERT_EQ(out.points.size(), 8u);
  bool foot = false;
  for (std::size_t v = 0; v < 4; ++v)
  {
    foot = foot || (std::fabs(out.points[2 * v] - 1.0) < 1e-12 && std::fabs(out.points[2 * v + 1]) < 1e-12);
  }
  EXPECT_TRUE(foot);
  const meshcheck::Report r = testsupport::verify(out, in, o, 1.2);
  EXPECT_TRUE(r.ok) << r.summary();
  EXPECT_EQ(r.trianglesAboveMaxAngle, 0u) << r.summary();
  EXPECT_LE(out.stats.maxAngleDegrees, 90.0 + 1e-9);
}

// The second try (refineWithRetryForMaxAngle, Refinement.cxx): at 90 degrees
// real-caspian-sea's first run leaves a front of near-right triangles 0.063
// along a segment of its 8-degree apex, down to the resolution limit (51 842
// triangles, 111 above 90, unconverged); run again with lenses no wider than
// the bound it converges (25 035 triangles) and says it ran twice. A run
// that converges the first time (square-with-holes) runs once.
TEST(MaxAngle, SecondTryWithNarrowLensesConvergesWhereTheFirstDoesNot)
{
  auto ranTwice = [](const MeshOutput& out) {
    for (const std::string& w : out.warnings)
    {
      if (w.find("ran twice") != std::string::npos)
      {
        return true;
      }
    }
    return false;
  };
  for (const char* file : { "real-caspian-sea.poly", "square-with-holes.poly" })
  {
    const testsupport::DataInput d = testsupport::loadDataInput(file);
    MeshOptions o;
    o.maxAngleDegrees = 90.0;
    o.maxSteinerPoints = 100000;
    const MeshOutput out = generateMesh(d.mesh, o);
    const bool caspian = std::string(file) == "real-caspian-sea.poly";
    EXPECT_TRUE(out.stats.converged) << file;
    EXPECT_EQ(ranTwice(out), caspian) << file;
    EXPECT_EQ(out.stats.trianglesAboveMaxAngleAtInputAngles, 0u) << file;
    EXPECT_LT(out.stats.triangles, caspian ? 30000u : 1000u) << file;
    const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area, !d.closed);
    EXPECT_TRUE(r.ok) << file << ": " << r.summary();
    EXPECT_EQ(r.trianglesAboveMaxAngle, 0u) << file << ": " << r.summary();
  }
}
