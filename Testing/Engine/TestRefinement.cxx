// TestRefinement.cxx — the refinement loop's promises: bounds met, budget
// honoured, deterministic, abortable, scale-free, conforming on request.
#include "EngineTestSupport.h"
#include "TriangleValueLookup.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <utility>

using namespace ruppert;

namespace
{
MeshInput squareWithHole()
{
  MeshInput in;
  testsupport::addSquare(in, 0, 0, 1);
  testsupport::addSquare(in, 0.4, 0.4, 0.2);
  return in;
}
} // namespace

TEST(Refinement, AreaAndEdgeBoundsAreMet)
{
  const MeshInput in = squareWithHole();
  MeshOptions o;
  o.minAngleDegrees = 30;
  o.maxArea = 1e-3;
  MeshOutput out = generateMesh(in, o);
  EXPECT_GT(out.stats.triangles, 960u / 1u); // area 0.96 / 1e-3
  meshcheck::Report r = testsupport::verify(out, in, o, 0.96);
  EXPECT_TRUE(r.ok) << r.summary();

  MeshOptions e;
  e.minAngleDegrees = 25;
  e.maxEdgeLength = 0.02;
  out = generateMesh(in, e);
  r = testsupport::verify(out, in, e, 0.96);
  EXPECT_TRUE(r.ok) << r.summary();
  EXPECT_LE(r.maxEdgeLength, 0.02 * (1 + 1e-9));
}

TEST(Refinement, SameInputSameMeshBitForBit)
{
  const testsupport::DataInput d = testsupport::loadDataInput("lake-like.poly");
  MeshOptions o;
  o.minAngleDegrees = 30;
  const MeshOutput a = generateMesh(d.mesh, o);
  const MeshOutput b = generateMesh(d.mesh, o);
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_EQ(0, std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(double)));
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(Refinement, SteinerBudgetStopsWithTheBestMeshSoFar)
{
  const testsupport::DataInput d = testsupport::loadDataInput("lake-like.poly");
  MeshOptions o;
  o.minAngleDegrees = 30;
  const MeshOutput full = generateMesh(d.mesh, o);
  ASSERT_TRUE(full.stats.converged);
  o.maxSteinerPoints = std::int64_t(full.stats.steinerPoints / 4);
  const MeshOutput part = generateMesh(d.mesh, o);
  EXPECT_FALSE(part.stats.converged);
  EXPECT_LE(part.stats.steinerPoints, std::uint64_t(o.maxSteinerPoints));
  EXPECT_FALSE(part.warnings.empty());
  // Worst first: a quarter of the points already lifts the worst angle.
  const MeshOptions raw = [] {
    MeshOptions r;
    r.refine = false;
    return r;
  }();
  const MeshOutput cdt = generateMesh(d.mesh, raw);
  EXPECT_GT(part.stats.minAngleDegrees, cdt.stats.minAngleDegrees);
  const meshcheck::Report r = testsupport::verify(part, d.mesh, o, d.area);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(Refinement, ProgressIsReportedAndAbortThrows)
{
  const MeshInput in = squareWithHole();
  MeshOptions o;
  o.maxArea = 1e-6; // ~1M triangles: long enough to be aborted
  int calls = 0;
  double last = -1.0;
  bool monotone = true;
  o.progress = [&](double fraction, const char*) {
    monotone = monotone && fraction >= 0.0 && fraction <= 1.0;
    last = fraction;
    return ++calls < 5;
  };
  EXPECT_THROW(generateMesh(in, o), Aborted);
  EXPECT_EQ(calls, 5);
  EXPECT_TRUE(monotone);
}

TEST(Refinement, ScaledAndTranslatedInputsGiveTheSameMeshShape)
{
  const testsupport::DataInput d = testsupport::loadDataInput("letter-r.poly");
  MeshOptions o;
  o.minAngleDegrees = 30;
  const MeshOutput reference = generateMesh(d.mesh, o);
  for (const double scale : { 1e-150, 1e150, 0x1p-400, 0x1p400 })
  {
    MeshInput in = d.mesh;
    for (double& c : in.points)
    {
      c *= scale;
    }
    for (double& c : in.holes)
    {
      c *= scale;
    }
    const MeshOutput out = generateMesh(in, o);
    const meshcheck::Report r = testsupport::verify(out, in, o, d.area * scale * scale);
    EXPECT_TRUE(r.ok) << "scale " << scale << ": " << r.summary();
    if (std::ldexp(1.0, std::ilogb(scale)) == scale)
    {
      EXPECT_EQ(out.stats.triangles, reference.stats.triangles) << "power-of-two scaling is exact";
    }
  }
  MeshInput moved = d.mesh;
  for (std::size_t i = 0; i < moved.points.size(); ++i)
  {
    moved.points[i] += 1e12;
  }
  for (double& c : moved.holes)
  {
    c += 1e12;
  }
  const MeshOutput out = generateMesh(moved, o);
  meshcheck::Criteria c;
  c.minAngleDegrees = 29.0; // coordinates near 1e12 keep only ~4 digits of the unit-size shape
  const meshcheck::Report r = meshcheck::verifyMesh(out.points, out.triangles, testsupport::verifierInput(moved, false), c);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(Refinement, ConformingModeWithoutRefinementLeavesNoEncroachedSubsegment)
{
  const testsupport::DataInput d = testsupport::loadDataInput("letter-a.poly");
  MeshOptions o;
  o.refine = false;
  o.segmentMode = SegmentMode::Conforming;
  const MeshOutput out = generateMesh(d.mesh, o);
  // Every subsegment's diametral circle is empty of the apexes of its triangles.
  std::size_t checked = 0;
  for (std::size_t i = 0; i < out.segmentEdges.size() / 2; ++i)
  {
    const double* a = &out.points[2 * out.segmentEdges[2 * i]];
    const double* b = &out.points[2 * out.segmentEdges[2 * i + 1]];
    for (std::size_t v = 0; v < out.points.size() / 2; ++v)
    {
      const double* p = &out.points[2 * v];
      const double dot = (a[0] - p[0]) * (b[0] - p[0]) + (a[1] - p[1]) * (b[1] - p[1]);
      ASSERT_GE(dot, -1e-12) << "vertex " << v << " encroaches subsegment " << i;
    }
    ++checked;
  }
  EXPECT_GT(checked, 19u);
  const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(Refinement, UnreachableAngleStopsAtTheInternalLimitWithAWarning)
{
  // 44 degrees: beyond what relocation reaches (spokes converges at 40 with
  // it, runs away at 42 and above).
  const testsupport::DataInput d = testsupport::loadDataInput("spokes.poly");
  MeshOptions o;
  o.minAngleDegrees = 44;
  const MeshOutput out = generateMesh(d.mesh, o);
  EXPECT_FALSE(out.stats.converged);
  bool warned = false;
  for (const std::string& w : out.warnings)
  {
    warned = warned || w.find("internal limit") != std::string::npos;
  }
  EXPECT_TRUE(warned);
  const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(Refinement, OutputTrianglesAreCounterClockwiseAndKindsAreCounted)
{
  const testsupport::DataInput d = testsupport::loadDataInput("square-with-holes.poly");
  MeshOptions o;
  o.minAngleDegrees = 33;
  const MeshOutput out = generateMesh(d.mesh, o);
  std::uint32_t kinds[5] = {};
  for (const VertexKind k : out.vertexKinds)
  {
    ++kinds[int(k)];
  }
  EXPECT_EQ(kinds[int(VertexKind::SegmentSplit)], out.stats.segmentSplitVertices);
  EXPECT_EQ(kinds[int(VertexKind::TriangleSplit)], out.stats.triangleSplitVertices);
  EXPECT_EQ(out.stats.steinerPoints, std::uint64_t(kinds[1]) + kinds[2]);
  EXPECT_EQ(kinds[int(VertexKind::Input)], d.mesh.points.size() / 2);
  EXPECT_GE(out.stats.minAngleDegrees, 33.0);
  // Input coordinates come through exactly.
  for (std::size_t i = 0; i < d.mesh.points.size() / 2; ++i)
  {
    const std::uint32_t v = out.inputPointToVertex[i];
    ASSERT_NE(v, kNoVertex);
    EXPECT_EQ(out.points[2 * v], d.mesh.points[2 * i]);
    EXPECT_EQ(out.points[2 * v + 1], d.mesh.points[2 * i + 1]);
  }
}

// SegmentSplitting: with no Steiner points on the boundary, every mesh edge
// on the domain's boundary joins two vertices the input gave (its points or
// crossings); with none on any segment, no segment is split at all. The mesh
// is still refined inside, valid, covering the same domain; its angles next
// to the protected segments are the quality cost, reported, not asserted.
TEST(Refinement, ProtectedSegmentsKeepTheirVertices)
{
  for (const char* file : { "letter-a.poly", "square-with-holes.poly", "lake-like.poly", "dangling-and-isolated.poly" })
  {
    const testsupport::DataInput d = testsupport::loadDataInput(file);
    MeshOptions o;
    o.minAngleDegrees = 30.0;
    const MeshOutput unrestricted = generateMesh(d.mesh, o);
    for (const SegmentSplitting mode : { SegmentSplitting::NoBoundarySplits, SegmentSplitting::NoSegmentSplits })
    {
      o.splitting = mode;
      const MeshOutput out = generateMesh(d.mesh, o);
      MeshOptions structural = o;
      structural.minAngleDegrees = 0.0; // the bound may be missed next to protected segments
      const meshcheck::Report r = testsupport::verify(out, d.mesh, structural, d.area, !d.closed);
      EXPECT_TRUE(r.ok) << file << ": " << r.summary();
      // letter-a is a thin glyph: inside the protected outline the locally
      // optimal point and the off-center of every skinny triangle lie behind
      // or in the lens of a protected segment (0 interior points; 1 with
      // off-centers alone). The other inputs have room inside.
      if (std::string(file) != "letter-a.poly")
      {
        EXPECT_GT(out.stats.triangleSplitVertices, 0u) << file << ": refined inside";
      }
      if (mode == SegmentSplitting::NoSegmentSplits)
      {
        EXPECT_EQ(out.stats.segmentSplitVertices, 0u) << file;
      }
      // Boundary edges: the edges of exactly one triangle.
      std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
      for (std::size_t t = 0; t < out.triangles.size(); t += 3)
      {
        for (int i = 0; i < 3; ++i)
        {
          const std::uint32_t a = out.triangles[t + i], b = out.triangles[t + (i + 1) % 3];
          ++uses[{ std::min(a, b), std::max(a, b) }];
        }
      }
      for (const auto& [edge, count] : uses)
      {
        if (count == 1)
        {
          EXPECT_NE(out.vertexKinds[edge.first], VertexKind::SegmentSplit) << file << ": a boundary vertex was added";
          EXPECT_NE(out.vertexKinds[edge.second], VertexKind::SegmentSplit) << file << ": a boundary vertex was added";
        }
      }
      std::printf("[ protected ] %-28s %s: %u triangles (free %u), min angle %.2f (free %.2f), %u below 30 degrees "
                  "(free %u), %llu points refused\n",
        file, mode == SegmentSplitting::NoBoundarySplits ? "no boundary splits" : "no segment splits ",
        out.stats.triangles, unrestricted.stats.triangles, out.stats.minAngleDegrees, unrestricted.stats.minAngleDegrees,
        out.stats.trianglesBelowBoundAtSmallInputAngles, unrestricted.stats.trianglesBelowBoundAtSmallInputAngles,
        (unsigned long long)out.stats.pointsRefusedAtProtectedSegments);
    }
  }
  MeshOptions conforming;
  conforming.segmentMode = SegmentMode::Conforming;
  conforming.splitting = SegmentSplitting::NoBoundarySplits;
  EXPECT_THROW(generateMesh(testsupport::loadDataInput("letter-a.poly").mesh, conforming), InputError);
}

// Triangles whose longest edge is longer than field() at their centroid, and
// triangles with their centroid in x < 0.5.
struct SizeFieldCount
{
  std::size_t tooLong = 0, fineHalf = 0;
};
template <class Field>
SizeFieldCount countAgainstField(const MeshOutput& out, const Field& field)
{
  SizeFieldCount count;
  const std::size_t triangles = out.triangles.size() / 3;
  for (std::size_t t = 0; t < triangles; ++t)
  {
    const double* p[3];
    for (int i = 0; i < 3; ++i)
    {
      p[i] = &out.points[2 * std::size_t(out.triangles[3 * t + i])];
    }
    const double cx = (p[0][0] + p[1][0] + p[2][0]) / 3.0, cy = (p[0][1] + p[1][1] + p[2][1]) / 3.0;
    double longest = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      longest = std::max(longest, std::hypot(p[i][0] - p[(i + 1) % 3][0], p[i][1] - p[(i + 1) % 3][1]));
    }
    count.tooLong += longest > field(cx, cy) * (1.0 + 1e-12) ? 1 : 0;
    count.fineHalf += cx < 0.5 ? 1 : 0;
  }
  return count;
}

// A size field: every triangle's longest edge is at most the field at its
// centroid, the angle bound still holds, and the mesh grades with the field
// (the fine half of the square holds most of the triangles).
// An area field: every triangle's area is at most the field at its centroid
// (with maxArea and without), the mesh grades with it, smoothing keeps it,
// and a field that bounds nothing anywhere (0, NaN) changes nothing.
TEST(Refinement, AreaFieldIsHonouredAndGrades)
{
  MeshInput in;
  testsupport::addSquare(in, 0.0, 0.0, 1.0);
  // Steps, as per-triangle bounds of a mesh being refined have.
  auto field = [](double x, double y) { return x < 0.5 ? (y < 0.5 ? 2e-5 : 1e-4) : 4e-3; };
  MeshOptions o;
  o.minAngleDegrees = 30.0;
  o.areaField = field;
  const MeshOutput out = generateMesh(in, o);
  EXPECT_TRUE(out.stats.converged);
  const meshcheck::Report r = testsupport::verify(out, in, o, 1.0);
  EXPECT_TRUE(r.ok) << r.summary();
  EXPECT_EQ(testsupport::trianglesLargerThanAreaField(out, field, 1e-12), 0u);
  std::size_t fineQuarter = 0;
  for (std::size_t t = 0; t < out.triangles.size() / 3; ++t)
  {
    const double cx = (out.points[2 * out.triangles[3 * t]] + out.points[2 * out.triangles[3 * t + 1]] +
                        out.points[2 * out.triangles[3 * t + 2]]) / 3.0;
    const double cy = (out.points[2 * out.triangles[3 * t] + 1] + out.points[2 * out.triangles[3 * t + 1] + 1] +
                        out.points[2 * out.triangles[3 * t + 2] + 1]) / 3.0;
    fineQuarter += cx < 0.5 && cy < 0.5 ? 1 : 0;
  }
  // 0.25 / 2e-5 = 12500 triangles at least in the fine quarter.
  EXPECT_GT(fineQuarter, 12500u);
  EXPECT_GT(double(fineQuarter), 0.6 * double(out.stats.triangles));
  // The uniform finest bound makes many more.
  MeshOptions uniform = o;
  uniform.areaField = nullptr;
  uniform.maxArea = 2e-5;
  const MeshOutput fine = generateMesh(in, uniform);
  EXPECT_GT(fine.stats.triangles, 2 * out.stats.triangles);
  // With maxArea the smaller bound holds.
  MeshOptions both = o;
  both.maxArea = 1e-3;
  const MeshOutput capped = generateMesh(in, both);
  EXPECT_EQ(testsupport::trianglesLargerThanAreaField(capped, field, 1e-12), 0u);
  EXPECT_EQ(testsupport::trianglesLargerThanAreaField(capped, [](double, double) { return 1e-3; }, 1e-12), 0u);
  EXPECT_GT(capped.stats.triangles, out.stats.triangles);
  // Smoothing keeps the field too.
  MeshOptions smoothed = o;
  smoothed.smoothingIterations = 10;
  const MeshOutput moved = generateMesh(in, smoothed);
  EXPECT_GT(moved.stats.smoothingMoves, 0u);
  EXPECT_EQ(testsupport::trianglesLargerThanAreaField(moved, field, 1e-12), 0u) << "after smoothing";
  // The estimate counts it.
  EXPECT_GT(out.stats.estimatedTriangles, 0.0);
  // A field bounding nothing is no field, bit for bit.
  MeshOptions none = o;
  none.areaField = [](double x, double) { return x < 0.5 ? 0.0 : std::nan(""); };
  none.maxArea = 1e-3;
  MeshOptions plain = o;
  plain.areaField = nullptr;
  plain.maxArea = 1e-3;
  const MeshOutput a = generateMesh(in, none);
  const MeshOutput b = generateMesh(in, plain);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.triangles, b.triangles);
  std::printf("area field 2e-5 / 1e-4 / 4e-3 on the unit square at 30 degrees: %u triangles, %zu in the fine quarter "
              "(uniform 2e-5: %u)\n",
    unsigned(out.stats.triangles), fineQuarter, unsigned(fine.stats.triangles));
}

// TriangleValueLookup: the value of the triangle holding the point; on a
// shared edge the smaller bound (none, <= 0, loses to any); a clockwise
// triangle counts as well; outside, the triangle it is least outside of.
TEST(Refinement, TriangleValueLookupFindsTheTriangle)
{
  const double points[] = { 0, 0, 1, 0, 1, 1, 0, 1, 2, 0 };
  const std::uint32_t triangles[] = { 0, 1, 2, 0, 2, 3, 1, 2, 4 }; // the last clockwise
  const double values[] = { 0.5, 0.25, 0.0 };
  const TriangleValueLookup lookup(points, 5, triangles, 3, values);
  EXPECT_EQ(lookup(0.7, 0.2), 0.5);
  EXPECT_EQ(lookup(0.2, 0.7), 0.25);
  EXPECT_EQ(lookup(0.5, 0.5), 0.25);  // on the diagonal: the smaller
  EXPECT_EQ(lookup(1.0, 0.25), 0.5);  // on the edge to the unbounded one
  EXPECT_EQ(lookup(1.2, 0.3), 0.0);   // in the clockwise one: no bound
  EXPECT_EQ(lookup(0.6, -0.01), 0.5); // just outside: the nearest
  // An area field from it: every triangle meets the bound under its centroid.
  MeshInput in;
  in.points = { 0, 0, 1, 0, 1, 1, 0, 1 };
  in.segments = { 0, 1, 1, 2, 2, 3, 3, 0 };
  const double fine[] = { 1e-4, 2e-3, 0.0 };
  const TriangleValueLookup bounds(points, 5, triangles, 3, fine);
  MeshOptions o;
  o.minAngleDegrees = 30.0;
  o.areaField = [&bounds](double x, double y) { return bounds(x, y); };
  const MeshOutput out = generateMesh(in, o);
  EXPECT_TRUE(out.stats.converged);
  EXPECT_EQ(testsupport::trianglesLargerThanAreaField(out, o.areaField, 1e-12), 0u);
  EXPECT_GT(out.stats.triangles, 5000u); // half the square at 1e-4
}

TEST(Refinement, SizeFieldIsHonouredAndGrades)
{
  MeshInput in;
  testsupport::addSquare(in, 0.0, 0.0, 1.0);
  auto field = [](double x, double /*y*/) { return 0.01 + 0.2 * x; };
  MeshOptions o;
  o.minAngleDegrees = 30.0;
  o.sizeField = field;
  const MeshOutput out = generateMesh(in, o);
  EXPECT_TRUE(out.stats.converged);
  const meshcheck::Report r = testsupport::verify(out, in, o, 1.0);
  EXPECT_TRUE(r.ok) << r.summary();
  const std::size_t triangles = out.triangles.size() / 3;
  const SizeFieldCount count = countAgainstField(out, field);
  const std::size_t fineHalf = count.fineHalf;
  EXPECT_EQ(count.tooLong, 0u) << "triangles longer than the field asks at their centroid";
  EXPECT_GT(double(fineHalf), 0.8 * double(triangles)) << fineHalf << " of " << triangles << " in the fine half";
  // A uniform field of the finest size makes many more triangles.
  MeshOptions uniform = o;
  uniform.sizeField = [](double, double) { return 0.01; };
  EXPECT_GT(generateMesh(in, uniform).stats.triangles, 3 * out.stats.triangles);
  // Smoothing keeps the field too (it moves vertices, so edges can grow).
  MeshOptions smoothed = o;
  smoothed.smoothingIterations = 10;
  const MeshOutput moved = generateMesh(in, smoothed);
  EXPECT_GT(moved.stats.smoothingMoves, 0u);
  EXPECT_EQ(countAgainstField(moved, field).tooLong, 0u) << "after smoothing";
  std::printf("size field 0.01 + 0.2 x on the unit square at 30 degrees: %zu triangles, %zu in x < 0.5\n", triangles,
    fineHalf);
}

// Issue 23's resolution limit: two input points 1e-11 apart at coordinates
// near 700 (about 88 ulps; Data/near-duplicate-points.poly, the convex hull
// of 1552 points of an outline). The double grid has room between them, and
// Triangle meshes it at 30 degrees with every triangle good. Before the
// limit was fitted to the input's features: 5 splits refused at the
// resolution limit, triangles down to 14.8 degrees, not converged.
TEST(Refinement, NearDuplicateInputPointsAreResolved)
{
  const testsupport::DataInput d = testsupport::loadDataInput("near-duplicate-points.poly");
  for (const double angle : { 20.0, 30.0, 33.0 })
  {
    MeshOptions o;
    o.minAngleDegrees = angle;
    o.domain = DomainMode::ConvexHull;
    const MeshOutput out = generateMesh(d.mesh, o);
    EXPECT_TRUE(out.stats.converged) << angle;
    EXPECT_EQ(out.stats.refusedAtResolutionLimit, 0u) << angle;
    EXPECT_EQ(out.stats.trianglesBelowBoundAtSmallInputAngles, 0u) << angle;
    EXPECT_GE(out.stats.minAngleDegrees, angle) << angle;
    const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area, true);
    EXPECT_TRUE(r.ok) << angle << ": " << r.summary();
    EXPECT_EQ(r.trianglesBelowAngleBound, 0u) << angle << ": " << r.summary();
  }
}
