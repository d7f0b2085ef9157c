// QualityBounds.h — the bounds a triangle of the mesh is judged by.
//
// The refiner makes them hold (RefinementSettings, Refinement.h), smoothing
// keeps them while it moves points (SmoothingSettings, Smoothing.h) and the
// size estimate counts the triangles they ask for before refinement starts
// (estimateMesh, MeshEstimate.h). All three take this one struct, so they
// cannot disagree on what a bound is; each applies it its own way (the
// refiner exactly, smoothing with small margins, the estimate on the low
// side). Lengths and areas are in the triangulation's units: the input scaled
// by a power of two (RuppertMesher.cxx's MeshingRun), so exactly.
//
// A triangle is bad when it is
//   * skinny: its smallest angle is below alpha = minAngleDegrees. By the law
//     of sines the shortest edge is 2 R sin(smallest angle) for circumradius
//     R, so  smallest angle < alpha  <=>  R / shortest edge > 1 / (2 sin alpha):
//     the refiner compares Predicates.h's radiusEdgeRatioSquared with
//     1 / (4 sin^2 alpha), no trigonometry per triangle;
//   * too obtuse: its largest angle is above beta = maxAngleDegrees, that is
//     its largestAngleCos is below cos(beta) (Predicates.h's maxAngleBoundCos,
//     -2, below every cosine, when the bound is off);
//   * oversized: its area is above the smaller of maxArea and its region's
//     own bound (RegionInfo::maxArea, Domain.h), its longest edge is above
//     maxEdgeLength, its longest edge is above the size field at its
//     centroid, or its area is above the area field at its centroid.
// Each bound is off when zero (or negative, a null field, no regions).
#pragma once

#include "Domain.h" // RegionInfo: each region's attribute and area bound

#include <cstdint>
#include <functional>
#include <vector>

namespace ruppert
{

struct QualityBounds
{
  double minAngleDegrees = 0.0; // alpha; 0: no minimum angle bound
  double maxAngleDegrees = 0.0; // beta; 0 or >= 180: no maximum angle bound
  double maxArea = 0.0;         // <= 0: off
  double maxEdgeLength = 0.0;   // longest edge; <= 0: off
  // Longest edge wanted at a point (MeshOptions::sizeField, scaled by
  // MeshingRun); <= 0 there: no bound; null: none.
  std::function<double(double, double)> sizeField;
  // Largest area wanted for a triangle with its centroid at a point
  // (MeshOptions::areaField, scaled by MeshingRun); <= 0 or NaN there: no
  // bound; null: none. Combined with areaBoundIn by areaBoundAt.
  std::function<double(double, double)> areaField;
  // Per region index (Triangulation::region), its area bound; null: none.
  const std::vector<RegionInfo>* regions = nullptr;

  // The area bound of a triangle in `region`: the smaller of maxArea and the
  // region's own, each off when <= 0; <= 0: no area bound. The refiner's
  // criteria, relocation, smoothing and the estimate all ask this.
  double areaBoundIn(std::uint32_t region) const
  {
    double limit = maxArea;
    if (regions != nullptr)
    {
      const double regionArea = (*regions)[region].maxArea;
      if (regionArea > 0.0 && (limit <= 0.0 || regionArea < limit))
      {
        limit = regionArea;
      }
    }
    return limit;
  }

  // The area bound of a triangle in `region` with its centroid at (x, y):
  // the smaller of areaBoundIn(region) and the area field there (each off
  // when <= 0); <= 0: no area bound.
  double areaBoundAt(std::uint32_t region, double x, double y) const
  {
    double limit = areaBoundIn(region);
    if (areaField)
    {
      const double wanted = areaField(x, y);
      if (wanted > 0.0 && (limit <= 0.0 || wanted < limit))
      {
        limit = wanted;
      }
    }
    return limit;
  }
};

} // namespace ruppert
