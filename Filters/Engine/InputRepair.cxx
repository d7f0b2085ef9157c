// InputRepair.cxx — validation, merging of coincident points, segment clean-up.
#include "InputRepair.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace ruppert
{

namespace
{
[[noreturn]] void fail(const std::string& message)
{
  throw InputError(message);
}

// The input as given is well formed: x, y pairs and index pairs, finite
// coordinates and seeds, fewer than 2^31 points, segments between them.
void validate(const MeshInput& input)
{
  if (input.points.size() % 2 != 0)
  {
    fail("the point array has an odd number of coordinates (" +
      std::to_string(input.points.size()) + "); expected x, y pairs");
  }
  if (input.segments.size() % 2 != 0)
  {
    fail("the segment array has an odd number of indices (" +
      std::to_string(input.segments.size()) + "); expected index pairs");
  }
  if (input.holes.size() % 2 != 0)
  {
    fail("the hole array has an odd number of coordinates; expected x, y pairs");
  }
  const std::size_t n = input.points.size() / 2;
  if (n >= 0x7fffffffu)
  {
    fail("too many points (" + std::to_string(n) + "); the engine indexes points with 32 bits");
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const double x = input.points[2 * i], y = input.points[2 * i + 1];
    if (!std::isfinite(x) || !std::isfinite(y))
    {
      std::ostringstream msg;
      msg << "point " << i << " has a non-finite coordinate (" << x << ", " << y << ")";
      fail(msg.str());
    }
  }
  for (std::size_t i = 0; i < input.holes.size() / 2; ++i)
  {
    if (!std::isfinite(input.holes[2 * i]) || !std::isfinite(input.holes[2 * i + 1]))
    {
      fail("hole point " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  for (std::size_t i = 0; i < input.regions.size(); ++i)
  {
    const RegionSeed& r = input.regions[i];
    if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.attribute) || std::isnan(r.maxArea))
    {
      fail("region seed " + std::to_string(i) + " has a non-finite value");
    }
  }
  for (std::size_t s = 0; s < input.segments.size() / 2; ++s)
  {
    for (int k = 0; k < 2; ++k)
    {
      const std::uint32_t v = input.segments[2 * s + k];
      if (v >= n)
      {
        fail("segment " + std::to_string(s) + " refers to point " + std::to_string(v) +
          ", but there are only " + std::to_string(n) + " points");
      }
    }
  }
}

// Merge exactly coincident points: sort by (x, y), then give each group
// the index of its first appearance so the order of the input is kept.
void mergeCoincidentPoints(const MeshInput& input, RepairedInput& out)
{
  const std::size_t n = input.points.size() / 2;
  const double* p = input.points.data();
  // The coordinates sorted with their index beside them (no indirection per
  // comparison); the order of (x, y, index) is total, so the result is too.
  struct Keyed
  {
    double x, y;
    std::uint32_t index;
  };
  std::vector<Keyed> order(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    order[i] = { p[2 * i], p[2 * i + 1], std::uint32_t(i) };
  }
  std::sort(order.begin(), order.end(), [](const Keyed& a, const Keyed& b) {
    if (a.x != b.x)
    {
      return a.x < b.x;
    }
    if (a.y != b.y)
    {
      return a.y < b.y;
    }
    return a.index < b.index;
  });
  std::vector<std::uint32_t> representative(n);
  for (std::size_t i = 0; i < n;)
  {
    std::size_t j = i;
    while (j < n && order[j].x == order[i].x && order[j].y == order[i].y)
    {
      representative[order[j].index] = order[i].index; // order[i] is the smallest index of the group
      ++j;
    }
    out.mergedPoints += std::uint32_t(j - i - 1);
    i = j;
  }
  out.inputToUnique.assign(n, kNoVertex);
  out.points.reserve(2 * (n - out.mergedPoints));
  for (std::size_t i = 0; i < n; ++i)
  {
    if (representative[i] == i)
    {
      out.inputToUnique[i] = std::uint32_t(out.points.size() / 2);
      out.points.push_back(p[2 * i]);
      out.points.push_back(p[2 * i + 1]);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    out.inputToUnique[i] = out.inputToUnique[representative[i]];
  }
}

// Segments: drop zero-length ones, keep the first of repeated ones.
void cleanSegments(const MeshInput& input, RepairedInput& out)
{
  // A segment repeats an earlier one when it joins the same two unique
  // points; the first (smallest id) of each such group is kept, in input
  // order with its direction. The groups are found by a counting sort on the
  // lower endpoint (stable: ids ascending in each run), then by the upper
  // endpoint inside each run, which holds the segments at one point: a few,
  // sorted in place. O(segments + points), where a comparison sort of all the
  // keys was 15% of a 3000-segment CDT.
  const std::size_t count = input.segments.size() / 2;
  const std::size_t points = out.points.size() / 2;
  std::vector<std::uint32_t> lo(count), hi(count), runStart(points + 1, 0);
  std::vector<char> dropped(count, 0);
  for (std::size_t s = 0; s < count; ++s)
  {
    const std::uint32_t a = out.inputToUnique[input.segments[2 * s]];
    const std::uint32_t b = out.inputToUnique[input.segments[2 * s + 1]];
    lo[s] = std::min(a, b);
    hi[s] = std::max(a, b);
    if (a == b)
    {
      ++out.zeroLengthSegments;
      dropped[s] = 1;
      continue;
    }
    ++runStart[lo[s] + 1];
  }
  std::partial_sum(runStart.begin(), runStart.end(), runStart.begin());
  std::vector<std::uint32_t> byLow(runStart[points]);
  {
    std::vector<std::uint32_t> next(runStart.begin(), runStart.end() - 1);
    for (std::size_t s = 0; s < count; ++s)
    {
      if (!dropped[s])
      {
        byLow[next[lo[s]]++] = std::uint32_t(s);
      }
    }
  }
  for (std::size_t v = 0; v < points; ++v)
  {
    const auto first = byLow.begin() + runStart[v], last = byLow.begin() + runStart[v + 1];
    if (last - first < 2)
    {
      continue;
    }
    std::sort(first, last, [&](std::uint32_t a, std::uint32_t b) { return hi[a] != hi[b] ? hi[a] < hi[b] : a < b; });
    for (auto i = first + 1; i < last; ++i)
    {
      if (hi[*i] == hi[*(i - 1)])
      {
        ++out.repeatedSegments;
        dropped[*i] = 1;
      }
    }
  }
  for (std::size_t s = 0; s < count; ++s)
  {
    if (!dropped[s])
    {
      out.segments.push_back(out.inputToUnique[input.segments[2 * s]]);
      out.segments.push_back(out.inputToUnique[input.segments[2 * s + 1]]);
      out.segmentInputId.push_back(std::uint32_t(s));
    }
  }
}

} // namespace

RepairedInput repairInput(const MeshInput& input)
{
  validate(input);
  RepairedInput out;
  mergeCoincidentPoints(input, out);
  cleanSegments(input, out);
  return out;
}

} // namespace ruppert
