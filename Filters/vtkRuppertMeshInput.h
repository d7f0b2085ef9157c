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
// which. The input triangles are located by a walk across their shared
// edges from the last one found (the output comes in spatial order), and
// where the walk leaves the triangles (a hole, a concave boundary) or runs
// past 4096 steps by a vtkStaticCellLocator over them in the mesh plane,
// built on first use. At 1 M triangles the walk answers every query: 0.8 s
// for the fields of 1 M vertices and triangles, where the locator alone took
// 2.1 s (its build 0.66 s, 1.4 us per FindCell).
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
class vtkPolyData;
class vtkUnstructuredGrid;

namespace vtkRuppertMeshInput
{

// vtkRuppertMeshFilter::MeshInputModes as resolved: REFINE_MESH, REMESH or
// CONSTRAIN_EDGES. Auto: REFINE_MESH for an input with 2D cells that is a
// vtkUnstructuredGrid (or `gridInput`: gathered from unstructured grid
// pieces) or whose 2D cells are all triangles; CONSTRAIN_EDGES otherwise.
// An input without 2D cells is CONSTRAIN_EDGES in every mode (its lines are
// constraints either way).
// Throws on a 3D cell whatever the mode.
int resolveMode(vtkPointSet* input, int meshInput, bool gridInput);

// The input as polydata for the PSLG reading (CONSTRAIN_EDGES): the input
// itself when it is polydata; an unstructured grid's vertices, lines and 2D
// cells (polys) otherwise, sharing its points and point data.
vtkSmartPointer<vtkPolyData> asPolyData(vtkPointSet* input);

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
Conversion convert(vtkPointSet* input, int mode, const char* regionArray, const char* areaArray);

// Once the plane is known: throws when two cells sharing an edge lie on the
// same side of it (a folded, inverted cell) and returns the cells' total area
// in the plane, which the mesh's area must match (cells that overlap without
// sharing an edge cover less than that).
double checkCells(const Conversion& conversion, vtkPointSet* input, const vtkRuppertPlanarInput::PlaneFrame& frame);

// The input's points in the plane: u, v per point.
std::vector<double> planeCoordinates(vtkPointSet* input, const vtkRuppertPlanarInput::PlaneFrame& frame);

// The input's point data onto `output`'s vertices and its cell data onto
// its triangles, with the cell array InputCellId (see the file comment).
// Returns the input triangles an output centroid was not found in (0).
std::size_t transferFields(vtkPointSet* input, const Conversion& conversion,
  const vtkRuppertPlanarInput::PlaneFrame& frame, vtkUnstructuredGrid* output);

} // namespace vtkRuppertMeshInput
