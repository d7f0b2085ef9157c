// vtkRuppertTriangleQuality.cxx — see the header for the formulas.
#include "vtkRuppertTriangleQuality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace vtkRuppertTriangleQuality
{

namespace
{

constexpr double kPi = 3.14159265358979323846;
constexpr double kHalfPi = kPi / 2.0;

// atan(k / 16) for k = 0, ..., 16, from std::atan once.
std::array<double, 17> sixteenthsTable()
{
  std::array<double, 17> table{};
  for (int k = 0; k <= 16; ++k)
  {
    table[static_cast<std::size_t>(k)] = std::atan(k / 16.0);
  }
  return table;
}
const std::array<double, 17> kAtanOfSixteenths = sixteenthsTable();

// The angle in degrees at corner i of (corner[0], corner[1], corner[2]), as
// atan2(|u x v|, u . v) for the edge vectors u, v leaving it (computed as the
// arctangent of the ratio where u . v != 0: a third of atan2's time).
// twiceArea becomes at least |u x v|.
double angleAtCorner(const double* const corner[3], int i, double& twiceArea)
{
  const double* p = corner[i];
  const double* q = corner[(i + 1) % 3];
  const double* r = corner[(i + 2) % 3];
  const double ux = q[0] - p[0], uy = q[1] - p[1];
  const double vx = r[0] - p[0], vy = r[1] - p[1];
  const double cross = std::abs(ux * vy - uy * vx);
  const double dot = ux * vx + uy * vy;
  twiceArea = std::max(twiceArea, cross);
  const double radians = dot > 0.0 ? arctangent(cross / dot)
    : (dot < 0.0 ? kPi - arctangent(cross / -dot) : std::atan2(cross, dot));
  return radians * (180.0 / kPi);
}

TriangleQuality measureTriangleAnyScale(const double* a, const double* b, const double* c)
{
  const double* const corner[3] = { a, b, c };
  double angle[3];
  double edgeLength[3]; // edgeLength[i]: the edge opposite corner i
  double twiceArea = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    angle[i] = angleAtCorner(corner, i, twiceArea);
    const double* q = corner[(i + 1) % 3];
    const double* r = corner[(i + 2) % 3];
    edgeLength[i] = std::hypot(r[0] - q[0], r[1] - q[1]);
  }
  TriangleQuality quality;
  quality.minAngle = std::min({ angle[0], angle[1], angle[2] });
  quality.maxAngle = std::max({ angle[0], angle[1], angle[2] });
  quality.area = 0.5 * twiceArea;
  const double shortest = std::min({ edgeLength[0], edgeLength[1], edgeLength[2] });
  const double circumradius = edgeLength[0] * edgeLength[1] * edgeLength[2] / (2.0 * twiceArea);
  quality.radiusEdgeRatio =
    (twiceArea > 0.0 && shortest > 0.0) ? circumradius / shortest : std::numeric_limits<double>::infinity();
  return quality;
}

// atan(y) for 0 <= y <= 1 (arctangent's second and third steps, below).
inline double arctangentUpToOne(double y)
{
  const int k = static_cast<int>(y * 16.0 + 0.5);
  const double c = k * (1.0 / 16.0);
  const double r = (y - c) / (1.0 + y * c);
  const double z = r * r;
  const double series =
    r + r * z * (-1.0 / 3.0 + z * (1.0 / 5.0 + z * (-1.0 / 7.0 + z * (1.0 / 9.0 + z * (-1.0 / 11.0)))));
  return kAtanOfSixteenths[static_cast<std::size_t>(k)] + series;
}

// The angle in degrees between the edges at a corner, from cross = |u x v|
// and dot = u . v, as atan2(cross, dot) is: the acute angle between the
// line of u and v (atan of cross / |dot|, taken as the smaller over the
// larger, one division), or its supplement when dot < 0.
inline double angleOf(double cross, double dot)
{
  if (std::isnan(cross) || std::isnan(dot))
  {
    return std::atan2(cross, dot) * (180.0 / kPi);
  }
  const double along = std::abs(dot);
  double acute = 0.0; // both zero: a degenerate corner, 0 as atan2 gives
  if (along >= cross && along > 0.0)
  {
    acute = arctangentUpToOne(cross / along);
  }
  else if (cross > along)
  {
    acute = kHalfPi - arctangentUpToOne(along / cross);
  }
  return (dot < 0.0 ? kPi - acute : acute) * (180.0 / kPi);
}

// The same measures with two arctangents instead of three and no hypot: the
// smallest angle is the one opposite the shortest edge, the largest the one
// opposite the longest; |u x v| is the same at every corner (twice the
// area), and R / shortest edge = (product of the two other edges) / (2 |u x v|).
// Squared edge lengths are used directly while they can neither overflow nor
// underflow; other triangles take the hypot path above.
inline TriangleQuality measure(const double* a, const double* b, const double* c)
{
  // Edge i is opposite corner i, from corner i + 1 to corner i + 2; the
  // edges leaving corner i are edge i + 2 and minus edge i + 1.
  const double ex[3] = { c[0] - b[0], a[0] - c[0], b[0] - a[0] };
  const double ey[3] = { c[1] - b[1], a[1] - c[1], b[1] - a[1] };
  double lengthSquared[3];
  for (int i = 0; i < 3; ++i)
  {
    lengthSquared[i] = ex[i] * ex[i] + ey[i] * ey[i];
  }
  int shortest = 0, longest = 0;
  for (int i = 1; i < 3; ++i)
  {
    shortest = lengthSquared[i] < lengthSquared[shortest] ? i : shortest;
    longest = lengthSquared[i] > lengthSquared[longest] ? i : longest;
  }
  if (!(lengthSquared[shortest] > 1e-280) || !(lengthSquared[longest] < 1e280))
  {
    return measureTriangleAnyScale(a, b, c);
  }
  constexpr int kNext[3] = { 1, 2, 0 };
  constexpr int kAfterNext[3] = { 2, 0, 1 };
  const double twiceArea = std::abs(ex[1] * ey[2] - ey[1] * ex[2]);
  auto dotAt = [&](int i) {
    return -(ex[kNext[i]] * ex[kAfterNext[i]] + ey[kNext[i]] * ey[kAfterNext[i]]);
  };
  TriangleQuality quality;
  quality.minAngle = angleOf(twiceArea, dotAt(shortest));
  quality.maxAngle = longest == shortest ? quality.minAngle : angleOf(twiceArea, dotAt(longest));
  quality.area = 0.5 * twiceArea;
  const double others = std::sqrt(lengthSquared[kNext[shortest]]) * std::sqrt(lengthSquared[kAfterNext[shortest]]);
  quality.radiusEdgeRatio =
    twiceArea > 0.0 ? others / (2.0 * twiceArea) : std::numeric_limits<double>::infinity();
  return quality;
}

// Corner ids as indices into the (x, y) pairs.
template <typename Id>
void measureAll(const Id* corners, vtkIdType count, const double* points, const Measures& out)
{
  // Vertices are numbered in creation order and triangles come in the
  // engine's slot order, so the corners' points are scattered through
  // `points`: those of the triangle kAhead further on are asked for while
  // this one is measured.
  constexpr vtkIdType kAhead = 8;
  for (vtkIdType t = 0; t < count; ++t)
  {
#if defined(__GNUC__)
    if (t + kAhead < count)
    {
      for (int k = 0; k < 3; ++k)
      {
        __builtin_prefetch(points + 2 * static_cast<std::size_t>(corners[3 * (t + kAhead) + k]));
      }
    }
#endif
    const Id* c = corners + 3 * t;
    const TriangleQuality quality = measure(points + 2 * static_cast<std::size_t>(c[0]),
      points + 2 * static_cast<std::size_t>(c[1]), points + 2 * static_cast<std::size_t>(c[2]));
    out.minAngle[t] = quality.minAngle;
    out.maxAngle[t] = quality.maxAngle;
    out.area[t] = quality.area;
    out.radiusEdgeRatio[t] = quality.radiusEdgeRatio;
  }
}

} // namespace

// The arctangent in three steps, each exact or within an ulp or two:
//   * x > 1 is taken as pi/2 - atan(1/x), so that y is in [0, 1];
//   * c = k/16 is the sixteenth nearest y, and atan(y) = atan(c) + atan(r)
//     with r = (y - c) / (1 + y c) (the tangent subtraction formula), where
//     |r| <= 1/32 and y - c is exact (Sterbenz: c/2 <= y <= 2c for k > 0);
//   * atan(r) = r - r^3/3 + r^5/5 - ..., alternating with r^2 <= 2^-10: the
//     first term left out, r^13/13, is below 2^-63 r.
// So the error is that of the table (half an ulp), of r (two ulps of r,
// which is at most the result's size) and of the two last additions.
double arctangent(double x)
{
  if (!(x >= 0.0))
  {
    return std::atan(x);
  }
  return x > 1.0 ? kHalfPi - arctangentUpToOne(1.0 / x) : arctangentUpToOne(x);
}

TriangleQuality measureTriangle(const double* a, const double* b, const double* c)
{
  return measure(a, b, c);
}

void measureTriangles(const vtkTypeInt32* corners, vtkIdType count, const double* points, const Measures& out)
{
  measureAll(corners, count, points, out);
}

void measureTriangles(const vtkTypeInt64* corners, vtkIdType count, const double* points, const Measures& out)
{
  measureAll(corners, count, points, out);
}

} // namespace vtkRuppertTriangleQuality
