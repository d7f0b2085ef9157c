// TestPeerFailureInputs.cxx — inputs other meshers are reported to fail on
// (crashes, endless refinement, invalid output), rebuilt from their
// descriptions and meshed at 20 to 33 degrees:
//
// - a very tiny edge next to long ones (a step of 1e-6 to 1e-12 in a unit
//   square's side, a 1000:1e-6 sliver end): circumcentres of the long skinny
//   triangles fall far away, and precision runs out near the tiny edge;
// - a segment touching a vertex at a shallow angle (a chord from a corner or
//   from a point on a side, at 1e-1 to 1e-6 radians): the classic endless
//   ping-pong of segment splits;
// - many segments meeting at one vertex: 200 spokes of a 200-gon, 200 open
//   spokes of random lengths, and 100 diameters crossing at one point that
//   is not an input vertex (the crossing points then round apart).
//
// Each run must end (an unreachable bound ends at the engine's internal
// limit with a warning), converge where the bound is reachable, and pass
// the verifier with the exact area.
#include "PropertySupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace
{

constexpr double kPi = 3.14159265358979323846;

void addLoop(ruppert::MeshInput& in, const std::vector<double>& xs, const std::vector<double>& ys)
{
  const std::uint32_t first = std::uint32_t(in.points.size() / 2);
  for (std::size_t i = 0; i < xs.size(); ++i)
  {
    in.points.push_back(xs[i]);
    in.points.push_back(ys[i]);
    in.segments.push_back(first + std::uint32_t(i));
    in.segments.push_back(first + std::uint32_t((i + 1) % xs.size()));
  }
}

void addSegment(ruppert::MeshInput& in, double x0, double y0, double x1, double y1)
{
  const std::uint32_t first = std::uint32_t(in.points.size() / 2);
  in.points.insert(in.points.end(), { x0, y0, x1, y1 });
  in.segments.insert(in.segments.end(), { first, first + 1 });
}

// Meshes `c` at 20, 25, 30 and 33 degrees; every run must pass the checks
// and, where `mustConverge`, meet its bound.
void meshAtEveryBound(property::Case c, bool mustConverge = true)
{
  const std::string name = c.name;
  for (const double angle : { 20.0, 25.0, 30.0, 33.0 })
  {
    c.run.options.minAngleDegrees = angle;
    c.name = name + " at " + std::to_string(int(angle)) + " degrees";
    const property::Outcome o = property::checkCase(c);
    EXPECT_TRUE(o.ok) << o.problem;
    if (o.ok && mustConverge)
    {
      EXPECT_TRUE(o.converged) << c.name << ": did not converge";
    }
  }
}

TEST(PeerFailureInputs, TinyEdgeNextToLongOnes)
{
  for (const double h : { 1e-6, 1e-9, 1e-12 })
  {
    // A step of height h in the top side of the unit square.
    property::Case c;
    c.name = "unit square with a step of " + std::to_string(h);
    addLoop(c.run.input, { 0, 1, 1, 0.5, 0.5, 0 }, { 0, 0, 1, 1, 1 - h, 1 - h });
    c.expectedArea = 1 - 0.5 * h;
    c.boundaryOnly = true;
    meshAtEveryBound(c);
  }
  // A 1000-long strip of width 1 whose far end is cut by a 1e-6 edge.
  property::Case c;
  c.name = "1000 x 1 strip with a 1e-6 end edge";
  addLoop(c.run.input, { 0, 1000, 1000, 1000 - 1e-6, 0 }, { 0, 0, 1 - 1e-6, 1, 1 });
  c.expectedArea = 1000 - 0.5e-12;
  c.boundaryOnly = true;
  meshAtEveryBound(c);
}

TEST(PeerFailureInputs, SegmentTouchingAVertexAtAShallowAngle)
{
  for (const double slope : { 1e-1, 1e-3, 1e-6 })
  {
    // From the corner (0, 0) to (1, slope) on the right side: the chord and
    // the bottom side meet at (0, 0) at about `slope` radians.
    property::Case c;
    c.name = "corner chord of slope " + std::to_string(slope);
    addLoop(c.run.input, { 0, 1, 1, 0 }, { 0, 0, 1, 1 });
    addSegment(c.run.input, 0, 0, 1, slope);
    c.expectedArea = 1;
    meshAtEveryBound(c);

    // From a point inside the bottom side, to a free end inside the square.
    // At slope 1e-6 the sliver between chord and side (0.4 long, 4e-7 wide
    // at its end) needs millions of triangles: the run must stop at its
    // budget, with the best mesh so far.
    property::Case t;
    t.name = "chord from a side point at slope " + std::to_string(slope);
    addLoop(t.run.input, { 0, 0.5, 1, 1, 0 }, { 0, 0, 0, 1, 1 });
    addSegment(t.run.input, 0.5, 0, 0.9, 0.4 * slope);
    t.expectedArea = 1;
    if (slope < 1e-4)
    {
      t.run.options.maxSteinerPoints = 3000;
    }
    meshAtEveryBound(t, slope >= 1e-4);
  }
}

TEST(PeerFailureInputs, TwoHundredSpokesAtOneVertex)
{
  const int n = 200;
  property::Case closed;
  closed.name = "200 spokes in a 200-gon";
  std::vector<double> xs, ys;
  for (int k = 0; k < n; ++k)
  {
    xs.push_back(std::cos(2 * kPi * k / n));
    ys.push_back(std::sin(2 * kPi * k / n));
  }
  addLoop(closed.run.input, xs, ys);
  closed.run.input.points.insert(closed.run.input.points.end(), { 0.0, 0.0 });
  const std::uint32_t centre = n;
  for (std::uint32_t k = 0; k < std::uint32_t(n); ++k)
  {
    closed.run.input.segments.insert(closed.run.input.segments.end(), { centre, k });
  }
  closed.expectedArea = 0.5 * n * std::sin(2 * kPi / n);
  meshAtEveryBound(closed);

  // Open spokes of random lengths: the convex hull is meshed.
  property::Case open;
  open.name = "200 open spokes of random lengths";
  std::mt19937_64 rng(200);
  open.run.input.points = { 0.0, 0.0 };
  for (std::uint32_t k = 0; k < std::uint32_t(n); ++k)
  {
    const double r = std::uniform_real_distribution<double>(0.5, 1.0)(rng);
    open.run.input.points.push_back(r * std::cos(2 * kPi * k / n));
    open.run.input.points.push_back(r * std::sin(2 * kPi * k / n));
    open.run.input.segments.insert(open.run.input.segments.end(), { 0u, k + 1 });
  }
  meshAtEveryBound(open);
}

TEST(PeerFailureInputs, HundredDiametersCrossingAtOnePoint)
{
  // 100 diameters of the unit circle, in a 3 x 3 square: the centre is no
  // input vertex, so the engine computes 4950 crossings there that round to
  // points a few ulps apart.
  property::Case c;
  c.name = "100 diameters crossing at one point";
  addLoop(c.run.input, { -1.5, 1.5, 1.5, -1.5 }, { -1.5, -1.5, 1.5, 1.5 });
  const int n = 100;
  for (int k = 0; k < n; ++k)
  {
    const double a = kPi * k / n + 0.01;
    addSegment(c.run.input, std::cos(a), std::sin(a), -std::cos(a), -std::sin(a));
  }
  c.expectedArea = 9;
  meshAtEveryBound(c, false);
}

} // namespace
