// TestGrading.cxx — the grading benchmark of Ruppert 1995 (Figs. 21-23): a unit
// square centred in a square of side d, the annulus between them meshed at 20
// degrees, for d = 10^1 .. 10^6 every half decade. Every mesh must pass the
// independent verifier, the vertex count must grow like log d, and it must stay
// below the paper's result, about 4x the vertices of a manual construction.
// Testing/Benchmarks/grading.py measures the same (plus Triangle) and draws it.
#include "EngineTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

using namespace ruppert;

namespace
{
// The manual construction (Fig. 22, left): to each edge of a square of side s
// attach an isosceles triangle with its 20 degree angle opposite the edge (apex
// s / (2 tan 10deg) beyond the edge); four more triangles (angles 110, 35, 35,
// between two neighbouring apexes and a corner) fill out the square on the four
// apexes, rotated 45 degrees, of side s cos 35deg / sin 10deg = 4.717 s. Each
// step adds 4 vertices; after k steps there are 4 (k + 1) and the outer square
// has side r^k, axis-aligned for even k. At d = r^(2m) that is exactly
// 4 + 4 log d / log r vertices; the paper's Fig. 23 draws this line at every d
// (at the d in between a real construction needs a few more, so the line
// favours the manual construction).
const double ManualSizeRatio = std::cos(35.0 * M_PI / 180.0) / std::sin(10.0 * M_PI / 180.0);

double manualConstructionVertices(double d)
{
  return 4.0 + 4.0 * std::log(d) / std::log(ManualSizeRatio);
}

// Manual-construction vertices per decade of d: 4 / log10(4.717) = 5.94.
const double ManualVerticesPerDecade = 4.0 / std::log10(ManualSizeRatio);

// Fig. 23: the paper's Delaunay refinement (circumcenters) made "about 4 times
// as many vertices as the manual construction"; the text gives no data points.
const double PaperFactor = 4.0;

MeshInput nestedSquares(double d)
{
  MeshInput input;
  testsupport::addSquare(input, -d / 2.0, -d / 2.0, d);
  testsupport::addSquare(input, -0.5, -0.5, 1.0); // a hole by nesting
  return input;
}

struct GradingRun
{
  double d;
  std::uint32_t vertices;
  double minAngleDegrees;
  bool converged;
  meshcheck::Report report; // the independent verifier's
};

const char* placementName(SteinerPlacement placement)
{
  return placement == SteinerPlacement::OffCenter ? "off-centers" : "circumcenters";
}

// Meshes every d at 20 degrees with `placement` and verifies each mesh.
std::vector<GradingRun> runGrading(SteinerPlacement placement)
{
  std::vector<GradingRun> runs;
  for (int halfDecades = 2; halfDecades <= 12; ++halfDecades)
  {
    const double d = std::pow(10.0, halfDecades / 2.0);
    const MeshInput input = nestedSquares(d);
    MeshOptions o;
    o.minAngleDegrees = 20.0;
    o.placement = placement;
    const MeshOutput out = generateMesh(input, o);
    runs.push_back({ d, out.stats.outputVertices, out.stats.minAngleDegrees, out.stats.converged,
      testsupport::verify(out, input, o, d * d - 1.0) });
  }
  return runs;
}

std::uint32_t verticesAt(const std::vector<GradingRun>& runs, double d)
{
  for (const GradingRun& run : runs)
  {
    if (std::fabs(run.d / d - 1.0) < 1e-9)
    {
      return run.vertices;
    }
  }
  ADD_FAILURE() << "no run at d = " << d;
  return 0;
}
} // namespace

TEST(Grading, ManualConstructionCountsFourVerticesPerSquare)
{
  EXPECT_NEAR(ManualSizeRatio, 4.7173, 1e-4);
  EXPECT_NEAR(manualConstructionVertices(1.0), 4.0, 1e-12);                                 // the unit square
  EXPECT_NEAR(manualConstructionVertices(ManualSizeRatio * ManualSizeRatio), 12.0, 1e-12); // two steps
  EXPECT_NEAR(ManualVerticesPerDecade, 5.94, 0.01);
}

// The input has no angle below 90 degrees: no triangle may stay below 20.
TEST(Grading, NestedSquaresMeshesPassTheVerifier)
{
  for (const SteinerPlacement placement : { SteinerPlacement::OffCenter, SteinerPlacement::Circumcenter })
  {
    for (const GradingRun& run : runGrading(placement))
    {
      EXPECT_TRUE(run.converged) << placementName(placement) << ", d = " << run.d;
      EXPECT_TRUE(run.report.ok) << placementName(placement) << ", d = " << run.d << ": " << run.report.summary();
      EXPECT_EQ(run.report.trianglesBelowAngleBound, 0u) << placementName(placement) << ", d = " << run.d;
      EXPECT_GE(run.minAngleDegrees, 20.0) << placementName(placement) << ", d = " << run.d;
    }
  }
}

// Measured when written (vertices / manual construction): off-centers 1.11-2.17
// (1.11 at d = 10^6), circumcenters 1.61-3.13 (3.03 at d = 10^6); the paper's
// circumcenters about 4.
TEST(Grading, NestedSquaresBelowThePapersFourTimesManual)
{
  for (const SteinerPlacement placement : { SteinerPlacement::OffCenter, SteinerPlacement::Circumcenter })
  {
    for (const GradingRun& run : runGrading(placement))
    {
      const double manual = manualConstructionVertices(run.d);
      const double ratio = run.vertices / manual;
      std::printf("[ grading ] %-13s d = %9.4g  vertices %4u  manual %5.1f  ratio %.2f  min angle %.2f\n",
        placementName(placement), run.d, run.vertices, manual, ratio, run.minAngleDegrees);
      EXPECT_LT(ratio, PaperFactor) << placementName(placement) << ", d = " << run.d << ": " << run.vertices
                                    << " vertices";
      if (placement == SteinerPlacement::OffCenter)
      {
        // The default must beat the paper clearly, not just barely.
        EXPECT_LT(ratio, 2.5) << placementName(placement) << ", d = " << run.d << ": " << run.vertices
                              << " vertices";
      }
    }
  }
}

// Grading like log d: from d = 10^3 to 10^6 at most 3x (off-centers) or 4x
// (circumcenters, the paper's factor) the manual construction's vertices per
// decade. Measured when written: off-centers +16 (bound 53), circumcenters +60
// (bound 71); the manual construction +17.8.
TEST(Grading, NestedSquaresVertexCountGrowsLikeLogD)
{
  for (const auto& [placement, factor] :
    { std::pair<SteinerPlacement, double>{ SteinerPlacement::OffCenter, 3.0 }, { SteinerPlacement::Circumcenter, 4.0 } })
  {
    const std::vector<GradingRun> runs = runGrading(placement);
    const double growth = double(verticesAt(runs, 1e6)) - double(verticesAt(runs, 1e3));
    const double bound = factor * 3.0 * ManualVerticesPerDecade;
    std::printf("[ grading ] %s: vertices(10^6) - vertices(10^3) = %.0f, bound %.1f\n", placementName(placement),
      growth, bound);
    EXPECT_LE(growth, bound);
    EXPECT_GT(growth, 0.0); // more room, more vertices: the graded mesh still has to reach the outer square
  }
}
