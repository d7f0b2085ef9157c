// ResolutionLimit.cxx — how short a subsegment, or how small a circumradius,
// refinement still splits (Refiner, Refinement.h; the refusals counted as
// RefusalCause::ResolutionLimit).
//
// MeshingRun (RuppertMesher.cxx) sets the limit from the input's size: 2^-40
// of its span, which ends every cascade an unreachable angle bound starts,
// and 2^-46, 64 to 128 units in the last place of the scaled coordinates
// (magnitudes in [1/2, 1)). Both are far below any feature of an ordinary
// input. Not of every input: two input points 1e-11 apart at coordinates near
// 700 (issue 23: about 88 ulps, a span of 150) are 2^-46 of the span apart,
// below both terms, and every split near them was refused, leaving slivers of
// 4 degrees that Triangle, which has no such limit, meshes at 30. The double
// grid has room there: the midpoint of two doubles 88 ulps apart is 44 ulps
// from each, and the triangles of a graded mesh around them need a few
// halvings more.
//
// So the limit is fitted to the input's own smallest feature f (below):
// lowered to f / 2^10 where that is smaller, but never below 2^-50, 8 ulps of
// the largest coordinates, where the double grid truly runs out of room (a
// rounded split point an ulp from where it should be turns angles by
// 1/8 radian). An input whose features are all above 2^-30 of its span (and
// above 2^-36, so above 16 ulps' worth of limit) keeps its limit exactly, and
// so its mesh.
#include "Refinement.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>

namespace ruppert
{

double Refiner::smallestInputFeature() const
{
  // Before refinement every vertex is the input's (or a crossing of two
  // segments). Its local feature size (Ruppert) at a vertex is at most the
  // distance to the nearest other vertex, or to the nearest segment it is not
  // on. The nearest vertex is joined to it by an edge of the (constrained)
  // Delaunay triangulation, or else a segment passes between them, nearer;
  // a segment near a vertex shows as a triangle on a subsegment whose apex
  // is near it: its altitude 2 area / |subsegment|. The angle two segments of
  // one vertex make is not a feature (their triangle's altitude is small only
  // because the angle is): only apexes joined to the subsegment by two
  // unconstrained edges count.
  double smallest = HUGE_VAL;
  for (std::uint32_t t = 0; t < mesh_.triangleSlots(); ++t)
  {
    if (!mesh_.isAlive(t))
    {
      continue;
    }
    for (std::uint32_t k = 0; k < 3; ++k)
    {
      const std::uint32_t e = 3 * t + k;
      const double* a = mesh_.point(mesh_.origin(e));
      const double* b = mesh_.point(mesh_.destination(e));
      const double length2 = squaredDistance(a, b);
      smallest = std::min(smallest, length2);
      if (mesh_.isConstrained(e) && !mesh_.isConstrained(nextEdge(e)) && !mesh_.isConstrained(prevEdge(e)) &&
        length2 > 0.0)
      {
        const double cross = signedArea2(a, b, mesh_.point(mesh_.apex(e)));
        smallest = std::min(smallest, cross * cross / length2);
      }
    }
  }
  return std::sqrt(smallest);
}

void Refiner::fitResolutionLimitToInput()
{
  const double feature = smallestInputFeature();
  const double fitted = std::max(std::ldexp(1.0, -50), std::ldexp(feature, -10));
  settings_.resolutionLimit = std::min(settings_.resolutionLimit, fitted);
}

} // namespace ruppert
