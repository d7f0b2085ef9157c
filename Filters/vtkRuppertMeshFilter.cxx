// vtkRuppertMeshFilter.cxx — vtkPolyData -> PSLG -> engine -> vtkUnstructuredGrid.
//
// The steps, each in its own function below:
//   1. collectPlanarGraph: the input's cells become the engine's points and
//      segments (VTK point ids compacted to the points cells use); fitPlane
//      chooses the plane and projects the points into it;
//   2. collectSeeds / collectSeedPoints: holes and regions, projected too;
//   3. ruppert::generateMesh does all the geometry;
//   4. fillGrid: the mesh becomes triangles back in 3D, annotated with their
//      quality measures and the engine's statistics; transferPointData
//      carries the input's point data over.
#include "vtkRuppertMeshFilter.h"

#include "RuppertMesher.h"
#include "vtkRuppertQuadraticTriangles.h"
#include "vtkRuppertSizeField.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkRuppertMeshFilter);

namespace
{

constexpr std::uint32_t kUnusedPoint = std::numeric_limits<std::uint32_t>::max();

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
};

// Thrown while collecting the graph; becomes the filter's one error line.
struct GraphError
{
  std::string message;
};

// Builds the engine's point list lazily: a VTK point enters the PSLG the
// first time a cell uses it, so points no cell refers to stay out of the mesh.
// The points are kept in 3D until the plane is known (fitPlane projects them).
class PointCompactor
{
public:
  PointCompactor(vtkPoints* points, PlanarGraph& graph)
    : Points(points)
    , Graph(graph)
    , PointToEngine(static_cast<std::size_t>(points->GetNumberOfPoints()), kUnusedPoint)
  {
  }

  std::uint32_t use(vtkIdType pointId)
  {
    if (pointId < 0 || pointId >= this->Points->GetNumberOfPoints())
    {
      throw GraphError{ "a cell refers to point " + std::to_string(pointId) +
        ", but the input has " + std::to_string(this->Points->GetNumberOfPoints()) + " points" };
    }
    std::uint32_t& engineIndex = this->PointToEngine[static_cast<std::size_t>(pointId)];
    if (engineIndex != kUnusedPoint)
    {
      return engineIndex;
    }
    double p[3];
    this->Points->GetPoint(pointId, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream message;
      message << "point " << pointId << " has a non-finite coordinate (" << p[0] << ", " << p[1]
              << ", " << p[2] << ")";
      throw GraphError{ message.str() };
    }
    if (this->Graph.engineToPointId.size() >= kUnusedPoint)
    {
      throw GraphError{ "the input uses more than 4294967294 points" };
    }
    engineIndex = static_cast<std::uint32_t>(this->Graph.engineToPointId.size());
    this->Graph.engineToPointId.push_back(pointId);
    this->Graph.points3d.insert(this->Graph.points3d.end(), p, p + 3);
    return engineIndex;
  }

  void segment(vtkIdType a, vtkIdType b)
  {
    const std::uint32_t ea = this->use(a);
    const std::uint32_t eb = this->use(b);
    this->Graph.input.segments.push_back(ea);
    this->Graph.input.segments.push_back(eb);
  }

private:
  vtkPoints* Points;
  PlanarGraph& Graph;
  std::vector<std::uint32_t> PointToEngine;
};

// The frame of an axis plane through `centroid`: unit axes, the origin on the
// coordinate axis along the normal.
PlaneFrame axisPlaneFrame(const AxisPlane& plane, const double centroid[3])
{
  PlaneFrame frame;
  frame.origin = { 0.0, 0.0, 0.0 };
  frame.origin[plane.normalAxis] = centroid[plane.normalAxis];
  frame.normal = { 0.0, 0.0, 0.0 };
  frame.normal[plane.normalAxis] = plane.normalSign;
  frame.axisU = { 0.0, 0.0, 0.0 };
  frame.axisU[plane.uAxis] = 1.0;
  vtkMath::Cross(frame.normal.data(), frame.axisU.data(), frame.axisV.data());
  return frame;
}

// The least-squares plane of the points: it passes through the centroid, and
// its normal is the direction in which the points spread least — the
// eigenvector of the smallest eigenvalue of their covariance matrix
// sum (p - c)(p - c)^T. The frame's orientation is fixed by the axis plane
// the normal is closest to, so that it changes continuously as an input
// tilts away from an axis plane:
//   * the normal's largest component gets that axis plane's normal sign;
//   * axisU is that plane's u axis projected onto the plane and normalised
//     (it is never parallel to the normal: the normal's component along it
//     is at most its largest one, and |normal| = 1, so at most 1/sqrt(2));
//   * axisV = normal x axisU;
//   * the origin is the plane point whose two kept coordinates are 0.
PlaneFrame bestFitFrame(const std::vector<double>& xyz, const double centroid[3])
{
  double covariance[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
  for (std::size_t i = 0; i < xyz.size(); i += 3)
  {
    const double d[3] = { xyz[i] - centroid[0], xyz[i + 1] - centroid[1],
      xyz[i + 2] - centroid[2] };
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        covariance[r][c] += d[r] * d[c];
      }
    }
  }
  double eigenvectors[3][3];
  double eigenvalues[3];
  double* rows[3] = { covariance[0], covariance[1], covariance[2] };
  double* vectorRows[3] = { eigenvectors[0], eigenvectors[1], eigenvectors[2] };
  vtkMath::Jacobi(rows, eigenvalues, vectorRows); // sorted decreasing, vectors in columns
  std::array<double, 3> normal = { eigenvectors[0][2], eigenvectors[1][2], eigenvectors[2][2] };
  vtkMath::Normalize(normal.data());

  const AxisPlane* closest = &kAxisPlanes[0];
  for (const AxisPlane& plane : kAxisPlanes)
  {
    if (std::abs(normal[plane.normalAxis]) > std::abs(normal[closest->normalAxis]))
    {
      closest = &plane;
    }
  }
  if (normal[closest->normalAxis] * closest->normalSign < 0.0)
  {
    normal = { -normal[0], -normal[1], -normal[2] };
  }

  PlaneFrame frame;
  frame.normal = normal;
  frame.axisU = { 0.0, 0.0, 0.0 };
  frame.axisU[closest->uAxis] = 1.0;
  for (int i = 0; i < 3; ++i)
  {
    frame.axisU[i] -= normal[closest->uAxis] * normal[i];
  }
  vtkMath::Normalize(frame.axisU.data());
  vtkMath::Cross(frame.normal.data(), frame.axisU.data(), frame.axisV.data());
  vtkMath::Normalize(frame.axisV.data());

  // normal . (origin - centroid) = 0 with origin zero except along the
  // normal's axis k: origin_k = c_k + (n_i c_i + n_j c_j) / n_k.
  const int k = closest->normalAxis;
  double offset = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    if (i != k)
    {
      offset += normal[i] * centroid[i];
    }
  }
  frame.origin = { 0.0, 0.0, 0.0 };
  frame.origin[k] = centroid[k] + offset / normal[k];
  return frame;
}

// Chooses the mesh plane (vtkRuppertMeshFilter::Plane), checks that every
// point is within relativeTolerance x (bounding box diagonal) of it, and
// fills graph.input.points with the points' plane coordinates.
void fitPlane(PlanarGraph& graph, int planeMode, double relativeTolerance)
{
  const std::vector<double>& xyz = graph.points3d;
  const std::size_t count = xyz.size() / 3;
  if (count == 0)
  {
    return;
  }
  // The centroid as the first point plus the mean offset from it: exact when
  // a coordinate is the same everywhere, and no cancellation far from 0.
  double centroid[3];
  double low[3], high[3];
  bool constant[3];
  for (int i = 0; i < 3; ++i)
  {
    double offsetSum = 0.0;
    low[i] = high[i] = xyz[i];
    constant[i] = true;
    for (std::size_t p = 0; p < count; ++p)
    {
      const double value = xyz[3 * p + i];
      offsetSum += value - xyz[i];
      low[i] = std::min(low[i], value);
      high[i] = std::max(high[i], value);
      constant[i] = constant[i] && value == xyz[i];
    }
    centroid[i] = xyz[i] + offsetSum / static_cast<double>(count);
  }
  const double diagonal =
    std::sqrt((high[0] - low[0]) * (high[0] - low[0]) + (high[1] - low[1]) * (high[1] - low[1]) +
      (high[2] - low[2]) * (high[2] - low[2]));

  const AxisPlane* axisPlane = nullptr;
  if (planeMode >= vtkRuppertMeshFilter::XY_PLANE && planeMode <= vtkRuppertMeshFilter::XZ_PLANE)
  {
    axisPlane = &kAxisPlanes[planeMode - vtkRuppertMeshFilter::XY_PLANE];
  }
  else
  {
    for (const AxisPlane& plane : kAxisPlanes)
    {
      if (constant[plane.normalAxis])
      {
        axisPlane = &plane;
        break;
      }
    }
  }
  graph.frame = axisPlane ? axisPlaneFrame(*axisPlane, centroid) : bestFitFrame(xyz, centroid);

  // The distance of every point from the plane, along the normal.
  const PlaneFrame& frame = graph.frame;
  const double tolerance = relativeTolerance * diagonal;
  std::size_t farthest = 0;
  double farthestDistance = -1.0;
  for (std::size_t p = 0; p < count; ++p)
  {
    double distance = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      distance += (xyz[3 * p + i] - centroid[i]) * frame.normal[i];
    }
    distance = std::abs(distance);
    if (distance > farthestDistance)
    {
      farthestDistance = distance;
      farthest = p;
    }
  }
  if (farthestDistance > tolerance)
  {
    std::ostringstream message;
    message << "input is not planar: point " << graph.engineToPointId[farthest] << " is "
            << farthestDistance << " from the ";
    if (axisPlane)
    {
      message << "plane " << axisPlane->droppedName << " = " << centroid[axisPlane->normalAxis]
              << " (Plane " << axisPlane->name << "; ";
    }
    else
    {
      message << "best-fit plane (";
    }
    message << "tolerance " << tolerance << ")";
    throw GraphError{ message.str() };
  }

  graph.input.points.resize(2 * count);
  for (std::size_t p = 0; p < count; ++p)
  {
    frame.project(&xyz[3 * p], graph.input.points[2 * p], graph.input.points[2 * p + 1]);
  }
}

// Step 1: lines and polylines give a segment per consecutive pair of points,
// polygons a segment per edge including the one closing the loop, vertices
// and polyvertices isolated points.
PlanarGraph collectPlanarGraph(vtkPolyData* input, int planeMode, double planarityTolerance)
{
  PlanarGraph graph;
  vtkPoints* points = input->GetPoints();
  if (!points || points->GetNumberOfPoints() == 0)
  {
    return graph;
  }
  PointCompactor compactor(points, graph);

  const bool hasCells = input->GetNumberOfCells() > 0;
  if (!hasCells)
  {
    // A bare point set: every point is an isolated vertex.
    for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
    {
      compactor.use(id);
    }
  }

  auto forEachCell = [](vtkCellArray* cells, auto&& visit) {
    if (!cells || cells->GetNumberOfCells() == 0)
    {
      return;
    }
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType count;
      const vtkIdType* ids;
      it->GetCurrentCell(count, ids);
      visit(count, ids);
    }
  };

  forEachCell(input->GetVerts(), [&](vtkIdType count, const vtkIdType* ids) {
    for (vtkIdType i = 0; i < count; ++i)
    {
      compactor.use(ids[i]);
    }
  });
  forEachCell(input->GetLines(), [&](vtkIdType count, const vtkIdType* ids) {
    if (count == 1)
    {
      compactor.use(ids[0]);
    }
    for (vtkIdType i = 0; i + 1 < count; ++i)
    {
      compactor.segment(ids[i], ids[i + 1]);
    }
  });
  forEachCell(input->GetPolys(), [&](vtkIdType count, const vtkIdType* ids) {
    if (count == 1)
    {
      compactor.use(ids[0]);
    }
    // Two points make one edge; its "closing edge" would repeat it.
    const vtkIdType edges = count > 2 ? count : count - 1;
    for (vtkIdType i = 0; i < edges; ++i)
    {
      compactor.segment(ids[i], ids[(i + 1) % count]);
    }
  });
  if (input->GetStrips())
  {
    graph.ignoredStrips = input->GetStrips()->GetNumberOfCells();
  }
  if (graph.input.segments.size() / 2 >= kUnusedPoint)
  {
    throw GraphError{ "the input has more than 4294967294 segments" };
  }
  fitPlane(graph, planeMode, planarityTolerance);
  return graph;
}

// Hole points (x, y[, z]) and region seeds (x, y, attribute, maximum area)
// come as field data arrays, as vtkTrianglePolyReader writes them; x, y are
// taken as plane coordinates (u, v), which are x, y for a z = const input.
void collectSeeds(vtkFieldData* fieldData, ruppert::MeshInput& input)
{
  if (!fieldData)
  {
    return;
  }
  if (vtkDataArray* holes = fieldData->GetArray("HolePoints"))
  {
    if (holes->GetNumberOfComponents() < 2)
    {
      throw GraphError{ "field data array HolePoints needs 2 or 3 components (x, y[, z]), it has " +
        std::to_string(holes->GetNumberOfComponents()) };
    }
    for (vtkIdType i = 0; i < holes->GetNumberOfTuples(); ++i)
    {
      input.holes.push_back(holes->GetComponent(i, 0));
      input.holes.push_back(holes->GetComponent(i, 1));
    }
  }
  if (vtkDataArray* regions = fieldData->GetArray("RegionSeeds"))
  {
    if (regions->GetNumberOfComponents() != 4)
    {
      throw GraphError{
        "field data array RegionSeeds needs 4 components (x, y, attribute, maximum area), it has " +
        std::to_string(regions->GetNumberOfComponents())
      };
    }
    for (vtkIdType i = 0; i < regions->GetNumberOfTuples(); ++i)
    {
      ruppert::RegionSeed seed;
      seed.x = regions->GetComponent(i, 0);
      seed.y = regions->GetComponent(i, 1);
      seed.attribute = regions->GetComponent(i, 2);
      seed.maxArea = regions->GetComponent(i, 3);
      input.regions.push_back(seed);
    }
  }
}

// The Seeds port: every point, projected into the mesh plane, is a hole
// unless the point arrays Region / MaxArea make it a region seed (the rule is
// in the class comment: either array present and Region not NaN).
void collectSeedPoints(vtkPointSet* seeds, const PlaneFrame& frame, ruppert::MeshInput& input)
{
  if (!seeds || seeds->GetNumberOfPoints() == 0)
  {
    return;
  }
  auto singleComponent = [&](const char* name) -> vtkDataArray* {
    vtkDataArray* array = seeds->GetPointData()->GetArray(name);
    if (array && array->GetNumberOfComponents() != 1)
    {
      throw GraphError{ std::string("Seeds point array ") + name + " needs 1 component, it has " +
        std::to_string(array->GetNumberOfComponents()) };
    }
    return array;
  };
  vtkDataArray* region = singleComponent("Region");
  vtkDataArray* maxArea = singleComponent("MaxArea");
  for (vtkIdType i = 0; i < seeds->GetNumberOfPoints(); ++i)
  {
    double p[3];
    seeds->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream message;
      message << "seed point " << i << " has a non-finite coordinate (" << p[0] << ", " << p[1]
              << ", " << p[2] << ")";
      throw GraphError{ message.str() };
    }
    double u, v;
    frame.project(p, u, v);
    const double attribute = region ? region->GetComponent(i, 0) : 0.0;
    if ((region || maxArea) && !std::isnan(attribute))
    {
      ruppert::RegionSeed seed;
      seed.x = u;
      seed.y = v;
      seed.attribute = attribute;
      seed.maxArea = maxArea ? maxArea->GetComponent(i, 0) : 0.0;
      input.regions.push_back(seed);
    }
    else
    {
      input.holes.push_back(u);
      input.holes.push_back(v);
    }
  }
}

// Quality of one triangle (a, b, c), from the same formulas the refinement
// criteria use:
//   * the angle at a vertex is atan2(|u x v|, u . v) for its two edge vectors
//     u, v — accurate for angles near 0 and 180 degrees, unlike acos;
//   * area = |u x v| / 2;
//   * circumradius R = (product of edge lengths) / (4 area), so the
//     radius-edge ratio R / shortest edge equals 1 / (2 sin(smallest angle)):
//     Ruppert's bound B = sqrt(2) is the 20.7 degree angle bound.
struct TriangleQuality
{
  double minAngle;
  double maxAngle;
  double area;
  double radiusEdgeRatio;
};

// The angle in degrees at corner i of (corner[0], corner[1], corner[2]), as
// atan2(|u x v|, u . v) for the edge vectors u, v leaving it (computed as atan
// of the ratio where u . v != 0: half atan2's time in glibc). twiceArea
// becomes at least |u x v|.
double angleAtCorner(const double* const corner[3], int i, double& twiceArea)
{
  const double* p = corner[i];
  const double* q = corner[(i + 1) % 3];
  const double* r = corner[(i + 2) % 3];
  const double ux = q[0] - p[0], uy = q[1] - p[1];
  const double vx = r[0] - p[0], vy = r[1] - p[1];
  const double cross = std::abs(ux * vy - uy * vx);
  const double dot = ux * vx + uy * vy;
  twiceArea = std::max(twiceArea, cross);
  constexpr double kPi = 3.14159265358979323846;
  const double radians = dot > 0.0 ? std::atan(cross / dot)
    : (dot < 0.0 ? kPi - std::atan(cross / -dot) : std::atan2(cross, dot));
  return radians * (180.0 / kPi);
}

TriangleQuality measureTriangleAnyScale(const double* a, const double* b, const double* c)
{
  const double* const corner[3] = { a, b, c };
  double angle[3];
  double edgeLength[3]; // edgeLength[i]: the edge opposite corner i
  double twiceArea = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    angle[i] = angleAtCorner(corner, i, twiceArea);
    const double* q = corner[(i + 1) % 3];
    const double* r = corner[(i + 2) % 3];
    edgeLength[i] = std::hypot(r[0] - q[0], r[1] - q[1]);
  }
  TriangleQuality quality;
  quality.minAngle = std::min({ angle[0], angle[1], angle[2] });
  quality.maxAngle = std::max({ angle[0], angle[1], angle[2] });
  quality.area = 0.5 * twiceArea;
  const double shortest = std::min({ edgeLength[0], edgeLength[1], edgeLength[2] });
  const double circumradius =
    edgeLength[0] * edgeLength[1] * edgeLength[2] / (2.0 * twiceArea);
  quality.radiusEdgeRatio = (twiceArea > 0.0 && shortest > 0.0)
    ? circumradius / shortest
    : std::numeric_limits<double>::infinity();
  return quality;
}

// The same measures with two arctangents instead of three and no hypot: the
// smallest angle is the one opposite the shortest edge, the largest the one
// opposite the longest, and R / shortest edge = (product of the two other
// edges) / (2 |u x v|). Squared edge lengths are used directly while they can
// neither overflow nor underflow; other triangles take the hypot path above.
TriangleQuality measureTriangle(const double* a, const double* b, const double* c)
{
  const double* const corner[3] = { a, b, c };
  double lengthSquared[3]; // opposite corner i
  for (int i = 0; i < 3; ++i)
  {
    const double* q = corner[(i + 1) % 3];
    const double* r = corner[(i + 2) % 3];
    lengthSquared[i] = (r[0] - q[0]) * (r[0] - q[0]) + (r[1] - q[1]) * (r[1] - q[1]);
  }
  int shortest = 0, longest = 0;
  for (int i = 1; i < 3; ++i)
  {
    shortest = lengthSquared[i] < lengthSquared[shortest] ? i : shortest;
    longest = lengthSquared[i] > lengthSquared[longest] ? i : longest;
  }
  if (!(lengthSquared[shortest] > 1e-280) || !(lengthSquared[longest] < 1e280))
  {
    return measureTriangleAnyScale(a, b, c);
  }
  double twiceArea = 0.0;
  TriangleQuality quality;
  quality.minAngle = angleAtCorner(corner, shortest, twiceArea);
  quality.maxAngle = longest == shortest ? quality.minAngle : angleAtCorner(corner, longest, twiceArea);
  quality.area = 0.5 * twiceArea;
  const double others =
    std::sqrt(lengthSquared[(shortest + 1) % 3]) * std::sqrt(lengthSquared[(shortest + 2) % 3]);
  quality.radiusEdgeRatio =
    twiceArea > 0.0 ? others / (2.0 * twiceArea) : std::numeric_limits<double>::infinity();
  return quality;
}

vtkSmartPointer<vtkDoubleArray> namedDoubleArray(const char* name, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(tuples);
  return array;
}

void addCount(vtkFieldData* fieldData, const char* name, std::uint64_t value)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->InsertNextValue(static_cast<vtkIdType>(value));
  fieldData->AddArray(array);
}

void addReal(vtkFieldData* fieldData, const char* name, double value)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  fieldData->AddArray(array);
}

void addStatistics(vtkFieldData* fieldData, const ruppert::MeshStats& stats)
{
  addCount(fieldData, "InputVertices", stats.inputVertices);
  addCount(fieldData, "InputSegments", stats.inputSegments);
  addCount(fieldData, "MergedDuplicatePoints", stats.mergedDuplicatePoints);
  addCount(fieldData, "DroppedZeroLengthSegments", stats.droppedZeroLengthSegments);
  addCount(fieldData, "DroppedRepeatedSegments", stats.droppedRepeatedSegments);
  addCount(fieldData, "SegmentIntersections", stats.segmentIntersections);
  addCount(fieldData, "PointsSplittingSegments", stats.pointsSplittingSegments);
  addCount(fieldData, "ClosedLoopFaces", stats.closedLoopFaces);
  addCount(fieldData, "HolesFromNesting", stats.holesFromNesting);
  addCount(fieldData, "HolesFromSeeds", stats.holesFromSeeds);
  addCount(fieldData, "OutputVertices", stats.outputVertices);
  addCount(fieldData, "Triangles", stats.triangles);
  addCount(fieldData, "SegmentSplitVertices", stats.segmentSplitVertices);
  addCount(fieldData, "TriangleSplitVertices", stats.triangleSplitVertices);
  addCount(fieldData, "IntersectionVertices", stats.intersectionVertices);
  addCount(fieldData, "SteinerPoints", stats.steinerPoints);
  addReal(fieldData, "MinAngleReached", stats.minAngleDegrees);
  addReal(fieldData, "MaxAngleReached", stats.maxAngleDegrees);
  addCount(fieldData, "TrianglesBelowBoundAtSmallInputAngles",
    stats.trianglesBelowBoundAtSmallInputAngles);
  addCount(fieldData, "PointsRefusedAtProtectedSegments", stats.pointsRefusedAtProtectedSegments);
  auto converged = vtkSmartPointer<vtkIntArray>::New();
  converged->SetName("Converged");
  converged->InsertNextValue(stats.converged ? 1 : 0);
  fieldData->AddArray(converged);
  addReal(fieldData, "Seconds", stats.seconds);
  if (stats.smoothingSweeps > 0)
  {
    addCount(fieldData, "SmoothingFreeVertices", stats.smoothingFreeVertices);
    addCount(fieldData, "SmoothedVertices", stats.smoothedVertices);
    addCount(fieldData, "SmoothingMoves", stats.smoothingMoves);
    addCount(fieldData, "SmoothingSweeps", stats.smoothingSweeps);
    addReal(fieldData, "SmoothingSeconds", stats.smoothingSeconds);
    addReal(fieldData, "MinAngleBeforeSmoothing", stats.anglesBeforeSmoothing.minAngleDegrees);
    addReal(fieldData, "MinAngleAfterSmoothing", stats.anglesAfterSmoothing.minAngleDegrees);
    addReal(fieldData, "MeanMinAngleBeforeSmoothing", stats.anglesBeforeSmoothing.meanMinAngleDegrees);
    addReal(fieldData, "MeanMinAngleAfterSmoothing", stats.anglesAfterSmoothing.meanMinAngleDegrees);
    for (const auto& [name, distribution] :
      { std::pair<const char*, const ruppert::AngleDistribution*>{ "MinAngleHistogramBeforeSmoothing",
          &stats.anglesBeforeSmoothing },
        { "MinAngleHistogramAfterSmoothing", &stats.anglesAfterSmoothing } })
    {
      // One tuple per 5-degree bin: [0, 5), [5, 10), ..., [55, 60].
      auto histogram = vtkSmartPointer<vtkIdTypeArray>::New();
      histogram->SetName(name);
      for (const std::uint32_t count : distribution->histogram)
      {
        histogram->InsertNextValue(static_cast<vtkIdType>(count));
      }
      fieldData->AddArray(histogram);
    }
  }
}

// For every output vertex, the input point it came from (the first one when
// duplicates were merged), -1 for Steiner points.
std::vector<vtkIdType> inputIdsOfVertices(const ruppert::MeshOutput& mesh, const PlanarGraph& graph)
{
  std::vector<vtkIdType> inputIds(mesh.points.size() / 2, -1);
  for (std::size_t i = 0; i < mesh.inputPointToVertex.size() && i < graph.engineToPointId.size();
       ++i)
  {
    const std::uint32_t v = mesh.inputPointToVertex[i];
    if (v != ruppert::kNoVertex && v < inputIds.size() && inputIds[v] < 0)
    {
      inputIds[v] = graph.engineToPointId[i];
    }
  }
  return inputIds;
}

// A vertex's point data as a combination of input points' values.
struct Stencil
{
  std::vector<vtkIdType> ids;
  std::vector<double> weights;
};

// The two rules that need no search:
//   * an input vertex is its input point;
//   * a vertex on an input segment a-b (it ends a mesh edge lying on it) is
//     its projection onto a-b, a + t (b - a) with t = (p - a).(b - a) / |b - a|^2
//     clamped to [0, 1], so its data is (1 - t) f(a) + t f(b).
// Every other vertex gets an empty stencil.
std::vector<Stencil> directStencils(const ruppert::MeshOutput& mesh, const PlanarGraph& graph,
  const std::vector<vtkIdType>& vertexInputIds)
{
  std::vector<Stencil> stencils(vertexInputIds.size());
  for (std::size_t v = 0; v < vertexInputIds.size(); ++v)
  {
    if (vertexInputIds[v] >= 0)
    {
      stencils[v].ids = { vertexInputIds[v] };
      stencils[v].weights = { 1.0 };
    }
  }
  const std::vector<double>& planar = graph.input.points;
  const std::size_t edgeCount =
    std::min(mesh.segmentEdgeInputSegment.size(), mesh.segmentEdges.size() / 2);
  for (std::size_t e = 0; e < edgeCount; ++e)
  {
    const std::size_t segment = mesh.segmentEdgeInputSegment[e];
    if (2 * segment + 1 >= graph.input.segments.size())
    {
      continue;
    }
    const std::uint32_t a = graph.input.segments[2 * segment];
    const std::uint32_t b = graph.input.segments[2 * segment + 1];
    const double ax = planar[2 * a], ay = planar[2 * a + 1];
    const double dx = planar[2 * b] - ax, dy = planar[2 * b + 1] - ay;
    const double lengthSquared = dx * dx + dy * dy;
    for (int end = 0; end < 2; ++end)
    {
      const std::uint32_t v = mesh.segmentEdges[2 * e + end];
      if (v >= stencils.size() || !stencils[v].ids.empty() || lengthSquared <= 0.0)
      {
        continue;
      }
      const double px = mesh.points[2 * v] - ax, py = mesh.points[2 * v + 1] - ay;
      const double t = std::min(1.0, std::max(0.0, (px * dx + py * dy) / lengthSquared));
      stencils[v].ids = { graph.engineToPointId[a], graph.engineToPointId[b] };
      stencils[v].weights = { 1.0 - t, t };
    }
  }
  return stencils;
}

// Point location in a triangulation in the plane: a uniform grid of buckets
// over its bounding box, about one triangle per bucket, each bucket listing
// the triangles whose bounding boxes overlap it (compressed-row storage).
class TriangleBuckets
{
public:
  TriangleBuckets(const std::vector<double>& points, const std::vector<std::uint32_t>& triangles)
    : Points(points)
    , Triangles(triangles)
  {
    const std::size_t triangleCount = triangles.size() / 3;
    this->Low[0] = this->Low[1] = std::numeric_limits<double>::infinity();
    double high[2] = { -this->Low[0], -this->Low[1] };
    for (std::uint32_t v : triangles)
    {
      for (int i = 0; i < 2; ++i)
      {
        this->Low[i] = std::min(this->Low[i], points[2 * v + i]);
        high[i] = std::max(high[i], points[2 * v + i]);
      }
    }
    const double width = std::max(high[0] - this->Low[0], 0.0);
    const double height = std::max(high[1] - this->Low[1], 0.0);
    const double side =
      std::sqrt(std::max(width * height, 1e-300) / static_cast<double>(triangleCount));
    for (int i = 0; i < 2; ++i)
    {
      const double extent = i == 0 ? width : height;
      this->Count[i] = static_cast<int>(std::min(2048.0, std::max(1.0, std::ceil(extent / side))));
      this->Scale[i] = extent > 0.0 ? this->Count[i] / extent : 0.0;
    }
    // Two passes over the triangles: count per bucket, then fill.
    this->Offsets.assign(static_cast<std::size_t>(this->Count[0]) * this->Count[1] + 1, 0);
    for (int pass = 0; pass < 2; ++pass)
    {
      std::vector<std::uint32_t> filled;
      if (pass == 1)
      {
        for (std::size_t b = 1; b < this->Offsets.size(); ++b)
        {
          this->Offsets[b] += this->Offsets[b - 1];
        }
        this->Entries.resize(this->Offsets.back());
        filled.assign(this->Offsets.begin(), this->Offsets.end() - 1);
      }
      for (std::uint32_t t = 0; t < triangleCount; ++t)
      {
        int from[2], to[2];
        for (int i = 0; i < 2; ++i)
        {
          double lowT = std::numeric_limits<double>::infinity(), highT = -lowT;
          for (int k = 0; k < 3; ++k)
          {
            const double c = points[2 * triangles[3 * t + k] + i];
            lowT = std::min(lowT, c);
            highT = std::max(highT, c);
          }
          from[i] = this->bucketOf(lowT, i);
          to[i] = this->bucketOf(highT, i);
        }
        for (int by = from[1]; by <= to[1]; ++by)
        {
          for (int bx = from[0]; bx <= to[0]; ++bx)
          {
            const std::size_t bucket = static_cast<std::size_t>(by) * this->Count[0] + bx;
            if (pass == 0)
            {
              ++this->Offsets[bucket + 1];
            }
            else
            {
              this->Entries[filled[bucket]++] = t;
            }
          }
        }
      }
    }
  }

  // The triangle holding (x, y), with the barycentric coordinates of the
  // point in it (weights of its corners in order), or -1 when none does.
  // Barycentric coordinates are ratios of signed areas, e.g.
  //   w0 = area(p, b, c) / area(a, b, c);
  // of the candidates the one whose smallest coordinate is largest wins, so
  // a point on a shared edge (coordinate 0 in both) is found either way, and
  // one rounding-off a boundary edge by 1e-12 still counts as inside.
  std::int64_t locate(double x, double y, double weights[3]) const
  {
    const int bx = this->bucketOf(x, 0), by = this->bucketOf(y, 1);
    const std::size_t bucket = static_cast<std::size_t>(by) * this->Count[0] + bx;
    std::int64_t best = -1;
    double bestMinimum = -1e-12;
    for (std::uint32_t e = this->Offsets[bucket]; e < this->Offsets[bucket + 1]; ++e)
    {
      const std::uint32_t t = this->Entries[e];
      const double* a = &this->Points[2 * this->Triangles[3 * t]];
      const double* b = &this->Points[2 * this->Triangles[3 * t + 1]];
      const double* c = &this->Points[2 * this->Triangles[3 * t + 2]];
      const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      if (area == 0.0)
      {
        continue;
      }
      const double w0 = ((b[0] - x) * (c[1] - y) - (b[1] - y) * (c[0] - x)) / area;
      const double w1 = ((c[0] - x) * (a[1] - y) - (c[1] - y) * (a[0] - x)) / area;
      const double w2 = 1.0 - w0 - w1;
      const double minimum = std::min({ w0, w1, w2 });
      if (minimum > bestMinimum)
      {
        best = t;
        bestMinimum = minimum;
        weights[0] = w0;
        weights[1] = w1;
        weights[2] = w2;
      }
    }
    return best;
  }

private:
  int bucketOf(double coordinate, int axis) const
  {
    const double position = (coordinate - this->Low[axis]) * this->Scale[axis];
    return static_cast<int>(std::min(static_cast<double>(this->Count[axis] - 1),
      std::max(0.0, std::floor(position))));
  }

  const std::vector<double>& Points;
  const std::vector<std::uint32_t>& Triangles;
  double Low[2];
  double Scale[2];
  int Count[2];
  std::vector<std::uint32_t> Offsets;
  std::vector<std::uint32_t> Entries;
};

// The third rule, for vertices inside the domain (circumcenters) and outside
// the input's hull (bounding box corners): barycentric interpolation in the
// triangle of the input's own constrained Delaunay triangulation holding the
// vertex, or at the closest point of that triangulation when none holds it.
// The triangulation is the engine's, run again on the same points and
// segments with refinement off, over the convex hull and without seeds, so
// that it covers every point the Interior and ConvexHull domains produce;
// its own vertices are input points and segment crossings, whose stencils
// the first two rules give. An input whose points are all on a line has no
// such triangulation (only the bounding box domain meshes it): the nearest
// input point then.
//
// One vertex at a time (find()), so that no stencil is stored per output
// vertex: at 10 M triangles those (two small vectors each) cost more memory
// than the whole grid.
class InteriorStencils
{
public:
  InteriorStencils(const PlanarGraph& graph, const ruppert::MeshOptions& options)
    : Graph(graph)
  {
    ruppert::MeshInput unseeded = graph.input;
    unseeded.holes.clear();
    unseeded.regions.clear();
    ruppert::MeshOptions triangulationOptions = options;
    triangulationOptions.refine = false;
    triangulationOptions.domain = ruppert::DomainMode::ConvexHull;
    triangulationOptions.segmentMode = ruppert::SegmentMode::Constrained;
    // The mesh is done: this run must not move the progress bar back, only
    // keep honouring an abort.
    const ruppert::ProgressCallback& report = options.progress;
    triangulationOptions.progress = [&report](double, const char*) {
      return !report || report(1.0, "interpolating point data");
    };
    try
    {
      this->Triangulation = ruppert::generateMesh(unseeded, triangulationOptions);
    }
    catch (const ruppert::InputError&)
    {
      this->Triangulation = ruppert::MeshOutput();
    }
    if (!this->Triangulation.triangles.empty())
    {
      this->CornerStencils = directStencils(
        this->Triangulation, graph, inputIdsOfVertices(this->Triangulation, graph));
      this->Buckets.reset(new TriangleBuckets(this->Triangulation.points, this->Triangulation.triangles));
    }
  }

  // Appends the stencil of the vertex at (x, y) to `stencil` (empty on entry);
  // leaves it empty when nothing is found.
  void find(double x, double y, Stencil& stencil)
  {
    if (this->Buckets)
    {
      double weights[3];
      const std::int64_t t = this->Buckets->locate(x, y, weights);
      if (t >= 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          append(this->CornerStencils[this->Triangulation.triangles[3 * t + k]], weights[k], stencil);
        }
        return;
      }
    }
    this->findClosest(x, y, stencil);
  }

private:
  static void append(const Stencil& corner, double weight, Stencil& stencil)
  {
    for (std::size_t j = 0; j < corner.ids.size(); ++j)
    {
      stencil.ids.push_back(corner.ids[j]);
      stencil.weights.push_back(weight * corner.weights[j]);
    }
  }

  // Points outside: the closest point of the triangulation (or the nearest
  // input point), found with a VTK cell locator over the same cells, built
  // when the first such point comes.
  void findClosest(double x, double y, Stencil& stencil)
  {
    if (!this->Locator)
    {
      this->buildLocator();
    }
    const double position[3] = { x, y, 0.0 };
    double closest[3], onCell[3], pcoords[3], weights[8], distance2;
    int subId = 0;
    vtkIdType cellId = -1;
    this->Locator->FindClosestPoint(position, closest, this->Cell, cellId, subId, distance2);
    if (cellId < 0)
    {
      return;
    }
    this->Cell->EvaluatePosition(closest, onCell, subId, pcoords, distance2, weights);
    for (vtkIdType k = 0; k < this->Cell->GetNumberOfPoints(); ++k)
    {
      append(this->SupportStencils[static_cast<std::size_t>(this->Cell->GetPointId(k))], weights[k], stencil);
    }
  }

  void buildLocator()
  {
    const ruppert::MeshOutput& triangulation = this->Triangulation;
    auto support = vtkSmartPointer<vtkPolyData>::New();
    auto supportPoints = vtkSmartPointer<vtkPoints>::New();
    supportPoints->SetDataTypeToDouble();
    auto supportCells = vtkSmartPointer<vtkCellArray>::New();
    if (!triangulation.triangles.empty())
    {
      for (std::size_t v = 0; v < triangulation.points.size() / 2; ++v)
      {
        supportPoints->InsertNextPoint(
          triangulation.points[2 * v], triangulation.points[2 * v + 1], 0.0);
      }
      for (std::size_t t = 0; t < triangulation.triangles.size(); t += 3)
      {
        const vtkIdType corners[3] = { triangulation.triangles[t], triangulation.triangles[t + 1],
          triangulation.triangles[t + 2] };
        supportCells->InsertNextCell(3, corners);
      }
      support->SetPolys(supportCells);
      this->SupportStencils = this->CornerStencils;
    }
    else
    {
      for (std::size_t p = 0; p < this->Graph.engineToPointId.size(); ++p)
      {
        const vtkIdType id = supportPoints->InsertNextPoint(
          this->Graph.input.points[2 * p], this->Graph.input.points[2 * p + 1], 0.0);
        supportCells->InsertNextCell(1, &id);
        this->SupportStencils.push_back(Stencil{ { this->Graph.engineToPointId[p] }, { 1.0 } });
      }
      support->SetVerts(supportCells);
    }
    support->SetPoints(supportPoints);
    this->Support = support;
    this->Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    this->Locator->SetDataSet(support);
    this->Locator->BuildLocator();
    this->Cell = vtkSmartPointer<vtkGenericCell>::New();
  }

  const PlanarGraph& Graph;
  ruppert::MeshOutput Triangulation;
  std::vector<Stencil> CornerStencils; // per vertex of Triangulation
  std::unique_ptr<TriangleBuckets> Buckets;
  vtkSmartPointer<vtkPolyData> Support;
  vtkSmartPointer<vtkStaticCellLocator> Locator;
  vtkSmartPointer<vtkGenericCell> Cell;
  std::vector<Stencil> SupportStencils; // per point of Support
};

// The mesh's point data: every input array interpolated with the three rules,
// one vertex at a time.
void transferPointData(vtkPointData* inputData, const PlanarGraph& graph,
  const ruppert::MeshOptions& options, const ruppert::MeshOutput& mesh,
  const std::vector<vtkIdType>& vertexInputIds, vtkPointData* outputData)
{
  if (!inputData || inputData->GetNumberOfArrays() == 0)
  {
    return;
  }
  const vtkIdType vertexCount = static_cast<vtkIdType>(vertexInputIds.size());
  // For the second rule: the first mesh edge on an input segment ending at
  // each vertex (the same edge directStencils() takes).
  std::vector<std::uint32_t> segmentEdgeOf(vertexInputIds.size(), ruppert::kNoVertex);
  const std::size_t edgeCount =
    std::min(mesh.segmentEdgeInputSegment.size(), mesh.segmentEdges.size() / 2);
  for (std::size_t e = 0; e < edgeCount; ++e)
  {
    for (int end = 0; end < 2; ++end)
    {
      const std::uint32_t v = mesh.segmentEdges[2 * e + end];
      if (v < segmentEdgeOf.size() && segmentEdgeOf[v] == ruppert::kNoVertex && vertexInputIds[v] < 0)
      {
        const std::size_t segment = mesh.segmentEdgeInputSegment[e];
        if (2 * segment + 1 >= graph.input.segments.size())
        {
          continue;
        }
        const std::uint32_t a = graph.input.segments[2 * segment];
        const std::uint32_t b = graph.input.segments[2 * segment + 1];
        const double dx = graph.input.points[2 * b] - graph.input.points[2 * a];
        const double dy = graph.input.points[2 * b + 1] - graph.input.points[2 * a + 1];
        if (dx * dx + dy * dy > 0.0)
        {
          segmentEdgeOf[v] = static_cast<std::uint32_t>(e);
        }
      }
    }
  }

  std::unique_ptr<InteriorStencils> interior;
  outputData->InterpolateAllocate(inputData, vertexCount);
  auto ids = vtkSmartPointer<vtkIdList>::New();
  Stencil stencil;
  const std::vector<double>& planar = graph.input.points;
  for (vtkIdType v = 0; v < vertexCount; ++v)
  {
    const std::size_t vertex = static_cast<std::size_t>(v);
    if (vertexInputIds[vertex] >= 0)
    {
      outputData->CopyData(inputData, vertexInputIds[vertex], v);
      continue;
    }
    stencil.ids.clear();
    stencil.weights.clear();
    const double px = mesh.points[2 * vertex], py = mesh.points[2 * vertex + 1];
    if (segmentEdgeOf[vertex] != ruppert::kNoVertex)
    {
      const std::size_t segment = mesh.segmentEdgeInputSegment[segmentEdgeOf[vertex]];
      const std::uint32_t a = graph.input.segments[2 * segment];
      const std::uint32_t b = graph.input.segments[2 * segment + 1];
      const double ax = planar[2 * a], ay = planar[2 * a + 1];
      const double dx = planar[2 * b] - ax, dy = planar[2 * b + 1] - ay;
      const double t =
        std::min(1.0, std::max(0.0, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)));
      stencil.ids = { graph.engineToPointId[a], graph.engineToPointId[b] };
      stencil.weights = { 1.0 - t, t };
    }
    else
    {
      if (!interior)
      {
        interior.reset(new InteriorStencils(graph, options));
      }
      interior->find(px, py, stencil);
    }
    ids->SetNumberOfIds(static_cast<vtkIdType>(stencil.ids.size()));
    for (std::size_t j = 0; j < stencil.ids.size(); ++j)
    {
      ids->SetId(static_cast<vtkIdType>(j), stencil.ids[j]);
    }
    outputData->InterpolatePoint(inputData, v, ids, stencil.weights.data());
  }
}

void addVector(vtkFieldData* fieldData, const char* name, const std::array<double, 3>& value)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->InsertNextTuple(value.data());
  fieldData->AddArray(array);
}

template <typename T>
void release(std::vector<T>& v)
{
  std::vector<T>().swap(v);
}

// The triangles as a vtkCellArray: 32-bit offsets and connectivity when the
// ids fit (half the memory of vtkIdType's), 64-bit otherwise.
template <typename IdArray>
vtkSmartPointer<vtkCellArray> triangleCells(const std::vector<std::uint32_t>& triangles)
{
  using Id = typename IdArray::ValueType;
  const vtkIdType count = static_cast<vtkIdType>(triangles.size() / 3);
  auto offsets = vtkSmartPointer<IdArray>::New();
  offsets->SetNumberOfValues(count + 1);
  Id* offset = offsets->GetPointer(0);
  for (vtkIdType t = 0; t <= count; ++t)
  {
    offset[t] = static_cast<Id>(3 * t);
  }
  auto connectivity = vtkSmartPointer<IdArray>::New();
  connectivity->SetNumberOfValues(3 * count);
  std::copy(triangles.begin(), triangles.end(), connectivity->GetPointer(0));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

// The per-triangle arrays, reading the corners from the cell array just made.
template <typename IdArray>
void measureTriangles(vtkCellArray* cells, const std::vector<double>& points, vtkDoubleArray* minAngle,
  vtkDoubleArray* maxAngle, vtkDoubleArray* area, vtkDoubleArray* radiusEdge)
{
  const auto* corner = IdArray::FastDownCast(cells->GetConnectivityArray())->GetPointer(0);
  const vtkIdType count = cells->GetNumberOfCells();
  for (vtkIdType t = 0; t < count; ++t)
  {
    const double* p[3];
    for (int k = 0; k < 3; ++k)
    {
      p[k] = &points[2 * static_cast<std::size_t>(corner[3 * t + k])];
    }
    const TriangleQuality quality = measureTriangle(p[0], p[1], p[2]);
    minAngle->SetValue(t, quality.minAngle);
    maxAngle->SetValue(t, quality.maxAngle);
    area->SetValue(t, quality.area);
    radiusEdge->SetValue(t, quality.radiusEdgeRatio);
  }
}

// Step 4: the mesh as a vtkUnstructuredGrid of triangles with its arrays,
// back in the input's plane in 3D. The engine's arrays are released as soon
// as they are copied, so the grid does not come on top of the whole output.
void fillGrid(ruppert::MeshOutput& mesh, const PlanarGraph& graph, vtkPolyData* input,
  const ruppert::MeshOptions& options, vtkUnstructuredGrid* grid)
{
  const vtkIdType vertexCount = static_cast<vtkIdType>(mesh.points.size() / 2);
  const vtkIdType triangleCount = static_cast<vtkIdType>(mesh.triangles.size() / 3);
  const std::vector<vtkIdType> vertexInputIds = inputIdsOfVertices(mesh, graph);

  // Input vertices are the input's points themselves (no round trip through
  // the plane coordinates); Steiner points are lifted from the plane.
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(vertexCount);
  double* xyz = coordinates->GetPointer(0);
  for (vtkIdType v = 0; v < vertexCount; ++v)
  {
    double* p = xyz + 3 * v;
    const vtkIdType inputId = vertexInputIds[static_cast<std::size_t>(v)];
    if (inputId >= 0)
    {
      input->GetPoint(inputId, p);
    }
    else
    {
      graph.frame.lift(mesh.points[2 * v], mesh.points[2 * v + 1], p);
    }
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  grid->SetPoints(points);

  const bool ids32 = 3 * triangleCount < static_cast<vtkIdType>(std::numeric_limits<std::int32_t>::max());
  vtkSmartPointer<vtkCellArray> cells =
    ids32 ? triangleCells<vtkTypeInt32Array>(mesh.triangles) : triangleCells<vtkTypeInt64Array>(mesh.triangles);
  release(mesh.triangles);
  grid->SetCells(VTK_TRIANGLE, cells);

  // Measured in the plane coordinates, which the orthonormal frame makes the
  // same as in 3D.
  auto minAngle = namedDoubleArray("MinAngle", triangleCount);
  auto maxAngle = namedDoubleArray("MaxAngle", triangleCount);
  auto area = namedDoubleArray("Area", triangleCount);
  auto radiusEdge = namedDoubleArray("RadiusEdgeRatio", triangleCount);
  if (ids32)
  {
    measureTriangles<vtkTypeInt32Array>(cells, mesh.points, minAngle, maxAngle, area, radiusEdge);
  }
  else
  {
    measureTriangles<vtkTypeInt64Array>(cells, mesh.points, minAngle, maxAngle, area, radiusEdge);
  }
  auto region = namedDoubleArray("Region", triangleCount);
  for (vtkIdType t = 0; t < triangleCount; ++t)
  {
    region->SetValue(t,
      static_cast<std::size_t>(t) < mesh.triangleRegion.size() ? mesh.triangleRegion[t] : 0.0);
  }
  release(mesh.triangleRegion);
  grid->GetCellData()->AddArray(minAngle);
  grid->GetCellData()->AddArray(maxAngle);
  grid->GetCellData()->AddArray(area);
  grid->GetCellData()->AddArray(radiusEdge);
  grid->GetCellData()->AddArray(region);

  // The input's arrays first: the filter's own (added after) win a name clash.
  transferPointData(
    input->GetPointData(), graph, options, mesh, vertexInputIds, grid->GetPointData());

  auto kinds = vtkSmartPointer<vtkUnsignedCharArray>::New();
  kinds->SetName("VertexKind");
  kinds->SetNumberOfValues(vertexCount);
  for (vtkIdType v = 0; v < vertexCount; ++v)
  {
    kinds->SetValue(v,
      static_cast<std::size_t>(v) < mesh.vertexKinds.size()
        ? static_cast<unsigned char>(mesh.vertexKinds[v])
        : static_cast<unsigned char>(ruppert::VertexKind::Input));
  }
  grid->GetPointData()->AddArray(kinds);
  release(mesh.points);
  release(mesh.vertexKinds);

  // Merged duplicates map to one vertex; it records the first input point.
  auto inputIds = vtkSmartPointer<vtkIdTypeArray>::New();
  inputIds->SetName("InputPointId");
  inputIds->SetNumberOfValues(vertexCount);
  for (vtkIdType v = 0; v < vertexCount; ++v)
  {
    inputIds->SetValue(v, vertexInputIds[static_cast<std::size_t>(v)]);
  }
  grid->GetPointData()->AddArray(inputIds);

  vtkFieldData* fieldData = grid->GetFieldData();
  addStatistics(fieldData, mesh.stats);
  auto segmentEdges = vtkSmartPointer<vtkIdTypeArray>::New();
  segmentEdges->SetName("SegmentEdges");
  segmentEdges->SetNumberOfComponents(2);
  segmentEdges->SetNumberOfTuples(static_cast<vtkIdType>(mesh.segmentEdges.size() / 2));
  for (std::size_t i = 0; i + 1 < mesh.segmentEdges.size(); i += 2)
  {
    segmentEdges->SetTypedComponent(static_cast<vtkIdType>(i / 2), 0, mesh.segmentEdges[i]);
    segmentEdges->SetTypedComponent(static_cast<vtkIdType>(i / 2), 1, mesh.segmentEdges[i + 1]);
  }
  fieldData->AddArray(segmentEdges);
  addVector(fieldData, "PlaneOrigin", graph.frame.origin);
  addVector(fieldData, "PlaneAxisU", graph.frame.axisU);
  addVector(fieldData, "PlaneAxisV", graph.frame.axisV);
  addVector(fieldData, "PlaneNormal", graph.frame.normal);
}

} // namespace

vtkRuppertMeshFilter::vtkRuppertMeshFilter()
{
  this->SetNumberOfInputPorts(3);
}

vtkRuppertMeshFilter::~vtkRuppertMeshFilter()
{
  this->SetSizeArrayName(nullptr);
}

void vtkRuppertMeshFilter::SetSeedsConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkRuppertMeshFilter::SetSeedsData(vtkDataObject* seeds)
{
  this->SetInputData(1, seeds);
}

const char* vtkRuppertMeshFilter::GetPlaneAsString()
{
  if (this->Plane >= XY_PLANE && this->Plane <= XZ_PLANE)
  {
    return kAxisPlanes[this->Plane - XY_PLANE].name;
  }
  return "Auto";
}

const char* vtkRuppertMeshFilter::GetDomainAsString()
{
  return ruppert::toString(static_cast<ruppert::DomainMode>(this->Domain));
}

vtkUnstructuredGrid* vtkRuppertMeshFilter::GetOutput()
{
  return this->GetOutput(0);
}

vtkUnstructuredGrid* vtkRuppertMeshFilter::GetOutput(int port)
{
  return vtkUnstructuredGrid::SafeDownCast(this->GetOutputDataObject(port));
}

int vtkRuppertMeshFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkRuppertMeshFilter::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkUnstructuredGrid");
  return 1;
}

vtkTypeBool vtkRuppertMeshFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkRuppertMeshFilter::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!vtkUnstructuredGrid::GetData(outInfo))
  {
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    outInfo->Set(vtkDataObject::DATA_OBJECT(), grid);
  }
  return 1;
}

int vtkRuppertMeshFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("needs a vtkPolyData input and a vtkUnstructuredGrid output");
    return 0;
  }
  output->Initialize();
  vtkPointSet* seeds = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkPointSet::GetData(inputVector[1], 0)
    : nullptr;

  PlanarGraph graph;
  try
  {
    graph = collectPlanarGraph(input, this->Plane, this->PlanarityTolerance);
    collectSeeds(input->GetFieldData(), graph.input);
    collectSeedPoints(seeds, graph.frame, graph.input);
  }
  catch (const GraphError& error)
  {
    vtkErrorMacro(<< error.message);
    return 1;
  }
  if (graph.input.points.empty())
  {
    vtkDebugMacro("empty input, empty output");
    return 1;
  }
  if (graph.ignoredStrips > 0)
  {
    vtkWarningMacro(<< graph.ignoredStrips << " triangle strip(s) ignored: only vertices, lines "
                    "and polygons describe a PSLG");
  }

  ruppert::MeshOptions options;
  options.minAngleDegrees = this->MinimumAngle;
  options.maxArea = this->MaximumArea;
  options.maxEdgeLength = this->MaximumEdgeLength;
  options.maxSteinerPoints = static_cast<std::int64_t>(this->MaximumSteinerPoints);
  options.domain = static_cast<ruppert::DomainMode>(this->Domain);
  options.segmentMode =
    this->ConformingSegments ? ruppert::SegmentMode::Conforming : ruppert::SegmentMode::Constrained;
  options.refine = this->Refine;
  options.smoothingIterations = this->SmoothingIterations;
  options.placement =
    this->OffCenters ? ruppert::SteinerPlacement::OffCenter : ruppert::SteinerPlacement::Circumcenter;
  options.splitting = static_cast<ruppert::SegmentSplitting>(this->SegmentSplitting);
  // The size field: a background dataset (the third input, or the input's
  // own triangulation carrying the array) probed at each triangle's centroid.
  vtkDataSet* sizeInput = inputVector[2]->GetNumberOfInformationObjects() > 0
    ? vtkDataSet::GetData(inputVector[2], 0)
    : nullptr;
  vtkRuppertSizeField sizeField;
  const bool sized = this->SizeArrayName && *this->SizeArrayName && this->Refine;
  if (sizeInput && !(this->SizeArrayName && *this->SizeArrayName))
  {
    vtkErrorMacro("a SizeField dataset is connected but SizeArrayName names none of its arrays");
    return 1;
  }
  if (sized)
  {
    vtkSmartPointer<vtkDataSet> background = sizeInput;
    if (!background)
    {
      if (!input->GetPointData()->GetArray(this->SizeArrayName))
      {
        vtkErrorMacro("the input has no point array '" << this->SizeArrayName << "' for the size field");
        return 1;
      }
      // The input's constrained Delaunay triangulation over its convex hull,
      // the size array interpolated along and between the input lines.
      auto copy = vtkSmartPointer<vtkPolyData>::New();
      copy->ShallowCopy(input);
      auto triangulation = vtkSmartPointer<vtkRuppertMeshFilter>::New();
      triangulation->SetInputData(copy);
      triangulation->SetRefine(false);
      triangulation->SetDomain(CONVEX_HULL);
      triangulation->SetPlane(this->Plane);
      triangulation->SetPlanarityTolerance(this->PlanarityTolerance);
      triangulation->Update();
      background = triangulation->GetOutput();
    }
    const std::string problem = sizeField.Build(background, this->SizeArrayName);
    if (!problem.empty())
    {
      vtkErrorMacro(<< problem);
      return 1;
    }
    options.sizeField = [&sizeField, &graph](double u, double v) {
      double p[3];
      graph.frame.lift(u, v, p);
      return sizeField.Evaluate(p);
    };
  }
  options.progress = [this](double fraction, const char* phase) {
    this->SetProgressText(phase);
    this->UpdateProgress(std::min(1.0, std::max(0.0, fraction)));
    return !this->CheckAbort();
  };
  auto meshOrReport = [this](auto&& work) {
    try
    {
      work();
      return true;
    }
    catch (const ruppert::InputError& error)
    {
      vtkErrorMacro(<< error.what());
    }
    catch (const ruppert::Aborted&)
    {
      vtkDebugMacro("aborted, empty output");
    }
    catch (const std::exception& error)
    {
      vtkErrorMacro("meshing failed: " << error.what());
    }
    this->SetProgressText(nullptr);
    return false;
  };

  ruppert::MeshOutput mesh;
  if (!meshOrReport([&] { mesh = ruppert::generateMesh(graph.input, options); }))
  {
    return 1;
  }
  for (const std::string& warning : mesh.warnings)
  {
    vtkWarningMacro(<< warning);
  }
  // Carrying point data over may run the engine once more (the input's own
  // triangulation); an abort there also leaves an empty output.
  if (!meshOrReport([&] { fillGrid(mesh, graph, input, options, output); }))
  {
    output->Initialize();
    return 1;
  }
  if (this->QuadraticTriangles && vtkRuppertQuadraticTriangles::Convert(output) < 0)
  {
    vtkErrorMacro("internal error: the mesh has a cell that is not a triangle");
    output->Initialize();
  }
  this->SetProgressText(nullptr);
  return 1;
}

void vtkRuppertMeshFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "MaximumArea: " << this->MaximumArea << "\n";
  os << indent << "MaximumEdgeLength: " << this->MaximumEdgeLength << "\n";
  os << indent << "MaximumSteinerPoints: " << this->MaximumSteinerPoints << "\n";
  os << indent << "Domain: " << this->GetDomainAsString() << "\n";
  os << indent << "ConformingSegments: " << (this->ConformingSegments ? "On" : "Off") << "\n";
  os << indent << "OffCenters: " << (this->OffCenters ? "On" : "Off") << "\n";
  os << indent << "SizeArrayName: " << (this->SizeArrayName && *this->SizeArrayName ? this->SizeArrayName : "(none)")
     << "\n";
  os << indent << "SegmentSplitting: "
     << (this->SegmentSplitting == SPLIT_SEGMENTS
           ? "Allowed"
           : (this->SegmentSplitting == NO_BOUNDARY_STEINER_POINTS ? "NoBoundary" : "NoSegment"))
     << "\n";
  os << indent << "Refine: " << (this->Refine ? "On" : "Off") << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "QuadraticTriangles: " << (this->QuadraticTriangles ? "On" : "Off") << "\n";
  os << indent << "Plane: " << this->GetPlaneAsString() << "\n";
  os << indent << "PlanarityTolerance: " << this->PlanarityTolerance << "\n";
}
