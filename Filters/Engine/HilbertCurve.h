// HilbertCurve.h — position of a grid cell along a Hilbert curve.
//
// Cells that are consecutive along the curve share an edge, so walking them in
// curve order keeps the work spatially local: the engine inserts input points
// in this order (each point location starts next to the previous point) and
// serves the size levels of BadTriangleQueue tile by tile in it (the triangles
// on a tile's border are still in cache when the next tile starts).
#pragma once

#include <cstdint>

namespace ruppert
{

// Position of cell (x, y), both below 2^order, along the curve of that order.
inline std::uint32_t hilbertIndex(std::uint32_t x, std::uint32_t y, int order)
{
  std::uint32_t d = 0;
  for (std::uint32_t s = order > 0 ? 1u << (order - 1) : 0u; s > 0; s >>= 1)
  {
    const std::uint32_t rx = (x & s) ? 1u : 0u;
    const std::uint32_t ry = (y & s) ? 1u : 0u;
    d += s * s * ((3u * rx) ^ ry);
    if (ry == 0)
    {
      // Reflect and rotate the quadrant so the curve's sub-order lines up.
      if (rx == 1)
      {
        x = s - 1 - (x & (s - 1)) + (x & ~(s - 1));
        y = s - 1 - (y & (s - 1)) + (y & ~(s - 1));
      }
      const std::uint32_t swap = x;
      x = y;
      y = swap;
    }
  }
  return d;
}

} // namespace ruppert
