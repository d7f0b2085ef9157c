// PointLocation.cxx — see the header.
//
// A visibility walk (Devillers, Pion and Teillaud, "Walking in a
// triangulation", 2002): from the triangle that held the previous query, step
// across an edge that has the query strictly on its outer side until no edge
// does. Successive queries (mesh vertices, made near each other) are usually
// close, so most walks are a few steps. The edge tried first turns with the
// step count, which keeps the walk from circling in a triangulation that is
// not Delaunay (a constrained one). A walk that leaves the triangulation or
// runs too long falls back to a scan of every triangle for the one the query
// is least outside of.
#include "PointLocation.h"

#include <algorithm>
#include <array>
#include <limits>
#include <unordered_map>

namespace ruppert
{
namespace python
{

namespace
{

// Twice the signed area of (a, b, c): > 0 when counter-clockwise.
double orient(const double* a, const double* b, const double* c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

class Triangulation
{
public:
  Triangulation(const double* points, const std::uint32_t* triangles, std::size_t triangleCount)
    : points_(points), triangles_(triangles), count_(triangleCount), across_(3 * triangleCount, -1)
  {
    // Edge i of triangle t is the one opposite its corner i; its twin is the
    // same pair of vertices in the other order.
    std::unordered_map<std::uint64_t, std::int64_t> halfEdges;
    halfEdges.reserve(3 * triangleCount);
    for (std::size_t t = 0; t < triangleCount; ++t)
    {
      for (int i = 0; i < 3; ++i)
      {
        const std::uint64_t a = triangles[3 * t + (i + 1) % 3], b = triangles[3 * t + (i + 2) % 3];
        const auto twin = halfEdges.find((b << 32) | a);
        if (twin != halfEdges.end())
        {
          across_[3 * t + i] = twin->second / 3;
          across_[twin->second] = static_cast<std::int64_t>(t);
        }
        else
        {
          halfEdges[(a << 32) | b] = static_cast<std::int64_t>(3 * t + i);
        }
      }
    }
  }

  const double* corner(std::size_t t, int i) const { return points_ + 2 * std::size_t(triangles_[3 * t + i]); }

  // The query's barycentric coordinates in t (unclamped): edge i's weight is
  // the area of the triangle the query makes with edge i over t's area.
  std::array<double, 3> weights(std::size_t t, const double* q) const
  {
    const double total = orient(corner(t, 0), corner(t, 1), corner(t, 2));
    std::array<double, 3> w;
    for (int i = 0; i < 3; ++i)
    {
      w[i] = total != 0.0 ? orient(q, corner(t, (i + 1) % 3), corner(t, (i + 2) % 3)) / total : 0.0;
    }
    return w;
  }

  std::int64_t walk(std::int64_t start, const double* q) const
  {
    std::int64_t t = start;
    const std::size_t limit = 64 + 4 * count_;
    for (std::size_t step = 0; step < limit; ++step)
    {
      int outside = -1;
      for (int k = 0; k < 3 && outside < 0; ++k)
      {
        const int i = static_cast<int>((step + k) % 3);
        if (orient(q, corner(t, (i + 1) % 3), corner(t, (i + 2) % 3)) < 0.0)
        {
          outside = i;
        }
      }
      if (outside < 0)
      {
        return t;
      }
      t = across_[3 * t + outside];
      if (t < 0)
      {
        return -1;
      }
    }
    return -1;
  }

  // The triangle whose smallest barycentric weight for q is the largest.
  std::int64_t leastOutside(const double* q) const
  {
    std::int64_t best = -1;
    double bestWeight = -std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < count_; ++t)
    {
      const std::array<double, 3> w = weights(t, q);
      const double smallest = std::min({ w[0], w[1], w[2] });
      if (smallest > bestWeight)
      {
        bestWeight = smallest;
        best = static_cast<std::int64_t>(t);
      }
    }
    return best;
  }

private:
  const double* points_;
  const std::uint32_t* triangles_;
  std::size_t count_;
  std::vector<std::int64_t> across_; // 3 per triangle: the triangle across edge i, -1 at the boundary
};

} // namespace

Locations locatePoints(const double* points, std::size_t /*pointCount*/, const std::uint32_t* triangles,
  std::size_t triangleCount, const double* queries, std::size_t queryCount)
{
  Locations found;
  found.triangle.assign(queryCount, -1);
  found.barycentric.assign(3 * queryCount, 0.0);
  if (triangleCount == 0)
  {
    return found;
  }
  const Triangulation mesh(points, triangles, triangleCount);
  std::int64_t previous = 0;
  for (std::size_t k = 0; k < queryCount; ++k)
  {
    const double* q = queries + 2 * k;
    std::int64_t t = mesh.walk(previous, q);
    if (t < 0)
    {
      t = mesh.leastOutside(q);
    }
    // Clamp rounding's small negative weights and renormalise, so the
    // interpolated values stay within the corners' range.
    std::array<double, 3> w = mesh.weights(static_cast<std::size_t>(t), q);
    double sum = 0.0;
    for (double& x : w)
    {
      x = std::max(x, 0.0);
      sum += x;
    }
    for (int i = 0; i < 3; ++i)
    {
      found.barycentric[3 * k + i] = sum > 0.0 ? w[i] / sum : 1.0 / 3.0;
    }
    found.triangle[k] = t;
    previous = t;
  }
  return found;
}

} // namespace python
} // namespace ruppert
