// TestInputRepair.cxx — bad input is a one-line error naming the culprit;
// repairable input is repaired, counted, and meshed correctly.
#include "EngineTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace ruppert;

namespace
{
std::string errorOf(const MeshInput& input, const MeshOptions& options = MeshOptions())
{
  try
  {
    generateMesh(input, options);
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(InputRepair, NonFiniteCoordinateNamesThePoint)
{
  MeshInput in;
  testsupport::addSquare(in, 0, 0, 1);
  in.points[5] = std::numeric_limits<double>::quiet_NaN();
  const std::string message = errorOf(in);
  EXPECT_NE(message.find("point 2"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  in.points[5] = std::numeric_limits<double>::infinity();
  EXPECT_NE(errorOf(in).find("point 2"), std::string::npos);
}

TEST(InputRepair, SegmentIndexOutOfRangeNamesTheSegment)
{
  MeshInput in;
  testsupport::addSquare(in, 0, 0, 1);
  in.segments[7] = 9;
  const std::string message = errorOf(in);
  EXPECT_NE(message.find("segment 3"), std::string::npos) << message;
  EXPECT_NE(message.find("point 9"), std::string::npos) << message;
}

TEST(InputRepair, TooFewOrCollinearPointsAreErrors)
{
  MeshInput in;
  in.points = { 0, 0, 1, 1 };
  EXPECT_NE(errorOf(in).find("distinct points"), std::string::npos);
  in.points = { 0, 0, 1, 1, 2, 2, 3, 3, 1, 1 };
  EXPECT_NE(errorOf(in).find("collinear"), std::string::npos) << errorOf(in);
  in.points = {};
  EXPECT_FALSE(errorOf(in).empty());
}

TEST(InputRepair, BadOptionsAreErrors)
{
  MeshInput in;
  testsupport::addSquare(in, 0, 0, 1);
  MeshOptions o;
  o.minAngleDegrees = 61;
  EXPECT_NE(errorOf(in, o).find("minimum angle"), std::string::npos);
  o.minAngleDegrees = std::nan("");
  EXPECT_NE(errorOf(in, o).find("minimum angle"), std::string::npos);
}

TEST(InputRepair, DuplicatesZeroLengthAndRepeatedSegmentsAreRepairedAndCounted)
{
  MeshInput in;
  testsupport::addSquare(in, 0, 0, 1);
  // Point 4 duplicates point 1; a zero-length segment 1-4; a repeated
  // segment 1-0 (reversed); a repeated segment 4-2 (via the duplicate).
  in.points.insert(in.points.end(), { 1.0, 0.0 });
  in.segments.insert(in.segments.end(), { 1, 4, 1, 0, 4, 2 });
  MeshOptions o;
  const MeshOutput out = generateMesh(in, o);
  EXPECT_EQ(out.stats.mergedDuplicatePoints, 1u);
  EXPECT_EQ(out.stats.droppedZeroLengthSegments, 1u);
  EXPECT_EQ(out.stats.droppedRepeatedSegments, 2u);
  EXPECT_EQ(out.inputPointToVertex[4], out.inputPointToVertex[1]);
  const meshcheck::Report r = testsupport::verify(out, in, o, 1.0);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(InputRepair, CrossingsAndPointsOnSegmentsAreSplit)
{
  MeshInput in;
  testsupport::addSquare(in, 0, 0, 4);
  // An X inside the square, and a point exactly on its first stroke.
  in.points.insert(in.points.end(), { 1, 1, 3, 3, 1, 3, 3, 1, 2.5, 2.5 });
  in.segments.insert(in.segments.end(), { 4, 5, 6, 7 });
  MeshOptions o;
  o.minAngleDegrees = 25;
  const MeshOutput out = generateMesh(in, o);
  EXPECT_EQ(out.stats.segmentIntersections, 1u);
  EXPECT_EQ(out.stats.pointsSplittingSegments, 1u);
  EXPECT_EQ(out.stats.intersectionVertices, 1u);
  EXPECT_FALSE(out.warnings.empty());
  const meshcheck::Report r = testsupport::verify(out, in, o, 16.0);
  EXPECT_TRUE(r.ok) << r.summary();
  // Every piece of the X is listed with the input segment it lies on.
  std::size_t onFirstStroke = 0;
  for (const std::uint32_t s : out.segmentEdgeInputSegment)
  {
    onFirstStroke += s == 4;
  }
  EXPECT_GE(onFirstStroke, 3u); // (1,1)-(2,2)-(2.5,2.5)-(3,3) at least
}
