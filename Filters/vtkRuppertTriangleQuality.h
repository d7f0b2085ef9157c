// vtkRuppertTriangleQuality — the per-triangle measures of the filter's
// output (MinAngle, MaxAngle, Area, RadiusEdgeRatio cell arrays).
//
// Each triangle is measured in the engine's plane coordinates, which the
// orthonormal plane frame makes the same as in 3D, with the formulas the
// refinement criteria use:
//   * the angle at a corner is atan2(|u x v|, u . v) for its two edge vectors
//     u, v — accurate for angles near 0 and 180 degrees, unlike acos;
//   * area = |u x v| / 2;
//   * circumradius R = (product of edge lengths) / (4 area), so the
//     radius-edge ratio R / shortest edge equals 1 / (2 sin(smallest angle)):
//     Ruppert's bound B = sqrt(2) is the 20.7 degree angle bound.
// A private header of the RuppertMesh::RuppertMeshFilters module (not
// installed, not wrapped): plain C++ on VTK's integer types, no VTK class.
#pragma once

#include "vtkType.h"

namespace vtkRuppertTriangleQuality
{

struct TriangleQuality
{
  double minAngle; // degrees
  double maxAngle; // degrees
  double area;
  double radiusEdgeRatio; // infinity for a degenerate triangle
};

// The quality of the triangle (a, b, c), each an (x, y) pair.
TriangleQuality measureTriangle(const double* a, const double* b, const double* c);

// atan(x) for x >= 0 (+infinity included), within 4 ulps of the correctly
// rounded value, for the two angles of every output triangle: a third of
// glibc's time (see the .cxx).
double arctangent(double x);

// The four measures of `count` triangles, whose corners are `corners[3 t]`,
// `corners[3 t + 1]`, `corners[3 t + 2]` into the (x, y) pairs `points`,
// written to the four arrays (each `count` long).
struct Measures
{
  double* minAngle;
  double* maxAngle;
  double* area;
  double* radiusEdgeRatio;
};
void measureTriangles(const vtkTypeInt32* corners, vtkIdType count, const double* points, const Measures& out);
void measureTriangles(const vtkTypeInt64* corners, vtkIdType count, const double* points, const Measures& out);

} // namespace vtkRuppertTriangleQuality
