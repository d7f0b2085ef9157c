// TriangleValueLookup.h — a value per triangle of a triangle mesh, and the
// triangle holding a point with its barycentric weights, looked up by point.
// Not used by the engine itself: its callers build MeshOptions::areaField
// with it (python/Binding.cxx for ruppertmesh's per-triangle area bounds,
// vtkRuppertMeshFilter for AreaArrayName on mesh input) and the filter
// carries the fields of a mesh input with locate(), so it lives beside the
// engine both link.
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
  // `points`: x, y per point; `triangles`: three point ids each; `values`:
  // one per triangle, or null (locate() only; operator() is then 0).
  TriangleValueLookup(const double* points, std::size_t pointCount, const std::uint32_t* triangles,
    std::size_t triangleCount, const double* values);
  double operator()(double x, double y) const;

  // The triangle holding a point (the first of several on their common
  // boundary), or the one least outside of as operator() takes it (inside
  // false), and the point's barycentric weights in it for its corners in
  // the order given, clamped to the triangle. triangle -1: no triangles.
  struct Location
  {
    std::int64_t triangle = -1;
    double weights[3] = { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 };
    bool inside = false;
  };
  Location locate(double x, double y) const;

private:
  std::size_t cellOf(double v, double low, double inverse, std::size_t count) const;
  // The cell's triangles [begin, end) for (x, y).
  void cellTriangles(double x, double y, const std::uint32_t*& begin, const std::uint32_t*& end) const;
  // How far inside triangle t the point q is: its smallest barycentric weight.
  double insideness(const double* q, std::uint32_t t) const;
  // The triangle of [begin, end), or of all when the range is empty, that q
  // is least outside of.
  std::uint32_t leastOutside(const double* q, const std::uint32_t* begin, const std::uint32_t* end) const;

  std::vector<double> corners_;          // 6 per triangle: its corners' x, y
  std::vector<double> values_;           // per triangle (empty without values)
  std::vector<bool> turned_;             // per triangle: its corners 1 and 2 swapped (given clockwise)
  std::vector<std::uint32_t> cellStart_; // per cell + 1: where its triangles start in cellTriangles_
  std::vector<std::uint32_t> cellTriangles_;
  double low_[2] = { 0.0, 0.0 };
  double inverse_[2] = { 0.0, 0.0 }; // cells per unit length
  std::size_t cells_[2] = { 0, 0 };
};

} // namespace ruppert
