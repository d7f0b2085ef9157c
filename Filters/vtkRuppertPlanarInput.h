// vtkRuppertPlanarInput — from a vtkPolyData in 3D to the engine's planar PSLG.
//
// The input side of vtkRuppertMeshFilter, in a file of its own: the plane
// choice (an axis plane, or the least-squares plane of the points), the
// projection of the input's points into it, and the hole and region seeds.
// collectPlanarGraph reads the input's cells as the engine's points and
// segments (VTK point ids compacted to the points cells use) and projects
// them, and the seeds given as marked vertices (SeedKind); collectSeeds /
// collectSeedPoints add the seeds from old field data and from the Seeds
// port, projected too. The PlanarGraph keeps what maps the
// mesh back: the 3D points, the VTK point ids and the PlaneFrame. Problems
// are thrown as GraphError, which the filter reports as its one error line.
// A private header of the RuppertMesh::RuppertMeshFilters module (not
// installed, not wrapped): plain C++ over VTK data, no VTK class.
#pragma once

#include "RuppertMesher.h"
#include "vtkType.h"

#include <array>
#include <string>
#include <vector>

class vtkFieldData;
class vtkPointSet;
class vtkPolyData;

namespace vtkRuppertPlanarInput
{

// An orthonormal frame of the mesh plane: in-plane coordinates
//   u = (p - origin) . axisU,  v = (p - origin) . axisV,
// and back, p = origin + u axisU + v axisV; normal = axisU x axisV.
struct PlaneFrame
{
  std::array<double, 3> origin{ 0.0, 0.0, 0.0 };
  std::array<double, 3> axisU{ 1.0, 0.0, 0.0 };
  std::array<double, 3> axisV{ 0.0, 1.0, 0.0 };
  std::array<double, 3> normal{ 0.0, 0.0, 1.0 };

  // For an axis plane the axes are unit vectors, so u and v are exactly the
  // coordinates kept (x * 1 + y * 0 + ... rounds to x) and lift() puts the
  // dropped coordinate exactly at the origin's.
  void project(const double p[3], double& u, double& v) const
  {
    const double d[3] = { p[0] - origin[0], p[1] - origin[1], p[2] - origin[2] };
    u = d[0] * axisU[0] + d[1] * axisU[1] + d[2] * axisU[2];
    v = d[0] * axisV[0] + d[1] * axisV[1] + d[2] * axisV[2];
  }

  void lift(double u, double v, double p[3]) const
  {
    for (int i = 0; i < 3; ++i)
    {
      p[i] = origin[i] + u * axisU[i] + v * axisV[i];
    }
  }
};

// The axis planes, in the order of vtkRuppertMeshFilter::PlaneModes 1..3:
// the coordinate dropped (the normal's axis), the normal's sign and the
// coordinate that becomes u; v = normal x u. XZ takes normal -y so that
// (u, v) = (x, z) is right-handed about it.
struct AxisPlane
{
  int normalAxis;
  double normalSign;
  int uAxis;
  const char* name;
  const char* droppedName;
};
constexpr AxisPlane kAxisPlanes[3] = {
  { 2, +1.0, 0, "XY", "z" },
  { 0, +1.0, 1, "YZ", "x" },
  { 1, -1.0, 0, "XZ", "y" },
};

// The PSLG read off a vtkPolyData, plus what is needed to map the mesh back.
struct PlanarGraph
{
  ruppert::MeshInput input;               // points in plane coordinates (u, v)
  std::vector<double> points3d;           // the same points as given, x y z
  std::vector<vtkIdType> engineToPointId; // engine input point -> VTK point id
  PlaneFrame frame;
  vtkIdType ignoredStrips = 0;
  // The input has a SeedKind point array: its seeds are vertices (already in
  // input.holes / input.regions), and field data seeds are not read.
  bool seedsAsPoints = false;
};

// Thrown while collecting the graph; becomes the filter's one error line.
struct GraphError
{
  std::string message;
};

// Step 1: lines and polylines give a segment per consecutive pair of points,
// polygons a segment per edge including the one closing the loop, vertices
// and polyvertices isolated points — except vertices at points that the point
// array SeedKind marks as seeds (1 hole, 2 region with RegionAttribute and
// RegionMaxArea), which become hole and region seeds in the plane.
PlanarGraph collectPlanarGraph(vtkPolyData* input, int planeMode, double planarityTolerance);

// Hole points (x, y[, z]) and region seeds (x, y, attribute, maximum area)
// come as field data arrays, as vtkTrianglePolyReader writes them; x, y are
// taken as plane coordinates (u, v), which are x, y for a z = const input.
void collectSeeds(vtkFieldData* fieldData, ruppert::MeshInput& input);

// The Seeds port: every point, projected into the mesh plane, is a hole
// unless the point arrays Region / MaxArea make it a region seed (the rule is
// in vtkRuppertMeshFilter's class comment: either array present and Region
// not NaN).
void collectSeedPoints(vtkPointSet* seeds, const PlaneFrame& frame, ruppert::MeshInput& input);

} // namespace vtkRuppertPlanarInput
