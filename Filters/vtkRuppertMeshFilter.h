// vtkRuppertMeshFilter — quality triangle meshes from polylines and PSLGs.
//
// The filter is an adapter between VTK data and the RuppertMesh engine
// (Filters/Engine, Ruppert's Delaunay refinement): it turns the input
// vtkPolyData into a planar straight-line graph, runs the engine, and turns
// the mesh back into a vtkUnstructuredGrid of triangles.
//
// Input (vtkPolyData or vtkUnstructuredGrid, port 0, or a multiblock or
// partitioned dataset of them: a region a leaf, the leaves one grid with
// their shared points merged, see vtkRuppertBlockInput.h). A mesh
// (MeshInput: an unstructured grid, or polydata whose 2D cells are all
// triangles, under Auto) is refined as Triangle's -r does: see SetMeshInput
// and vtkRuppertMeshInput.h. Other polydata is a PSLG:
//   * lines and polylines: every pair of consecutive points is a segment;
//   * polygons: closed loops, every edge a segment including the closing one;
//   * vertices and polyvertices: isolated points the mesh must contain;
//   * triangle strips are not segments and are ignored (with a warning);
//   * an input without any cell is taken as a point cloud (every point isolated).
//   Points are those used by cells; points shared by id or with exactly the
//   same coordinates (after projection into the plane) are one mesh vertex.
//   Hole and region seeds as geometry, as vtkTrianglePolyReader writes them:
//   vertex cells whose point has the point array `SeedKind` (1 component)
//   not 0 are seeds, not input points: 1 a hole point, 2 a region seed with
//   the point arrays `RegionAttribute` and `RegionMaxArea` (0 or less: no
//   area bound; both optional, 0 when absent). Seeds are points, so every
//   filter that moves points (Transform, Reflect, Translate) moves them with
//   the lines; they are projected into the plane like the lines. A seed
//   point that a line or polygon uses is an error.
//   Field data `HolePoints` (x, y[, z]) and `RegionSeeds` (x, y, attribute,
//   maximum area), which earlier readers wrote, are read only when the input
//   has no `SeedKind` array, as plane coordinates (u, v), with a warning that
//   they do not follow transforms.
//   Field data `InputFormat` ("triangle-poly", "triangle-node", written by
//   vtkTrianglePolyReader) selects the Seeds hole rule under HoleDetection
//   Auto.
//
// The plane. The input may lie in any plane in 3D (a slice of a 3D model, a
// contour in the XZ plane). The filter chooses the plane (property Plane),
// checks that every point used is within PlanarityTolerance x (the diagonal
// of the points' bounding box) of it — otherwise it is an error naming the
// farthest point and its distance — and meshes the projection onto the plane
// in the orthonormal in-plane coordinates
//     u = (p - origin) . axisU,   v = (p - origin) . axisV,
// normal = axisU x axisV (so counter-clockwise in (u, v) is counter-clockwise
// seen from the normal's tip). The three axis planes are
//     XY: u = x, v = y, normal +z;   YZ: u = y, v = z, normal +x;
//     XZ: u = x, v = z, normal -y,
// with the origin on the coordinate axis along the normal, so u and v are
// exactly the kept coordinates. Auto (the default) uses an axis plane when
// one coordinate is exactly the same at every point (checked in the order
// z, x, y: an input in z = const meshes exactly as a 2D input); otherwise the
// least-squares plane through the centroid whose normal is the eigenvector of
// the smallest eigenvalue of the points' 3x3 covariance. Its normal is
// signed like the normal of the axis plane it is closest to (largest normal
// component), axisU is that axis plane's u axis projected onto the plane,
// and the origin is the point of the plane above the coordinate origin along
// that axis: a slightly tilted XY input gets u ~ x, v ~ y.
// Output points map back to 3D: input vertices (InputPointId >= 0) are the
// input's own points, bit for bit; Steiner points are origin + u axisU +
// v axisV, on the plane.
//
// Seeds (optional port 1, any vtkPointSet such as vtkPolyData): each point,
// projected into the plane, is a hole seed or a region seed:
//   * without point arrays `Region` and `MaxArea`, every point is a hole;
//   * with either array (1 component each), a point is a region seed with
//     attribute Region (0 when there is no Region array) and maximum area
//     MaxArea (0 = no region-specific bound when there is no MaxArea array),
//     except that a point whose Region value is NaN is a hole.
//   Seeds add to the seeds of the main input.
//
// Point data of the input is carried to the output (every array VTK
// interpolates: not global or pedigree ids):
//   * input vertices keep their values exactly (copied via InputPointId);
//   * points added on an input segment (segment splits and crossings)
//     interpolate linearly between that segment's two end points, at the
//     point's projection onto it;
//   * all other Steiner points (circumcenters, bounding box corners)
//     interpolate barycentrically in the triangle containing them of the
//     input's own constrained Delaunay triangulation (the engine run with
//     refine off over the convex hull, without seeds); a point outside that
//     triangulation (only bounding box meshes have them) takes the value at
//     the closest point of the triangulation.
//   Interpolation was chosen over marking Steiner points invalid because a
//   mesh is usually made to carry fields: both rules reproduce any field that
//   is linear over the plane exactly (up to round-off), they are
//   deterministic, and they never invent values outside the range of the
//   input values around the point. Integer arrays are rounded by VTK.
//
// Output (vtkUnstructuredGrid): VTK_TRIANGLE cells over double-precision
// points in the input's plane (input points come through exactly), or with
// QuadraticTriangles on VTK_QUADRATIC_TRIANGLE cells (mid-edge nodes at the
// edge midpoints, VertexKind 5, InputPointId -1; see the property);
//   * the input's point data, as above;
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
//     `HolesFromNesting`, `HolesFromSeeds`, `HoleRule` (a string: "nesting"
//     or "seeds", the rule applied), `OutputVertices`, `Triangles`,
//     `SegmentSplitVertices`, `TriangleSplitVertices`, `IntersectionVertices`,
//     `SteinerPoints`, `MinAngleReached`, `MaxAngleReached`,
//     `TrianglesBelowBoundAtSmallInputAngles`,
//     `PointsRefusedAtProtectedSegments`, `Relocations` (Steiner points moved
//     instead of a point inserted, RelocateSteinerPoints),
//     `RemovedSteinerPoints` (free Steiner points merged away, Coarsen),
//     `TrianglesAboveMaxAngleAtInputAngles`, the splits refinement refused
//     by cause, `RefusedAtResolutionLimit`, `RefusedThinFan`,
//     `RefusedBoundaryRounding`, and where the first few happened:
//     `FirstRefusals` (3 components: the place in the input's 3D
//     coordinates, on the plane) with `FirstRefusalCauses` (strings:
//     "resolution-limit", "thin-fan", "boundary-rounding"; one per tuple),
//     `Converged`, `Seconds`, and the options the engine was given that
//     other properties change: `SteinerPlacement` (a string: "off-center",
//     "circumcenter", "locally-optimal") and `MaximumAngleBound` (degrees,
//     0: none);
//     with SmoothingIterations > 0 also `SmoothingFreeVertices`,
//     `SmoothedVertices`, `SmoothingMoves`, `SmoothingSweeps`,
//     `SmoothingSeconds`, `MinAngleBeforeSmoothing`, `MinAngleAfterSmoothing`,
//     `MeanMinAngleBeforeSmoothing`, `MeanMinAngleAfterSmoothing`, and the
//     12-tuple histograms of the triangles' minimum angles in 5-degree bins
//     `MinAngleHistogramBeforeSmoothing`, `MinAngleHistogramAfterSmoothing`) and
//     `SegmentEdges` (2 components: the output vertex ids of every mesh edge
//     lying on an input segment), and the plane used: `PlaneOrigin`,
//     `PlaneAxisU`, `PlaneAxisV`, `PlaneNormal` (one 3-component tuple each).
//   The cell arrays measure the triangles in the plane (u, v), which is the
//   same as in 3D: the in-plane axes are orthonormal.
//
// Errors: bad input (non-finite coordinates, a non-planar input, a degenerate
// PSLG, a request that does not fit in MaximumMemory, ...) is
// reported with one vtkErrorMacro line naming the problem and gives an empty
// output; RequestData still returns 1 so that a pipeline keeps running and
// recovers when the input is fixed. An aborted run (SetAbortExecute, or an
// upstream abort) gives an empty output without an error.
#pragma once

#include "RuppertMeshFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

#include <string> // for MeshAcrossRanks

namespace ruppert
{
struct OptionSpec;
}

class vtkAlgorithmOutput;
class vtkDataObject;
class vtkDataSet;
class vtkMultiProcessController;
class vtkPointSet;
class vtkPolyData;
class vtkUnstructuredGrid;

class RUPPERTMESHFILTERS_EXPORT vtkRuppertMeshFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkRuppertMeshFilter* New();
  vtkTypeMacro(vtkRuppertMeshFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Which part of the plane is meshed (the values of ruppert::DomainMode).
  enum DomainModes
  {
    INTERIOR = 0,     // inside closed loops, minus holes
    CONVEX_HULL = 1,  // the convex hull of the input points
    BOUNDING_BOX = 2, // the paper's bounding square, 3x the input's span
  };

  // Which enclosed faces are holes in the Interior domain (ruppert::HoleRule).
  enum HoleDetectionModes
  {
    AUTO_HOLES = 0,    // SEEDS for input read from a Triangle .poly/.node file, else NESTING
    NESTING_HOLES = 1, // nesting by connected components, plus hole seeds
    SEEDS_HOLES = 2,   // Triangle's -p: only hole seeds make holes
  };

  // The plane the input lies in; see the class comment for the in-plane
  // coordinates each gives.
  enum PlaneModes
  {
    AUTO_PLANE = 0, // an axis plane if a coordinate is constant, else the best fit
    XY_PLANE = 1,   // z = const; u = x, v = y
    YZ_PLANE = 2,   // x = const; u = y, v = z
    XZ_PLANE = 3,   // y = const; u = x, v = z
  };

  ///@{
  /**
   * The optional seeds input (port 1): points marking holes, or regions when
   * they carry the point arrays Region / MaxArea (see the class comment).
   */
  void SetSeedsConnection(vtkAlgorithmOutput* output);
  void SetSeedsData(vtkDataObject* seeds);
  ///@}

  ///@{
  /**
   * Which plane the mesh is built in: Auto (default; the best-fit plane, or
   * an axis plane when a coordinate is constant), XY, YZ or XZ (the dropped
   * coordinate must then be constant within PlanarityTolerance).
   */
  virtual void SetPlane(int value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(Plane, int);
  void SetPlaneToAuto() { this->SetPlane(AUTO_PLANE); }
  void SetPlaneToXY() { this->SetPlane(XY_PLANE); }
  void SetPlaneToYZ() { this->SetPlane(YZ_PLANE); }
  void SetPlaneToXZ() { this->SetPlane(XZ_PLANE); }
  const char* GetPlaneAsString();
  ///@}

  ///@{
  /**
   * How far from the plane an input point may be, as a fraction of the
   * diagonal of the input points' bounding box; farther is an error.
   * Default 1e-6.
   */
  virtual void SetPlanarityTolerance(double value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(PlanarityTolerance, double);
  ///@}

  ///@{
  /**
   * Lower bound on every triangle angle, in degrees (0 turns the angle
   * criterion off). Ruppert's algorithm terminates for bounds up to about
   * 20.7 degrees in theory; in practice up to about 34 with off-centers and
   * up to about 40 with the default locally optimal points and relocation. Above that
   * refinement stops at its internal limit with a warning. At most 45.
   * Default 20.
   */
  virtual void SetMinimumAngle(double value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(MinimumAngle, double);
  ///@}

  ///@{
  /**
   * Upper bound on triangle area; 0 (the default) turns it off.
   */
  virtual void SetMaximumArea(double value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(MaximumArea, double);
  ///@}

  ///@{
  /**
   * Upper bound on the longest edge of every triangle; 0 (the default)
   * turns it off.
   */
  virtual void SetMaximumEdgeLength(double value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(MaximumEdgeLength, double);
  ///@}

  ///@{
  /**
   * Most Steiner points refinement may insert; -1 (the default) for no
   * limit. When the budget runs out the output field array `Converged` is 0.
   */
  virtual void SetMaximumSteinerPoints(vtkIdType value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(MaximumSteinerPoints, vtkIdType);
  ///@}

  ///@{
  /**
   * The part of the plane that is meshed: Interior (default), ConvexHull or
   * BoundingBox; see DomainModes.
   */
  virtual void SetDomain(int value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(Domain, int);
  void SetDomainToInterior() { this->SetDomain(INTERIOR); }
  void SetDomainToConvexHull() { this->SetDomain(CONVEX_HULL); }
  void SetDomainToBoundingBox() { this->SetDomain(BOUNDING_BOX); }
  const char* GetDomainAsString();
  ///@}

  ///@{
  /**
   * Which enclosed faces of the Interior domain are holes (see Domain.h):
   * Auto (default): Seeds when the input came from a Triangle .poly/.node
   * file (field data InputFormat, written by vtkTrianglePolyReader), Nesting
   * otherwise. Nesting: the faces of one connected set of lines share one
   * depth, one more than the face they lie in; odd depths are meshed, even
   * depths are holes (a map of regions with shared borders keeps every
   * region, a lake loop inside an island is a hole). Seeds: every face
   * enclosed by lines is meshed and only hole seeds make holes (Triangle's
   * meaning of a .poly file). Hole seeds remove and region seeds keep their
   * face under both rules.
   */
  virtual void SetHoleDetection(int value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(HoleDetection, int);
  void SetHoleDetectionToAuto() { this->SetHoleDetection(AUTO_HOLES); }
  void SetHoleDetectionToNesting() { this->SetHoleDetection(NESTING_HOLES); }
  void SetHoleDetectionToSeeds() { this->SetHoleDetection(SEEDS_HOLES); }
  const char* GetHoleDetectionAsString();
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

  // Where a skinny triangle is split (the values of ruppert::SteinerPlacement).
  enum SteinerPlacements
  {
    OFF_CENTER = 0,      // Üngör's off-center, the circumcenter when that is nearer
    CIRCUMCENTER = 1,    // always the circumcenter (Ruppert's paper)
    LOCALLY_OPTIMAL = 2, // Erten and Üngör's locally optimal point in the shortest edge's petal
  };

  ///@{
  /**
   * Where a skinny triangle is split. LOCALLY_OPTIMAL (default), see below.
   * OFF_CENTER: at its off-center (Üngör: on the bisector of its shortest edge, no farther than
   * the apex of the triangle that just meets the angle bound) when that is
   * nearer than its circumcenter: the same guarantees with far fewer
   * triangles (about 3x fewer at 33 degrees). CIRCUMCENTER: always at the
   * circumcenter, as in Ruppert's paper. LOCALLY_OPTIMAL: Erten and Üngör's
   * point (SIAM J. Sci. Comput. 31(3), 2009): of the points that see the
   * shortest edge under at least the angle bound, the one farthest from
   * every vertex; it converges at higher bounds (38 degrees; 40 with relocation) with fewer
   * triangles (0.83x the off-centers' at 30 degrees, 0.74x at 33, on Data/).
   * OffCenters Off means CIRCUMCENTER (see OffCenters). The placement applied
   * is the output's field data SteinerPlacement.
   */
  virtual void SetSteinerPlacement(int value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(SteinerPlacement, int);
  void SetSteinerPlacementToOffCenter() { this->SetSteinerPlacement(OFF_CENTER); }
  void SetSteinerPlacementToCircumcenter() { this->SetSteinerPlacement(CIRCUMCENTER); }
  void SetSteinerPlacementToLocallyOptimal() { this->SetSteinerPlacement(LOCALLY_OPTIMAL); }
  // The property's value as the engine names it: "off-center",
  // "circumcenter" or "locally-optimal".
  const char* GetSteinerPlacementAsString();
  // The placement the engine is given: SteinerPlacement, except that
  // OffCenters Off makes it CIRCUMCENTER.
  int GetAppliedSteinerPlacement();
  ///@}

  ///@{
  /**
   * Before a skinny triangle is split, move one of its corners instead when
   * that corner is a Steiner point inside the domain and every triangle
   * around it then meets the bounds (default On). Fewer triangles at every
   * angle bound (0.95x at 30 degrees on Data/, 0.69x at 38) and convergence
   * at 40 degrees; Off: insertion only (Ruppert's algorithm with the chosen
   * placement). The moves made are the field data Relocations.
   */
  vtkSetMacro(RelocateSteinerPoints, bool);
  vtkGetMacro(RelocateSteinerPoints, bool);
  vtkBooleanMacro(RelocateSteinerPoints, bool);
  ///@}

  ///@{
  /**
   * After refinement, merge pairs of free Steiner points into one where
   * every bound still holds (default Off; independent of
   * RelocateSteinerPoints). Fewer triangles at a price: on a square with a
   * hole at 30 degrees (100 k and 1 M triangles) 1-2% fewer where the angle
   * bound sets the count, ~11% fewer where an area bound does, for +79%
   * instructions. The points merged away are the field data
   * RemovedSteinerPoints.
   */
  vtkSetMacro(Coarsen, bool);
  vtkGetMacro(Coarsen, bool);
  vtkBooleanMacro(Coarsen, bool);
  ///@}

  ///@{
  /**
   * The older switch, kept for scripts written before SteinerPlacement: On
   * (default) leaves SteinerPlacement as it is; Off gives CIRCUMCENTER
   * whatever SteinerPlacement says (what Off always meant: Ruppert's
   * circumcenters instead of the smarter points). The two properties never
   * overwrite each other, so the order they are set in (ParaView pushes them
   * in its own order) does not matter.
   */
  vtkSetMacro(OffCenters, bool);
  vtkGetMacro(OffCenters, bool);
  vtkBooleanMacro(OffCenters, bool);
  ///@}

  ///@{
  /**
   * Upper bound on every triangle angle, in degrees (aCute's maximum angle
   * bound); 0 (the default) or 180: off. A triangle with a larger angle is
   * split like a skinny one, at input corners too (the field array
   * TrianglesAboveMaxAngleAtInputAngles counts the triangles left above it:
   * in a converged mesh only at input angles below MinimumAngle). Every
   * triangle has an angle of 60 degrees or more, so a bound in (0, 60] is an
   * error; 90 to 120 is the useful range (no obtuse triangles at 90).
   */
  virtual void SetMaximumAngle(double value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(MaximumAngle, double);
  ///@}

  ///@{
  /**
   * A file to trace the refinement into, as CSV (empty, the default: no
   * trace): the header line
   *   steiner_points,triangles,min_angle_deg,encroached_queue,bad_queue
   * then one row per sample the engine takes (after each of the first 4096
   * insertions, then after every 1/256 growth of the Steiner point count):
   * the Steiner points inserted so far, the triangles of the domain and
   * their smallest angle in degrees then, and the subsegments and bad
   * triangles waiting (Ruppert's Fig. 19 is min_angle_deg against
   * steiner_points). A pass over the mesh per sample: for plots, not for
   * production runs. NumberOfThreads > 1 traces nothing (the header only);
   * under MPI the first rank writes it. A file that cannot be written is an
   * error (empty output).
   */
  vtkSetStringMacro(TraceFile);
  vtkGetStringMacro(TraceFile);
  ///@}

  ///@{
  /**
   * Which segments refinement may put Steiner points on (Triangle's -Y and
   * -YY): SPLIT_SEGMENTS (default) any; NO_BOUNDARY_STEINER_POINTS none on
   * the boundary of the meshed domain (outer boundary and hole boundaries),
   * so that two meshes can share it vertex for vertex; NO_SEGMENT_STEINER_POINTS
   * none on any segment. Points that would encroach or hide behind such a
   * segment are not inserted, so triangles next to it may stay below the
   * bounds: the field arrays MinAngleReached, TrianglesBelowBoundAtSmallInputAngles
   * and PointsRefusedAtProtectedSegments report the cost. Not with
   * ConformingSegments (an error).
   */
  enum SegmentSplittingModes
  {
    SPLIT_SEGMENTS = 0,
    NO_BOUNDARY_STEINER_POINTS = 1,
    NO_SEGMENT_STEINER_POINTS = 2,
  };
  virtual void SetSegmentSplitting(int value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(SegmentSplitting, int);
  ///@}

  ///@{
  /**
   * Off (default): VTK_TRIANGLE cells. On: VTK_QUADRATIC_TRIANGLE cells, the
   * same triangles with one node at the midpoint of every mesh edge, shared
   * by the two triangles on it (the mesh stays straight-sided). The first
   * OutputVertices points are the linear mesh's vertices, in the same order
   * (so InputPointId and SegmentEdges keep their meaning); the mid-edge
   * nodes follow. Point arrays are interpolated halfway along the edge,
   * except VertexKind (5 at a mid-edge node) and InputPointId (-1); cell and
   * field data are those of the linear mesh. See vtkRuppertQuadraticTriangles.h.
   */
  vtkSetMacro(QuadraticTriangles, bool);
  vtkGetMacro(QuadraticTriangles, bool);
  vtkBooleanMacro(QuadraticTriangles, bool);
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
   * Sweeps of smoothing after refinement, 0 (default) to 100; 0 is off.
   * Free Steiner points (never input points nor points on segments) move
   * toward their optimal-Delaunay position when that keeps every triangle
   * valid, does not lower the smallest angle of the triangles around them
   * and keeps the size bounds. Same triangles and connectivity; the mesh may
   * no longer be exactly Delaunay.
   */
  virtual void SetSmoothingIterations(int value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * Threads for the refinement, 1 (default: the serial engine) to 256. When
   * the size bounds (area, edge, size field) ask for a large mesh, N > 1
   * refines N parts of a coarse mesh at once, joined along interfaces that
   * both sides share vertex for vertex (ruppert::MeshOptions::threads,
   * Filters/Engine/ParallelMesher.h); the mesh is deterministic for a given
   * N and has about as many triangles as the serial one (0.1% more at 10 M).
   */
  virtual void SetNumberOfThreads(int value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * A size field: the name of a one-component point array giving the longest
   * edge wanted near each point (empty, the default: none). Read from the
   * optional third input, SizeField (any dataset: a background mesh, an
   * image), when it is connected; else from the input itself, interpolated
   * linearly along and between its lines (through the input's own
   * constrained Delaunay triangulation). A triangle longer than the field at
   * its centroid is split, along with the other bounds; the angle bound
   * grades the mesh between regions of different size. Outside the
   * background, and where the array is not positive, the field asks for
   * nothing.
   */
  vtkSetStringMacro(SizeArrayName);
  vtkGetStringMacro(SizeArrayName);
  ///@}

  /// What the input's 2D cells mean (MeshOptionTable.h's mesh_input).
  enum MeshInputModes
  {
    AUTO_MESH_INPUT = 0,  // a vtkUnstructuredGrid, or polydata whose 2D cells are all triangles: REFINE_MESH
    REFINE_MESH = 1,      // Triangle's -r: the cells are the starting mesh, its borders the constraints
    REMESH = 2,           // the same borders, the interior vertices dropped
    CONSTRAIN_EDGES = 3,  // every cell edge a segment, each polygon a region (the polydata PSLG reading)
  };

  ///@{
  /**
   * What the input's 2D cells (triangles, quads, polygons) mean.
   * REFINE_MESH (Triangle's -r): the cells are the starting mesh. Its
   * constraints are the boundary edges (edges of one cell), the edges
   * between cells of different regions (RegionArrayName) and
   * the input's lines; every other edge may flip or split; the domain is the
   * union of the cells; every vertex a cell uses stays a vertex. REMESH: the
   * same constraints, the vertices on none of them dropped. CONSTRAIN_EDGES:
   * every cell edge is a segment and each polygon a region (how a polydata
   * PSLG is read). AUTO_MESH_INPUT (default): REFINE_MESH for a
   * vtkUnstructuredGrid and for polydata whose 2D cells are all triangles,
   * CONSTRAIN_EDGES for other polydata. See vtkRuppertMeshInput.h.
   */
  virtual void SetMeshInput(int value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(MeshInput, int);
  ///@}

  ///@{
  /**
   * Mesh input: the cell array whose values are regions (edges between
   * cells of different values are constraints; the output's Region array
   * takes the value). Empty (default): the cell array Region when the input
   * has one, else one region per connected set of cells.
   */
  vtkSetStringMacro(RegionArrayName);
  vtkGetStringMacro(RegionArrayName);
  ///@}

  ///@{
  /**
   * Mesh input: a one-component cell array giving each cell's largest
   * triangle area (Triangle's .area; a bound <= 0: none): the engine's area
   * field, a new triangle meets the bound of the cell holding its centroid
   * (Triangle's -ra); the borders between bounds are free. Empty (default):
   * none.
   */
  vtkSetStringMacro(AreaArrayName);
  vtkGetStringMacro(AreaArrayName);
  ///@}

  ///@{
  /**
   * The controller of a parallel run (pvbatch, pvserver under MPI); by
   * default the global controller. With more than one process and the
   * output asked for in one piece per process, every rank's input piece is
   * gathered, every rank meshes the whole input (the same mesh on all), and
   * each keeps its part: a contiguous run of triangles, balanced by count,
   * with the point array GlobalIds and ghost cells when asked for. Null: the
   * input is taken as whole. See vtkRuppertDistributed.h.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /**
   * The most memory the mesh may take, in MB (2^20 bytes): before refining,
   * the filter estimates the triangles the size bounds (MaximumArea,
   * MaximumEdgeLength, region areas, the size field) ask for, on the low
   * side, and a request whose mesh and output grid would need more is
   * refused at once with one error naming the estimate (empty output) instead
   * of running until memory is gone. 0 (the default): the memory the machine
   * has available (Linux MemAvailable; no check where unknown); -1: no check.
   * Memory that runs out anyway is the same kind of one-line error.
   */
  virtual void SetMaximumMemory(double value); // clamped to the range of MeshOptionTable.h
  vtkGetMacro(MaximumMemory, double);
  ///@}

protected:
  vtkRuppertMeshFilter();
  ~vtkRuppertMeshFilter() override;

  // The data types the three input ports accept (see the class comment):
  // the one place that says what the filter can mesh. The output port is
  // the base class's vtkUnstructuredGrid, which the executive creates.
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  // Under MPI with the output asked for in one piece per rank: gather the
  // input pieces, mesh the whole on every rank, agree on success and keep
  // piece `piece` of `pieces` in `output`. Collective: every rank calls it.
  // `inputProblem`: this rank's input could not be read (a bad leaf of a
  // composite input), the error of every rank.
  void MeshAcrossRanks(vtkPointSet* input, vtkPointSet* seeds, vtkDataSet* sizeInput, int piece, int pieces,
    int ghostLevels, vtkUnstructuredGrid* output, const std::string& inputProblem);
  // Mesh one whole input into `output`; false when it reported an error (or
  // was aborted), with an empty output. With `partsController` (under MPI,
  // every rank with the same input) a large size-bounded mesh is refined in
  // parts, one per rank, and `output` is this rank's part (*meshedInParts
  // set); otherwise the whole mesh.
  // `gridInput`: the input was gathered from vtkUnstructuredGrid pieces
  // (MeshInput Auto refines it).
  bool MeshWhole(vtkPointSet* input, vtkPointSet* seeds, vtkDataSet* sizeInput, vtkUnstructuredGrid* output,
    vtkMultiProcessController* partsController = nullptr, int ghostLevels = 0, bool* meshedInParts = nullptr,
    bool gridInput = false);

  double MinimumAngle; // MeshOptionTable.h's default (the constructor)
  double MaximumArea; // MeshOptionTable.h's default (the constructor)
  double MaximumEdgeLength; // MeshOptionTable.h's default (the constructor)
  vtkIdType MaximumSteinerPoints; // MeshOptionTable.h's default (the constructor)
  int Domain; // MeshOptionTable.h's default (the constructor)
  int HoleDetection; // MeshOptionTable.h's default (the constructor)
  bool ConformingSegments; // MeshOptionTable.h's default (the constructor)
  int SteinerPlacement; // MeshOptionTable.h's default (the constructor)
  bool RelocateSteinerPoints; // MeshOptionTable.h's default (the constructor)
  bool Coarsen; // MeshOptionTable.h's default (the constructor)
  bool OffCenters; // MeshOptionTable.h's default (the constructor)
  double MaximumAngle; // MeshOptionTable.h's default (the constructor)
  char* TraceFile = nullptr;
  int SegmentSplitting; // MeshOptionTable.h's default (the constructor)
  bool Refine; // MeshOptionTable.h's default (the constructor)
  int SmoothingIterations; // MeshOptionTable.h's default (the constructor)
  int NumberOfThreads; // MeshOptionTable.h's default (the constructor)
  char* SizeArrayName = nullptr;
  int MeshInput; // MeshOptionTable.h's default (the constructor)
  char* RegionArrayName = nullptr;
  char* AreaArrayName = nullptr;
  bool QuadraticTriangles; // MeshOptionTable.h's default (the constructor)
  int Plane; // MeshOptionTable.h's default (the constructor)
  double PlanarityTolerance; // MeshOptionTable.h's default (the constructor)
  double MaximumMemory; // MeshOptionTable.h's default (the constructor)
  vtkMultiProcessController* Controller = nullptr;

private:
  // property = value clamped to spec's range; Modified() if it changed.
  template <typename T>
  void SetClamped(T& property, T value, const ruppert::OptionSpec& spec);

  vtkRuppertMeshFilter(const vtkRuppertMeshFilter&) = delete;
  void operator=(const vtkRuppertMeshFilter&) = delete;
};
