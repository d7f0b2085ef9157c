// Predicates.cxx — exact fallbacks for the filtered predicates in Predicates.h.
//
// Reached only when the double-precision determinant is within its error bound
// of zero. CGAL's Exact_predicates_inexact_constructions_kernel evaluates the
// same determinants with interval arithmetic and then exact rationals.
#include "Predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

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

} // namespace detail
} // namespace ruppert
