// TestDomains.cxx — interior (with nesting and seeds), convex hull and
// bounding box modes mesh exactly the region they promise.
#include "EngineTestSupport.h"

#include <gtest/gtest.h>

using namespace ruppert;

namespace
{
MeshInput nestedSquares()
{
  // Outer 0..10, a hole 2..8 by nesting, an island 4..6 inside the hole.
  MeshInput in;
  testsupport::addSquare(in, 0, 0, 10);
  testsupport::addSquare(in, 2, 2, 6);
  testsupport::addSquare(in, 4, 4, 2);
  return in;
}

double outputArea(const MeshOutput& out)
{
  double area = 0.0;
  for (std::size_t t = 0; t < out.triangles.size() / 3; ++t)
  {
    const double* a = &out.points[2 * out.triangles[3 * t]];
    const double* b = &out.points[2 * out.triangles[3 * t + 1]];
    const double* c = &out.points[2 * out.triangles[3 * t + 2]];
    area += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }
  return area;
}
} // namespace

TEST(Domains, InteriorFindsHolesByNesting)
{
  const MeshInput in = nestedSquares();
  MeshOptions o;
  const MeshOutput out = generateMesh(in, o);
  EXPECT_EQ(out.stats.holesFromNesting, 1u);
  const meshcheck::Report r = testsupport::verify(out, in, o, 100.0 - 36.0 + 4.0);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(Domains, HoleSeedRemovesTheIsland)
{
  MeshInput in = nestedSquares();
  in.holes = { 5.0, 5.0 };
  MeshOptions o;
  const MeshOutput out = generateMesh(in, o);
  EXPECT_EQ(out.stats.holesFromSeeds, 1u);
  const meshcheck::Report r = testsupport::verify(out, in, o, 64.0);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(Domains, RegionSeedKeepsANestedFaceWithItsAttributeAndAreaBound)
{
  MeshInput in = nestedSquares();
  in.regions.push_back({ 3.0, 5.0, 7.0, 0.05 }); // inside the hole ring
  MeshOptions o;
  const MeshOutput out = generateMesh(in, o);
  EXPECT_NEAR(outputArea(out), 100.0, 1e-9);
  std::size_t inRegion = 0;
  for (std::size_t t = 0; t < out.triangleRegion.size(); ++t)
  {
    if (out.triangleRegion[t] == 7.0)
    {
      ++inRegion;
      const double* a = &out.points[2 * out.triangles[3 * t]];
      const double* b = &out.points[2 * out.triangles[3 * t + 1]];
      const double* c = &out.points[2 * out.triangles[3 * t + 2]];
      const double area = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
      EXPECT_LE(area, 0.05 * (1 + 1e-9));
    }
  }
  EXPECT_GE(inRegion, std::size_t(32.0 / 0.05)); // the ring has area 32
  const meshcheck::Report r = testsupport::verify(out, in, o, 100.0);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(Domains, NoClosedLoopMeshesTheConvexHullWithAWarning)
{
  MeshInput in;
  in.points = { 0, 0, 4, 0, 2, 3, 2, 1, 1, 0.5 };
  in.segments = { 3, 4 };
  MeshOptions o;
  const MeshOutput out = generateMesh(in, o);
  ASSERT_FALSE(out.warnings.empty());
  EXPECT_NE(out.warnings.front().find("convex hull"), std::string::npos);
  const meshcheck::Report r = testsupport::verify(out, in, o, 6.0, true);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(Domains, HullEdgesThroughCollinearPointsAreNoPointsOnSegments)
{
  // The differential suite saw spokes-open.poly (no closed loop: its hull is
  // meshed) report 2 "points splitting segments": the hull edges passing
  // through collinear input points, which are no input segments.
  const testsupport::DataInput d = testsupport::loadDataInput("spokes-open.poly");
  MeshOptions o;
  const MeshOutput out = generateMesh(d.mesh, o);
  EXPECT_EQ(out.stats.pointsSplittingSegments, 0u);
  MeshInput in;
  in.points = { 0, 0, 1, 0, 2, 0, 2, 2, 0, 2, 1, 1 }; // (1, 0) on the hull edge from (0, 0) to (2, 0)
  in.segments = { 5, 3 };
  const MeshOutput square = generateMesh(in, o);
  EXPECT_EQ(square.stats.pointsSplittingSegments, 0u);
  const meshcheck::Report r = testsupport::verify(square, in, o, 4.0, true);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(Domains, ConvexHullModeIgnoresNesting)
{
  const MeshInput in = nestedSquares();
  MeshOptions o;
  o.domain = DomainMode::ConvexHull;
  const MeshOutput out = generateMesh(in, o);
  EXPECT_NEAR(outputArea(out), 100.0, 1e-9);
  const meshcheck::Report r = testsupport::verify(out, in, o, 100.0);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(Domains, BoundingBoxIsThreeTimesTheSpan)
{
  MeshInput in;
  in.points = { 0, 0, 2, 0, 1, 1 };
  in.segments = { 0, 1 };
  MeshOptions o;
  o.domain = DomainMode::BoundingBox;
  const MeshOutput out = generateMesh(in, o);
  EXPECT_NEAR(outputArea(out), 36.0, 1e-9); // span 2 -> side 6
  std::size_t corners = 0;
  for (const VertexKind k : out.vertexKinds)
  {
    corners += k == VertexKind::BoundingBoxCorner;
  }
  EXPECT_EQ(corners, 4u);
  const meshcheck::Report r = testsupport::verify(out, in, o, 36.0);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(Domains, DanglingSegmentsAndIsolatedPointsInsideAreMeshEdgesAndVertices)
{
  MeshInput in;
  testsupport::addSquare(in, 0, 0, 10);
  in.points.insert(in.points.end(), { 2, 2, 5, 5, 7, 3, 8, 8, 20, 20 });
  in.segments.insert(in.segments.end(), { 4, 5, 5, 6 }); // a dangling polyline
  MeshOptions o;
  o.minAngleDegrees = 30;
  const MeshOutput out = generateMesh(in, o);
  EXPECT_NE(out.inputPointToVertex[7], kNoVertex); // the isolated point (8, 8)
  EXPECT_EQ(out.inputPointToVertex[8], kNoVertex); // the one outside the square
  const meshcheck::Report r = testsupport::verify(out, in, o, 100.0);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(Domains, KeptInputTriangulationIsTheCdtOfTheInputBeforeCarving)
{
  MeshInput in = nestedSquares();
  in.points.insert(in.points.end(), { 2.0, 2.0 }); // a duplicate of point 4: one vertex, input point 4's
  MeshOptions o;
  o.minAngleDegrees = 30.0;
  o.maxArea = 0.5;
  const MeshOutput plain = generateMesh(in, o);
  EXPECT_TRUE(plain.inputTriangulation.inputPoint.empty()); // only when asked for
  o.keepInputTriangulation = true;
  const MeshOutput out = generateMesh(in, o);
  EXPECT_EQ(out.triangles, plain.triangles); // asking changes nothing else
  EXPECT_EQ(out.points, plain.points);

  const MeshOutput::InputTriangulation& kept = out.inputTriangulation;
  ASSERT_EQ(kept.inputPoint.size(), 12u); // the twelve distinct input points, no crossings
  for (std::uint32_t v = 0; v < 12; ++v)
  {
    const std::uint32_t i = kept.inputPoint[v];
    ASSERT_LT(i, 12u); // the first input point at each vertex, never the duplicate (12)
    EXPECT_EQ(kept.points[2 * v], in.points[2 * i]);
    EXPECT_EQ(kept.points[2 * v + 1], in.points[2 * i + 1]);
  }
  // Its triangles cover the convex hull (the outer square) as the unrefined
  // hull triangulation does, counter-clockwise and just as many.
  MeshOptions hull;
  hull.domain = DomainMode::ConvexHull;
  hull.refine = false;
  const MeshOutput coarse = generateMesh(in, hull);
  ASSERT_EQ(kept.triangles.size(), coarse.triangles.size());
  double area = 0.0;
  for (std::size_t t = 0; t < kept.triangles.size() / 3; ++t)
  {
    const double* a = &kept.points[2 * kept.triangles[3 * t]];
    const double* b = &kept.points[2 * kept.triangles[3 * t + 1]];
    const double* c = &kept.points[2 * kept.triangles[3 * t + 2]];
    const double twice = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    EXPECT_GT(twice, 0.0);
    area += 0.5 * twice;
  }
  EXPECT_DOUBLE_EQ(area, 100.0);
}
