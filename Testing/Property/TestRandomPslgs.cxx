// TestRandomPslgs.cxx — the randomized property test: thousands of messy
// PSLGs, every output verified.
//
// Each case is built from its own seed (the case number), so a failure names
// a case that can be rebuilt alone (RUPPERT_PROPERTY_ONLY=<number>). Shapes:
// star polygons with holes (found by nesting or by hole points), collinear
// boundary and interior points, cocircular points, points exactly on
// segments, segments crossing at angles down to 1e-4 degrees, points 1e-12
// apart, wedges whose input angle goes down to 1e-4 degrees, and random
// chords (overlapping, crossing, dangling) in a square. Each is then left
// alone, scaled by 1e-150 or 1e150, or translated by 1e12, and meshed at
// 0 to 34 degrees, sometimes with an area bound or conforming segments.
//
// What must hold (PropertySupport.h): the run ends (every run has a Steiner
// budget; the engine's own limits end the rest), and it either raises a
// one-line InputError (allowed only where the translation may collapse the
// input) or returns a mesh the verifier accepts: a valid triangulation, input
// segments as edge chains, input points as vertices, the angle bound where
// the run converged (except at small input angles), no hole point covered,
// and the exact area where it is known (every case but the translated ones).
// RUPPERT_PROPERTY_CASES sets the number of cases (default 3000);
// RUPPERT_PROPERTY_DUMP=<dir> writes each failing input (or the one case of
// RUPPERT_PROPERTY_ONLY) there as a .poly file.
#include "PropertySupport.h"

#include "TrianglePolyFile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace
{

constexpr double kPi = 3.14159265358979323846;

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi)
{
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

int integer(Rng& rng, int lo, int hi) // inclusive
{
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

// Builds a MeshInput loop by loop, and the signed area of the loops.
struct Builder
{
  ruppert::MeshInput input;
  double area = 0.0;

  std::uint32_t point(double x, double y)
  {
    input.points.push_back(x);
    input.points.push_back(y);
    return std::uint32_t(input.points.size() / 2 - 1);
  }
  void segment(std::uint32_t a, std::uint32_t b)
  {
    input.segments.push_back(a);
    input.segments.push_back(b);
  }
  // A closed loop through (xs, ys); its area counts positive for a boundary,
  // negative for a hole, whatever the orientation.
  void loop(const std::vector<double>& xs, const std::vector<double>& ys, bool hole)
  {
    const std::uint32_t first = std::uint32_t(input.points.size() / 2);
    double twice = 0.0;
    for (std::size_t i = 0; i < xs.size(); ++i)
    {
      const std::size_t j = (i + 1) % xs.size();
      twice += (xs[i] - xs[0]) * (ys[j] - ys[0]) - (xs[j] - xs[0]) * (ys[i] - ys[0]);
      point(xs[i], ys[i]);
    }
    for (std::uint32_t i = 0; i < xs.size(); ++i)
    {
      segment(first + i, first + (i + 1) % std::uint32_t(xs.size()));
    }
    area += (hole ? -0.5 : 0.5) * std::fabs(twice);
  }
  void unitSquare() { loop({ 0, 1, 1, 0 }, { 0, 0, 1, 1 }, false); }
};

// A star polygon around (cx, cy): n corners at jittered, evenly spread angles
// with radii in [rMin, rMax]; simple because each ray from the centre meets it
// once. Reversed at random.
void starLoop(Builder& b, Rng& rng, double cx, double cy, int n, double rMin, double rMax, bool hole)
{
  std::vector<double> xs, ys;
  const double phase = uniform(rng, 0, 2 * kPi);
  for (int k = 0; k < n; ++k)
  {
    const double a = phase + 2 * kPi * (k + uniform(rng, -0.4, 0.4)) / n;
    const double r = uniform(rng, rMin, rMax);
    xs.push_back(cx + r * std::cos(a));
    ys.push_back(cy + r * std::sin(a));
  }
  if (rng() & 1)
  {
    std::reverse(xs.begin(), xs.end());
    std::reverse(ys.begin(), ys.end());
  }
  b.loop(xs, ys, hole);
}

property::Case starWithHoles(Rng& rng)
{
  // Outer radii >= 0.6 and corner gaps <= 0.36 turns keep the disk of radius
  // 0.46 inside; the holes (radius <= 0.12 around points 0.28 from the
  // centre) stay in it and apart from each other.
  Builder b;
  starLoop(b, rng, 0, 0, integer(rng, 8, 40), 0.6, 1.0, false);
  const int holes = integer(rng, 0, 4);
  const bool holePoints = rng() & 1;
  const double cx[4] = { 0.2, -0.2, -0.2, 0.2 }, cy[4] = { 0.2, 0.2, -0.2, -0.2 };
  for (int h = 0; h < holes; ++h)
  {
    // Four corners or more keep the angular gaps below 180 degrees, so
    // the centre (the hole point) is inside.
    starLoop(b, rng, cx[h], cy[h], integer(rng, 4, 12), 0.04, 0.12, true);
    if (holePoints)
    {
      b.input.holes.push_back(cx[h]);
      b.input.holes.push_back(cy[h]);
    }
  }
  property::Case c;
  c.name = "star polygon with " + std::to_string(holes) + (holePoints ? " hole points" : " nested holes");
  c.run.input = b.input;
  c.expectedArea = b.area;
  c.boundaryOnly = true;
  return c;
}

property::Case collinearPoints(Rng& rng)
{
  // A w x 1 rectangle whose sides carry extra corners (collinear runs), and a
  // row of isolated points on one line inside.
  Builder b;
  const double w = uniform(rng, 0.5, 3.0);
  std::vector<double> xs, ys;
  auto side = [&](double x0, double y0, double x1, double y1) {
    const int k = integer(rng, 0, 12);
    std::vector<double> t;
    for (int i = 0; i < k; ++i)
    {
      t.push_back(uniform(rng, 0.01, 0.99));
    }
    std::sort(t.begin(), t.end());
    xs.push_back(x0);
    ys.push_back(y0);
    for (const double s : t)
    {
      // Corners exactly on the side: one coordinate is the side's own.
      xs.push_back(x0 == x1 ? x0 : x0 + s * (x1 - x0));
      ys.push_back(y0 == y1 ? y0 : y0 + s * (y1 - y0));
    }
  };
  side(0, 0, w, 0);
  side(w, 0, w, 1);
  side(w, 1, 0, 1);
  side(0, 1, 0, 0);
  b.loop(xs, ys, false);
  const int inside = integer(rng, 0, 30);
  const double y = uniform(rng, 0.1, 0.9);
  for (int i = 0; i < inside; ++i)
  {
    b.point(uniform(rng, 0.01, 0.99) * w, y);
  }
  property::Case c;
  c.name = "collinear points";
  c.run.input = b.input;
  c.expectedArea = b.area;
  c.boundaryOnly = true;
  return c;
}

property::Case cocircularPoints(Rng& rng)
{
  // A regular n-gon (its corners cocircular up to rounding), its centre, and
  // isolated points on a concentric circle.
  Builder b;
  const int n = integer(rng, 3, 64);
  std::vector<double> xs, ys;
  for (int k = 0; k < n; ++k)
  {
    xs.push_back(std::cos(2 * kPi * k / n));
    ys.push_back(std::sin(2 * kPi * k / n));
  }
  b.loop(xs, ys, false);
  if (rng() & 1)
  {
    b.point(0, 0);
  }
  const int m = integer(rng, 0, 48);
  const double r = uniform(rng, 0.1, 0.4); // inside the inscribed circle of a triangle (0.5)
  for (int k = 0; k < m; ++k)
  {
    b.point(r * std::cos(2 * kPi * k / m), r * std::sin(2 * kPi * k / m));
  }
  property::Case c;
  c.name = "cocircular points (" + std::to_string(n) + "-gon, " + std::to_string(m) + " on a circle)";
  c.run.input = b.input;
  c.expectedArea = b.area;
  c.boundaryOnly = true;
  return c;
}

property::Case pointsOnSegments(Rng& rng)
{
  // The unit square, isolated points exactly on its sides, and interior
  // segments (a midline, a diagonal) with points exactly on them.
  Builder b;
  b.unitSquare();
  for (int i = integer(rng, 1, 10); i > 0; --i)
  {
    const double t = uniform(rng, 0.001, 0.999);
    switch (rng() % 4)
    {
      case 0: b.point(t, 0); break;
      case 1: b.point(1, t); break;
      case 2: b.point(t, 1); break;
      default: b.point(0, t); break;
    }
  }
  if (rng() & 1)
  {
    const double y = uniform(rng, 0.1, 0.9);
    b.segment(b.point(0, y), b.point(1, y));
    for (int i = integer(rng, 1, 6); i > 0; --i)
    {
      b.point(uniform(rng, 0.01, 0.99), y);
    }
  }
  else
  {
    b.segment(0, 2); // the diagonal between two corners
    for (int i = integer(rng, 1, 6); i > 0; --i)
    {
      const double t = std::ldexp(double(integer(rng, 1, 1023)), -10); // (t, t) exactly on the diagonal
      b.point(t, t);
    }
  }
  property::Case c;
  c.name = "points on segments";
  c.run.input = b.input;
  c.run.options.domain = ruppert::DomainMode::ConvexHull;
  c.expectedArea = 1.0;
  return c;
}

property::Case tinyCrossingAngle(Rng& rng)
{
  // Two segments inside the unit square crossing near its centre at an angle
  // of 1e-4 to 1 degree; sometimes a third through the same crossing.
  Builder b;
  b.unitSquare();
  const double degrees = std::pow(10.0, uniform(rng, -4, 0));
  const double half = 0.5 * degrees * kPi / 180.0;
  const double cx = uniform(rng, 0.4, 0.6), cy = uniform(rng, 0.4, 0.6);
  const double l = uniform(rng, 0.2, 0.35), base = uniform(rng, 0, kPi);
  for (const double a : { base - half, base + half })
  {
    b.segment(b.point(cx - l * std::cos(a), cy - l * std::sin(a)), b.point(cx + l * std::cos(a), cy + l * std::sin(a)));
  }
  if (rng() % 3 == 0)
  {
    b.segment(b.point(cx - l * std::cos(base), cy - l * std::sin(base)),
      b.point(cx + l * std::cos(base), cy + l * std::sin(base)));
  }
  property::Case c;
  c.name = "segments crossing at " + std::to_string(degrees) + " degrees";
  c.run.input = b.input;
  c.run.options.domain = ruppert::DomainMode::ConvexHull;
  c.expectedArea = 1.0;
  return c;
}

property::Case nearDuplicates(Rng& rng)
{
  // The unit square with a corner doubled 1e-12 along its side, and
  // clusters of interior points 1e-12 apart.
  Builder b;
  const double gap = 1e-12 * integer(rng, 1, 4);
  const double t = uniform(rng, 0.2, 0.8);
  b.loop({ 0, t, t + gap, 1, 1, 0 }, { 0, 0, 0, 0, 1, 1 }, false);
  for (int i = integer(rng, 1, 5); i > 0; --i)
  {
    const double x = uniform(rng, 0.1, 0.9), y = uniform(rng, 0.1, 0.9);
    b.point(x, y);
    b.point(x + gap, y);
    if (rng() & 1)
    {
      b.point(x, y + gap);
    }
    if (rng() % 4 == 0)
    {
      b.point(x, y); // an exact duplicate too
    }
  }
  property::Case c;
  c.name = "near-duplicate points";
  c.run.input = b.input;
  c.expectedArea = b.area;
  c.boundaryOnly = true;
  return c;
}

property::Case thinWedge(Rng& rng)
{
  // A triangle with an input angle of 1e-4 to 10 degrees, or a square with a
  // spike of that angle.
  Builder b;
  const double degrees = std::pow(10.0, uniform(rng, -4, 1));
  const double a = degrees * kPi / 180.0;
  if (rng() & 1)
  {
    b.loop({ 0, 1, std::cos(a) }, { 0, 0, std::sin(a) }, false);
  }
  else
  {
    // The unit square with a spike to (2, 0.5) whose two sides meet there
    // at `a`.
    const double d = std::tan(0.5 * a);
    b.loop({ 0, 1, 1, 2, 1, 1, 0 }, { 0, 0, 0.5 - d, 0.5, 0.5 + d, 1, 1 }, false);
  }
  property::Case c;
  c.name = "input angle of " + std::to_string(degrees) + " degrees";
  c.run.input = b.input;
  c.expectedArea = b.area;
  c.boundaryOnly = true;
  return c;
}

property::Case randomChords(Rng& rng)
{
  // The unit square and random segments between grid points inside it:
  // crossings, collinear overlaps, shared end points, dangling chains.
  Builder b;
  b.unitSquare();
  const int grid = integer(rng, 2, 16);
  for (int i = integer(rng, 1, 25); i > 0; --i)
  {
    auto gridPoint = [&]() {
      return b.point(double(integer(rng, 0, grid)) / grid, double(integer(rng, 0, grid)) / grid);
    };
    b.segment(gridPoint(), gridPoint());
  }
  property::Case c;
  c.name = "random chords on a " + std::to_string(grid) + "-grid";
  c.run.input = b.input;
  // Chords may close loops inside the square, which loop nesting would make
  // holes: the convex hull (the square) is meshed instead.
  c.run.options.domain = ruppert::DomainMode::ConvexHull;
  c.expectedArea = 1.0;
  return c;
}

// Scales or translates a case in place.
void transform(property::Case& c, Rng& rng)
{
  const int which = integer(rng, 0, 5);
  double scale = 1.0, shift = 0.0;
  if (which == 3)
  {
    scale = 1e-150;
  }
  else if (which == 4)
  {
    scale = 1e150;
  }
  else if (which == 5)
  {
    shift = (rng() & 1) ? 1e12 : -1e12;
  }
  else
  {
    return;
  }
  for (std::vector<double>* values : { &c.run.input.points, &c.run.input.holes })
  {
    for (double& v : *values)
    {
      v = v * scale + shift;
    }
  }
  if (shift != 0.0)
  {
    // About 2^-13 at 1e12: corners round, features of 1e-12 vanish, and
    // what is left may not be a valid domain any more.
    c.name += ", translated by " + std::to_string(shift);
    c.expectedArea = std::numeric_limits<double>::quiet_NaN();
    c.mayBeRejected = true;
    c.checkHoles = false;
    c.boundaryOnly = false;
  }
  else
  {
    c.name += scale < 1 ? ", scaled by 1e-150" : ", scaled by 1e150";
    c.expectedArea *= scale * scale;
  }
}

property::Case makeCase(std::uint64_t number)
{
  Rng rng(0x5eed0000ull + number);
  property::Case c;
  switch (number % 8)
  {
    case 0: c = starWithHoles(rng); break;
    case 1: c = collinearPoints(rng); break;
    case 2: c = cocircularPoints(rng); break;
    case 3: c = pointsOnSegments(rng); break;
    case 4: c = tinyCrossingAngle(rng); break;
    case 5: c = nearDuplicates(rng); break;
    case 6: c = thinWedge(rng); break;
    default: c = randomChords(rng); break;
  }
  transform(c, rng);
  const double angles[] = { 0, 20, 20, 25, 28, 30, 30, 32, 33, 34 };
  c.run.options.minAngleDegrees = angles[integer(rng, 0, 9)];
  c.run.options.maxSteinerPoints = 4000;
  if (rng() % 5 == 0 && std::isfinite(c.expectedArea))
  {
    c.run.options.maxArea = c.expectedArea / integer(rng, 10, 200);
  }
  if (rng() % 6 == 0)
  {
    c.run.options.segmentMode = ruppert::SegmentMode::Conforming;
  }
  c.name = "case " + std::to_string(number) + " (" + c.name + ", " +
    std::to_string(c.run.options.minAngleDegrees) + " degrees)";
  return c;
}

int caseCount()
{
  const char* value = std::getenv("RUPPERT_PROPERTY_CASES");
  return value ? std::max(1, std::atoi(value)) : 3000;
}

// Every case: a verified mesh or a one-line InputError where one is allowed.
TEST(RandomPslgs, EveryOutputIsVerifiedOrAOneLineError)
{
  const char* only = std::getenv("RUPPERT_PROPERTY_ONLY");
  const int count = caseCount();
  int meshed = 0, rejected = 0, converged = 0, inconclusive = 0, failures = 0;
  for (int i = 0; i < count; ++i)
  {
    if (only && std::atoi(only) != i)
    {
      continue;
    }
    const property::Case c = makeCase(std::uint64_t(i));
    const property::Outcome o = property::checkCase(c);
    if (only && std::getenv("RUPPERT_PROPERTY_DUMP"))
    {
      ruppert::writePolyFile(std::string(std::getenv("RUPPERT_PROPERTY_DUMP")) + "/case-" + std::to_string(i) + ".poly",
        c.run.input);
    }
    meshed += o.meshed;
    rejected += o.rejected;
    converged += o.converged;
    inconclusive += o.inconclusive;
    if (!o.ok)
    {
      ++failures;
      ADD_FAILURE() << o.problem;
      if (const char* dir = std::getenv("RUPPERT_PROPERTY_DUMP"))
      {
        // The failing input as a .poly file, for a reproducer.
        ruppert::writePolyFile(std::string(dir) + "/case-" + std::to_string(i) + ".poly", c.run.input);
      }
    }
  }
  std::printf("random PSLGs: %d inputs, %d meshed (%d converged, %d with an inconclusive segment check), "
              "%d rejected with a one-line InputError, %d failures\n",
    count, meshed, converged, inconclusive, rejected, failures);
  EXPECT_GT(meshed, (only ? 1 : count) * 8 / 10);
}

// Refinement in parts (MeshOptions::threads, ParallelMesher.h) on random
// PSLGs of every family, large enough to be split (an area bound for about
// 50 000 triangles), at the angle each case drew (up to 30 degrees): every
// output verified, the triangle count against the serial engine's.
TEST(RandomPslgs, InPartsAgainstTheSerialEngine)
{
  const int count = std::max(8, std::min(caseCount() / 10, 48)); // 30 in the sanitizer job
  int compared = 0, failures = 0;
  double sumLog = 0.0, worst = 1.0;
  std::string worstName;
  for (int i = 0; i < count; ++i)
  {
    property::Case c = makeCase(std::uint64_t(i));
    if (!std::isfinite(c.expectedArea) || c.run.options.segmentMode == ruppert::SegmentMode::Conforming)
    {
      continue;
    }
    c.run.options.minAngleDegrees = std::min(c.run.options.minAngleDegrees, 30.0);
    c.run.options.maxSteinerPoints = -1;
    c.run.options.maxArea = c.expectedArea / 35000.0;
    c.run.options.threads = 1;
    ruppert::MeshOutput serial;
    try
    {
      serial = ruppert::generateMesh(c.run.input, c.run.options);
    }
    catch (const ruppert::InputError&)
    {
      continue; // the property test covers the one-line errors
    }
    c.run.options.threads = 2;
    c.name += ", 2 threads";
    const property::Outcome o = property::checkCase(c);
    if (!o.ok)
    {
      ++failures;
      ADD_FAILURE() << o.problem;
      continue;
    }
    const ruppert::MeshOutput parts = ruppert::generateMesh(c.run.input, c.run.options);
    const double ratio = double(parts.stats.triangles) / double(std::max<std::uint32_t>(serial.stats.triangles, 1));
    ++compared;
    sumLog += std::log(ratio);
    if (std::abs(std::log(ratio)) > std::abs(std::log(worst)))
    {
      worst = ratio;
      worstName = c.name;
    }
    EXPECT_NEAR(ratio, 1.0, 0.08) << c.name << ": " << parts.stats.triangles << " in parts, " << serial.stats.triangles
                                  << " serially";
  }
  const double mean = compared ? std::exp(sumLog / compared) : 1.0;
  std::printf("random PSLGs in parts: %d compared, %d failures, triangles in parts / serial: geometric mean %.4f, "
              "farthest %.4f (%s)\n",
    compared, failures, mean, worst, worstName.c_str());
  EXPECT_GT(compared, count / 3);
  EXPECT_NEAR(mean, 1.0, 0.03);
}

} // namespace
