// PointLocation.h — which triangle of a triangulation holds a point, and
// where in it (barycentric coordinates). ruppertmesh uses it to interpolate
// Triangle-style vertex attributes: a mesh vertex takes the attributes of the
// input's own triangulation at its place (ruppertmesh/_attributes.py).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ruppert
{
namespace python
{

struct Locations
{
  std::vector<std::int64_t> triangle; // per query: the triangle holding it, -1 when there is none
  std::vector<double> barycentric;    // per query: 3 weights of its corners, >= 0, summing to 1
};

// points: x, y per vertex; triangles: 3 vertex ids each, counter-clockwise;
// queries: x, y each. A query outside every triangle (rounding at the
// boundary) is given the triangle it is least outside of, its weights clamped
// to that triangle.
Locations locatePoints(const double* points, std::size_t pointCount, const std::uint32_t* triangles,
  std::size_t triangleCount, const double* queries, std::size_t queryCount);

} // namespace python
} // namespace ruppert
