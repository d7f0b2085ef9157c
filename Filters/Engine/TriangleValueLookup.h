// TriangleValueLookup.h — a value per triangle of a triangle mesh, looked up
// by point. Not used by the engine itself: its callers build
// MeshOptions::areaField with it (python/Binding.cxx for ruppertmesh's
// per-triangle area bounds, vtkRuppertMeshFilter for AreaArrayName on mesh
// input), so it lives beside the engine both link.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ruppert
{

// A per-triangle value looked up by point: the value of the triangle of a
// triangulation holding the point (MeshOptions::areaField for per-triangle
// area bounds: Triangle's -ra in ruppertmesh, AreaArrayName on the filter's
// mesh input). Copies what it needs; const and without
// mutable state, so several threads may query it at once. Either
// orientation of a triangle will do. A uniform grid of
// about one cell per triangle lists the triangles whose bounding box meets
// each cell; a query tests its cell's triangles. A point on an edge or
// vertex shared by triangles takes the smallest of their values (every
// triangle holding it is satisfied), a point in none (outside, or rounding
// at the boundary) the value of the triangle of its cell it is least outside
// of, or of the whole triangulation's when its cell lists none.
class TriangleValueLookup
{
public:
  TriangleValueLookup(const double* points, std::size_t pointCount, const std::uint32_t* triangles,
    std::size_t triangleCount, const double* values);
  double operator()(double x, double y) const;

private:
  std::size_t cellOf(double v, double low, double inverse, std::size_t count) const;
  double leastOutside(const double* q, const std::uint32_t* begin, const std::uint32_t* end) const;

  std::vector<double> corners_;          // 6 per triangle: its corners' x, y
  std::vector<double> values_;           // per triangle
  std::vector<std::uint32_t> cellStart_; // per cell + 1: where its triangles start in cellTriangles_
  std::vector<std::uint32_t> cellTriangles_;
  double low_[2] = { 0.0, 0.0 };
  double inverse_[2] = { 0.0, 0.0 }; // cells per unit length
  std::size_t cells_[2] = { 0, 0 };
};

} // namespace ruppert
