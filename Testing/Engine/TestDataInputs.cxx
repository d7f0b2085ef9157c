// TestDataInputs.cxx — every Data/ input at 20 to 40 degrees, with and
// without an area bound, meshed and checked by the independent verifier; with
// each Steiner point placement (Ruppert's circumcenters, off-centers, the
// locally optimal points), and the default with and without relocation
// (Relocation.cxx), which takes it from 38 to 40 degrees.
#include "EngineTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <set>
#include <utility>

using namespace ruppert;

namespace
{
struct Case
{
  std::string file;
  double angle;
  bool areaBound;
  SteinerPlacement placement = SteinerPlacement::LocallyOptimal;
  bool relocate = true; // MeshOptions::relocateSteinerPoints
};

std::vector<Case> allCases()
{
  std::vector<Case> cases;
  for (const std::string& f : testsupport::dataFileNames())
  {
    // The default placement at every bound up to its practical limit, with
    // and without an area bound at three of them; the other two placements
    // at the bounds they are used at.
    for (const double angle : { 20.0, 25.0, 30.0, 33.0, 34.0, 36.0, 38.0, 40.0 })
    {
      cases.push_back({ f, angle, false, SteinerPlacement::LocallyOptimal });
    }
    for (const double angle : { 20.0, 33.0, 38.0, 40.0 })
    {
      cases.push_back({ f, angle, true, SteinerPlacement::LocallyOptimal });
    }
    // Plain insertion, the locally optimal points alone, at their practical
    // limit (at 40 degrees they run away on 59 of the 65 inputs).
    cases.push_back({ f, 38.0, false, SteinerPlacement::LocallyOptimal, false });
    for (const double angle : { 20.0, 30.0, 34.0 })
    {
      cases.push_back({ f, angle, false, SteinerPlacement::OffCenter });
    }
    cases.push_back({ f, 30.0, true, SteinerPlacement::OffCenter });
    for (const double angle : { 20.0, 30.0 })
    {
      cases.push_back({ f, angle, false, SteinerPlacement::Circumcenter });
    }
  }
  return cases;
}

std::string caseName(const testing::TestParamInfo<Case>& info)
{
  std::string name = info.param.file.substr(0, info.param.file.size() - 5) + "_q" +
    std::to_string(int(info.param.angle)) + (info.param.areaBound ? "_area" : "") + "_" + toString(info.param.placement) +
    (info.param.relocate ? "" : "_insertion");
  for (char& c : name)
  {
    if (!std::isalnum(static_cast<unsigned char>(c)))
    {
      c = '_';
    }
  }
  return name;
}

// Short names in test listings instead of a byte dump.
void PrintTo(const Case& c, std::ostream* os)
{
  *os << c.file << " q" << c.angle << (c.areaBound ? " area" : "") << " " << toString(c.placement)
      << (c.relocate ? "" : " insertion");
}

class DataInputs : public testing::TestWithParam<Case>
{
};
} // namespace

TEST_P(DataInputs, MeshPassesTheVerifier)
{
  const Case& c = GetParam();
  const testsupport::DataInput d = testsupport::loadDataInput(c.file);
  MeshOptions o;
  o.minAngleDegrees = c.angle;
  o.relocateSteinerPoints = c.relocate;
  o.placement = c.placement;
  if (c.areaBound)
  {
    o.maxArea = d.area / 2000.0; // a few thousand triangles on every input
  }
  const MeshOutput out = generateMesh(d.mesh, o);
  EXPECT_TRUE(out.stats.converged) << c.file;
  // Above 34 degrees only angles between segments below the bound itself
  // excuse a triangle (below, the verifier's 60 degree rule of thumb).
  const double smallInputAngle = c.angle > 34.0 ? c.angle : 60.0;
  const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area, !d.closed, smallInputAngle);
  EXPECT_TRUE(r.ok) << c.file << ": " << r.summary();
  // Skinny triangles are only allowed where the input forces them.
  EXPECT_EQ(r.trianglesBelowAngleBound, r.exemptTriangles);
  std::printf("[ data ] %-34s q=%2.0f %-5s %-15s triangles %7u steiner %7llu min %.2f s %.3f\n", c.file.c_str(), c.angle,
    c.areaBound ? "area" : "", toString(c.placement), out.stats.triangles, (unsigned long long)out.stats.steinerPoints,
    out.stats.minAngleDegrees, out.stats.seconds);
}

INSTANTIATE_TEST_SUITE_P(Corpus, DataInputs, testing::ValuesIn(allCases()), caseName);

TEST(DataInputsCorpus, HasTheInputsTheTestsNeed)
{
  const std::vector<std::string> names = testsupport::dataFileNames();
  EXPECT_GE(names.size(), 15u);
  for (const char* needed : { "fig3-polygon.poly", "spokes.poly", "fig24-1deg.poly", "letter-a.poly",
         "square-with-holes.poly", "nested-squares-d1000000.poly", "crossing-segments.poly",
         "dangling-and-isolated.poly" })
  {
    EXPECT_NE(std::find(names.begin(), names.end(), needed), names.end()) << needed;
  }
}

// The geometric mean over the corpus (quality bound only) of the triangle
// counts with placement `over` divided by those with `under`, printed. The
// placements are compared under plain insertion (no relocation, which makes
// every placement's meshes alike: off-centers / circumcenters 0.99 with it).
static double triangleRatioOverCorpus(double angle, SteinerPlacement over, SteinerPlacement under)
{
  double logSum = 0.0;
  int count = 0;
  for (const std::string& f : testsupport::dataFileNames())
  {
    const testsupport::DataInput d = testsupport::loadDataInput(f);
    MeshOptions o;
    o.minAngleDegrees = angle;
    o.relocateSteinerPoints = false;
    o.placement = over;
    const double numerator = generateMesh(d.mesh, o).stats.triangles;
    o.placement = under;
    const double denominator = generateMesh(d.mesh, o).stats.triangles;
    logSum += std::log(numerator / denominator);
    ++count;
  }
  const double mean = std::exp(logSum / count);
  std::printf("%s / %s at %.0f degrees: %.3f (geometric mean of %d inputs)\n", toString(over), toString(under), angle,
    mean, count);
  return mean;
}

// Off-centers exist to save Steiner points: over the corpus (quality bound
// only) they must make clearly fewer triangles than circumcenters, the more
// so near the practical limit. Measured when written: geometric mean
// off-centers / circumcenters 0.75 at 30 degrees, 0.52 at 33.
TEST(DataInputsCorpus, OffCentersMakeFewerTrianglesThanCircumcenters)
{
  for (const auto& [angle, bar] : { std::pair<double, double>{ 30.0, 0.85 }, { 33.0, 0.7 } })
  {
    EXPECT_LT(triangleRatioOverCorpus(angle, SteinerPlacement::OffCenter, SteinerPlacement::Circumcenter), bar)
      << angle << " degrees";
  }
}

// Locally optimal points exist to save Steiner points too: over the corpus
// they must make clearly fewer triangles than off-centers. Measured when
// written (quality bound only, the nesting rule): geometric mean locally
// optimal / off-centers 0.826 at 30 degrees, 0.742 at 33 over the 40 inputs
// then; 0.797 and 0.695 over 65 with the curved inputs.
TEST(DataInputsCorpus, LocallyOptimalPointsMakeFewerTrianglesThanOffCenters)
{
  for (const auto& [angle, bar] : { std::pair<double, double>{ 30.0, 0.88 }, { 33.0, 0.8 } })
  {
    EXPECT_LT(triangleRatioOverCorpus(angle, SteinerPlacement::LocallyOptimal, SteinerPlacement::OffCenter), bar)
      << angle << " degrees";
  }
}

// The maximum angle bound (aCute's): on every Data input at 30 degrees with a
// maximum of 110 and of 120 degrees, refinement converges and the verifier
// finds no angle above the bound except at input angles (both edges of the
// corner on input segments); the engine's count of those agrees with the
// verifier's.
TEST(DataInputsCorpus, MaximumAngleBoundIsMetExceptAtInputAngles)
{
  for (const double maxAngle : { 110.0, 120.0 })
  {
    for (const std::string& f : testsupport::dataFileNames())
    {
      const testsupport::DataInput d = testsupport::loadDataInput(f);
      MeshOptions o;
      o.minAngleDegrees = 30.0;
      o.maxAngleDegrees = maxAngle;
      const MeshOutput out = generateMesh(d.mesh, o);
      EXPECT_TRUE(out.stats.converged) << f << " max " << maxAngle;
      const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area, !d.closed);
      EXPECT_TRUE(r.ok) << f << " max " << maxAngle << ": " << r.summary();
      EXPECT_EQ(r.trianglesAboveMaxAngle, r.exemptAboveMaxAngle) << f << " max " << maxAngle;
      // Input corners above the bound are split too (issue 23): none is left
      // for the verifier to excuse (before: 13 inputs kept some at 110).
      EXPECT_EQ(r.trianglesAboveMaxAngle, 0u) << f << " max " << maxAngle << ": " << r.summary();
      if (d.closed)
      {
        EXPECT_EQ(out.stats.trianglesAboveMaxAngleAtInputAngles, r.exemptAboveMaxAngle) << f << " max " << maxAngle;
      }
    }
  }
}

// A Data input meshed with a maximum angle bound o.maxAngleDegrees: converged,
// through the verifier, and no triangle above the bound.
static void expectConvergedWithinTheMaxAngle(
  const testsupport::DataInput& d, const MeshOptions& o, const std::string& f)
{
  const MeshOutput out = generateMesh(d.mesh, o);
  EXPECT_TRUE(out.stats.converged) << f;
  EXPECT_EQ(out.stats.trianglesAboveMaxAngleAtInputAngles, 0u) << f;
  const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area, !d.closed);
  EXPECT_TRUE(r.ok) << f << ": " << r.summary();
  EXPECT_EQ(r.trianglesAboveMaxAngle, 0u) << f << ": " << r.summary();
  EXPECT_LE(out.stats.maxAngleDegrees, o.maxAngleDegrees + 1e-9) << f;
}

// Non-obtuse meshes (issue 23): a maximum angle of 90 degrees, with the
// default minimum of 20, converges on every Data polygon (closed loops only,
// every vertex on two segments) but two whose input angles are below 11
// degrees, and no triangle is left above 90. Before: 1 of 56 converged
// (exact right angles counted as above 90, and circumcenter splits of
// near-right triangles make near-right triangles again; relocation of free
// vertices ends that, Refinement.cxx); then 51 (lake-like, 14.75 degrees,
// cascaded next to a 23.8-degree wedge until the altitude-foot splits of
// subsegments, SegmentSplitting.cxx); then 52; then 54 (real-caspian-sea
// and real-indonesia, on the second try with lenses no wider than the
// bound, refineWithRetryForMaxAngle).
TEST(DataInputsCorpus, NinetyDegreeBoundConvergesOnPolygons)
{
  const std::set<std::string> known = { "real-chile.poly", "real-norway.poly" };
  int polygons = 0;
  for (const std::string& f : testsupport::dataFileNames())
  {
    const testsupport::DataInput d = testsupport::loadDataInput(f);
    std::vector<int> degree(d.mesh.points.size() / 2, 0);
    for (const std::uint32_t v : d.mesh.segments)
    {
      ++degree[v];
    }
    if (!d.closed || known.count(f) || std::any_of(degree.begin(), degree.end(), [](int k) { return k != 2; }))
    {
      continue;
    }
    ++polygons;
    MeshOptions o;
    o.maxAngleDegrees = 90.0;
    o.maxSteinerPoints = 100000;
    expectConvergedWithinTheMaxAngle(d, o, f);
  }
  EXPECT_EQ(polygons, 54);
}

// The PSLGs of Data (dangling segments, isolated points, no closed loop: the
// convex hull is meshed) at 90 degrees: the five that converge, through the
// verifier with the hull as boundary. Before the second try with narrow
// lenses near-duplicate-points ran to the budget (374 137 triangles, 6468
// above 90); now 46 256, none. The other five do not converge (spokes,
// spokes-open and real-greece have input angles of 2 degrees;
// crossing-segments and real-africa-countries, docs/quality.md).
TEST(DataInputsCorpus, NinetyDegreeBoundConvergesOnPslgsWhereMeasured)
{
  for (const char* f : { "dangling-and-isolated.poly", "grid-3x3.poly", "map-enclaves.poly",
         "near-duplicate-points.poly", "real-benelux.poly" })
  {
    const testsupport::DataInput d = testsupport::loadDataInput(f);
    MeshOptions o;
    o.maxAngleDegrees = 90.0;
    o.maxSteinerPoints = 100000;
    expectConvergedWithinTheMaxAngle(d, o, f);
  }
}

// Both bounds together, 30 and 90 degrees (every triangle between the
// 30-60-90 triangle and the equilateral): the Data polygons that converge
// (docs/quality.md's table, 32 of 56; 24 before the altitude-foot splits, 29
// before the second try with narrow lenses, which gains
// curved-glyphs-quality-garamond, curved-glyphs-refinement-liberation-sans and
// random-pslg-4),
// checked through the verifier with no triangle above 90 and none below 30
// outside input angles. The others run to the budget (docs/quality.md).
TEST(DataInputsCorpus, ThirtyAndNinetyDegreeBoundsConvergeWhereMeasured)
{
  const std::set<std::string> converging = { "comb.poly", "curved-airfoil-naca0012-100.poly",
    "curved-airfoil-naca2412-100-blunt.poly", "curved-blob-s1-h8-64.poly", "curved-gear-z12.poly",
    "curved-glyphs-bobbed-dejavu-sans-bold-coarse.poly", "curved-glyphs-mesh-dejavu-serif.poly",
    "curved-glyphs-quality-garamond.poly", "curved-glyphs-refinement-liberation-sans.poly",
    "curved-glyphs-ruppert-dejavu-sans.poly", "curved-glyphs-triangle-liberation-serif.poly", "fig24-1deg.poly",
    "fig24-small-angle.poly", "fig3-polygon.poly", "hole-by-point-only.poly", "letter-a.poly", "letter-r.poly",
    "nested-squares-d10.poly", "nested-squares-d100.poly", "nested-squares-d1000.poly",
    "nested-squares-d10000.poly", "nested-squares-d1000000.poly", "nested-squares-filled-d100.poly",
    "random-pslg-2.poly", "random-pslg-4.poly", "real-glyph-ampersand-garamond.poly", "real-glyph-at.poly", "real-glyph-b-serif.poly",
    "real-glyph-command.poly", "square-nested-holes.poly", "square-with-holes.poly", "two-surfaces.poly" };
  int meshed = 0;
  for (const std::string& f : testsupport::dataFileNames())
  {
    if (!converging.count(f))
    {
      continue;
    }
    ++meshed;
    const testsupport::DataInput d = testsupport::loadDataInput(f);
    MeshOptions o;
    o.minAngleDegrees = 30.0;
    o.maxAngleDegrees = 90.0;
    o.maxSteinerPoints = 200000;
    expectConvergedWithinTheMaxAngle(d, o, f);
  }
  EXPECT_EQ(meshed, 32);
}
