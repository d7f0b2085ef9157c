// TestTriangulation.cxx — the half-edge structure, Delaunay insertion and
// constraint insertion, checked on degenerate and random point sets.
#include "Constraints.h"
#include "Predicates.h"
#include "Triangulation.h"

#include <gtest/gtest.h>

#include <random>

using namespace ruppert;

namespace
{

// Build the Delaunay triangulation of `points` inside a large enclosing triangle.
Triangulation delaunay(const std::vector<double>& points, std::vector<VertexKind>& kinds)
{
  Triangulation mesh;
  const double s0[2] = { -1e3, -1e3 }, s1[2] = { 1e3, -1e3 }, s2[2] = { 0.0, 1e3 };
  mesh.initialize(s0, s1, s2);
  kinds.assign(3, VertexKind::Input);
  std::uint32_t last = 0;
  for (std::size_t i = 0; i < points.size() / 2; ++i)
  {
    const std::uint32_t v = mesh.insertPoint(points[2 * i], points[2 * i + 1], last);
    EXPECT_NE(v, kNone);
    kinds.push_back(VertexKind::Input);
    last = mesh.newTriangles.front();
  }
  return mesh;
}

// Structural invariants plus: every unconstrained edge is locally Delaunay.
void expectConstrainedDelaunay(const Triangulation& mesh)
{
  std::size_t live = 0;
  for (std::uint32_t t = 0; t < mesh.triangleSlots(); ++t)
  {
    if (!mesh.isAlive(t))
    {
      continue;
    }
    ++live;
    const std::uint32_t* c = &mesh.corner[3 * t];
    ASSERT_EQ(orientation(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2])), 1) << "triangle " << t;
    for (std::uint32_t i = 0; i < 3; ++i)
    {
      const std::uint32_t e = 3 * t + i;
      const std::uint32_t f = mesh.twin[e];
      if (f == kNone)
      {
        continue;
      }
      ASSERT_EQ(mesh.twin[f], e);
      ASSERT_EQ(mesh.origin(f), mesh.destination(e));
      ASSERT_EQ(mesh.destination(f), mesh.origin(e));
      ASSERT_EQ(mesh.segment[f], mesh.segment[e]);
      if (!mesh.isConstrained(e))
      {
        ASSERT_LE(inCircle(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]), mesh.point(mesh.apex(f))), 0)
          << "edge " << mesh.origin(e) << "-" << mesh.destination(e) << " is not locally Delaunay";
      }
    }
  }
  // Euler: an enclosing triangle with n vertices inside has 2n + 1 triangles.
  EXPECT_EQ(live, 2 * (mesh.vertexCount() - 3) + 1);
}

} // namespace

TEST(Triangulation, RandomPointsAreDelaunay)
{
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> points;
  for (int i = 0; i < 3000; ++i)
  {
    points.push_back(u(rng));
    points.push_back(u(rng));
  }
  std::vector<VertexKind> kinds;
  const Triangulation mesh = delaunay(points, kinds);
  expectConstrainedDelaunay(mesh);
}

TEST(Triangulation, CocircularGridIsDelaunay)
{
  // A square grid: every cell's four corners are cocircular, and rows and
  // columns are collinear — the degenerate case for both predicates.
  std::vector<double> points;
  for (int i = 0; i < 30; ++i)
  {
    for (int j = 0; j < 30; ++j)
    {
      points.push_back(i * 0.1);
      points.push_back(j * 0.1);
    }
  }
  std::vector<VertexKind> kinds;
  const Triangulation mesh = delaunay(points, kinds);
  expectConstrainedDelaunay(mesh);
}

TEST(Triangulation, FindEdgeAndFlip)
{
  const std::vector<double> points = { 0, 0, 1, 0, 1, 1, 0, 1 };
  std::vector<VertexKind> kinds;
  Triangulation mesh = delaunay(points, kinds);
  // The unit square's four corners are cocircular: one diagonal is present.
  const bool diagonal02 = mesh.findEdge(3, 5) != kNone;
  const bool diagonal13 = mesh.findEdge(4, 6) != kNone;
  ASSERT_NE(diagonal02, diagonal13);
  const std::uint32_t e = diagonal02 ? mesh.findEdge(3, 5) : mesh.findEdge(4, 6);
  mesh.flip(e);
  EXPECT_EQ(mesh.findEdge(3, 5) != kNone, !diagonal02);
  EXPECT_EQ(mesh.findEdge(4, 6) != kNone, !diagonal13);
  expectConstrainedDelaunay(mesh); // cocircular: either diagonal is Delaunay
}

TEST(Constraints, SegmentsOfARandomStarPolygonArePresent)
{
  // A star-shaped polygon with random radii: its edges cross many Delaunay
  // edges, which the flips must remove.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> r(0.05, 0.5);
  const int n = 400;
  std::vector<double> points;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * 3.141592653589793 * i / n;
    const double radius = r(rng);
    points.push_back(0.5 + radius * std::cos(a));
    points.push_back(0.5 + radius * std::sin(a));
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 2000; ++i)
  {
    points.push_back(u(rng));
    points.push_back(u(rng));
  }
  std::vector<VertexKind> kinds;
  Triangulation mesh = delaunay(points, kinds);
  ConstraintInserter inserter(mesh, kinds);
  for (int i = 0; i < n; ++i)
  {
    inserter.insertSegment(3 + i, 3 + (i + 1) % n, std::uint32_t(i));
  }
  EXPECT_EQ(inserter.intersectionsInserted, 0u);
  std::size_t constrainedEdges = 0;
  for (int i = 0; i < n; ++i)
  {
    // A random point may lie exactly on a polygon edge only with probability 0.
    const std::uint32_t e = mesh.findEdge(3 + i, 3 + (i + 1) % n);
    ASSERT_NE(e, kNone) << "segment " << i << " missing";
    EXPECT_EQ(mesh.segment[e], std::uint32_t(i));
    ++constrainedEdges;
  }
  EXPECT_EQ(constrainedEdges, std::size_t(n));
  expectConstrainedDelaunay(mesh);
}

TEST(Constraints, CrossingSegmentsMeetAtAnInsertedVertex)
{
  const std::vector<double> points = { 0, 0, 2, 2, 0, 2, 2, 0, 1, 3, 1, -1 };
  std::vector<VertexKind> kinds;
  Triangulation mesh = delaunay(points, kinds);
  ConstraintInserter inserter(mesh, kinds);
  inserter.insertSegment(3, 4, 0); // (0,0)-(2,2)
  inserter.insertSegment(5, 6, 1); // (0,2)-(2,0): crosses at (1,1)
  inserter.insertSegment(7, 8, 2); // (1,3)-(1,-1): passes through (1,1)
  EXPECT_EQ(inserter.intersectionsInserted, 1u);
  ASSERT_EQ(mesh.vertexCount(), 10u);
  EXPECT_EQ(kinds[9], VertexKind::SegmentIntersection);
  EXPECT_EQ(mesh.point(9)[0], 1.0);
  EXPECT_EQ(mesh.point(9)[1], 1.0);
  for (const std::uint32_t v : { 3u, 4u, 5u, 6u, 7u, 8u })
  {
    const std::uint32_t e = mesh.findEdge(v, 9);
    ASSERT_NE(e, kNone) << "vertex " << v << " is not joined to the crossing";
    EXPECT_TRUE(mesh.isConstrained(e));
  }
  expectConstrainedDelaunay(mesh);
}

TEST(Constraints, PointOnSegmentSplitsIt)
{
  const std::vector<double> points = { 0, 0, 4, 0, 1, 0, 3, 0, 2, 1, 2, -1 };
  std::vector<VertexKind> kinds;
  Triangulation mesh = delaunay(points, kinds);
  ConstraintInserter inserter(mesh, kinds);
  inserter.insertSegment(3, 4, 0); // passes through (1,0) and (3,0)
  EXPECT_EQ(inserter.pointsOnSegments, 2u);
  EXPECT_NE(mesh.findEdge(3, 5), kNone);
  EXPECT_NE(mesh.findEdge(5, 6), kNone);
  EXPECT_NE(mesh.findEdge(6, 4), kNone);
  EXPECT_EQ(mesh.findEdge(3, 4), kNone);
  EXPECT_TRUE(mesh.isConstrained(mesh.findEdge(5, 6)));
  expectConstrainedDelaunay(mesh);
}
