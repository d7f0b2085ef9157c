// TestMalformedPolyFiles.cxx — malformed .poly/.node files beyond those of
// Testing/PolyFile: numbers that overflow the index types, lying counts in
// every section, bytes that are not text, line endings from other systems.
// Each must be one short, printable error line "file:line: reason" (or, for
// harmless variations, the same parse as the clean file).
#include "TrianglePolyFile.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace
{

using ruppert::InputError;

// Parses `text` expecting an InputError at `line` whose message holds every
// word of `words`, is one line of printable characters and stays short even
// when the offending token is long.
void expectError(const std::string& text, int line, const std::vector<std::string>& words, bool node = false)
{
  const std::string name = node ? "bad.node" : "bad.poly";
  try
  {
    ruppert::parsePolyText(text, name, node);
    ADD_FAILURE() << "no error for:\n" << text.substr(0, 200);
  }
  catch (const InputError& error)
  {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind(name + ":" + std::to_string(line) + ": ", 0), 0u) << message;
    for (const std::string& word : words)
    {
      EXPECT_NE(message.find(word), std::string::npos) << "'" << word << "' missing from: " << message;
    }
    for (const char c : message)
    {
      EXPECT_TRUE(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) << "control character "
        << int(static_cast<unsigned char>(c)) << " in: " << message;
    }
    EXPECT_LT(message.size(), 300u) << message.substr(0, 300);
  }
}

const std::string kTriangle = "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n";

TEST(MalformedPolyFiles, SegmentEndpointsBeyondThe32BitRange)
{
  // 2^32 and 2^32 + 1 must not wrap around to vertices 0 and 1.
  expectError(kTriangle + "1 0\n0 4294967296 1\n0\n", 6, { "out of range" });
  expectError(kTriangle + "1 0\n0 0 4294967297\n0\n", 6, { "out of range" });
  expectError(kTriangle + "1 0\n0 0 18446744073709551617\n0\n", 6, { "out of range" });
  expectError(kTriangle + "1 0\n0 -4294967296 1\n0\n", 6, { "out of range" });
}

TEST(MalformedPolyFiles, VertexIdsBeyondThe64BitRange)
{
  expectError("2 2 0 0\n99999999999999999999 0 0\n1 1 1\n", 2, { "out of range" });
  expectError("2 2 0 0\n9223372036854775807 0 0\n1 1 1\n", 2, { "first vertex id" });
}

TEST(MalformedPolyFiles, LyingCountsInTheLaterSections)
{
  expectError(kTriangle + "0 0\n1000000000000\n0 0.5 0.5\n", 7, { "truncated", "found 1" });
  expectError(kTriangle + "0 0\n0\n1000000000000\n0 0.5 0.5 1 0\n", 8, { "truncated", "found 1" });
  expectError(kTriangle + "4294967297 0\n0 0 1\n", 6, { "truncated", "found 1" });
  expectError("4294967299 2 0 0\n0 0 0\n1 1 0\n2 0 1\n", 4, { "truncated", "found 3" }, true);
}

TEST(MalformedPolyFiles, CountsThatAreNotPlainIntegers)
{
  expectError("3e0 2 0 0\n", 1, { "expected an integer", "3e0" });
  expectError("0x3 2 0 0\n", 1, { "expected an integer" });
  expectError(kTriangle + "1 0\n0 0 1.0\n0\n", 6, { "expected an integer" });
  expectError(kTriangle + "1 0\n0 0 nan\n0\n", 6, { "expected an integer" });
}

TEST(MalformedPolyFiles, BytesThatAreNotText)
{
  expectError(std::string("3 2 0 0\n0 0\0 0\n", 15), 2, {});
  expectError("3 2 0 0\n0 \x1b[31m 0\n", 2, { "expected a number" });
  expectError("\xff\xfe\x00\x01", 1, {});
  expectError(std::string("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n1 0\n0 0 1\x07\n0\n"), 6, {});
}

TEST(MalformedPolyFiles, AVeryLongTokenGivesAShortMessage)
{
  expectError("3 2 0 0\n0 " + std::string(100000, '7') + " 0\n", 2, { "not a finite number" });
  expectError("3 2 0 0\n0 " + std::string(100000, 'x') + " 0\n", 2, { "expected a number" });
  expectError(std::string(100000, '9') + " 2 0 0\n", 1, { "out of range" });
}

TEST(MalformedPolyFiles, NodeFilesTruncatedOrEmpty)
{
  expectError("", 1, { "empty" }, true);
  expectError("2 2 1 1\n0 0 0 3\n", 2, { "too few values" }, true);
  expectError("2 2 1 1\n0 0 0 3 1\n", 2, { "truncated", "found 1" }, true);
}

TEST(MalformedPolyFiles, WindowsAndOldMacLineEndingsParseLikeUnixOnes)
{
  const std::string unix = kTriangle + "3 0\n0 0 1\n1 1 2\n2 2 0\n0\n";
  std::string windows, mac;
  for (const char c : unix)
  {
    windows += c == '\n' ? std::string("\r\n") : std::string(1, c);
    mac += c == '\n' ? '\r' : c;
  }
  const ruppert::PolyFile expected = ruppert::parsePolyText(unix, "unix.poly");
  const ruppert::PolyFile crlf = ruppert::parsePolyText(windows, "windows.poly");
  EXPECT_EQ(crlf.mesh.points, expected.mesh.points);
  EXPECT_EQ(crlf.mesh.segments, expected.mesh.segments);
  // A lone CR is not a line break for Triangle either; the file must then be
  // refused (or read the same), never misread.
  try
  {
    const ruppert::PolyFile cr = ruppert::parsePolyText(mac, "mac.poly");
    EXPECT_EQ(cr.mesh.points, expected.mesh.points);
    EXPECT_EQ(cr.mesh.segments, expected.mesh.segments);
  }
  catch (const InputError& error)
  {
    EXPECT_EQ(std::string(error.what()).rfind("mac.poly:1: ", 0), 0u) << error.what();
  }
}

} // namespace
