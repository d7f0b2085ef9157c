// vtkRuppertMeshInput — a mesh in (vtkUnstructuredGrid, or polydata cells
// meant as a triangulation), as a PSLG for the engine.
//
// The input side of vtkRuppertMeshFilter's MeshInput property, in a file of
// its own. The engine refines a PSLG; a mesh to refine (Triangle's -r)
// becomes one whose constrained Delaunay triangulation is the mesh again,
// with its free edges flipped to Delaunay:
//
//   * points: every point a 2D cell uses (REFINE_MESH), or only those on a
//     constraint (REMESH: the interior vertices dropped), plus vertex cells;
//   * segments (the constraints): the boundary edges (cell edges of exactly
//     one cell), the edges between cells of different regions (RegionArray
//     value) and the input's lines. Every other edge of the input is free:
//     it may flip or split;
//   * one region seed per connected set of cells (cells joined across free
//     edges): the centroid of its largest triangle, strictly inside that
//     triangle and so inside the set's face of the PSLG, with the region's
//     attribute (the RegionArray value, else the set's index), no area bound;
//   * the AreaArray bounds: per triangle of the cells (triangleBound), the
//     engine's area field (MeshOptions::areaField): a new triangle meets the
//     bound of the cell holding its centroid (Triangle's -ra convention);
//   * HoleRule::RegionSeedsOnly: only faces holding a seed are meshed, so the
//     domain is the union of the cells and a hole is wherever there is none.
//
// Quads and polygons are split into triangles only to place seeds, probe the
// size field and carry fields over (the split's diagonals are free edges, the
// engine never sees them): a triangle as it is; a quad along the diagonal
// that leaves both halves turning the quad's way (the other diagonal of a
// non-convex quad is outside it); a polygon of five or more points by
// vtkPolygon's ear clipping in the polygon's own plane (a fan is wrong for a
// non-convex polygon, and the ear clipping is VTK's, already linked).
//
// Vectorised in flat arrays with 32-bit indices: every cell edge is one
// 64-bit key (low id << 32 | high id) beside its cell, sorted once; runs of
// equal keys are the shared edges (a run of one is a boundary edge, of three
// or more a non-manifold edge: overlapping cells). No per-edge allocation.
//
// Fields (transferFields): the input's point data are interpolated linearly
// in the input triangle holding each output vertex (the input vertices are
// copied exactly, by InputPointId), cell data are copied from the input cell
// whose triangle holds each output triangle's centroid, and InputCellId says
// which. The input triangles are located in the plane by the engine's
// ruppert::TriangleValueLookup (a uniform grid of about one cell per
// triangle), the same one that serves the AreaArray bounds.
//
// Orientation: cells may come either way round (a mesh seen from the other
// side of its plane, clockwise files, a mesh of mixed turns); the
// constraints are undirected edges, the fold check compares the sides of
// each shared edge, and areas, seeds and lookups do not depend on the turn,
// so a clockwise cell is meshed as its counter-clockwise twin. Only two
// cells on the same side of their shared edge (a fold) are an error.
//
// Problems are thrown as vtkRuppertPlanarInput::GraphError (one line). A
// private header of the RuppertMesh::RuppertMeshFilters module.
#pragma once

#include "vtkRuppertPlanarInput.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstdint>
#include <vector>

class vtkPointSet;
namespace ruppert
{
class TriangleValueLookup;
}
class vtkPolyData;
class vtkUnstructuredGrid;

namespace vtkRuppertMeshInput
{

// Cells of one kind, flat: the input cell id of each and its point ids.
struct CellList
{
  std::vector<std::uint32_t> cell;     // the input cell id of each
  std::vector<std::uint32_t> start{ 0 }; // where each one's points start in `points`
  std::vector<std::uint32_t> points;

  std::size_t size() const { return this->cell.size(); }
  const std::uint32_t* of(std::size_t c) const { return this->points.data() + this->start[c]; }
  int count(std::size_t c) const { return static_cast<int>(this->start[c + 1] - this->start[c]); }
  void add(vtkIdType id, const vtkIdType* ids, vtkIdType n)
  {
    this->cell.push_back(static_cast<std::uint32_t>(id));
    this->points.insert(this->points.end(), ids, ids + n);
    this->start.push_back(static_cast<std::uint32_t>(this->points.size()));
  }
};

// The input's cells, read in one walk: 2D cells as rings of corners
// (`faces`: triangles, quads, pixels in ring order, polygons; a quadratic
// cell's corners), lines and polylines, vertices and polyvertices, triangle
// strips (ignored by every reading, counted for a warning).
struct InputCells
{
  CellList faces, lines, vertices, strips;
  bool allTriangles = true; // every 2D cell a VTK_TRIANGLE
};

// Throws on a 3D cell, a cell type none of the readings takes, or a point id
// out of range (one line naming the cell).
InputCells readCells(vtkPointSet* input);

// vtkRuppertMeshFilter::MeshInputModes as resolved: REFINE_MESH, REMESH or
// CONSTRAIN_EDGES. Auto: REFINE_MESH for an input with 2D cells that is a
// vtkUnstructuredGrid (or `gridInput`: gathered from unstructured grid
// pieces) or whose 2D cells are all triangles; CONSTRAIN_EDGES otherwise.
// An input without 2D cells is CONSTRAIN_EDGES in every mode (its lines are
// constraints either way).
int resolveMode(const InputCells& cells, vtkPointSet* input, int meshInput, bool gridInput);

// The input as polydata for the PSLG reading (CONSTRAIN_EDGES): the input
// itself when it is polydata; an unstructured grid's vertices, lines and 2D
// cells (polys) otherwise, sharing its points and point data.
vtkSmartPointer<vtkPolyData> asPolyData(vtkPointSet* input, const InputCells& cells);

struct Conversion
{
  // The PSLG: the input's points (shared, no point data: the fields are
  // carried by transferFields), vertex cells and one line per constraint.
  vtkSmartPointer<vtkPolyData> pslg;
  // One region seed per connected set of cells, in 3D (point arrays Region
  // and MaxArea, as the Seeds port takes them).
  vtkSmartPointer<vtkPolyData> seeds;
  // The 2D cells split into triangles, in 3D (the input's points and point
  // data): the size field's background on mesh input.
  vtkSmartPointer<vtkPolyData> triangulated;
  std::vector<std::uint32_t> triangles;    // VTK point ids, three per triangle
  std::vector<std::uint32_t> triangleCell; // the input cell of each triangle
  std::vector<std::uint32_t> triangleFace; // the 2D cell (index among the 2D cells) of each triangle
  // The AreaArray bound of each triangle's cell (<= 0 or NaN: none); empty
  // without an AreaArray.
  std::vector<double> triangleBound;
  // Every interior (shared, free or not) cell edge: a, b, the opposite
  // corners c, d of the triangles on either side, and the two cells; for the
  // fold check.
  std::vector<std::uint32_t> sharedEdges; // a, b, c, d, cellC, cellD per edge
  std::size_t constraints = 0;
  std::size_t regions = 0; // connected sets of cells (= seeds)
  std::size_t cells2d = 0;
};

// Reads the input's cells as a mesh (mode REFINE_MESH or REMESH).
// regionArray / areaArray: the filter's RegionArrayName and AreaArrayName
// (null or empty: the cell array Region if any / none).
Conversion convert(
  vtkPointSet* input, const InputCells& cells, int mode, const char* regionArray, const char* areaArray);

// The input's points in the plane: u, v per point (projected once; every
// step below takes these).
std::vector<double> planeCoordinates(vtkPointSet* input, const vtkRuppertPlanarInput::PlaneFrame& frame);

// The total area of `triangles` (three point ids each) over points `uv` (u,
// v per point), either turn: the input cells' and the mesh's.
double triangleArea(const std::vector<double>& uv, const std::vector<std::uint32_t>& triangles);

// Once the plane is known (`uv`, planeCoordinates): throws when two cells
// sharing an edge lie on the same side of it (a folded, inverted cell) and
// returns the cells' total area in the plane, which the mesh's area must
// match (cells that overlap without sharing an edge cover less than that).
double checkCells(const Conversion& conversion, const std::vector<double>& uv);

// The input's point data onto `output`'s vertices and its cell data onto
// its triangles, with the cell array InputCellId (see the file comment);
// `triangles` locates Conversion::triangles in the plane. Returns the output
// points and centroids found in no input triangle (the closest one used; 0).
std::size_t transferFields(vtkPointSet* input, const Conversion& conversion,
  const ruppert::TriangleValueLookup& triangles, const vtkRuppertPlanarInput::PlaneFrame& frame,
  vtkUnstructuredGrid* output);

} // namespace vtkRuppertMeshInput
