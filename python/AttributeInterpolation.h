// AttributeInterpolation.h — Triangle-style vertex attributes on the mesh's
// vertices from the input's own (coarse) triangulation, in one pass
// (ruppertmesh/_attributes.py says what the values are and why).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ruppert
{
namespace python
{

// The coarse triangulation whose every vertex is an input point: its
// points, counter-clockwise triangles, and the first input point of each
// vertex (MeshOutput::InputTriangulation::inputPoint, none kNoVertex).
struct CoarseTriangulation
{
  const double* points = nullptr;
  std::size_t pointCount = 0;
  const std::uint32_t* triangles = nullptr;
  std::size_t triangleCount = 0;
  const std::uint32_t* firstInput = nullptr;
};

// attributes: k values per input point. first: per mesh vertex the first
// input point that became it, -1 for a Steiner point; points: x, y per mesh
// vertex. An input vertex keeps its input point's values; a Steiner point
// takes the barycentric combination, in its coarse triangle, of the corners'
// values (summed in the order numpy's einsum of the Python version summed
// them: AttributeInterpolation.cxx). meshCount x k values.
std::vector<double> interpolateAttributes(const double* attributes, std::size_t k, const std::int64_t* first,
  const double* points, std::size_t meshCount, const CoarseTriangulation& coarse);

} // namespace python
} // namespace ruppert
