// Predicates.cxx — exact fallbacks for the filtered predicates in Predicates.h.
//
// Reached only when the double-precision determinant is within its error bound
// of zero. Each determinant is evaluated again, exactly, in the expansion
// arithmetic of ExactArithmetic.h: the coordinate differences are exact as
// two-component expansions, and the products and sums of those are exact, so
// the sign of the result is the sign of the true determinant.
//
// Exponent range. Expansions are exact only while no component overflows and
// no Two-Product underflows (ExactArithmetic.h). Both are secured by scaling
// the query's coordinates by one power of two 2^k first (k = 0 when they are
// already in range, as the engine's are); that is exact, and
// it multiplies a degree-d determinant by 2^(d k), which keeps its sign (and a
// crossing point, degree 1, is scaled back exactly). Let every nonzero
// coordinate lie below 2^(high + 1) and be a multiple of 2^low (low: the
// exponent of its ulp). Every component of every expansion of degree j is then
// a multiple of 2^(j (low + k)), and below 2^(j (high + k + 2) + a few), so
// with k chosen to put high + k at a ceiling that leaves room for the largest
// products, the evaluation is exact as long as d (low + k) >= -1074. That
// holds when the query spans fewer than about 1000 / d binades between its
// largest coordinate and the ulp of its smallest nonzero one (500 for
// orientation, 250 for in-circle, 330 for a crossing): for points of any one
// scale from 2^-1074 to 2^1023, and in the engine, whose coordinates are
// scaled to order 1, unless an input holds values like 1e-200 beside 1. A
// query that spans more is answered by WideRangePredicates.h, in exact
// integers of any length: slower, and not met by ordinary inputs.
#include "Predicates.h"

#include "ExactArithmetic.h"
#include "WideRangePredicates.h"
#include "NearestDouble.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>

namespace ruppert
{
namespace detail
{
namespace
{
using exact::Expansion;
using exact::difference;

// The binary exponents that bound a query's nonzero coordinates: each lies
// below 2^(high + 1) and is a multiple of 2^low. Read from the bits (this is
// on every exact call; std::ilogb is a library call).
struct ExponentRange
{
  int high = INT_MIN;
  int low = INT_MAX;

  void add(double v)
  {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    const int biased = int((bits >> 52) & 0x7ff);
    if ((bits << 1) == 0)
    {
      return; // +-0
    }
    // Normal: v = 1.f 2^(biased - 1023), a multiple of its ulp 2^(biased - 1075).
    // Subnormal (biased 0): below 2^-1022, a multiple of 2^-1074.
    const int e = biased == 0 ? -1023 : biased - 1023;
    high = std::max(high, e);
    low = std::min(low, biased == 0 ? -1074 : e - 52);
  }
  bool empty() const { return high == INT_MIN; }
};

// The power of two 2^k to scale the query by, and whether a degree-d
// evaluation is then exact: d (low + k) >= -1074 with high + k <= ceiling.
// No scaling (k = 0) when the query is already in range, as the engine's
// coordinates of order 1 are; else the largest coordinate is put just under
// 2^(ceiling + 1).
struct Scaling
{
  int k = 0;
  bool exact = false;
};

Scaling chooseScaling(const ExponentRange& range, int ceiling, int degree)
{
  Scaling s;
  if (range.high <= ceiling && degree * range.low >= -1074)
  {
    s.exact = true;
    return s;
  }
  s.k = ceiling - range.high;
  s.exact = degree * (range.low + s.k) >= -1074;
  return s;
}

struct ScaledPoint
{
  double x, y;
};

ScaledPoint scaled(const double* p, int k)
{
  if (k == 0)
  {
    return { p[0], p[1] };
  }
  return { std::ldexp(p[0], k), std::ldexp(p[1], k) };
}

// Ceilings: coordinates below 2^(ceiling + 1), so differences below
// 2^(ceiling + 2). Orientation: two products of differences, below 2^1009.
// In-circle: lifts and cross products below 2^505, their products below
// 2^1010, three of them below 2^1012. Crossing: areas below 2^5, numerators
// (area times coordinate) below 2^7, and a quotient of at most 2^7 over the
// smallest nonzero denominator, 2^-716, fits too.
constexpr int kOrientationCeiling = 500;
constexpr int kInCircleCeiling = 250;
constexpr int kCrossingCeiling = 0;

// a * b exactly, as an expansion of two components (no underflow: the
// caller's range check).
Expansion<2> exactProduct(double a, double b)
{
  Expansion<2> p;
  double product, error;
  exact::twoProduct(a, b, product, error);
  if (error != 0.0)
  {
    p.component[p.size++] = error;
  }
  if (product != 0.0)
  {
    p.component[p.size++] = product;
  }
  return p;
}

// Twice the signed area of abc, exactly: (a - c) x (b - c).
Expansion<16> exactArea2(const ScaledPoint& a, const ScaledPoint& b, const ScaledPoint& c)
{
  const Expansion<2> acx = difference(a.x, c.x), acy = difference(a.y, c.y);
  const Expansion<2> bcx = difference(b.x, c.x), bcy = difference(b.y, c.y);
  return acx * bcy - acy * bcx;
}

int signOf(double v)
{
  return (v > 0.0) - (v < 0.0);
}

} // namespace

int orientationExact(const double* a, const double* b, const double* c)
{
  // The determinant is left - right, left = (a.x - c.x)(b.y - c.y) and right
  // = (a.y - c.y)(b.x - c.x). The sign of each term is known exactly from
  // comparisons (a difference of doubles rounds to zero only when they are
  // equal, and never changes sign): when a term is zero, or the two have
  // opposite signs, that decides, with no magnitudes. Collinear points on an
  // axis-parallel line, the common case here, end at this step.
  const int left = signOf(a[0] - c[0]) * signOf(b[1] - c[1]);
  const int right = signOf(a[1] - c[1]) * signOf(b[0] - c[0]);
  if (left != right || left == 0)
  {
    return left != 0 ? left : -right;
  }
  ExponentRange range;
  for (const double* p : { a, b, c })
  {
    range.add(p[0]);
    range.add(p[1]);
  }
  if (range.empty())
  {
    return 0; // three points at the origin
  }
  const Scaling s = chooseScaling(range, kOrientationCeiling, 2);
  if (!s.exact)
  {
    return wideOrientation(a, b, c);
  }
  if (s.k == 0)
  {
    // Nearby points (a split point and its segment's ends, mostly): the four
    // differences are exact doubles, and the two products are then exact
    // as two doubles each (no underflow: the range check above).
    double acx, acy, bcx, bcy, tail[4];
    exact::twoSum(a[0], -c[0], acx, tail[0]);
    exact::twoSum(a[1], -c[1], acy, tail[1]);
    exact::twoSum(b[0], -c[0], bcx, tail[2]);
    exact::twoSum(b[1], -c[1], bcy, tail[3]);
    if (tail[0] == 0.0 && tail[1] == 0.0 && tail[2] == 0.0 && tail[3] == 0.0)
    {
      return (exactProduct(acx, bcy) - exactProduct(acy, bcx)).sign();
    }
  }
  return exactArea2(scaled(a, s.k), scaled(b, s.k), scaled(c, s.k)).sign();
}

int inCircleExact(const double* a, const double* b, const double* c, const double* d)
{
  ExponentRange range;
  for (const double* p : { a, b, c, d })
  {
    range.add(p[0]);
    range.add(p[1]);
  }
  if (range.empty())
  {
    return 0;
  }
  const Scaling s = chooseScaling(range, kInCircleCeiling, 4);
  if (!s.exact)
  {
    return wideInCircle(a, b, c, d);
  }
  // Translated so d is the origin, the lifted points (x, y, x^2 + y^2) of a,
  // b, c span a parallelepiped whose signed volume is the in-circle
  // determinant: sum over the cyclic (p, q, r) of lift(p) * cross(q, r).
  const ScaledPoint sa = scaled(a, s.k), sb = scaled(b, s.k), sc = scaled(c, s.k), sd = scaled(d, s.k);
  const Expansion<2> adx = difference(sa.x, sd.x), ady = difference(sa.y, sd.y);
  const Expansion<2> bdx = difference(sb.x, sd.x), bdy = difference(sb.y, sd.y);
  const Expansion<2> cdx = difference(sc.x, sd.x), cdy = difference(sc.y, sd.y);
  const Expansion<16> alift = adx * adx + ady * ady;
  const Expansion<16> blift = bdx * bdx + bdy * bdy;
  const Expansion<16> clift = cdx * cdx + cdy * cdy;
  const Expansion<16> bcCross = bdx * cdy - cdx * bdy;
  const Expansion<16> caCross = cdx * ady - adx * cdy;
  const Expansion<16> abCross = adx * bdy - bdx * ady;
  return (alift * bcCross + blift * caCross + clift * abCross).sign();
}

namespace
{
// The crossing's coordinate in the scaled frame is the exact quotient
// numerator / denominator; its value in the caller's frame is that times
// 2^-k. RoundedQuotient finds the double nearest it (ties to even) by
// testing, exactly, on which side of the midpoint between two adjacent
// doubles the quotient lies.
struct RoundedQuotient
{
  const Expansion<64>& numerator;
  const Expansion<32>& denominator;
  int k;

  // Sign of quotient - (lo + hi) / 2 for adjacent doubles lo < hi of the
  // caller's frame. The midpoint m is taken to the scaled frame and the whole
  // comparison by a further 2^s so that both sides are of order one:
  //   sign(numerator 2^s - denominator m 2^(k + s)) sign(denominator).
  // m 2^(k + s) = lo 2^(k + s) + (hi - lo) 2^(k + s - 1), both exact
  // (hi - lo is one ulp, exact; the scaled values are normal doubles), and
  // with s >= 0 the numerator is only scaled up, so nothing is lost.
  int sideOfMidpoint(double lo, double hi) const
  {
    const double larger = std::max(std::fabs(lo), std::fabs(hi));
    const int t = -std::ilogb(larger);
    const int u = std::max(k, t);
    const int s = u - k;
    double sum, error;
    exact::twoSum(std::ldexp(lo, u), std::ldexp(hi - lo, u - 1), sum, error);
    Expansion<2> midpoint;
    if (error != 0.0)
    {
      midpoint.component[midpoint.size++] = error;
    }
    if (sum != 0.0)
    {
      midpoint.component[midpoint.size++] = sum;
    }
    Expansion<64> lifted = numerator;
    for (int i = 0; i < lifted.size; ++i)
    {
      lifted.component[i] = std::ldexp(lifted.component[i], s);
    }
    return (lifted - denominator * midpoint).sign() * denominator.sign();
  }

  double operator()() const
  {
    if (numerator.sign() == 0)
    {
      return 0.0;
    }
    // A first guess within a few ulps: the two estimates divided with their
    // exponents apart, so that neither the quotient in the scaled frame nor
    // its value in the caller's frame under- or overflows before ldexp
    // rounds it into range.
    int en = 0, ed = 0;
    const double mn = std::frexp(numerator.estimate(), &en);
    const double md = std::frexp(denominator.estimate(), &ed);
    double q = std::ldexp(mn / md, en - ed - k);
    if (std::isinf(q))
    {
      return q; // the crossing lies beyond the largest double
    }
    // Walk to the nearest double: a few steps at most (NearestDouble.h).
    return nearestDouble(q, [this](double lo, double hi) { return sideOfMidpoint(lo, hi); });
  }
};
} // namespace

bool lineIntersectionExact(const double* u, const double* w, const double* x, const double* y, double* out)
{
  ExponentRange range;
  for (const double* p : { u, w, x, y })
  {
    range.add(p[0]);
    range.add(p[1]);
  }
  if (range.empty())
  {
    return false; // four points at the origin: no line at all
  }
  const Scaling s = chooseScaling(range, kCrossingCeiling, 3);
  if (!s.exact)
  {
    return wideLineIntersection(u, w, x, y, out);
  }
  // With au = area(x, y, u) and aw = area(x, y, w) (twice the signed areas),
  // the crossing u + t (w - u), t = au / (au - aw), is
  //   X = (au w - aw u) / (au - aw),
  // a quotient of exact expansions: numerators of degree 3, denominator of
  // degree 2 (zero exactly when the lines are parallel or u == w).
  const ScaledPoint su = scaled(u, s.k), sw = scaled(w, s.k), sx = scaled(x, s.k), sy = scaled(y, s.k);
  const Expansion<16> au = exactArea2(sx, sy, su);
  const Expansion<16> aw = exactArea2(sx, sy, sw);
  const Expansion<32> denominator = au - aw;
  if (denominator.sign() == 0)
  {
    return false;
  }
  const Expansion<64> numeratorX = au * sw.x - aw * su.x;
  const Expansion<64> numeratorY = au * sw.y - aw * su.y;
  out[0] = RoundedQuotient{ numeratorX, denominator, s.k }();
  out[1] = RoundedQuotient{ numeratorY, denominator, s.k }();
  return true;
}

} // namespace detail
} // namespace ruppert
