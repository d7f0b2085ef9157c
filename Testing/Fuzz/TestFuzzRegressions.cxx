// TestFuzzRegressions.cxx — the fuzz targets' checks, replayed in every build.
//
// - Every file in Testing/Fuzz/regressions/ (an input the fuzzers once failed
//   on, or a hand-made variant of one) goes through the check of its target:
//   poly-* through FuzzPolyParser's (parse, then mesh), engine-* through
//   FuzzEngine's (decode, mesh, verify). A new finding: drop the crash file
//   there under that prefix.
// - The seed corpora: the small Data/*.poly files through FuzzPolyParser's
//   check, and their encodings (make-engine-seeds) through FuzzEngine's.
// - A few hundred random byte strings from a fixed seed through FuzzEngine's
//   check, so that the GCC build fuzzes a little too.
#include "FuzzChecks.h"

#include "TrianglePolyFile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <dirent.h>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{

std::vector<std::string> filesIn(const std::string& dir, const std::string& prefix, const std::string& suffix)
{
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str()))
  {
    while (dirent* entry = readdir(d))
    {
      const std::string name = entry->d_name;
      if (name.rfind(prefix, 0) == 0 && name.size() >= suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      {
        names.push_back(dir + "/" + name);
      }
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::uint8_t> bytesOf(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The seed corpus keeps to the small inputs, as the fuzzers do: a seed of a
// few kilobytes is mutated thousands of times per second, one of a megabyte
// is not.
std::vector<std::string> smallDataFiles()
{
  std::vector<std::string> small;
  for (const std::string& path : filesIn(RUPPERT_DATA_DIR, "", ".poly"))
  {
    struct stat info;
    if (stat(path.c_str(), &info) == 0 && info.st_size <= 16384)
    {
      small.push_back(path);
    }
  }
  return small;
}

TEST(FuzzRegressions, EveryFindingPassesItsTargetsCheck)
{
  const auto poly = filesIn(RUPPERT_FUZZ_REGRESSIONS_DIR, "poly-", "");
  const auto engine = filesIn(RUPPERT_FUZZ_REGRESSIONS_DIR, "engine-", "");
  for (const std::string& path : poly)
  {
    const auto bytes = bytesOf(path);
    const fuzzcheck::Verdict v = fuzzcheck::checkPolyThenMesh(bytes.data(), bytes.size());
    EXPECT_TRUE(v.ok) << path << ": " << v.problem;
  }
  for (const std::string& path : engine)
  {
    const auto bytes = bytesOf(path);
    const fuzzcheck::Verdict v = fuzzcheck::checkEngineBytes(bytes.data(), bytes.size());
    EXPECT_TRUE(v.ok) << path << ": " << v.problem;
  }
  std::printf("replayed %zu poly and %zu engine findings\n", poly.size(), engine.size());
}

TEST(FuzzRegressions, PolySeedsParseAndMesh)
{
  const auto seeds = smallDataFiles();
  ASSERT_GE(seeds.size(), 10u);
  for (const std::string& path : seeds)
  {
    const auto bytes = bytesOf(path);
    const fuzzcheck::Verdict v = fuzzcheck::checkPolyThenMesh(bytes.data(), bytes.size());
    EXPECT_TRUE(v.ok) << path << ": " << v.problem;
    EXPECT_FALSE(v.inputError) << path << ": a corpus file must parse";
  }
}

TEST(FuzzRegressions, EngineSeedsDecodeToTheirInputAndMesh)
{
  int meshed = 0;
  for (const std::string& path : smallDataFiles())
  {
    const ruppert::PolyFile file = ruppert::readPolyFile(path);
    if (file.mesh.points.size() / 2 > 255)
    {
      continue;
    }
    const auto bytes = fuzzcheck::encodePslg(file.mesh, 28.0, 2000, 0);
    const fuzzcheck::EngineCase decoded = fuzzcheck::decodePslg(bytes.data(), bytes.size());
    // The encoding keeps the structure: counts, segment indices, holes.
    EXPECT_EQ(decoded.input.points.size(), file.mesh.points.size()) << path;
    EXPECT_EQ(decoded.input.segments, file.mesh.segments) << path;
    EXPECT_EQ(decoded.input.holes.size(), file.mesh.holes.size()) << path;
    EXPECT_DOUBLE_EQ(decoded.options.minAngleDegrees, 28.0);
    EXPECT_EQ(decoded.options.maxSteinerPoints, 2000);
    const fuzzcheck::Verdict v = fuzzcheck::checkEngineCase(decoded);
    EXPECT_TRUE(v.ok) << path << ": " << v.problem;
    meshed += v.meshed ? 1 : 0;
  }
  EXPECT_GE(meshed, 5);
}

TEST(FuzzRegressions, RandomBytesThroughTheEngineCheck)
{
  std::mt19937_64 random(20261214);
  int meshed = 0, errors = 0, inconclusive = 0;
  const int cases = 400;
  for (int i = 0; i < cases; ++i)
  {
    std::vector<std::uint8_t> bytes(8 + random() % 200);
    for (std::uint8_t& b : bytes)
    {
      b = std::uint8_t(random());
    }
    bytes[1] = std::uint8_t(random() % 137);        // angles 0..34 degrees
    bytes[4] = std::uint8_t(3 + random() % 30);     // 3..32 points
    bytes[5] = std::uint8_t(random() % 24);         // segments
    bytes[6] = std::uint8_t(random() % 3);          // holes
    const fuzzcheck::Verdict v = fuzzcheck::checkEngineBytes(bytes.data(), bytes.size());
    EXPECT_TRUE(v.ok) << "case " << i << ": " << v.problem;
    meshed += v.meshed ? 1 : 0;
    errors += v.inputError ? 1 : 0;
    inconclusive += v.segmentCheckInconclusive ? 1 : 0;
  }
  std::printf("%d random engine cases: %d meshed (%d with an inconclusive segment check), %d input errors\n", cases,
    meshed, inconclusive, errors);
  EXPECT_GT(meshed, cases / 2);
}

} // namespace

// ---------------------------------------------------------------------------
// Engine bugs the fuzzers and the property test found, reduced to a few points
// (Testing/Fuzz/regressions/reduced/, each file's header says what went
// wrong; all fixed in commit 91f04ee). Their raw fuzz inputs are the engine-*
// files replayed above.
namespace
{

fuzzcheck::Verdict meshReduced(const std::string& file, double angle, ruppert::DomainMode domain, bool refine)
{
  fuzzcheck::EngineCase c;
  c.input = ruppert::readPolyFile(std::string(RUPPERT_FUZZ_REGRESSIONS_DIR) + "/reduced/" + file).mesh;
  c.options.minAngleDegrees = angle;
  c.options.domain = domain;
  c.options.refine = refine;
  return fuzzcheck::checkEngineCase(c);
}

} // namespace

// Near (1e12, 1e12) refinement used to split down to points an ulp apart
// around vertex 0, where segments meet at small angles: rounded split points
// fell on each other, cavities swallowed vertices and edges crossed. Now the
// resolution limit is also 64 ulps of the coordinates and a cavity that
// would orphan a vertex is refused.
TEST(FixedEngineBugs, TranslatedBy1e12SmallAngleApexMeshesValidly)
{
  for (const double angle : { 20.0, 28.0, 33.0 })
  {
    const fuzzcheck::Verdict v = meshReduced("translated-1e12-apex.poly", angle, ruppert::DomainMode::Interior, true);
    EXPECT_TRUE(v.ok) << angle << " degrees: " << v.problem;
  }
}

// Collinear overlapping chords with duplicate points: refinement (even at
// 0 degrees, splitting only encroached subsegments) used to run away and leave
// vertices strictly inside triangles.
TEST(FixedEngineBugs, OverlappingChordsRefine)
{
  for (const double angle : { 0.0, 20.0, 30.0 })
  {
    const fuzzcheck::Verdict v =
      meshReduced("overlapping-chords-refinement.poly", angle, ruppert::DomainMode::Interior, true);
    EXPECT_TRUE(v.ok) << angle << " degrees: " << v.problem;
  }
}

// A segment end lying (to rounding) on another segment: the crossing rounds
// onto that end, which becomes the crossing vertex; the segment that starts
// there used to be lost.
TEST(FixedEngineBugs, CrossingAtASegmentEndKeepsBothSegments)
{
  const fuzzcheck::Verdict cdt =
    meshReduced("crossing-moved-to-vertex-loses-segment.poly", 0.0, ruppert::DomainMode::ConvexHull, false);
  EXPECT_TRUE(cdt.ok) << "without refinement: " << cdt.problem;
  const fuzzcheck::Verdict refined =
    meshReduced("crossing-moved-to-vertex-loses-segment.poly", 25.0, ruppert::DomainMode::ConvexHull, true);
  EXPECT_TRUE(refined.ok) << "at 25 degrees: " << refined.problem;
}

// Two crossings on one segment that also passes exactly through an input
// point: the second crossing's rounded point used to fail the fan check and
// be "moved to the nearby vertex", 0.13 off the segment.
TEST(FixedEngineBugs, SecondCrossingNextToAPointOnTheSegmentStaysOnIt)
{
  for (const bool refine : { false, true })
  {
    const fuzzcheck::Verdict v =
      meshReduced("crossing-snapped-to-far-vertex.poly", 20.0, ruppert::DomainMode::ConvexHull, refine);
    EXPECT_TRUE(v.ok) << (refine ? "at 20 degrees: " : "without refinement: ") << v.problem;
  }
}

// Nearly collinear overlapping segments (a rotated grid line): the mesh used
// to get two vertices at identical coordinates and a segment that is no edge
// chain, in both segment modes, with or without refinement.
TEST(FixedEngineBugs, NearlyCollinearOverlapsGiveOneVertexPerPoint)
{
  for (const bool refine : { false, true })
  {
    fuzzcheck::EngineCase c;
    c.input = ruppert::readPolyFile(std::string(RUPPERT_FUZZ_REGRESSIONS_DIR) +
      "/reduced/near-collinear-overlaps-coincident-vertices.poly").mesh;
    c.options.minAngleDegrees = 34.0;
    c.options.maxSteinerPoints = 78;
    c.options.refine = refine;
    for (const auto mode : { ruppert::SegmentMode::Constrained, ruppert::SegmentMode::Conforming })
    {
      c.options.segmentMode = mode;
      const fuzzcheck::Verdict v = fuzzcheck::checkEngineCase(c);
      EXPECT_TRUE(v.ok) << v.problem;
    }
  }
}

// A point 1e-15 left of segment u-w (well within the on-segment distance of
// 64 ulps of the largest coordinate) was skipped when it was the left corner
// of the first triangle the segment enters: the walk starts across the edge
// to it and only tests the apexes beyond. The segment then passed beside it,
// leaving a triangle with a 180-degree angle (the one-hour fuzz run's 1e-149
// finding had this next to a sliver between two nearly collinear segments).
TEST(FixedEngineBugs, PointWithinRoundingLeftOfTheSegmentsFirstTriangleIsOnIt)
{
  ruppert::MeshInput input;
  input.points = { 0, 0, 1, 1, 0.5, 0.500000000000001, 0.5, 0.2, 1, 0, 0, 1 };
  input.segments = { 0, 1, 0, 4, 4, 1, 1, 5, 5, 0 };
  ruppert::MeshOptions options;
  options.refine = false;
  const ruppert::MeshOutput out = ruppert::generateMesh(input, options);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> onDiagonal;
  for (std::size_t i = 0; i < out.segmentEdgeInputSegment.size(); ++i)
  {
    if (out.segmentEdgeInputSegment[i] == 0)
    {
      const std::uint32_t a = out.segmentEdges[2 * i], b = out.segmentEdges[2 * i + 1];
      onDiagonal.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(onDiagonal.begin(), onDiagonal.end());
  const std::uint32_t u = out.inputPointToVertex[0], w = out.inputPointToVertex[1], z = out.inputPointToVertex[2];
  std::vector<std::pair<std::uint32_t, std::uint32_t>> expected = { { std::min(u, z), std::max(u, z) },
    { std::min(z, w), std::max(z, w) } };
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(onDiagonal, expected) << "the diagonal should run through the point beside it";
  EXPECT_GT(out.stats.minAngleDegrees, 20.0);
  fuzzcheck::EngineCase c;
  c.input = input;
  c.options = options;
  const fuzzcheck::Verdict v = fuzzcheck::checkEngineCase(c);
  EXPECT_TRUE(v.ok) << v.problem;
}
