// TestPredicates.cxx — the filtered predicates agree with exact arithmetic,
// above all where double precision alone gets the sign wrong.
#include "Predicates.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
using Exact = CGAL::Exact_predicates_exact_constructions_kernel;

int exactOrientation(const double* a, const double* b, const double* c)
{
  return int(CGAL::orientation(Exact::Point_2(a[0], a[1]), Exact::Point_2(b[0], b[1]), Exact::Point_2(c[0], c[1])));
}

int exactInCircle(const double* a, const double* b, const double* c, const double* d)
{
  return int(CGAL::side_of_oriented_circle(Exact::Point_2(a[0], a[1]), Exact::Point_2(b[0], b[1]),
    Exact::Point_2(c[0], c[1]), Exact::Point_2(d[0], d[1])));
}

int naiveOrientation(const double* a, const double* b, const double* c)
{
  const double det = (a[0] - c[0]) * (b[1] - c[1]) - (a[1] - c[1]) * (b[0] - c[0]);
  return (det > 0) - (det < 0);
}
} // namespace

TEST(Predicates, CollinearPointsAreExactlyZero)
{
  // Points on the line y = x/3 + 0.1 whose coordinates are not representable:
  // exact zero only for the truly collinear triple built from exact values.
  const double a[2] = { 0.0, 0.0 }, b[2] = { 1.0, 3.0 }, c[2] = { 2.0, 6.0 };
  EXPECT_EQ(ruppert::orientation(a, b, c), 0);
  const double d[2] = { 0.5, 1.5 };
  EXPECT_EQ(ruppert::orientation(a, d, c), 0);
  const double e[2] = { 1e-300, 3e-300 }; // tiny but exactly on the line? no: 3e-300 is not 3 * 1e-300 exactly
  EXPECT_EQ(ruppert::orientation(a, b, e), exactOrientation(a, b, e));
}

TEST(Predicates, NearDegenerateOrientationMatchesExact)
{
  // The classic grid of ulp-perturbed points near (0.5, 0.5) against the
  // line through (12, 12) and (24, 24): naive evaluation gets many signs wrong.
  const double b[2] = { 12.0, 12.0 }, c[2] = { 24.0, 24.0 };
  int naiveWrong = 0;
  for (int i = 0; i < 64; ++i)
  {
    for (int j = 0; j < 64; ++j)
    {
      const double a[2] = { 0.5 + i * std::ldexp(1.0, -53), 0.5 + j * std::ldexp(1.0, -53) };
      const int exact = exactOrientation(a, b, c);
      ASSERT_EQ(ruppert::orientation(a, b, c), exact) << i << " " << j;
      naiveWrong += naiveOrientation(a, b, c) != exact;
    }
  }
  EXPECT_GT(naiveWrong, 0) << "the test grid should include cases plain doubles get wrong";
}

TEST(Predicates, CocircularPointsAreExactlyZero)
{
  const double a[2] = { 1.0, 0.0 }, b[2] = { 0.0, 1.0 }, c[2] = { -1.0, 0.0 }, d[2] = { 0.0, -1.0 };
  EXPECT_EQ(ruppert::inCircle(a, b, c, d), 0);
  const double e[2] = { 0.6, 0.8 }, f[2] = { -0.8, 0.6 };
  EXPECT_EQ(ruppert::inCircle(a, b, c, e), exactInCircle(a, b, c, e));
  EXPECT_EQ(ruppert::inCircle(a, b, c, f), exactInCircle(a, b, c, f));
  const double inside[2] = { 0.1, 0.1 }, outside[2] = { 2.0, 0.0 };
  EXPECT_EQ(ruppert::inCircle(a, b, c, inside), 1);
  EXPECT_EQ(ruppert::inCircle(a, b, c, outside), -1);
}

TEST(Predicates, NearCocircularInCircleMatchesExact)
{
  // d walks in ulp steps across the circle through a, b, c.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  for (int trial = 0; trial < 2000; ++trial)
  {
    double p[4][2];
    for (auto& q : p)
    {
      const double t = angle(rng);
      q[0] = std::cos(t);
      q[1] = std::sin(t);
    }
    if (ruppert::orientation(p[0], p[1], p[2]) <= 0)
    {
      std::swap(p[1][0], p[2][0]);
      std::swap(p[1][1], p[2][1]);
    }
    for (int k = -3; k <= 3; ++k)
    {
      const double d[2] = { p[3][0] * (1.0 + k * 1e-16), p[3][1] * (1.0 + k * 1e-16) };
      ASSERT_EQ(ruppert::inCircle(p[0], p[1], p[2], d), exactInCircle(p[0], p[1], p[2], d));
    }
  }
}
