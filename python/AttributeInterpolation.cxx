// AttributeInterpolation.cxx — see the header.
#include "AttributeInterpolation.h"

#include "TriangleValueLookup.h"

#include <algorithm>
#include <memory>

namespace ruppert
{
namespace python
{

namespace
{
// w0 v0 + w1 v1 + w2 v2 summed as numpy's einsum("qk,qkj->qj") sums it, so
// that the values are those the Python version made, bit for bit (numpy
// 2.4): with one attribute its dot-product loop adds two lanes,
// (w0 v0 + w2 v2) + w1 v1; with more it accumulates over the corners in
// order, (w0 v0 + w1 v1) + w2 v2. Products rounded on their own (this file
// is compiled without fused multiply-adds).
double weightedSum(const double* w, double v0, double v1, double v2, std::size_t k)
{
  const double p0 = w[0] * v0, p1 = w[1] * v1, p2 = w[2] * v2;
  return k == 1 ? (p0 + p2) + p1 : (p0 + p1) + p2;
}
} // namespace

std::vector<double> interpolateAttributes(const double* attributes, std::size_t k, const std::int64_t* first,
  const double* points, std::size_t meshCount, const CoarseTriangulation& coarse)
{
  std::vector<double> result(meshCount * k);
  // Built only when there is a Steiner point to place (its grid costs about
  // what the lookups do).
  std::unique_ptr<TriangleValueLookup> lookup;
  for (std::size_t v = 0; v < meshCount; ++v)
  {
    double* out = &result[v * k];
    if (first[v] >= 0)
    {
      const double* from = attributes + std::size_t(first[v]) * k;
      std::copy(from, from + k, out);
      continue;
    }
    if (!lookup)
    {
      lookup = std::make_unique<TriangleValueLookup>(
        coarse.points, coarse.pointCount, coarse.triangles, coarse.triangleCount, nullptr);
    }
    const TriangleValueLookup::Location at = lookup->locate(points[2 * v], points[2 * v + 1]);
    if (at.triangle < 0)
    {
      continue; // no coarse triangle at all
    }
    const std::uint32_t* corner = coarse.triangles + 3 * std::size_t(at.triangle);
    const double* value[3];
    for (int c = 0; c < 3; ++c)
    {
      value[c] = attributes + std::size_t(coarse.firstInput[corner[c]]) * k;
    }
    for (std::size_t j = 0; j < k; ++j)
    {
      out[j] = weightedSum(at.weights, value[0][j], value[1][j], value[2][j], k);
    }
  }
  return result;
}

} // namespace python
} // namespace ruppert
