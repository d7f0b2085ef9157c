// Predicates.cxx — exact fallbacks for the filtered predicates in Predicates.h.
//
// Reached only when the double-precision determinant is within its error bound
// of zero. CGAL's Exact_predicates_inexact_constructions_kernel evaluates the
// same determinants with interval arithmetic and then exact rationals.
#include "Predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>

namespace ruppert
{
namespace detail
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;

int toSign(CGAL::Sign s)
{
  return s == CGAL::POSITIVE ? 1 : (s == CGAL::NEGATIVE ? -1 : 0);
}
} // namespace

int orientationExact(const double* a, const double* b, const double* c)
{
  static const Kernel::Orientation_2 orient = Kernel().orientation_2_object();
  return toSign(orient(Point(a[0], a[1]), Point(b[0], b[1]), Point(c[0], c[1])));
}

int inCircleExact(const double* a, const double* b, const double* c, const double* d)
{
  // Side_of_oriented_circle_2 is positive when d is inside the circle of a
  // counter-clockwise abc, matching inCircle().
  static const Kernel::Side_of_oriented_circle_2 side =
    Kernel().side_of_oriented_circle_2_object();
  return toSign(
    side(Point(a[0], a[1]), Point(b[0], b[1]), Point(c[0], c[1]), Point(d[0], d[1])));
}

bool lineIntersectionExact(const double* u, const double* w, const double* x, const double* y, double* out)
{
  using Q = CGAL::Exact_rational;
  auto area2 = [](const double* a, const double* b, const double* c) -> Q {
    return (Q(a[0]) - Q(c[0])) * (Q(b[1]) - Q(c[1])) - (Q(a[1]) - Q(c[1])) * (Q(b[0]) - Q(c[0]));
  };
  const Q au = area2(x, y, u);
  const Q aw = area2(x, y, w);
  if (au == aw)
  {
    return false; // parallel (or u == w)
  }
  const Q t = au / (au - aw);
  const Q px = Q(u[0]) + t * (Q(w[0]) - Q(u[0]));
  const Q py = Q(u[1]) + t * (Q(w[1]) - Q(u[1]));
  out[0] = CGAL::to_double(px);
  out[1] = CGAL::to_double(py);
  return true;
}

} // namespace detail
} // namespace ruppert
