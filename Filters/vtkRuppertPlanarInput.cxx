// vtkRuppertPlanarInput.cxx — see the header for the contract.
#include "vtkRuppertPlanarInput.h"

#include "vtkRuppertMeshFilter.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>

namespace vtkRuppertPlanarInput
{

namespace
{

constexpr std::uint32_t kUnusedPoint = std::numeric_limits<std::uint32_t>::max();

// Builds the engine's point list lazily: a VTK point enters the PSLG the
// first time a cell uses it, so points no cell refers to stay out of the mesh.
// The points are kept in 3D until the plane is known (fitPlane projects them).
class PointCompactor
{
public:
  PointCompactor(vtkPoints* points, vtkDataArray* seedKind, PlanarGraph& graph)
    : Points(points)
    , SeedKind(seedKind)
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
    if (this->isSeed(pointId))
    {
      throw GraphError{ "point " + std::to_string(pointId) + " is a seed (SeedKind " +
        std::to_string(this->SeedKind->GetComponent(pointId, 0)) + ") but a line or polygon uses it" };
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

  // A point marked as a hole or region seed (SeedKind not 0).
  bool isSeed(vtkIdType pointId) const
  {
    return this->SeedKind && pointId >= 0 && pointId < this->SeedKind->GetNumberOfTuples() &&
      this->SeedKind->GetComponent(pointId, 0) != 0.0;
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
  vtkDataArray* SeedKind;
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

// A one-component point array of the input's seeds, or null when absent.
vtkDataArray* seedArray(vtkPolyData* input, const char* name)
{
  vtkDataArray* array = input->GetPointData()->GetArray(name);
  if (array && array->GetNumberOfComponents() != 1)
  {
    throw GraphError{ std::string("point array ") + name + " needs 1 component, it has " +
      std::to_string(array->GetNumberOfComponents()) };
  }
  return array;
}

// The seed vertices, projected into the plane like the lines: SeedKind 1 a
// hole, 2 a region seed with RegionAttribute and RegionMaxArea.
void addSeedPoints(vtkPolyData* input, vtkDataArray* seedKind, const std::vector<vtkIdType>& seedPoints,
  PlanarGraph& graph)
{
  vtkDataArray* attribute = seedArray(input, "RegionAttribute");
  vtkDataArray* maxArea = seedArray(input, "RegionMaxArea");
  for (const vtkIdType id : seedPoints)
  {
    double p[3];
    input->GetPoint(id, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream message;
      message << "seed point " << id << " has a non-finite coordinate (" << p[0] << ", " << p[1] << ", "
              << p[2] << ")";
      throw GraphError{ message.str() };
    }
    double u, v;
    graph.frame.project(p, u, v);
    const double kind = seedKind->GetComponent(id, 0);
    if (kind == 1.0)
    {
      graph.input.holes.push_back(u);
      graph.input.holes.push_back(v);
    }
    else if (kind == 2.0)
    {
      ruppert::RegionSeed seed;
      seed.x = u;
      seed.y = v;
      seed.attribute = attribute ? attribute->GetComponent(id, 0) : 0.0;
      seed.maxArea = maxArea ? maxArea->GetComponent(id, 0) : 0.0;
      graph.input.regions.push_back(seed);
    }
    else
    {
      std::ostringstream message;
      message << "point " << id << " has SeedKind " << kind
              << "; expected 0 (input point), 1 (hole) or 2 (region seed)";
      throw GraphError{ message.str() };
    }
  }
}

} // namespace

PlanarGraph collectPlanarGraph(vtkPolyData* input, int planeMode, double planarityTolerance)
{
  PlanarGraph graph;
  vtkPoints* points = input->GetPoints();
  if (!points || points->GetNumberOfPoints() == 0)
  {
    return graph;
  }
  vtkDataArray* seedKind = seedArray(input, "SeedKind");
  graph.seedsAsPoints = seedKind != nullptr;
  PointCompactor compactor(points, seedKind, graph);
  std::vector<vtkIdType> seedPoints;
  // A vertex (or a point of a bare point set) is an isolated input point,
  // unless SeedKind marks it as a seed.
  auto vertex = [&](vtkIdType id) {
    if (compactor.isSeed(id))
    {
      seedPoints.push_back(id);
    }
    else
    {
      compactor.use(id);
    }
  };

  const bool hasCells = input->GetNumberOfCells() > 0;
  if (!hasCells)
  {
    // A bare point set: every point is an isolated vertex.
    for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
    {
      vertex(id);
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
      if (ids[i] < 0 || ids[i] >= points->GetNumberOfPoints())
      {
        compactor.use(ids[i]); // the out-of-range error
      }
      vertex(ids[i]);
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
  if (graph.engineToPointId.empty())
  {
    return graph; // nothing to mesh; seeds alone mean nothing
  }
  fitPlane(graph, planeMode, planarityTolerance);
  addSeedPoints(input, seedKind, seedPoints, graph);
  return graph;
}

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

} // namespace vtkRuppertPlanarInput
