// TestNesting.cxx — the hole rules of Domain.h on the inputs users have:
// regions that share borders (a grid, a map with a landlocked region), lakes
// and islands as separate loops, enclaves, loops touching at a vertex, and
// Triangle's rule (HoleRule::Seeds) on the same inputs. Every mesh goes
// through the independent verifier with the area the rule promises.
#include "EngineTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

using namespace ruppert;

namespace
{

// An n x n grid of unit squares from (x0, y0): every shared edge is one
// segment, so the squares are faces of one connected component.
void addGrid(MeshInput& in, double x0, double y0, int n)
{
  const std::uint32_t first = std::uint32_t(in.points.size() / 2);
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      in.points.push_back(x0 + i);
      in.points.push_back(y0 + j);
    }
  }
  auto id = [&](int i, int j) { return first + std::uint32_t(j * (n + 1) + i); };
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      in.segments.insert(in.segments.end(), { id(i, j), id(i + 1, j) }); // horizontal
      in.segments.insert(in.segments.end(), { id(j, i), id(j, i + 1) }); // vertical
    }
  }
}

// A closed polygon through the given corners.
void addLoop(MeshInput& in, std::initializer_list<double> xy)
{
  const std::uint32_t first = std::uint32_t(in.points.size() / 2);
  const std::uint32_t count = std::uint32_t(xy.size() / 2);
  in.points.insert(in.points.end(), xy);
  for (std::uint32_t i = 0; i < count; ++i)
  {
    in.segments.push_back(first + i);
    in.segments.push_back(first + (i + 1) % count);
  }
}

MeshOutput meshAndVerify(const MeshInput& in, const MeshOptions& o, double expectedArea)
{
  const MeshOutput out = generateMesh(in, o);
  const meshcheck::Report r = testsupport::verify(out, in, o, expectedArea);
  EXPECT_TRUE(r.ok) << r.summary();
  return out;
}

MeshOptions triangulationOnly(HoleRule rule = HoleRule::Nesting)
{
  MeshOptions o;
  o.refine = false;
  o.holes = rule;
  return o;
}

} // namespace

TEST(Nesting, GridOfSquaresSharingEdgesKeepsTheCentre)
{
  // The case: nine squares, the centre one surrounded by the others.
  // The old rule (fewest loops crossed) made it depth 2, a hole: 16 triangles.
  MeshInput in;
  addGrid(in, 0, 0, 3);
  const MeshOutput out = meshAndVerify(in, triangulationOnly(), 9.0);
  EXPECT_EQ(out.triangles.size() / 3, 18u);
  EXPECT_EQ(out.stats.closedLoopFaces, 9u);
  EXPECT_EQ(out.stats.holesFromNesting, 0u);
  EXPECT_EQ(out.stats.holeRule, HoleRule::Nesting);
}

TEST(Nesting, LargeGridKeepsEveryCellAtEveryRefinement)
{
  MeshInput in;
  addGrid(in, -4, 7, 12); // cells surrounded by up to 5 rings of others
  MeshOptions o;
  o.minAngleDegrees = 30;
  o.maxArea = 0.05;
  const MeshOutput out = meshAndVerify(in, o, 144.0);
  EXPECT_EQ(out.stats.closedLoopFaces, 144u);
  EXPECT_EQ(out.stats.holesFromNesting, 0u);
}

TEST(Nesting, MapWithALakeAndAnIslandInIt)
{
  // Two regions sharing the border x = 5; a lake (a separate loop) inside the
  // left one is a hole, an island in the lake is land again.
  MeshInput in;
  addLoop(in, { 0, 0, 5, 0, 10, 0, 10, 10, 5, 10, 0, 10 });
  in.segments.insert(in.segments.end(), { 1, 4 }); // the shared border
  testsupport::addSquare(in, 1, 1, 3);             // the lake
  testsupport::addSquare(in, 2, 2, 1);             // the island
  const MeshOutput out = meshAndVerify(in, triangulationOnly(), 100.0 - 9.0 + 1.0);
  EXPECT_EQ(out.stats.closedLoopFaces, 3u);
  EXPECT_EQ(out.stats.holesFromNesting, 1u);

  // Triangle's rule meshes every enclosed face.
  const MeshOutput seeds = meshAndVerify(in, triangulationOnly(HoleRule::Seeds), 100.0);
  EXPECT_EQ(seeds.stats.closedLoopFaces, 4u);
  EXPECT_EQ(seeds.stats.holesFromNesting, 0u);
  EXPECT_EQ(seeds.stats.holeRule, HoleRule::Seeds);

  // ...and only hole points make holes, under both rules alike.
  MeshInput withHole = in;
  withHole.holes = { 1.5, 3.5 };
  const MeshOutput holed = meshAndVerify(withHole, triangulationOnly(HoleRule::Seeds), 92.0);
  EXPECT_EQ(holed.stats.holesFromSeeds, 1u);
  meshAndVerify(withHole, triangulationOnly(HoleRule::Nesting), 92.0);
}

TEST(Nesting, LandlockedRegionAmongNeighboursIsKept)
{
  // A ring of four regions around a central one, all sharing borders: the
  // central region crosses two borders from outside but is one component.
  MeshInput in;
  addLoop(in, { 0, 0, 9, 0, 9, 9, 0, 9 });                // 0..3
  addLoop(in, { 3, 3, 6, 3, 6, 6, 3, 6 });                // 4..7: the landlocked one
  in.segments.insert(in.segments.end(), { 0, 4, 1, 5, 2, 6, 3, 7 }); // borders to the corners
  const MeshOutput out = meshAndVerify(in, triangulationOnly(), 81.0);
  EXPECT_EQ(out.stats.closedLoopFaces, 5u);
  EXPECT_EQ(out.stats.holesFromNesting, 0u);
}

TEST(Nesting, EnclaveTouchingNoOtherBorderIsAHoleUnlessSeeded)
{
  // A loop inside a region, touching nothing, is a lake by nesting. A region
  // seed (the map's own meaning: a country) keeps it.
  MeshInput in;
  testsupport::addSquare(in, 0, 0, 10);
  addLoop(in, { 4, 4, 6, 5, 5, 7 }); // a triangle of area 2.5
  meshAndVerify(in, triangulationOnly(), 97.5);
  in.regions.push_back({ 5.0, 5.2, 2.0, 0.0 });
  const MeshOutput out = meshAndVerify(in, triangulationOnly(), 100.0);
  EXPECT_EQ(out.stats.holesFromNesting, 0u);
}

TEST(Nesting, LoopTouchingTheBoundaryAtAVertexIsTheSameComponent)
{
  // The inner triangle shares the vertex (0, 5) with the outer square: one
  // component, so one depth, and the triangle is meshed. A hole that touches
  // its boundary needs a hole point.
  MeshInput in;
  addLoop(in, { 0, 0, 10, 0, 10, 10, 0, 10, 0, 5 });
  const std::uint32_t touch = 4;
  in.points.insert(in.points.end(), { 4, 4, 4, 6 });
  in.segments.insert(in.segments.end(), { touch, 5, 5, 6, 6, touch });
  const MeshOutput out = meshAndVerify(in, triangulationOnly(), 100.0);
  EXPECT_EQ(out.stats.closedLoopFaces, 2u);
  in.holes = { 3.0, 5.0 };
  meshAndVerify(in, triangulationOnly(), 100.0 - 4.0);
}

TEST(Nesting, LetterWithTwoCountersAndADiagonal)
{
  // A "B"-like outline: two separate counters are holes; the outline cut by a
  // diagonal segment stays one component, both halves meshed.
  MeshInput in;
  addLoop(in, { 0, 0, 6, 0, 6, 10, 0, 10 });
  in.segments.insert(in.segments.end(), { 0, 2 }); // the diagonal
  testsupport::addSquare(in, 1, 6, 2);             // upper counter (the diagonal misses it)
  testsupport::addSquare(in, 3.5, 1, 2);           // lower counter
  const MeshOutput out = meshAndVerify(in, triangulationOnly(), 60.0 - 8.0);
  EXPECT_EQ(out.stats.holesFromNesting, 2u);
  EXPECT_EQ(out.stats.closedLoopFaces, 2u);
}

TEST(Nesting, DanglingTreesAndPointsChangeNothing)
{
  // A dangling tree inside the lake and one hanging from the island: the lake
  // is still a hole, the island still land.
  MeshInput in;
  testsupport::addSquare(in, 0, 0, 10);
  testsupport::addSquare(in, 2, 2, 6);
  testsupport::addSquare(in, 4, 4, 2);
  const std::uint32_t island = 8;
  in.points.insert(in.points.end(), { 2.5, 2.5, 3.5, 3.0, 3.0, 3.8, 4.5, 3.2, 7.0, 7.5 });
  in.segments.insert(in.segments.end(), { 12, 13, 13, 14, island, 15 }); // a tree; a spur of the island
  MeshOptions o = triangulationOnly();
  const MeshOutput out = generateMesh(in, o);
  EXPECT_EQ(out.stats.holesFromNesting, 1u);
  EXPECT_EQ(out.stats.closedLoopFaces, 2u);
  meshcheck::Criteria c;
  c.expectedArea = 100.0 - 36.0 + 4.0;
  c.requireAllSegments = false; // the tree lies in the lake, which is empty
  const meshcheck::Report r =
    meshcheck::verifyMesh(out.points, out.triangles, testsupport::verifierInput(in, false), c);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(Nesting, DeepNestingAlternatesAndSeedsKeepEverything)
{
  // Ten concentric diamonds (their leftmost vertex has edges going up-right
  // and down-right, and the next ring's vertex exactly to its left): depths
  // 1..10, odd meshed.
  MeshInput in;
  double expected = 0.0;
  for (int k = 10; k >= 1; --k)
  {
    const double r = k;
    addLoop(in, { -r, 0, 0, -r, r, 0, 0, r });
    expected += ((10 - k) % 2 == 0 ? 1.0 : -1.0) * 2.0 * r * r;
  }
  const MeshOutput out = meshAndVerify(in, triangulationOnly(), expected);
  EXPECT_EQ(out.stats.closedLoopFaces, 5u);
  EXPECT_EQ(out.stats.holesFromNesting, 5u);
  meshAndVerify(in, triangulationOnly(HoleRule::Seeds), 200.0);
}

TEST(Nesting, RandomMapsOfGridCellsWithLakes)
{
  // Grids of shared-edge cells, some holding a lake (a separate square loop)
  // and some of those an island: the area is known by construction.
  std::mt19937 random(12);
  for (int trial = 0; trial < 20; ++trial)
  {
    MeshInput in;
    const int n = 2 + int(random() % 5);
    addGrid(in, 0, 0, n);
    double area = n * n;
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const unsigned roll = random() % 4;
        if (roll >= 2)
        {
          testsupport::addSquare(in, i + 0.25, j + 0.25, 0.5); // a lake
          area -= 0.25;
        }
        if (roll == 3)
        {
          testsupport::addSquare(in, i + 0.375, j + 0.375, 0.25); // its island
          area += 0.0625;
        }
      }
    }
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(n) + "x" + std::to_string(n));
    MeshOptions o;
    o.minAngleDegrees = 25;
    meshAndVerify(in, o, area);
    o.holes = HoleRule::Seeds;
    meshAndVerify(in, o, double(n * n));
  }
}

TEST(Nesting, PartsTouchingAtAVertexAreRefinedOnBothSides)
{
  // Found by the differential suite against Triangle (Testing/Domain,
  // corner-touch): a square with a lake and a second square touching it at
  // the corner (1, 0) only. That vertex has one fan of triangles per square,
  // and the walk around it saw one: the subsegment (1, 0)-(1, 1) of the other
  // was never found to split, so two 9.46 degree triangles stayed and the run
  // reported "not converged".
  MeshInput in;
  testsupport::addSquare(in, 0, 0, 1);
  testsupport::addSquare(in, 0.4, 0.4, 0.5);
  testsupport::addSquare(in, 1, -1, 1);
  in.holes = { 0.6, 0.6 };
  for (const HoleRule rule : { HoleRule::Nesting, HoleRule::Seeds })
  {
    MeshOptions o;
    o.minAngleDegrees = 30;
    o.holes = rule;
    const MeshOutput out = meshAndVerify(in, o, 2.0 - 0.25);
    EXPECT_TRUE(out.stats.converged);
    EXPECT_GE(out.stats.minAngleDegrees, 30.0);
  }
}

TEST(Nesting, CheckerboardOfCellsTouchingAtCornersIsRefined)
{
  // Every interior grid vertex is a pinch: the black cells of a checkerboard
  // are holes (hole points), the white ones touch each other at corners only,
  // so both ends of many subsegments are pinch vertices.
  for (const int n : { 3, 4, 7 })
  {
    MeshInput in;
    addGrid(in, 0, 0, n);
    int white = 0;
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        if ((i + j) % 2 == 1)
        {
          in.holes.insert(in.holes.end(), { i + 0.5, j + 0.5 });
        }
        else
        {
          ++white;
        }
      }
    }
    SCOPED_TRACE(std::to_string(n) + "x" + std::to_string(n));
    MeshOptions o;
    o.minAngleDegrees = 33;
    o.maxArea = 0.01;
    const MeshOutput out = meshAndVerify(in, o, double(white));
    EXPECT_TRUE(out.stats.converged);
    EXPECT_GE(out.stats.minAngleDegrees, 33.0);
  }
}
