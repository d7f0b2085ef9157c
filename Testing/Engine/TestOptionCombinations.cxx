// TestOptionCombinations.cxx — the engine's options together, as users set
// them together: threads, the maximum angle, the placement, segment splitting,
// smoothing and region area bounds, every combination on inputs with holes,
// curves, regions and small input angles. Each option has its own tests; these
// are for the places where two of them meet (the maximum angle across parallel
// parts' interfaces was one: claimed converged with a triangle above the bound).
// Every mesh goes through the independent verifier with every bound it was
// asked for, and a run that stops short must say so (converged false).
#include "EngineTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

using namespace ruppert;

namespace
{

// A test name from a description: gtest names take no '-'.
std::string identifier(std::string name)
{
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

struct Combination
{
  std::string file;
  int threads;
  double maxAngle;
  SteinerPlacement placement;
  SegmentSplitting splitting;
  int smoothing;
  bool regionBounds; // halve the area bound inside the first region seed's face
};

std::string placementName(SteinerPlacement p)
{
  return p == SteinerPlacement::LocallyOptimal ? "lo" : p == SteinerPlacement::OffCenter ? "oc" : "cc";
}

std::string caseName(const testing::TestParamInfo<Combination>& info)
{
  const Combination& c = info.param;
  std::string name = c.file.substr(0, c.file.find('.')) + "_j" + std::to_string(c.threads) + "_max" +
    std::to_string(int(c.maxAngle)) + "_" + placementName(c.placement) + "_" +
    (c.splitting == SegmentSplitting::Allowed ? "split" : "keepboundary") + "_smooth" + std::to_string(c.smoothing) +
    (c.regionBounds ? "_regions" : "");
  return identifier(name);
}

class OptionCombinations : public testing::TestWithParam<Combination>
{
};

std::vector<Combination> allCombinations()
{
  std::vector<Combination> all;
  for (const char* file : { "square-with-holes.poly", "letter-a.poly", "map-enclaves.poly", "spokes.poly" })
  {
    for (const int threads : { 1, 2 })
    {
      for (const double maxAngle : { 0.0, 110.0 })
      {
        for (const SteinerPlacement placement : { SteinerPlacement::LocallyOptimal, SteinerPlacement::OffCenter })
        {
          for (const SegmentSplitting splitting : { SegmentSplitting::Allowed, SegmentSplitting::NoBoundarySplits })
          {
            for (const int smoothing : { 0, 3 })
            {
              all.push_back({ file, threads, maxAngle, placement, splitting, smoothing, std::string(file) == "map-enclaves.poly" });
            }
          }
        }
      }
    }
  }
  return all;
}

} // namespace

TEST_P(OptionCombinations, MeshPassesTheVerifierWithEveryBound)
{
  const Combination& c = GetParam();
  testsupport::DataInput d = testsupport::loadDataInput(c.file);
  MeshOptions o;
  o.minAngleDegrees = 30.0;
  o.maxAngleDegrees = c.maxAngle;
  o.placement = c.placement;
  o.splitting = c.splitting;
  o.smoothingIterations = c.smoothing;
  o.threads = c.threads;
  // About 50 000 triangles with two threads (a size-bounded mesh they
  // split), 13 000 with one (the serial engine needs no more to be tested).
  o.maxArea = d.area / (c.threads > 1 ? 30000.0 : 8000.0);
  if (c.regionBounds)
  {
    ASSERT_FALSE(d.mesh.regions.empty()) << c.file << " has no region seeds";
    d.mesh.regions.front().maxArea = 0.5 * o.maxArea;
  }
  const MeshOutput out = generateMesh(d.mesh, o);
  ASSERT_GT(out.stats.triangles, 0u);
  if (c.threads > 1 && c.splitting == SegmentSplitting::Allowed)
  {
    EXPECT_GT(out.stats.triangles, 40000u) << "the case should be large enough to split";
  }
  // Without boundary splits the boundary keeps the input's vertices, so
  // triangles on a long boundary edge may stay skinny and large (Triangle's
  // -Y leaves the same: up to 2845x the area bound on square-with-holes, as
  // here): such a run ends unconverged and must say so (the verifier then
  // checks validity, segments and area, not the bounds). With splits
  // allowed it must converge.
  if (c.splitting == SegmentSplitting::Allowed)
  {
    EXPECT_TRUE(out.stats.converged);
  }
  const meshcheck::Report report = testsupport::verify(out, d.mesh, o, d.area);
  EXPECT_TRUE(report.ok) << report.summary();
  if (out.stats.converged)
  {
    EXPECT_EQ(report.trianglesBelowAngleBound, report.exemptTriangles)
      << "converged, but triangles below the bound away from small input angles: " << report.summary();
  }
  if (c.regionBounds && out.stats.converged)
  {
    // The halved bound holds in the first region's face (attribute of its seed).
    const double attribute = d.mesh.regions.front().attribute;
    std::size_t inRegion = 0;
    for (std::size_t t = 0; t < out.triangles.size() / 3; ++t)
    {
      if (out.triangleRegion[t] != attribute)
      {
        continue;
      }
      ++inRegion;
      const double* a = &out.points[2 * out.triangles[3 * t]];
      const double* b = &out.points[2 * out.triangles[3 * t + 1]];
      const double* e = &out.points[2 * out.triangles[3 * t + 2]];
      const double area = 0.5 * std::fabs((b[0] - a[0]) * (e[1] - a[1]) - (b[1] - a[1]) * (e[0] - a[0]));
      ASSERT_LE(area, 0.5 * o.maxArea * (1.0 + 1e-9)) << "triangle " << t << " in region " << attribute;
    }
    EXPECT_GT(inRegion, 0u);
  }
  std::printf("[ options ] %-58s triangles %7u min %.2f max %.2f converged %d\n", caseName({ c, 0 }).c_str(),
    out.stats.triangles, out.stats.minAngleDegrees, out.stats.maxAngleDegrees, int(out.stats.converged));
}

INSTANTIATE_TEST_SUITE_P(Corpus, OptionCombinations, testing::ValuesIn(allCombinations()), caseName);

// The second set: how segments are recovered, which domain, which size bound,
// with threads, the maximum angle and smoothing. Hull meshes are checked for
// validity, segments and bounds (their area is the hull's, not the input's).
namespace
{

struct DomainCombination
{
  std::string file;
  SegmentMode segments;
  DomainMode domain;
  bool sizeField; // a size field instead of an edge bound
  int threads;
  double maxAngle;
  int smoothing;
};

std::string domainCaseName(const testing::TestParamInfo<DomainCombination>& info)
{
  const DomainCombination& c = info.param;
  std::string name = c.file.substr(0, c.file.find('.')) +
    (c.segments == SegmentMode::Conforming ? "_conforming" : "_constrained") +
    (c.domain == DomainMode::ConvexHull ? "_hull" : "_interior") + (c.sizeField ? "_field" : "_edge") + "_j" +
    std::to_string(c.threads) + "_max" + std::to_string(int(c.maxAngle)) + "_smooth" + std::to_string(c.smoothing);
  return identifier(name);
}

class DomainCombinations : public testing::TestWithParam<DomainCombination>
{
};

std::vector<DomainCombination> allDomainCombinations()
{
  std::vector<DomainCombination> all;
  for (const char* file : { "square-with-holes.poly", "letter-a.poly" })
  {
    for (const SegmentMode segments : { SegmentMode::Constrained, SegmentMode::Conforming })
    {
      for (const DomainMode domain : { DomainMode::Interior, DomainMode::ConvexHull })
      {
        for (const bool sizeField : { false, true })
        {
          for (const int threads : { 1, 2 })
          {
            for (const double maxAngle : { 0.0, 110.0 })
            {
              for (const int smoothing : { 0, 3 })
              {
                all.push_back({ file, segments, domain, sizeField, threads, maxAngle, smoothing });
              }
            }
          }
        }
      }
    }
  }
  return all;
}

} // namespace

TEST_P(DomainCombinations, MeshPassesTheVerifierWithEveryBound)
{
  const DomainCombination& c = GetParam();
  const testsupport::DataInput d = testsupport::loadDataInput(c.file);
  MeshOptions o;
  o.minAngleDegrees = 30.0;
  o.maxAngleDegrees = c.maxAngle;
  o.segmentMode = c.segments;
  o.domain = c.domain;
  o.threads = c.threads;
  o.smoothingIterations = c.smoothing;
  // Edges about 1/120 of the domain's side with two threads (~40 000
  // triangles, split), 1/60 with one (~10 000).
  const double edge = std::sqrt(d.area) / (c.threads > 1 ? 120.0 : 60.0);
  if (c.sizeField)
  {
    // Finer toward the left: twice as fine at the left of the box as at the right.
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (std::size_t i = 0; i < d.mesh.points.size(); i += 2)
    {
      lo = std::min(lo, d.mesh.points[i]);
      hi = std::max(hi, d.mesh.points[i]);
    }
    o.sizeField = [=](double x, double) { return edge * (1.0 + std::min(1.0, std::max(0.0, (x - lo) / (hi - lo)))); };
  }
  else
  {
    o.maxEdgeLength = edge;
  }
  const MeshOutput out = generateMesh(d.mesh, o);
  ASSERT_GT(out.stats.triangles, 1000u);
  // letter-a's hull with the maximum angle bound used to be a known loss:
  // circumcenter splits of obtuse triangles cascaded into the 67.9-degree
  // wedge between the hull edge and the input segment at (9.5, 0.4) until a
  // triangle there reached the resolution limit. Since obtuse triangles are
  // offered relocation first (issue 23), every combination converges.
  EXPECT_TRUE(out.stats.converged);
  const bool hull = c.domain == DomainMode::ConvexHull;
  const meshcheck::Report report = testsupport::verify(out, d.mesh, o, hull ? std::nan("") : d.area, hull);
  EXPECT_TRUE(report.ok) << report.summary();
  EXPECT_EQ(report.trianglesBelowAngleBound, report.exemptTriangles)
    << "below the bound away from small input angles: " << report.summary();
  if (c.sizeField)
  {
    // The field holds at every triangle's centroid (the engine's own test of it).
    EXPECT_EQ(testsupport::trianglesLongerThanField(out, o.sizeField, 1e-6), 0u);
  }
  std::printf("[ options ] %-58s triangles %7u min %.2f max %.2f converged %d\n", domainCaseName({ c, 0 }).c_str(),
    out.stats.triangles, out.stats.minAngleDegrees, out.stats.maxAngleDegrees, int(out.stats.converged));
}

INSTANTIATE_TEST_SUITE_P(Corpus, DomainCombinations, testing::ValuesIn(allDomainCombinations()), domainCaseName);
