// TestPredicatesOracle.cxx — the engine's exact predicates (Predicates.h:
// filter, expansions, wide integers) against CGAL's exact kernel on millions
// of near-degenerate queries, and its crossing point against CGAL's exact
// rationals.
//
// Oracle: CGAL::Exact_predicates_exact_constructions_kernel's orientation
// and side_of_oriented_circle (both the sign of the same determinants as
// ours, for any orientation of abc), and CGAL::Exact_rational (GMP) for the
// crossing. The cases, each family at every scale 2^k from 2^-498 (about
// 1e-150) to 2^498 (about 1e150) and at the decimal scales 1e-150, 1e-77,
// 1e77 and 1e150 (which round, so they make near-degenerate cases of exact ones):
//   - exactly collinear points on integer lines and through exact midpoints;
//   - exactly cocircular Pythagorean points about integer centres;
//   - the same moved by 1 to 3 ulps (std::nextafter) in x or y;
//   - points on a line or the unit circle rounded to doubles (within an ulp
//     of it, on either side);
//   - random points.
// Every query is asked of ruppert::orientation / inCircle (the filtered
// predicates the engine calls) and of the exact fallbacks directly (which
// the filter would otherwise spare most of these cases).
#include "Predicates.h"
#include "WideRangePredicates.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
using Q = CGAL::Exact_rational;
using Point = std::array<double, 2>;

int cgalOrientation(const Point& a, const Point& b, const Point& c)
{
  return int(CGAL::orientation(Exact::Point_2(a[0], a[1]), Exact::Point_2(b[0], b[1]), Exact::Point_2(c[0], c[1])));
}

int cgalInCircle(const Point& a, const Point& b, const Point& c, const Point& d)
{
  return int(CGAL::side_of_oriented_circle(Exact::Point_2(a[0], a[1]), Exact::Point_2(b[0], b[1]),
    Exact::Point_2(c[0], c[1]), Exact::Point_2(d[0], d[1])));
}

// The scales: powers of two (exact, degeneracies kept) and decimal ones.
// Around 2^-520 orientation's products, around 2^-255 in-circle's, are near
// the underflow threshold (where the filter needs its absolute error term:
// without it, in-circle signs at 2^-260 came out wrong).
std::vector<double> scales()
{
  std::vector<double> s;
  for (int k = -498; k <= 498; k += 83)
  {
    s.push_back(std::ldexp(1.0, k));
  }
  for (int k : { -537, -530, -520, -260, -255, -250, -200, -1, 0, 1, 200, 250, 255 })
  {
    s.push_back(std::ldexp(1.0, k));
  }
  for (double d : { 1e-150, 1e-77, 1e77, 1e150 })
  {
    s.push_back(d);
  }
  return s;
}

Point scaled(const Point& p, double s)
{
  return { p[0] * s, p[1] * s };
}

// p moved by `ulps` steps of nextafter along one axis, towards +inf or -inf.
Point nudged(Point p, int axis, int ulps)
{
  for (int i = 0; i < std::abs(ulps); ++i)
  {
    p[axis] = std::nextafter(p[axis], ulps > 0 ? HUGE_VAL : -HUGE_VAL);
  }
  return p;
}

struct Counts
{
  long queries = 0;
  long zeros = 0; // exactly degenerate by CGAL
  long disagreements = 0;
};

class Oracle
{
public:
  explicit Oracle(Counts& counts) : counts_(counts) {}

  void orientation(const Point& a, const Point& b, const Point& c)
  {
    const int expected = cgalOrientation(a, b, c);
    ++counts_.queries;
    counts_.zeros += expected == 0;
    const int filtered = ruppert::orientation(a.data(), b.data(), c.data());
    const int exact = ruppert::detail::orientationExact(a.data(), b.data(), c.data());
    if (filtered != expected || exact != expected)
    {
      ++counts_.disagreements;
      if (failuresShown_++ < 10)
      {
        ADD_FAILURE() << "orientation of (" << a[0] << ", " << a[1] << ") (" << b[0] << ", " << b[1] << ") ("
                      << c[0] << ", " << c[1] << "): CGAL " << expected << ", filtered " << filtered
                      << ", exact " << exact;
      }
    }
  }

  void inCircle(const Point& a, const Point& b, const Point& c, const Point& d)
  {
    const int expected = cgalInCircle(a, b, c, d);
    ++counts_.queries;
    counts_.zeros += expected == 0;
    const int filtered = ruppert::inCircle(a.data(), b.data(), c.data(), d.data());
    const int exact = ruppert::detail::inCircleExact(a.data(), b.data(), c.data(), d.data());
    if (filtered != expected || exact != expected)
    {
      ++counts_.disagreements;
      if (failuresShown_++ < 10)
      {
        ADD_FAILURE() << "inCircle of (" << a[0] << ", " << a[1] << ") (" << b[0] << ", " << b[1] << ") (" << c[0]
                      << ", " << c[1] << ") (" << d[0] << ", " << d[1] << "): CGAL " << expected << ", filtered "
                      << filtered << ", exact " << exact;
      }
    }
  }

private:
  Counts& counts_;
  int failuresShown_ = 0;
};

// A random integer in [-range, range] as a double.
double randomInteger(std::mt19937_64& rng, std::int64_t range)
{
  return double(std::int64_t(rng() % std::uint64_t(2 * range + 1)) - range);
}
} // namespace

TEST(PredicatesOracle, OrientationAgreesWithCgal)
{
  Counts counts;
  Oracle oracle(counts);
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const double s : scales())
  {
    for (int trial = 0; trial < 3000; ++trial)
    {
      // Integer lines: p + i d for 26-bit integers p and small d, i.
      const Point p{ randomInteger(rng, 1 << 25), randomInteger(rng, 1 << 25) };
      const Point d{ randomInteger(rng, 1000), randomInteger(rng, 1000) };
      const double i = randomInteger(rng, 1000), j = randomInteger(rng, 1000), k = randomInteger(rng, 1000);
      const Point a = scaled({ p[0] + i * d[0], p[1] + i * d[1] }, s);
      const Point b = scaled({ p[0] + j * d[0], p[1] + j * d[1] }, s);
      const Point c = scaled({ p[0] + k * d[0], p[1] + k * d[1] }, s);
      oracle.orientation(a, b, c);
      // Axis-parallel lines (one coordinate shared by all three points, or
      // by two), on them and an ulp off: the cases the terms' signs decide.
      const Point h0 = scaled({ p[0] + i, p[1] }, s), h1 = scaled({ p[0] + j, p[1] }, s);
      const Point v0 = scaled({ p[0], p[1] + i }, s), v1 = scaled({ p[0], p[1] + j }, s);
      oracle.orientation(h0, h1, scaled({ p[0] + k, p[1] }, s));
      oracle.orientation(v0, v1, scaled({ p[0], p[1] + k }, s));
      oracle.orientation(h0, h1, nudged(scaled({ p[0] + k, p[1] }, s), 1, int(rng() % 7) - 3));
      oracle.orientation(v0, v1, nudged(scaled({ p[0], p[1] + k }, s), 0, int(rng() % 7) - 3));
      oracle.orientation(h0, v1, scaled({ p[0] + k, p[1] + j }, s));
      // Exact midpoints of dyadic points (sums of 50-bit multiples of 2^-50 are exact).
      const Point m0{ std::ldexp(randomInteger(rng, std::int64_t(1) << 50), -50),
        std::ldexp(randomInteger(rng, std::int64_t(1) << 50), -50) };
      const Point m1{ std::ldexp(randomInteger(rng, std::int64_t(1) << 50), -50),
        std::ldexp(randomInteger(rng, std::int64_t(1) << 50), -50) };
      const Point mid{ 0.5 * (m0[0] + m1[0]), 0.5 * (m0[1] + m1[1]) };
      const Point sm0 = scaled(m0, s), sm1 = scaled(m1, s), smid = scaled(mid, s);
      oracle.orientation(sm0, sm1, smid);
      // Within a few ulps of those lines.
      for (int ulps : { -3, -2, -1, 1, 2, 3 })
      {
        oracle.orientation(a, b, nudged(c, int(rng() & 1u), ulps));
        oracle.orientation(sm0, sm1, nudged(smid, int(rng() & 1u), ulps));
      }
      // On a line between random points, rounded: within an ulp of it.
      const Point r0{ unit(rng), unit(rng) }, r1{ unit(rng), unit(rng) };
      const double t = unit(rng);
      const Point on{ r0[0] + t * (r1[0] - r0[0]), r0[1] + t * (r1[1] - r0[1]) };
      oracle.orientation(scaled(r0, s), scaled(r1, s), scaled(on, s));
      // Random.
      oracle.orientation(scaled({ unit(rng), unit(rng) }, s), scaled({ unit(rng), unit(rng) }, s),
        scaled({ unit(rng), unit(rng) }, s));
    }
  }
  // Queries spanning far more binades than expansions hold (WideInteger):
  // a tiny point on the line through the origin and a huge one.
  for (int trial = 0; trial < 2000; ++trial)
  {
    const double tiny = std::ldexp(1.0 + 0.5 * unit(rng), -1000 - int(rng() % 70));
    const double huge = std::ldexp(1.0 + 0.5 * unit(rng), 900 + int(rng() % 100));
    const Point o{ 0.0, 0.0 }, h{ huge, huge }, c{ tiny, tiny };
    oracle.orientation(o, h, c);
    oracle.orientation(o, h, nudged(c, 1, int(rng() % 7) - 3));
    oracle.orientation(h, nudged(c, 0, 1), nudged(o, 1, -1));
  }
  std::printf("orientation: %ld queries, %ld exactly degenerate\n", counts.queries, counts.zeros);
  EXPECT_EQ(counts.disagreements, 0);
  EXPECT_GT(counts.zeros, counts.queries / 10) << "the cases should include many exact degeneracies";
}

TEST(PredicatesOracle, InCircleAgreesWithCgal)
{
  Counts counts;
  Oracle oracle(counts);
  std::mt19937_64 rng(1997);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  // Pythagorean triples (m^2 - n^2, 2 m n, m^2 + n^2).
  std::vector<std::array<double, 3>> triples;
  for (int m = 2; m < 40; ++m)
  {
    for (int n = 1; n < m; ++n)
    {
      triples.push_back({ double(m * m - n * n), double(2 * m * n), double(m * m + n * n) });
    }
  }
  for (const double s : scales())
  {
    for (int trial = 0; trial < 2500; ++trial)
    {
      // Four of the eight points (+-x, +-y), (+-y, +-x) of a triple about an
      // integer centre, times an integer radius factor.
      const auto& tr = triples[rng() % triples.size()];
      const double f = double(1 + rng() % 1000);
      const Point centre{ randomInteger(rng, 1 << 20), randomInteger(rng, 1 << 20) };
      Point on[4];
      for (Point& q : on)
      {
        const double x = tr[rng() & 1u] * f, y = tr[0] * f == x ? tr[1] * f : tr[0] * f;
        const double sx = (rng() & 1u) ? x : -x, sy = (rng() & 1u) ? y : -y;
        q = scaled({ centre[0] + sx, centre[1] + sy }, s);
      }
      oracle.inCircle(on[0], on[1], on[2], on[3]);
      for (int ulps : { -3, -2, -1, 1, 2, 3 })
      {
        oracle.inCircle(on[0], on[1], on[2], nudged(on[3], int(rng() & 1u), ulps));
      }
      // On the unit circle, rounded: within an ulp or two of it.
      Point circle[4];
      for (Point& q : circle)
      {
        const double angle = 3.141592653589793 * unit(rng);
        q = scaled({ std::cos(angle), std::sin(angle) }, s);
      }
      oracle.inCircle(circle[0], circle[1], circle[2], circle[3]);
      oracle.inCircle(circle[0], circle[1], circle[2], nudged(circle[3], int(rng() & 1u), int(rng() % 5) - 2));
      // Random.
      oracle.inCircle(scaled({ unit(rng), unit(rng) }, s), scaled({ unit(rng), unit(rng) }, s),
        scaled({ unit(rng), unit(rng) }, s), scaled({ unit(rng), unit(rng) }, s));
    }
  }
  // Wide queries: a unit circle through points, one of them shifted by a
  // subnormal amount; and a circle through the origin with huge points.
  for (int trial = 0; trial < 500; ++trial)
  {
    const Point a{ 1.0, 0.0 }, b{ 0.0, 1.0 }, c{ -1.0, 0.0 };
    oracle.inCircle(a, b, c, { std::ldexp(double(rng() % 8) - 4.0, -1070), -1.0 });
    const double huge = std::ldexp(1.0, 200 + int(rng() % 50));
    oracle.inCircle({ huge, 0.0 }, { 0.0, huge }, { -huge, 0.0 }, { std::ldexp(unit(rng), -900), -huge });
  }
  std::printf("in-circle: %ld queries, %ld exactly degenerate\n", counts.queries, counts.zeros);
  EXPECT_EQ(counts.disagreements, 0);
  EXPECT_GT(counts.zeros, counts.queries / 20) << "the cases should include many exact degeneracies";
}

TEST(PredicatesOracle, CrossingIsTheCorrectlyRoundedExactOne)
{
  // For lines through random, near-parallel and ulp-perturbed points, our
  // crossing is compared with CGAL's exact rational one: each coordinate must
  // be a double nearest the rational (no neighbour strictly nearer), and the
  // parallel verdicts must agree.
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  long crossings = 0, parallel = 0;
  const auto check = [&](const Point& u, const Point& w, const Point& x, const Point& y) {
    // "-> Q": the rational type may be an expression template, which must not
    // outlive the temporaries it refers to.
    const auto area2 = [](const Point& a, const Point& b, const Point& c) -> Q {
      return (Q(a[0]) - Q(c[0])) * (Q(b[1]) - Q(c[1])) - (Q(a[1]) - Q(c[1])) * (Q(b[0]) - Q(c[0]));
    };
    const Q au = area2(x, y, u), aw = area2(x, y, w);
    double out[2] = { 0.0, 0.0 };
    const bool found = ruppert::lineIntersection(u.data(), w.data(), x.data(), y.data(), out);
    ASSERT_EQ(found, au != aw);
    if (!found)
    {
      ++parallel;
      return;
    }
    ++crossings;
    const Q t = au / (au - aw);
    for (int i = 0; i < 2; ++i)
    {
      const Q exact = Q(u[i]) + t * (Q(w[i]) - Q(u[i]));
      if (!std::isfinite(out[i]))
      {
        continue; // beyond the largest double (near-parallel lines)
      }
      const Q error = CGAL::abs(exact - Q(out[i]));
      for (const double neighbour : { std::nextafter(out[i], HUGE_VAL), std::nextafter(out[i], -HUGE_VAL) })
      {
        if (std::isfinite(neighbour))
        {
          const Q neighbourError = CGAL::abs(exact - Q(neighbour));
          ASSERT_LE(error, neighbourError)
            << "coordinate " << i << " of the crossing of (" << u[0] << ", " << u[1] << ")-(" << w[0] << ", " << w[1]
            << ") and (" << x[0] << ", " << x[1] << ")-(" << y[0] << ", " << y[1] << "): " << out[i]
            << " is not the nearest double, " << neighbour << " is nearer";
        }
      }
    }
  };
  for (const double s : scales())
  {
    for (int trial = 0; trial < 300; ++trial)
    {
      const Point u = scaled({ unit(rng), unit(rng) }, s), w = scaled({ unit(rng), unit(rng) }, s);
      const Point x = scaled({ unit(rng), unit(rng) }, s), y = scaled({ unit(rng), unit(rng) }, s);
      check(u, w, x, y);
      // Nearly parallel: x y is u w shifted, then turned by a few ulps.
      const Point shift = scaled({ unit(rng), unit(rng) }, s);
      const Point x2{ u[0] + shift[0], u[1] + shift[1] }, y2{ w[0] + shift[0], w[1] + shift[1] };
      check(u, w, x2, nudged(y2, int(rng() & 1u), int(rng() % 7) - 3));
      // Exactly parallel (integer points, the same direction).
      const Point d = { randomInteger(rng, 100), randomInteger(rng, 100) };
      const Point p = { randomInteger(rng, 1000), randomInteger(rng, 1000) };
      const Point r = { randomInteger(rng, 1000), randomInteger(rng, 1000) };
      check(scaled(p, s), scaled({ p[0] + d[0], p[1] + d[1] }, s), scaled(r, s),
        scaled({ r[0] + 3 * d[0], r[1] + 3 * d[1] }, s));
    }
  }
  // Wide queries (WideRangePredicates): lines through points of order one
  // and points of order 2^-400 to 2^-1000 or 2^400 to 2^1000.
  for (int trial = 0; trial < 300; ++trial)
  {
    const double tiny = std::ldexp(unit(rng), -400 - int(rng() % 600));
    const double huge = std::ldexp(unit(rng), 400 + int(rng() % 600));
    check({ 0.0, 0.0 }, { 1.0, 1.0 }, { tiny, unit(rng) }, { unit(rng), tiny });
    check({ tiny, 0.0 }, { 1.0, tiny }, { 0.5, -1.0 }, { unit(rng), 1.0 });
    check({ huge, 1.0 }, { -1.0, unit(rng) }, { 0.0, huge }, { tiny, -huge });
  }
  std::printf("crossings: %ld found, %ld parallel\n", crossings, parallel);
  EXPECT_GT(parallel, 100);
}
