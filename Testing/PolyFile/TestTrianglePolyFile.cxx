// TestTrianglePolyFile.cxx — Triangle .poly/.node reading and writing.
//
// Well-formed files: exact round trips, 0- and 1-based numbering, comments,
// attributes, markers, regions, and a .poly taking its vertices from the
// .node file next to it. Malformed files: each must raise InputError whose
// one-line message names the file, the line and what is wrong.
#include "TrianglePolyFile.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

// ---------------------------------------------------------------------------
// The largest single allocation, so a test can show that a lying count in a
// header does not size any storage. Replacing the global operator new is
// allowed by the standard; the array and sized forms forward to these. They
// are kept out of line so the compiler does not pair an inlined malloc/free
// with new/delete and warn about a mismatch.
namespace
{
std::atomic<std::size_t> largestAllocation{ 0 };

void noteAllocation(std::size_t size)
{
  std::size_t seen = largestAllocation.load(std::memory_order_relaxed);
  while (size > seen && !largestAllocation.compare_exchange_weak(seen, size, std::memory_order_relaxed))
  {
  }
}
} // namespace

[[gnu::noinline]] void* operator new(std::size_t size)
{
  noteAllocation(size);
  if (void* p = std::malloc(size ? size : 1))
  {
    return p;
  }
  throw std::bad_alloc();
}

[[gnu::noinline]] void operator delete(void* p) noexcept
{
  std::free(p);
}

[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept
{
  std::free(p);
}

namespace
{

using ruppert::InputError;
using ruppert::MeshInput;
using ruppert::PolyFile;
using ruppert::RegionSeed;

std::uint64_t bitsOf(double value)
{
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

void expectBitwiseEqual(const std::vector<double>& expected, const std::vector<double>& actual, const char* what)
{
  ASSERT_EQ(expected.size(), actual.size()) << what;
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    EXPECT_EQ(bitsOf(expected[i]), bitsOf(actual[i])) << what << "[" << i << "]: " << expected[i] << " vs " << actual[i];
  }
}

void expectSameMesh(const MeshInput& expected, const MeshInput& actual)
{
  expectBitwiseEqual(expected.points, actual.points, "points");
  EXPECT_EQ(expected.segments, actual.segments);
  expectBitwiseEqual(expected.holes, actual.holes, "holes");
  ASSERT_EQ(expected.regions.size(), actual.regions.size());
  for (std::size_t i = 0; i < expected.regions.size(); ++i)
  {
    const RegionSeed& e = expected.regions[i];
    const RegionSeed& a = actual.regions[i];
    EXPECT_EQ(bitsOf(e.x), bitsOf(a.x)) << "region " << i;
    EXPECT_EQ(bitsOf(e.y), bitsOf(a.y)) << "region " << i;
    EXPECT_EQ(bitsOf(e.attribute), bitsOf(a.attribute)) << "region " << i;
    EXPECT_EQ(bitsOf(e.maxArea), bitsOf(a.maxArea)) << "region " << i;
  }
}

// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir
{
public:
  TempDir()
  {
    std::string pattern = (std::filesystem::temp_directory_path() / "ruppert-polyfile-XXXXXX").string();
    if (!mkdtemp(&pattern[0]))
    {
      throw std::runtime_error("mkdtemp failed");
    }
    path_ = pattern;
  }
  ~TempDir()
  {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
  std::filesystem::path path_;
};

void writeText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

// Parses `text` as "test.poly" (or "test.node") and checks that it fails with
// a one-line InputError "test.poly:<line>: ..." containing every key word.
void expectParseError(const std::string& text, std::size_t line, const std::vector<std::string>& keywords,
  bool isNodeFile = false)
{
  const std::string name = isNodeFile ? "test.node" : "test.poly";
  try
  {
    ruppert::parsePolyText(text, name, isNodeFile);
    ADD_FAILURE() << "no InputError for:\n" << text;
  }
  catch (const InputError& error)
  {
    const std::string message = error.what();
    const std::string prefix = name + ":" + std::to_string(line) + ": ";
    EXPECT_EQ(message.rfind(prefix, 0), 0u) << "message: " << message << "\nexpected prefix: " << prefix;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "message spans lines: " << message;
    for (const std::string& keyword : keywords)
    {
      EXPECT_NE(message.find(keyword), std::string::npos) << "message: " << message << "\nmissing: " << keyword;
    }
  }
}

// A small PSLG: a square with a square hole, two regions.
MeshInput squareWithHole()
{
  MeshInput input;
  input.points = { 0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 3, 1, 3, 3, 1, 3 };
  input.segments = { 0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4 };
  input.holes = { 2, 2 };
  input.regions = { RegionSeed{ 0.5, 0.5, 7.0, 0.25 }, RegionSeed{ 3.5, 3.5, -2.0, -1.0 } };
  return input;
}

// ---------------------------------------------------------------------------
// Well-formed files

TEST(TrianglePolyFile, RoundTripIsBitExact)
{
  MeshInput input;
  // Values whose shortest decimal text is long or tricky: thirds, values one
  // ulp apart, subnormals, signed zero, extremes.
  const double tricky[] = { 0.1, 1.0 / 3.0, -2.0 / 3.0, std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0), -0.0,
    4.9406564584124654e-324, 2.2250738585072014e-308, 1.7976931348623157e308, -1e-300, 123456789.123456789,
    3.141592653589793 };
  for (double value : tricky)
  {
    input.points.push_back(value);
  }
  std::mt19937_64 random(12345);
  std::uniform_real_distribution<double> coordinate(-1e6, 1e6);
  for (int i = 0; i < 500; ++i)
  {
    input.points.push_back(coordinate(random));
  }
  const std::uint32_t pointCount = static_cast<std::uint32_t>(input.points.size() / 2);
  for (std::uint32_t i = 0; i + 1 < pointCount; ++i)
  {
    input.segments.push_back(i);
    input.segments.push_back((i * 7 + 3) % pointCount);
  }
  input.holes = { 1.0 / 7.0, -0.0, coordinate(random), coordinate(random) };
  input.regions = { RegionSeed{ 0.1, 0.2, 1.0 / 3.0, 1e-9 }, RegionSeed{ -5.5, 1e300, -0.0, -1.0 },
    RegionSeed{ coordinate(random), coordinate(random), 0.0, 0.0 } };

  TempDir dir;
  const std::string path = dir.file("roundtrip.poly");
  ruppert::writePolyFile(path, input);
  const PolyFile read = ruppert::readPolyFile(path);

  expectSameMesh(input, read.mesh);
  EXPECT_EQ(read.firstIndex, 0);
  ASSERT_EQ(read.vertexIds.size(), pointCount);
  for (std::uint32_t i = 0; i < pointCount; ++i)
  {
    EXPECT_EQ(read.vertexIds[i], static_cast<std::int64_t>(i));
  }
  EXPECT_EQ(read.vertexAttributeCount, 0u);
  EXPECT_FALSE(read.hasVertexMarkers);
  EXPECT_FALSE(read.hasSegmentMarkers);
}

TEST(TrianglePolyFile, RoundTripOfEmptyInputAndNoRegions)
{
  TempDir dir;
  MeshInput input = squareWithHole();
  input.regions.clear();
  ruppert::writePolyFile(dir.file("a.poly"), input);
  expectSameMesh(input, ruppert::readPolyFile(dir.file("a.poly")).mesh);

  const MeshInput empty;
  ruppert::writePolyFile(dir.file("empty.poly"), empty);
  expectSameMesh(empty, ruppert::readPolyFile(dir.file("empty.poly")).mesh);
}

TEST(TrianglePolyFile, ZeroAndOneBasedNumberingGiveTheSameMesh)
{
  const std::string zeroBased = "4 2 0 0\n"
                                "0 0 0\n1 1 0\n2 1 1\n3 0 1\n"
                                "4 0\n"
                                "0 0 1\n1 1 2\n2 2 3\n3 3 0\n"
                                "0\n";
  const std::string oneBased = "4 2 0 0\n"
                               "1 0 0\n2 1 0\n3 1 1\n4 0 1\n"
                               "4 0\n"
                               "1 1 2\n2 2 3\n3 3 4\n4 4 1\n"
                               "0\n";
  const PolyFile a = ruppert::parsePolyText(zeroBased, "zero.poly");
  const PolyFile b = ruppert::parsePolyText(oneBased, "one.poly");
  EXPECT_EQ(a.firstIndex, 0);
  EXPECT_EQ(b.firstIndex, 1);
  expectSameMesh(a.mesh, b.mesh);
  const std::vector<std::uint32_t> expectedSegments = { 0, 1, 1, 2, 2, 3, 3, 0 };
  EXPECT_EQ(a.mesh.segments, expectedSegments);
  EXPECT_EQ(b.vertexIds, (std::vector<std::int64_t>{ 1, 2, 3, 4 }));
}

TEST(TrianglePolyFile, CommentsBlankLinesAndWhitespace)
{
  const std::string text = "# a unit square\n"
                           "\n"
                           "   4 2 0 0   # header\n"
                           "\t0 0.0 0.0\r\n"
                           "# a comment between vertices\n"
                           "1 +1.0 0\n"
                           "\n"
                           "2 1 1e0#no space before comment\n"
                           "3   0   .1e1\n"
                           "2 0\n"
                           "0 0 1\n"
                           "   # indented comment\n"
                           "1 2 3\n"
                           "1\n"
                           "0 0.5 0.5\n"
                           "# trailing comment, no final newline";
  const PolyFile file = ruppert::parsePolyText(text, "comments.poly");
  expectBitwiseEqual({ 0, 0, 1, 0, 1, 1, 0, 1 }, file.mesh.points, "points");
  EXPECT_EQ(file.mesh.segments, (std::vector<std::uint32_t>{ 0, 1, 2, 3 }));
  expectBitwiseEqual({ 0.5, 0.5 }, file.mesh.holes, "holes");
  EXPECT_TRUE(file.mesh.regions.empty());
}

TEST(TrianglePolyFile, AttributesAndMarkers)
{
  const std::string text = "3 2 2 1\n"
                           "1 0 0 10.5 -1 7\n"
                           "2 1 0 11.5 -2 0\n"
                           "3 0 1 12.5 -3 -4\n"
                           "2 1\n"
                           "1 1 2 5\n"
                           "2 2 3 -6\n"
                           "0\n";
  const PolyFile file = ruppert::parsePolyText(text, "markers.poly");
  EXPECT_EQ(file.vertexAttributeCount, 2u);
  expectBitwiseEqual({ 10.5, -1, 11.5, -2, 12.5, -3 }, file.vertexAttributes, "attributes");
  EXPECT_TRUE(file.hasVertexMarkers);
  EXPECT_EQ(file.vertexMarkers, (std::vector<std::int32_t>{ 7, 0, -4 }));
  EXPECT_TRUE(file.hasSegmentMarkers);
  EXPECT_EQ(file.segmentMarkers, (std::vector<std::int32_t>{ 5, -6 }));
  EXPECT_EQ(file.mesh.segments, (std::vector<std::uint32_t>{ 0, 1, 1, 2 }));
  expectBitwiseEqual({ 0, 0, 1, 0, 0, 1 }, file.mesh.points, "points");
}

TEST(TrianglePolyFile, HeaderFieldsTakeTriangleDefaultsAndExtraTokensAreIgnored)
{
  // "3" alone means dimension 2, no attributes, no markers; "1" alone means
  // segments without markers. Extra tokens after a record's fields are ignored.
  const std::string text = "3\n"
                           "0 0 0 extra tokens\n"
                           "1 1 0 99\n"
                           "2 0 1\n"
                           "1\n"
                           "0 0 2 trailing\n"
                           "0\n";
  const PolyFile file = ruppert::parsePolyText(text, "defaults.poly");
  EXPECT_EQ(file.mesh.points.size(), 6u);
  EXPECT_EQ(file.vertexAttributeCount, 0u);
  EXPECT_FALSE(file.hasVertexMarkers);
  EXPECT_FALSE(file.hasSegmentMarkers);
  EXPECT_EQ(file.mesh.segments, (std::vector<std::uint32_t>{ 0, 2 }));
}

TEST(TrianglePolyFile, RegionsWithAndWithoutMaximumArea)
{
  const std::string text = "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n"
                           "0 0\n"
                           "0\n"
                           "4\n"
                           "1 0.25 0.25 3 0.5\n"   // attribute and area
                           "2 0.3 0.3 4 -1\n"      // negative area: none
                           "3 0.1 0.2 5\n"         // area omitted
                           "4 0.2 0.1\n";          // attribute and area omitted
  const PolyFile file = ruppert::parsePolyText(text, "regions.poly");
  ASSERT_EQ(file.mesh.regions.size(), 4u);
  const auto& r = file.mesh.regions;
  EXPECT_EQ(r[0].x, 0.25);
  EXPECT_EQ(r[0].y, 0.25);
  EXPECT_EQ(r[0].attribute, 3.0);
  EXPECT_EQ(r[0].maxArea, 0.5);
  EXPECT_EQ(r[1].attribute, 4.0);
  EXPECT_EQ(r[1].maxArea, -1.0);
  EXPECT_EQ(r[2].x, 0.1);
  EXPECT_EQ(r[2].attribute, 5.0);
  EXPECT_LE(r[2].maxArea, 0.0); // no area bound
  EXPECT_EQ(r[3].y, 0.1);
  EXPECT_EQ(r[3].attribute, 0.0);
  EXPECT_LE(r[3].maxArea, 0.0);

  // The region section is optional.
  const PolyFile noRegions = ruppert::parsePolyText("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n0 0\n0\n", "none.poly");
  EXPECT_TRUE(noRegions.mesh.regions.empty());
}

TEST(TrianglePolyFile, PolyWithZeroVerticesReadsTheNeighbouringNodeFile)
{
  TempDir dir;
  writeText(dir.file("shape.node"), "# the vertices\n"
                                    "4 2 1 1\n"
                                    "1 0 0 0.5 1\n"
                                    "2 2 0 1.5 1\n"
                                    "3 2 2 2.5 0\n"
                                    "4 0 2 3.5 1\n");
  writeText(dir.file("shape.poly"), "0 2 0 0\n"
                                    "4 1\n"
                                    "1 1 2 1\n"
                                    "2 2 3 2\n"
                                    "3 3 4 3\n"
                                    "4 4 1 4\n"
                                    "1\n"
                                    "1 1 1\n");
  const PolyFile file = ruppert::readPolyFile(dir.file("shape.poly"));
  expectBitwiseEqual({ 0, 0, 2, 0, 2, 2, 0, 2 }, file.mesh.points, "points");
  EXPECT_EQ(file.firstIndex, 1);
  EXPECT_EQ(file.mesh.segments, (std::vector<std::uint32_t>{ 0, 1, 1, 2, 2, 3, 3, 0 }));
  EXPECT_EQ(file.segmentMarkers, (std::vector<std::int32_t>{ 1, 2, 3, 4 }));
  EXPECT_EQ(file.vertexAttributeCount, 1u);
  expectBitwiseEqual({ 0.5, 1.5, 2.5, 3.5 }, file.vertexAttributes, "attributes");
  EXPECT_EQ(file.vertexMarkers, (std::vector<std::int32_t>{ 1, 1, 0, 1 }));
  expectBitwiseEqual({ 1, 1 }, file.mesh.holes, "holes");

  // The .node file read on its own: vertices only.
  const PolyFile nodes = ruppert::readPolyFile(dir.file("shape.node"));
  expectBitwiseEqual(file.mesh.points, nodes.mesh.points, "node points");
  EXPECT_TRUE(nodes.mesh.segments.empty());
  EXPECT_TRUE(nodes.mesh.holes.empty());
}

TEST(TrianglePolyFile, ErrorsInTheNeighbouringNodeFileNameThatFile)
{
  TempDir dir;
  writeText(dir.file("bad.node"), "2 2 0 0\n0 0 0\n1 nan 0\n");
  writeText(dir.file("bad.poly"), "0 2 0 0\n0 0\n0\n");
  try
  {
    ruppert::readPolyFile(dir.file("bad.poly"));
    ADD_FAILURE() << "no InputError";
  }
  catch (const InputError& error)
  {
    EXPECT_EQ(std::string(error.what()).rfind(dir.file("bad.node") + ":3: ", 0), 0u) << error.what();
  }
}

TEST(TrianglePolyFile, ZeroVerticesWithoutNodeFileMakesSegmentsOutOfRange)
{
  expectParseError("0 2 0 0\n1 0\n0 0 1\n0\n", 3, { "out of range", "segment 0", ".node" });

  TempDir dir;
  writeText(dir.file("lonely.poly"), "0 2 0 0\n1 0\n0 0 1\n0\n");
  try
  {
    ruppert::readPolyFile(dir.file("lonely.poly"));
    ADD_FAILURE() << "no InputError";
  }
  catch (const InputError& error)
  {
    EXPECT_NE(std::string(error.what()).find("lonely.node"), std::string::npos) << error.what();
  }
}

TEST(TrianglePolyFile, MissingFileCannotBeOpened)
{
  TempDir dir;
  const std::string path = dir.file("missing.poly");
  try
  {
    ruppert::readPolyFile(path);
    ADD_FAILURE() << "no InputError";
  }
  catch (const InputError& error)
  {
    EXPECT_EQ(std::string(error.what()), "cannot open " + path);
  }
}

TEST(TrianglePolyFile, ReadsManyVertices)
{
  // Big enough to exercise the reserve bound and the record loop; values are
  // checked, time is not.
  const int count = 200000;
  std::string text = std::to_string(count) + " 2 0 1\n";
  for (int i = 0; i < count; ++i)
  {
    text += std::to_string(i) + " " + std::to_string(i) + ".5 -" + std::to_string(i) + " " + std::to_string(i % 3) + "\n";
  }
  text += "0 0\n0\n";
  const PolyFile file = ruppert::parsePolyText(text, "big.poly");
  ASSERT_EQ(file.mesh.points.size(), 2u * count);
  for (int i = 0; i < count; i += 997)
  {
    EXPECT_EQ(file.mesh.points[2 * i], i + 0.5);
    EXPECT_EQ(file.mesh.points[2 * i + 1], -static_cast<double>(i));
    EXPECT_EQ(file.vertexMarkers[i], i % 3);
  }
}

TEST(TrianglePolyFile, UnderflowReadsAsTheNearestDouble)
{
  const PolyFile file = ruppert::parsePolyText("1 2 0 0\n0 1e-999 -4e-320\n0 0\n0\n", "tiny.poly");
  EXPECT_EQ(file.mesh.points[0], 0.0);
  EXPECT_EQ(file.mesh.points[1], -4e-320);
}

TEST(TrianglePolyFile, WriterRefusesWhatCouldNotBeReadBack)
{
  TempDir dir;
  MeshInput nan = squareWithHole();
  nan.points[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ruppert::writePolyFile(dir.file("nan.poly"), nan), InputError);

  MeshInput badIndex = squareWithHole();
  badIndex.segments[5] = 8;
  EXPECT_THROW(ruppert::writePolyFile(dir.file("index.poly"), badIndex), InputError);

  EXPECT_THROW(ruppert::writePolyFile(dir.file("no-such-dir/x.poly"), squareWithHole()), std::runtime_error);
}

// ---------------------------------------------------------------------------
// Malformed files

TEST(TrianglePolyFileErrors, EmptyFile)
{
  expectParseError("", 1, { "empty" });
  expectParseError("# only a comment\n\n   \n", 3, { "empty" });
  expectParseError("", 1, { "empty" }, true);
}

TEST(TrianglePolyFileErrors, TruncatedSections)
{
  // Vertex lines end early: the message names the last line and both counts.
  expectParseError("3 2 0 0\n0 0 0\n1 1 0\n", 3, { "truncated", "expected 3 vertices", "found 2" });
  expectParseError("3 2 0 0\n0 0 0\n1 1 0\n", 3, { "truncated", "found 2" }, true);
  const std::string vertices = "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n";
  expectParseError(vertices, 4, { "truncated", "segment count" });
  expectParseError(vertices + "3 0\n0 0 1\n", 6, { "truncated", "expected 3 segments", "found 1" });
  expectParseError(vertices + "1 0\n0 0 1\n", 6, { "truncated", "hole count" });
  expectParseError(vertices + "0 0\n2\n0 0.5 0.5\n", 7, { "truncated", "expected 2 holes", "found 1" });
  expectParseError(vertices + "0 0\n0\n3\n0 0.2 0.2 1 0.1\n", 8, { "truncated", "expected 3 regions", "found 1" });
}

TEST(TrianglePolyFileErrors, NegativeCounts)
{
  expectParseError("-3 2 0 0\n", 1, { "negative", "vertex count" });
  expectParseError("1 2 -1 0\n0 0 0\n", 1, { "negative", "attribute count" });
  const std::string vertices = "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n";
  expectParseError(vertices + "-1 0\n", 5, { "negative", "segment count" });
  expectParseError(vertices + "0 0\n-2\n", 6, { "negative", "hole count" });
  expectParseError(vertices + "0 0\n0\n-1\n", 7, { "negative", "region count" });
}

TEST(TrianglePolyFileErrors, HugeLyingCountFailsWithoutAllocating)
{
  const std::string text = "1000000000000 2 0 0\n0 0 0\n1 1 1\n";
  largestAllocation = 0;
  expectParseError(text, 3, { "truncated", "expected 1000000000000 vertices", "found 2" });
  // The message strings and a few small vectors: nothing near the claim.
  EXPECT_LT(largestAllocation.load(), std::size_t{ 4096 });

  const std::string segments = "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n999999999999999 1\n0 0 1 1\n";
  largestAllocation = 0;
  expectParseError(segments, 6, { "truncated", "found 1" });
  EXPECT_LT(largestAllocation.load(), std::size_t{ 4096 });

  // A lying attribute count cannot size attribute storage either.
  largestAllocation = 0;
  expectParseError("2 2 4000000000 0\n0 0 0 1 2\n", 2, { "too few values" });
  EXPECT_LT(largestAllocation.load(), std::size_t{ 4096 });

  // A count that does not fit in 64 bits.
  expectParseError("99999999999999999999 2 0 0\n", 1, { "out of range", "99999999999999999999" });
}

TEST(TrianglePolyFileErrors, SegmentEndpointOutOfRange)
{
  const std::string zeroBased = "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n2 0\n0 0 1\n7 1 3\n0\n";
  expectParseError(zeroBased, 7, { "out of range", "segment 7", "3", "0..2" });
  const std::string oneBased = "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n1 0\n5 0 2\n0\n";
  expectParseError(oneBased, 6, { "out of range", "segment 5", "index 0", "1..3" });
  expectParseError("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n1 0\n0 -1 2\n0\n", 6, { "out of range", "-1" });
}

TEST(TrianglePolyFileErrors, DuplicateAndOutOfOrderVertexIds)
{
  expectParseError("3 2 0 0\n0 0 0\n1 1 0\n1 2 2\n", 4, { "duplicate vertex id 1", "line 3" });
  expectParseError("3 2 0 0\n1 0 0\n\n2 1 0\n# c\n1 2 2\n", 6, { "duplicate vertex id 1", "line 2" });
  expectParseError("3 2 0 0\n0 0 0\n2 1 0\n1 2 2\n", 3, { "out of order", "expected 1" });
  expectParseError("2 2 0 0\n5 0 0\n6 1 0\n", 2, { "first vertex id", "5" });
}

TEST(TrianglePolyFileErrors, TextWhereANumberBelongs)
{
  expectParseError("abc 2 0 0\n", 1, { "expected an integer", "'abc'" });
  expectParseError("1.5 2 0 0\n", 1, { "expected an integer", "'1.5'" });
  expectParseError("2 2 0 0\n0 zero 0\n", 2, { "expected a number", "'zero'", "x coordinate" });
  expectParseError("2 2 0 0\n0 0 0\n1 1.0x 0\n", 3, { "expected a number", "'1.0x'", "vertex 1" });
  expectParseError("2 2 0 0\n0.0 0 0\n", 2, { "expected an integer", "'0.0'" });
  const std::string vertices = "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n";
  expectParseError(vertices + "1 0\n0 0 one\n", 6, { "expected an integer", "'one'" });
  expectParseError(vertices + "0 0\n1\n0 0.5 half\n", 7, { "expected a number", "'half'", "hole 0" });
  expectParseError(vertices + "0 0\n0\n1\n0 0.5 0.5 attr 1\n", 8, { "expected a number", "'attr'", "region 0" });
}

TEST(TrianglePolyFileErrors, NotFiniteNumbers)
{
  expectParseError("2 2 0 0\n0 nan 0\n1 1 1\n", 2, { "not a finite number", "'nan'" });
  expectParseError("2 2 0 0\n0 0 0\n1 1 inf\n", 3, { "not a finite number", "'inf'" });
  expectParseError("2 2 0 0\n0 0 0\n1 -Infinity 1\n", 3, { "not a finite number", "'-Infinity'" });
  expectParseError("2 2 0 0\n0 0 0\n1 1 1e999\n", 3, { "not a finite number", "'1e999'" });
  expectParseError("2 2 1 0\n0 0 0 NaN\n", 2, { "not a finite number", "attribute" });
  expectParseError("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n0 0\n1\n0 -1e400 0\n", 7, { "not a finite number", "hole 0" });
}

TEST(TrianglePolyFileErrors, WrongDimensionAndMarkerFlags)
{
  expectParseError("3 3 0 0\n0 0 0 0\n", 1, { "dimension", "2", "3" });
  expectParseError("3 2 0 2\n", 1, { "marker flag", "0 or 1", "2" });
  expectParseError("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n1 5\n", 5, { "marker flag", "0 or 1", "5" });
}

TEST(TrianglePolyFileErrors, TooFewValuesOnALine)
{
  expectParseError("2 2 0 0\n0 0\n", 2, { "too few values", "vertex" });
  expectParseError("2 2 1 1\n0 0 0 5\n", 2, { "too few values", "expected 5" });
  // Miscounted vertices: the segment header is read as a vertex line.
  expectParseError("3 2 0 0\n0 0 0\n1 1 0\n1 0\n0 0 1\n", 4, { "too few values", "announced 3 vertices" });
  const std::string vertices = "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n";
  expectParseError(vertices + "1 1\n0 0 1\n", 6, { "too few values", "segment" });
  expectParseError(vertices + "0 0\n1\n0 0.5\n", 7, { "too few values", "hole" });
  expectParseError(vertices + "0 0\n0\n1\n0 0.5\n", 8, { "too few values", "region" });
}

TEST(TrianglePolyFileErrors, MangledFilesFailOnlyWithOneLineInputErrors)
{
  // Deterministic byte-level damage to a valid file: every outcome is either
  // a parse or an InputError naming the file and a line, never another
  // exception, a crash, or a multi-line message.
  const std::string valid = "# square with hole\n"
                            "8 2 1 1\n0 0 0 1.5 1\n1 4 0 2 1\n2 4 4 3 1\n3 0 4 4 1\n"
                            "4 1 1 0 0\n5 3 1 0 0\n6 3 3 0 0\n7 1 3 0 0\n"
                            "8 1\n0 0 1 1\n1 1 2 1\n2 2 3 1\n3 3 0 1\n4 4 5 2\n5 5 6 2\n6 6 7 2\n7 7 4 2\n"
                            "1\n0 2 2\n"
                            "1\n0 0.5 0.5 1 0.1\n";
  ASSERT_NO_THROW(ruppert::parsePolyText(valid, "valid.poly"));
  const char replacements[] = { '0', '1', '9', '-', '.', 'e', 'x', '#', ' ', '\n', '\0', '+' };
  std::mt19937 random(2024);
  int failures = 0;
  for (int trial = 0; trial < 3000; ++trial)
  {
    std::string text = valid;
    const int edits = 1 + static_cast<int>(random() % 3);
    for (int e = 0; e < edits; ++e)
    {
      const std::size_t at = random() % text.size();
      switch (random() % 3)
      {
        case 0: text[at] = replacements[random() % sizeof(replacements)]; break;
        case 1: text.erase(at, 1 + random() % 8); break;
        default: text.insert(at, 1, replacements[random() % sizeof(replacements)]); break;
      }
    }
    try
    {
      ruppert::parsePolyText(text, "mangled.poly");
    }
    catch (const InputError& error)
    {
      ++failures;
      const std::string message = error.what();
      EXPECT_EQ(message.rfind("mangled.poly:", 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  // Most damage must be noticed (a run where nothing failed would mean the
  // damage never reached the parser).
  EXPECT_GT(failures, 1000);
}

} // namespace
