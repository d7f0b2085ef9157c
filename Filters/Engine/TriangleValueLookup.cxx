// TriangleValueLookup.cxx — see the header.
#include "TriangleValueLookup.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace ruppert
{

namespace
{

// Twice the signed area of (a, b, c): > 0 when counter-clockwise.
double orient(const double* a, const double* b, const double* c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

} // namespace

TriangleValueLookup::TriangleValueLookup(const double* points, std::size_t /*pointCount*/,
  const std::uint32_t* triangles, std::size_t triangleCount, const double* values)
  : values_(values, values ? values + triangleCount : values)
  , turned_(triangleCount, false)
{
  corners_.resize(6 * triangleCount);
  double high[2] = { -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };
  low_[0] = low_[1] = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      for (int d = 0; d < 2; ++d)
      {
        const double v = points[2 * std::size_t(triangles[3 * t + i]) + d];
        corners_[6 * t + 2 * i + d] = v;
        low_[d] = std::min(low_[d], v);
        high[d] = std::max(high[d], v);
      }
    }
    double* c = &corners_[6 * t];
    if (orient(c, c + 2, c + 4) < 0.0)
    {
      // Clockwise (a mesh seen from the other side of its plane): turned.
      std::swap(c[2], c[4]);
      std::swap(c[3], c[5]);
      turned_[t] = true;
    }
  }
  if (triangleCount == 0)
  {
    cellStart_.assign(1, 0);
    return;
  }
  // About one cell per triangle, square cells (at most 2^12 per side).
  const double width = std::max(high[0] - low_[0], 0.0), height = std::max(high[1] - low_[1], 0.0);
  const double side = std::sqrt(std::max(width * height, 0.0) / double(triangleCount));
  for (int d = 0; d < 2; ++d)
  {
    const double extent = d == 0 ? width : height;
    const double n = side > 0.0 ? std::ceil(extent / side) : 1.0;
    cells_[d] = std::size_t(std::min(std::max(n, 1.0), 4096.0));
    inverse_[d] = extent > 0.0 ? double(cells_[d]) / extent : 0.0;
  }
  // Two passes: count, then fill (a counting sort by cell); each triangle's
  // range of cells (its bounding box's) found once, in the first.
  cellStart_.assign(cells_[0] * cells_[1] + 1, 0);
  std::vector<std::uint32_t> ranges(4 * triangleCount); // x0, x1, y0, y1
  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    const double* c = &corners_[6 * t];
    std::uint32_t* r = &ranges[4 * t];
    r[0] = std::uint32_t(cellOf(std::min({ c[0], c[2], c[4] }), low_[0], inverse_[0], cells_[0]));
    r[1] = std::uint32_t(cellOf(std::max({ c[0], c[2], c[4] }), low_[0], inverse_[0], cells_[0]));
    r[2] = std::uint32_t(cellOf(std::min({ c[1], c[3], c[5] }), low_[1], inverse_[1], cells_[1]));
    r[3] = std::uint32_t(cellOf(std::max({ c[1], c[3], c[5] }), low_[1], inverse_[1], cells_[1]));
    for (std::size_t y = r[2]; y <= r[3]; ++y)
    {
      for (std::size_t x = r[0]; x <= r[1]; ++x)
      {
        ++cellStart_[y * cells_[0] + x + 1];
      }
    }
  }
  for (std::size_t c = 1; c < cellStart_.size(); ++c)
  {
    cellStart_[c] += cellStart_[c - 1];
  }
  cellTriangles_.resize(cellStart_.back());
  std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    const std::uint32_t* r = &ranges[4 * t];
    for (std::size_t y = r[2]; y <= r[3]; ++y)
    {
      for (std::size_t x = r[0]; x <= r[1]; ++x)
      {
        cellTriangles_[fill[y * cells_[0] + x]++] = static_cast<std::uint32_t>(t);
      }
    }
  }
}

std::size_t TriangleValueLookup::cellOf(double v, double low, double inverse, std::size_t count) const
{
  const double k = std::floor((v - low) * inverse);
  if (!(k > 0.0)) // NaN too
  {
    return 0;
  }
  return k >= double(count) ? count - 1 : std::size_t(k);
}

void TriangleValueLookup::cellTriangles(
  double x, double y, const std::uint32_t*& begin, const std::uint32_t*& end) const
{
  const std::size_t cell =
    cellOf(y, low_[1], inverse_[1], cells_[1]) * cells_[0] + cellOf(x, low_[0], inverse_[0], cells_[0]);
  begin = cellTriangles_.data() + cellStart_[cell];
  end = cellTriangles_.data() + cellStart_[cell + 1];
}

double TriangleValueLookup::insideness(const double* q, std::uint32_t t) const
{
  const double* c = &corners_[6 * std::size_t(t)];
  const double total = orient(c, c + 2, c + 4);
  double smallest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i)
  {
    const double w = total > 0.0 ? orient(q, c + 2 * ((i + 1) % 3), c + 2 * ((i + 2) % 3)) / total : -1.0;
    smallest = std::min(smallest, w);
  }
  return smallest;
}

std::uint32_t TriangleValueLookup::leastOutside(
  const double* q, const std::uint32_t* begin, const std::uint32_t* end) const
{
  std::uint32_t best = 0;
  double bestWeight = -std::numeric_limits<double>::infinity();
  const std::size_t count = begin != end ? std::size_t(end - begin) : corners_.size() / 6;
  for (std::size_t i = 0; i < count; ++i)
  {
    const std::uint32_t t = begin != end ? begin[i] : static_cast<std::uint32_t>(i);
    const double weight = insideness(q, t);
    if (weight > bestWeight)
    {
      bestWeight = weight;
      best = t;
    }
  }
  return best;
}

double TriangleValueLookup::operator()(double x, double y) const
{
  if (values_.empty())
  {
    return 0.0;
  }
  const double q[2] = { x, y };
  const std::uint32_t *begin, *end;
  cellTriangles(x, y, begin, end);
  bool found = false;
  double value = 0.0;
  for (const std::uint32_t* t = begin; t != end; ++t)
  {
    if (insideness(q, *t) >= 0.0)
    {
      // Several hold it only on their common boundary: the smallest bound
      // (<= 0 and NaN, no bound, lose to any bound).
      const double v = values_[*t];
      if (!found || (v > 0.0 && (!(value > 0.0) || v < value)))
      {
        value = v;
      }
      found = true;
    }
  }
  return found ? value : values_[leastOutside(q, begin, end)];
}

TriangleValueLookup::Location TriangleValueLookup::locate(double x, double y) const
{
  Location at;
  if (corners_.empty())
  {
    return at;
  }
  const double q[2] = { x, y };
  const std::uint32_t *begin, *end;
  cellTriangles(x, y, begin, end);
  for (const std::uint32_t* t = begin; t != end && !at.inside; ++t)
  {
    if (insideness(q, *t) >= 0.0)
    {
      at.triangle = *t;
      at.inside = true;
    }
  }
  if (!at.inside)
  {
    at.triangle = leastOutside(q, begin, end);
  }
  const double* c = &corners_[6 * std::size_t(at.triangle)];
  const double total = orient(c, c + 2, c + 4);
  if (total > 0.0)
  {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      at.weights[i] = std::max(0.0, orient(q, c + 2 * ((i + 1) % 3), c + 2 * ((i + 2) % 3)) / total);
      sum += at.weights[i];
    }
    for (double& w : at.weights)
    {
      w = sum > 0.0 ? w / sum : 1.0 / 3.0;
    }
  }
  if (turned_[std::size_t(at.triangle)])
  {
    std::swap(at.weights[1], at.weights[2]);
  }
  return at;
}

} // namespace ruppert
