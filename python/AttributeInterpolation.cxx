// AttributeInterpolation.cxx — see the header.
#include "AttributeInterpolation.h"

#include "PointLocation.h"

#include <algorithm>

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
  std::vector<double> queries;
  std::vector<std::size_t> steiner; // the mesh vertices of the queries, in order
  for (std::size_t v = 0; v < meshCount; ++v)
  {
    if (first[v] >= 0)
    {
      const double* from = attributes + std::size_t(first[v]) * k;
      std::copy(from, from + k, result.begin() + v * k);
      continue;
    }
    steiner.push_back(v);
    queries.insert(queries.end(), { points[2 * v], points[2 * v + 1] });
  }
  if (steiner.empty())
  {
    return result;
  }
  const Locations found = locatePoints(coarse.points, coarse.pointCount, coarse.triangles, coarse.triangleCount,
    queries.data(), steiner.size());
  for (std::size_t q = 0; q < steiner.size(); ++q)
  {
    if (found.triangle[q] < 0)
    {
      continue; // no coarse triangle at all
    }
    const std::uint32_t* corner = coarse.triangles + 3 * std::size_t(found.triangle[q]);
    const double* w = &found.barycentric[3 * q];
    double* out = &result[steiner[q] * k];
    const double* value[3];
    for (int c = 0; c < 3; ++c)
    {
      value[c] = attributes + std::size_t(coarse.firstInput[corner[c]]) * k;
    }
    for (std::size_t j = 0; j < k; ++j)
    {
      out[j] = weightedSum(w, value[0][j], value[1][j], value[2][j], k);
    }
  }
  return result;
}

} // namespace python
} // namespace ruppert
