// StarDirections.h — the two places a free vertex p may move toward, from
// its star (the triangles (p, a_j, a_j+1) around it): relocation
// (Relocation.cxx) and smoothing (Smoothing.cxx) both ask.
//
//   * The ODT point (Chen and Xu's optimal Delaunay triangulation): the
//     area-weighted mean of the star triangles' circumcenters,
//     sum |T| c_T / sum |T|. For T = (p, a, b) with a, b taken relative to p,
//     |T| (c_T - p) = (by |a|^2 - ay |b|^2, ax |b|^2 - bx |a|^2) / 4 and
//     |T| = (a x b) / 2, so no circumcenter is divided out per triangle.
//   * The ring's centroid (the Laplacian direction): the mean of the a_j.
//
// Both are accumulated relative to p, one triangle at a time, in the order
// the caller walks the ring (the sums' rounding depends on it).
#pragma once

namespace ruppert
{

struct StarDirections
{
  double sx = 0.0, sy = 0.0; // sum |T| (c_T - p)
  double area = 0.0;         // sum |T|
  double cx = 0.0, cy = 0.0; // the ring centroid, relative to p

  // The star triangle (p, a, b), a = (ax, ay) and b = (bx, by) relative to
  // p, of a ring of `ringSize` vertices.
  void add(double ax, double ay, double bx, double by, double ringSize)
  {
    const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
    sx += 0.25 * (by * a2 - ay * b2);
    sy += 0.25 * (ax * b2 - bx * a2);
    cx += ax / ringSize;
    cy += ay / ringSize;
    area += 0.5 * (ax * by - ay * bx);
  }

  // directions[0]: to the ODT point, directions[1]: to the centroid, both
  // relative to p; false for a star of no positive area (no ODT point).
  bool write(double directions[2][2]) const
  {
    if (!(area > 0.0))
    {
      return false;
    }
    directions[0][0] = sx / area;
    directions[0][1] = sy / area;
    directions[1][0] = cx;
    directions[1][1] = cy;
    return true;
  }
};

} // namespace ruppert
