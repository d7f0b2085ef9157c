// TestCoarsening.cxx — Steiner points removed after refinement (issue 23):
// pairs of free points replaced by one (EdgeContraction.cxx), with
// MeshOptions::coarsen (off by default). The removals must happen (the
// count says so), and every mesh goes through the independent verifier with
// the bounds: minimum angle, maximum angle, area, segments as chains of
// edges.
#include "EngineTestSupport.h"

#include <gtest/gtest.h>

using namespace ruppert;

namespace
{

struct Bounds
{
  double minAngle, maxAngle, maxAreaFraction; // maxAreaFraction: of the domain's area, 0: none
};

} // namespace

TEST(Coarsening, RemovedPointsKeepEveryBound)
{
  const Bounds bounds[] = { { 20.0, 0.0, 0.0 }, { 30.0, 0.0, 0.0 }, { 33.0, 0.0, 0.0 }, { 30.0, 110.0, 0.0 },
    { 20.0, 0.0, 1.0 / 2000.0 }, { 38.0, 0.0, 0.0 } };
  for (const char* file : { "curved-blob-s1-h8-256.poly", "lake-like.poly", "real-glyph-command.poly",
         "curved-gear-z12.poly" })
  {
    const testsupport::DataInput d = testsupport::loadDataInput(file);
    std::uint64_t removed = 0, cases = 0, casesWithRemovals = 0;
    for (const Bounds& b : bounds)
    {
      MeshOptions o;
      o.coarsen = true;
      o.minAngleDegrees = b.minAngle;
      o.maxAngleDegrees = b.maxAngle;
      o.maxArea = b.maxAreaFraction * d.area;
      const MeshOutput out = generateMesh(d.mesh, o);
      const std::string what = std::string(file) + " q" + std::to_string(b.minAngle) + " max " +
        std::to_string(b.maxAngle) + " area " + std::to_string(o.maxArea);
      EXPECT_TRUE(out.stats.converged) << what;
      removed += out.stats.removedSteinerPoints;
      ++cases;
      casesWithRemovals += out.stats.removedSteinerPoints > 0;
      const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area, !d.closed);
      EXPECT_TRUE(r.ok) << what << ": " << r.summary();
      EXPECT_EQ(r.trianglesAboveMaxAngle, 0u) << what;
      // Every output vertex is in a triangle: removed points leave the output.
      EXPECT_EQ(r.usedVertices, r.vertices) << what;
      EXPECT_EQ(out.stats.steinerPoints, out.stats.segmentSplitVertices + out.stats.triangleSplitVertices) << what;
    }
    // Measured: removals in 23 of the 24 cases (none in real-glyph-command at
    // 20 degrees, 404 triangles).
    EXPECT_GT(removed, 0u) << file;
    EXPECT_GE(casesWithRemovals + 1, cases) << file;
  }
}

// Off by default: nothing is removed. On, with or without relocation, the
// same input has fewer triangles than without it (measured at 30 degrees:
// 836 -> 822 with relocation, 968 -> 912 with insertion only).
TEST(Coarsening, OnlyWhenAskedWithOrWithoutRelocation)
{
  const testsupport::DataInput d = testsupport::loadDataInput("curved-blob-s1-h8-256.poly");
  for (const bool relocate : { true, false })
  {
    MeshOptions o;
    o.minAngleDegrees = 30.0;
    o.relocateSteinerPoints = relocate;
    EXPECT_FALSE(o.coarsen);
    const MeshOutput plain = generateMesh(d.mesh, o);
    EXPECT_EQ(plain.stats.removedSteinerPoints, 0u) << "relocate " << relocate;
    o.coarsen = true;
    const MeshOutput coarse = generateMesh(d.mesh, o);
    EXPECT_GT(coarse.stats.removedSteinerPoints, 0u) << "relocate " << relocate;
    EXPECT_LT(coarse.stats.triangles, plain.stats.triangles) << "relocate " << relocate;
    for (const MeshOutput* out : { &plain, &coarse })
    {
      EXPECT_TRUE(out->stats.converged) << "relocate " << relocate;
      const meshcheck::Report r = testsupport::verify(*out, d.mesh, o, d.area, !d.closed);
      EXPECT_TRUE(r.ok) << "relocate " << relocate << ": " << r.summary();
    }
  }
}
