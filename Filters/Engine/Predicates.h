// Predicates.h — the two geometric questions that decide topology, answered exactly.
//
// orientation(a, b, c): sign of the signed area of triangle abc; > 0 when c is
// to the left of the directed line a->b (abc counter-clockwise).
// inCircle(a, b, c, d): for counter-clockwise abc, > 0 when d lies strictly
// inside the circle through a, b, c, < 0 outside, 0 on it.
// Both are exact for all finite doubles.
//
// Both are evaluated first in double precision with a forward error bound
// (the bounds of Shewchuk's "Adaptive Precision Floating-Point Arithmetic and
// Fast Robust Geometric Predicates", 1997: a determinant whose magnitude
// exceeds the bound has the right sign). Only the rare near-degenerate cases
// fall back to exact arithmetic (Predicates.cxx: the engine's own expansion
// arithmetic, ExactArithmetic.h). No epsilon decides topology anywhere in the
// engine.
//
// Shewchuk's bounds cover rounding errors relative to each result, which is
// all there is while no product underflows. A product in the subnormal range
// (or flushed to zero) is off by up to eta = 2^-1075 absolutely instead. The
// bounds here are Shewchuk's with a little more relative room (16 eps^2 more
// for orientation, 96 eps^2 for in-circle), and that room covers the
// absolute errors as long as the terms are not tiny: at most 3 eta for
// orientation, and for in-circle 8 eta per unit of lifts plus 32 eta (an eta
// in a cross product is multiplied by its lift, one in a lift by its cross
// product, which is at most its pair, and the pairs sum to at most the lifts:
// |bdx cdy| + |cdx bdy| <= (blift + clift) / 2). So a query whose terms are
// tiny (|left| + |right| < 2^-968; permanent < (lifts + 4) 2^-968) goes to the
// exact path. The tests use normal constants only: arithmetic on subnormals
// is slow on common processors. For coordinates of order 1, as the engine's
// are (it scales its input by a power of two), nothing changes; without the
// test the in-circle filter gave wrong signs at coordinates near 2^-260.
// Overflow needs nothing: an infinite or NaN determinant or bound fails both
// tests.
#pragma once

#include <algorithm>
#include <cmath>

namespace ruppert
{
namespace detail
{
int orientationExact(const double* a, const double* b, const double* c);
int inCircleExact(const double* a, const double* b, const double* c, const double* d);
bool lineIntersectionExact(const double* u, const double* w, const double* x, const double* y, double* out);

constexpr double kEpsilon = 1.1102230246251565e-16; // 2^-53, half an ulp of 1
constexpr double kOrientationBound = (3.0 + 32.0 * kEpsilon) * kEpsilon;  // Shewchuk's + 16 eps^2
constexpr double kInCircleBound = (10.0 + 192.0 * kEpsilon) * kEpsilon;   // Shewchuk's + 96 eps^2
constexpr double kTinyTerms = 0x1p-968; // see above: 16 eps^2 2^-968 = 2 eta
} // namespace detail

constexpr double kPi = 3.14159265358979323846;

// |ab|^2.
inline double squaredDistance(const double* a, const double* b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1];
  return dx * dx + dy * dy;
}

// Twice the signed area of abc in floating point (not exact; for constructions).
inline double signedArea2(const double* a, const double* b, const double* c)
{
  return (a[0] - c[0]) * (b[1] - c[1]) - (a[1] - c[1]) * (b[0] - c[0]);
}

// sin^2 of the smallest angle of triangle abc (of either orientation):
// 4 area^2 / (l_mid l_max), the two longer edges' squared lengths (the
// smallest angle is opposite the shortest edge; written without the triple
// product l0 l1 l2, which underflows for features 1e-100 of the input's size).
// The one quality measure of the engine: a triangle meets an angle bound alpha
// when this is at least sin^2(alpha).
inline double smallestAngleSin2(const double* a, const double* b, const double* c)
{
  const double l0 = squaredDistance(a, b), l1 = squaredDistance(b, c), l2 = squaredDistance(c, a);
  const double lmax = l0 > l1 ? (l0 > l2 ? l0 : l2) : (l1 > l2 ? l1 : l2);
  const double lmin = l0 < l1 ? (l0 < l2 ? l0 : l2) : (l1 < l2 ? l1 : l2);
  const double lmid = l0 + l1 + l2 - lmax - lmin;
  const double cross = signedArea2(a, b, c);
  return cross * cross / (lmid * lmax);
}

// (circumradius / shortest edge)^2 of a triangle from its squared edge lengths
// and twice its signed area: l0 l1 l2 / (4 cross^2 lmin), written as the
// product of the two longer edges over 4 cross^2 (no triple product to
// underflow). A triangle is skinny for an angle bound alpha when this exceeds
// 1 / (4 sin^2 alpha).
inline double radiusEdgeRatioSquared(double l0, double l1, double l2, double cross)
{
  const double shortest = l0 < l1 ? (l0 < l2 ? l0 : l2) : (l1 < l2 ? l1 : l2);
  const double longest = l0 > l1 ? (l0 > l2 ? l0 : l2) : (l1 > l2 ? l1 : l2);
  return (l0 + l1 + l2 - shortest - longest) * longest / (4.0 * cross * cross);
}

// cos of the angle between two edges of squared lengths l1 and l2 whose third
// edge has squared length opposite (law of cosines): for the largest angle,
// opposite is the longest edge. For callers that hold the squared lengths.
inline double angleCosFromSquaredEdges(double l1, double l2, double opposite)
{
  return (l1 + l2 - opposite) / (2.0 * std::sqrt(l1 * l2));
}

// The three squared edge lengths of a triangle in order, without branches.
inline void sortSquaredEdges(const double* l, double& lmin, double& lmid, double& lmax)
{
  lmin = std::min(l[0], std::min(l[1], l[2]));
  lmax = std::max(l[0], std::max(l[1], l[2]));
  lmid = std::max(std::min(l[0], l[1]), std::min(std::max(l[0], l[1]), l[2]));
}

// cos of the largest angle of a triangle from its three squared edge lengths
// (law of cosines: the angle between the two shorter edges, opposite the
// longest). The one formula the refinement's criteria, relocation, smoothing
// and the final statistics all use, so that they agree bit for bit on
// whether a triangle meets a maximum angle bound beta: it does when this is
// at least cos(beta).
inline double largestAngleCosOfSquaredEdges(const double* l)
{
  double lmin, lmid, lmax;
  sortSquaredEdges(l, lmin, lmid, lmax);
  return angleCosFromSquaredEdges(lmin, lmid, lmax);
}

// cos of the largest angle of triangle abc, and which corner holds it (0: a,
// 1: b, 2: c; the one opposite the longest edge).
inline double largestAngleCos(const double* a, const double* b, const double* c, int& corner)
{
  const double opposite[3] = { squaredDistance(b, c), squaredDistance(c, a), squaredDistance(a, b) };
  corner = opposite[0] >= opposite[1] ? (opposite[0] >= opposite[2] ? 0 : 2) : (opposite[1] >= opposite[2] ? 1 : 2);
  return largestAngleCosOfSquaredEdges(opposite);
}

// cos of a maximum angle bound in degrees (MeshOptions::maxAngleDegrees): a
// triangle meets it when largestAngleCos is at least this; -2, below every
// cosine, when the bound is off (0 or >= 180 degrees). Less a hair (1e-12,
// about 6e-11 degrees; the verifier allows 1e-9): a right angle of exact
// coordinates has the cosine 0 exactly, below cos(90 degrees) = 6.1e-17 in
// doubles, and must meet a bound of 90 (non-obtuse meshes), as must the
// rounding noise of a cosine near 0 (a few 1e-16).
inline double maxAngleBoundCos(double maxAngleDegrees)
{
  return maxAngleDegrees > 0.0 && maxAngleDegrees < 180.0 ? std::cos(maxAngleDegrees * kPi / 180.0) - 1e-12 : -2.0;
}

inline int orientation(const double* a, const double* b, const double* c)
{
  const double left = (a[0] - c[0]) * (b[1] - c[1]);
  const double right = (a[1] - c[1]) * (b[0] - c[0]);
  const double det = left - right;
  const double sum = std::fabs(left) + std::fabs(right);
  const double bound = detail::kOrientationBound * sum;
  if (sum >= detail::kTinyTerms) // else products may have underflowed
  {
    if (det > bound)
    {
      return 1;
    }
    if (-det > bound)
    {
      return -1;
    }
  }
  return detail::orientationExact(a, b, c);
}

inline int inCircle(const double* a, const double* b, const double* c, const double* d)
{
  // Translate so d is the origin: the circle test becomes the sign of a 3x3
  // determinant of the lifted points (x, y, x^2 + y^2).
  const double adx = a[0] - d[0], ady = a[1] - d[1];
  const double bdx = b[0] - d[0], bdy = b[1] - d[1];
  const double cdx = c[0] - d[0], cdy = c[1] - d[1];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det =
    alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double bcPair = std::fabs(bdxcdy) + std::fabs(cdxbdy);
  const double caPair = std::fabs(cdxady) + std::fabs(adxcdy);
  const double abPair = std::fabs(adxbdy) + std::fabs(bdxady);
  const double permanent = bcPair * alift + caPair * blift + abPair * clift;
  const double bound = detail::kInCircleBound * permanent;
  if (permanent >= ((alift + blift + clift) + 4.0) * detail::kTinyTerms) // else products may have underflowed
  {
    if (det > bound)
    {
      return 1;
    }
    if (-det > bound)
    {
      return -1;
    }
  }
  return detail::inCircleExact(a, b, c, d);
}

// The crossing point of the lines uw and xy,
// X = u + t (w - u) with t = area(x, y, u) / (area(x, y, u) - area(x, y, w)),
// evaluated exactly (a quotient of expansions, Predicates.cxx) and rounded to
// doubles: each coordinate is the double nearest the true crossing's
// (correctly rounded, ties to even; a coordinate beyond the largest double
// is infinite). Only segment
// crossings of the input need it, so its cost does not matter; evaluated in
// floating point, t loses all its digits when the segments meet at a tiny
// angle and the "crossing" lands far along the segment.
// Returns false, and leaves out alone, when the lines are parallel.
inline bool lineIntersection(const double* u, const double* w, const double* x, const double* y, double* out)
{
  return detail::lineIntersectionExact(u, w, x, y, out);
}

} // namespace ruppert
