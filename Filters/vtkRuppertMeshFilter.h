// vtkRuppertMeshFilter — quality triangle meshes from polylines and PSLGs.
//
// The filter is an adapter between VTK data and the RuppertMesh engine
// (Filters/Engine, Ruppert's Delaunay refinement): it turns the input
// vtkPolyData into a planar straight-line graph, runs the engine, and turns
// the mesh back into a vtkUnstructuredGrid of triangles.
//
// Input (vtkPolyData):
//   * lines and polylines: every pair of consecutive points is a segment;
//   * polygons: closed loops, every edge a segment including the closing one;
//   * vertices and polyvertices: isolated points the mesh must contain;
//   * triangle strips are not segments and are ignored (with a warning);
//   * an input without any cell is taken as a point cloud (every point isolated).
//   Points are those used by cells; points shared by id or with exactly the
//   same coordinates are one mesh vertex. The z coordinate is dropped: the
//   mesh is built in the input's z = const plane (a warning when the input
//   is not planar; its z then becomes 0).
//   Field data, as written by vtkTrianglePolyReader:
//   * `HolePoints` (2 or 3 components: x, y[, z]): seeds of holes;
//   * `RegionSeeds` (4 components: x, y, attribute, maximum area).
//
// Output (vtkUnstructuredGrid): VTK_TRIANGLE cells over double-precision
// points (input coordinates come through exactly, z = the input plane's z);
//   * cell data `MinAngle`, `MaxAngle` (degrees), `Area`, `RadiusEdgeRatio`
//     (circumradius / shortest edge) and `Region` (region attribute);
//   * point data `VertexKind` (values of ruppert::VertexKind: 0 input,
//     1 segment split, 2 circumcenter, 3 segment intersection, 4 bounding
//     box corner) and `InputPointId` (the input point a vertex came from,
//     -1 for Steiner points);
//   * field data: one single-value array per engine statistic
//     (`InputVertices`, `InputSegments`, `MergedDuplicatePoints`,
//     `DroppedZeroLengthSegments`, `DroppedRepeatedSegments`,
//     `SegmentIntersections`, `PointsSplittingSegments`, `ClosedLoopFaces`,
//     `HolesFromNesting`, `HolesFromSeeds`, `OutputVertices`, `Triangles`,
//     `SegmentSplitVertices`, `TriangleSplitVertices`, `IntersectionVertices`,
//     `SteinerPoints`, `MinAngleReached`, `MaxAngleReached`,
//     `TrianglesBelowBoundAtSmallInputAngles`, `Converged`, `Seconds`) and
//     `SegmentEdges` (2 components: the output vertex ids of every mesh edge
//     lying on an input segment).
//
// Errors: bad input (non-finite coordinates, a degenerate PSLG, ...) is
// reported with one vtkErrorMacro line naming the problem and gives an empty
// output; RequestData still returns 1 so that a pipeline keeps running and
// recovers when the input is fixed. An aborted run (SetAbortExecute, or an
// upstream abort) gives an empty output without an error.
#pragma once

#include "RuppertMeshFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkUnstructuredGrid;

class RUPPERTMESHFILTERS_EXPORT vtkRuppertMeshFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkRuppertMeshFilter* New();
  vtkTypeMacro(vtkRuppertMeshFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Which part of the plane is meshed (the values of ruppert::DomainMode).
  enum DomainModes
  {
    INTERIOR = 0,     // inside closed loops, minus holes
    CONVEX_HULL = 1,  // the convex hull of the input points
    BOUNDING_BOX = 2, // the paper's bounding square, 3x the input's span
  };

  ///@{
  /**
   * Lower bound on every triangle angle, in degrees (0 turns the angle
   * criterion off). Ruppert's algorithm terminates for bounds up to about
   * 20.7 degrees in theory and usually up to about 34 in practice.
   * Default 20.
   */
  vtkSetClampMacro(MinimumAngle, double, 0.0, 34.0);
  vtkGetMacro(MinimumAngle, double);
  ///@}

  ///@{
  /**
   * Upper bound on triangle area; 0 (the default) turns it off.
   */
  vtkSetClampMacro(MaximumArea, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumArea, double);
  ///@}

  ///@{
  /**
   * Upper bound on the longest edge of every triangle; 0 (the default)
   * turns it off.
   */
  vtkSetClampMacro(MaximumEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumEdgeLength, double);
  ///@}

  ///@{
  /**
   * Most Steiner points refinement may insert; -1 (the default) for no
   * limit. When the budget runs out the output field array `Converged` is 0.
   */
  vtkSetClampMacro(MaximumSteinerPoints, vtkIdType, -1, VTK_ID_MAX);
  vtkGetMacro(MaximumSteinerPoints, vtkIdType);
  ///@}

  ///@{
  /**
   * The part of the plane that is meshed: Interior (default), ConvexHull or
   * BoundingBox; see DomainModes.
   */
  vtkSetClampMacro(Domain, int, INTERIOR, BOUNDING_BOX);
  vtkGetMacro(Domain, int);
  void SetDomainToInterior() { this->SetDomain(INTERIOR); }
  void SetDomainToConvexHull() { this->SetDomain(CONVEX_HULL); }
  void SetDomainToBoundingBox() { this->SetDomain(BOUNDING_BOX); }
  const char* GetDomainAsString();
  ///@}

  ///@{
  /**
   * Off (default): segments are constraints of a constrained Delaunay
   * triangulation. On: segments are recovered by splitting them until every
   * piece is a Delaunay edge (the paper's conforming variant).
   */
  vtkSetMacro(ConformingSegments, bool);
  vtkGetMacro(ConformingSegments, bool);
  vtkBooleanMacro(ConformingSegments, bool);
  ///@}

  ///@{
  /**
   * On (default): refine to the quality bounds. Off: output the
   * (constrained) Delaunay triangulation of the input, domain applied.
   */
  vtkSetMacro(Refine, bool);
  vtkGetMacro(Refine, bool);
  vtkBooleanMacro(Refine, bool);
  ///@}

  ///@{
  /**
   * The output mesh. The output port holds a vtkUnstructuredGrid, which the
   * vtkPolyDataAlgorithm::GetOutput() of the base class would not return.
   */
  vtkUnstructuredGrid* GetOutput();
  vtkUnstructuredGrid* GetOutput(int port);
  ///@}

protected:
  vtkRuppertMeshFilter();
  ~vtkRuppertMeshFilter() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  // vtkPolyDataAlgorithm does not dispatch REQUEST_DATA_OBJECT; this does, so
  // that RequestDataObject can put a vtkUnstructuredGrid on the output port.
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  virtual int RequestDataObject(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double MinimumAngle = 20.0;
  double MaximumArea = 0.0;
  double MaximumEdgeLength = 0.0;
  vtkIdType MaximumSteinerPoints = -1;
  int Domain = INTERIOR;
  bool ConformingSegments = false;
  bool Refine = true;

private:
  vtkRuppertMeshFilter(const vtkRuppertMeshFilter&) = delete;
  void operator=(const vtkRuppertMeshFilter&) = delete;
};
