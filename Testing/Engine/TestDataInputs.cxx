// TestDataInputs.cxx — every Data/ input at 20, 25, 30, 33 and 34 degrees, with
// and without an area bound, meshed and checked by the independent verifier;
// with Ruppert's circumcenters as well as the default off-centers.
#include "EngineTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <utility>

using namespace ruppert;

namespace
{
struct Case
{
  std::string file;
  double angle;
  bool areaBound;
  bool circumcenters = false;
};

std::vector<Case> allCases()
{
  std::vector<Case> cases;
  for (const std::string& f : testsupport::dataFileNames())
  {
    for (const double angle : { 20.0, 25.0, 30.0, 33.0, 34.0 })
    {
      cases.push_back({ f, angle, false });
      cases.push_back({ f, angle, true });
    }
    for (const double angle : { 20.0, 30.0, 33.0 })
    {
      cases.push_back({ f, angle, false, true });
    }
  }
  return cases;
}

std::string caseName(const testing::TestParamInfo<Case>& info)
{
  std::string name = info.param.file.substr(0, info.param.file.size() - 5) + "_q" +
    std::to_string(int(info.param.angle)) + (info.param.areaBound ? "_area" : "") +
    (info.param.circumcenters ? "_circumcenters" : "");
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
  *os << c.file << " q" << c.angle << (c.areaBound ? " area" : "") << (c.circumcenters ? " circumcenters" : "");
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
  o.placement = c.circumcenters ? SteinerPlacement::Circumcenter : SteinerPlacement::OffCenter;
  if (c.areaBound)
  {
    o.maxArea = d.area / 2000.0; // a few thousand triangles on every input
  }
  const MeshOutput out = generateMesh(d.mesh, o);
  EXPECT_TRUE(out.stats.converged) << c.file;
  const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area, !d.closed);
  EXPECT_TRUE(r.ok) << c.file << ": " << r.summary();
  // Skinny triangles are only allowed where the input forces them.
  EXPECT_EQ(r.trianglesBelowAngleBound, r.exemptTriangles);
  std::printf("[ data ] %-34s q=%2.0f %-5s %-4s triangles %7u steiner %7llu min %.2f s %.3f\n", c.file.c_str(), c.angle,
    c.areaBound ? "area" : "", c.circumcenters ? "circ" : "off", out.stats.triangles, (unsigned long long)out.stats.steinerPoints,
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

// Off-centers exist to save Steiner points: over the corpus (quality bound
// only) they must make clearly fewer triangles than circumcenters, the more
// so near the practical limit. Measured when written: geometric mean
// off-centers / circumcenters 0.75 at 30 degrees, 0.52 at 33.
TEST(DataInputsCorpus, OffCentersMakeFewerTrianglesThanCircumcenters)
{
  for (const auto& [angle, bar] : { std::pair<double, double>{ 30.0, 0.85 }, { 33.0, 0.7 } })
  {
    double logSum = 0.0;
    int count = 0;
    for (const std::string& f : testsupport::dataFileNames())
    {
      const testsupport::DataInput d = testsupport::loadDataInput(f);
      MeshOptions o;
      o.minAngleDegrees = angle;
      const double off = generateMesh(d.mesh, o).stats.triangles;
      o.placement = SteinerPlacement::Circumcenter;
      const double circ = generateMesh(d.mesh, o).stats.triangles;
      logSum += std::log(off / circ);
      ++count;
    }
    const double mean = std::exp(logSum / count);
    std::printf("off-centers / circumcenters at %.0f degrees: %.3f (geometric mean of %d inputs)\n", angle, mean,
      count);
    EXPECT_LT(mean, bar) << angle << " degrees";
  }
}
