// TestDataInputs.cxx — every Data/ input at 20, 25, 30 and 33 degrees, with
// and without an area bound, meshed and checked by the independent verifier.
#include "EngineTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>

using namespace ruppert;

namespace
{
struct Case
{
  std::string file;
  double angle;
  bool areaBound;
};

std::vector<Case> allCases()
{
  std::vector<Case> cases;
  for (const std::string& f : testsupport::dataFileNames())
  {
    for (const double angle : { 20.0, 25.0, 30.0, 33.0 })
    {
      cases.push_back({ f, angle, false });
      cases.push_back({ f, angle, true });
    }
  }
  return cases;
}

std::string caseName(const testing::TestParamInfo<Case>& info)
{
  std::string name = info.param.file.substr(0, info.param.file.size() - 5) + "_q" +
    std::to_string(int(info.param.angle)) + (info.param.areaBound ? "_area" : "");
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
  *os << c.file << " q" << c.angle << (c.areaBound ? " area" : "");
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
  std::printf("[ data ] %-34s q=%2.0f %-5s triangles %7u steiner %7llu min %.2f s %.3f\n", c.file.c_str(), c.angle,
    c.areaBound ? "area" : "", out.stats.triangles, (unsigned long long)out.stats.steinerPoints,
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
