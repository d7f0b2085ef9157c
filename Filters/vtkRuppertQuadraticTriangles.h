// vtkRuppertQuadraticTriangles — linear triangle meshes to VTK_QUADRATIC_TRIANGLE.
//
// The conversion behind vtkRuppertMeshFilter's QuadraticTriangles option, in
// a file of its own. A private header of the RuppertMesh::RuppertMeshFilters
// module (not installed, not wrapped); the tests include it for the
// MidEdgeVertexKind constant and may call Convert directly.
//
// Convert(grid) turns a vtkUnstructuredGrid whose cells are all VTK_TRIANGLE
// into one of VTK_QUADRATIC_TRIANGLE cells, in place:
//   * points: the grid's points keep their ids and coordinates (ids 0 .. n-1),
//     followed by one mid-edge node per mesh edge (ids n .. n+E-1), shared by
//     the two triangles on the edge. The edges are found with a flat array of
//     (smaller id, larger id, slot) records sorted by vertex pair (no per-edge
//     heap objects); mid-edge nodes are numbered in that order (by smaller,
//     then larger corner id), so the result is deterministic.
//   * a mid-edge node is the exact midpoint 0.5 * (a + b) of its edge: the
//     mesh stays straight-sided (no curved boundary is reconstructed), so the
//     quadratic cells have the same geometry as the linear ones;
//   * cell i keeps its corners in their order, then the mid-edge nodes of its
//     edges (0,1), (1,2), (2,0): VTK's node order for a quadratic triangle;
//   * point data: every array is interpolated to a mid-edge node linearly,
//     halfway between its edge's two ends (vtkDataSetAttributes::InterpolateEdge
//     with t = 0.5; VTK rounds integer arrays, string arrays take one end's
//     value), except where an average means nothing: `VertexKind` is
//     MidEdgeVertexKind (5) at every mid-edge node, and the arrays VTK does
//     not interpolate (vtkIdTypeArray, such as the filter's `InputPointId`,
//     global and pedigree ids) are -1 there (no input point);
//   * cell data and field data are left as they are (same cells, same order).
// Returns the number of mid-edge nodes added (0 for a grid without cells), or
// -1, leaving the grid untouched, when a cell is not a VTK_TRIANGLE.
#pragma once

#include "RuppertMeshFiltersModule.h" // for export macro
#include "vtkType.h"

class vtkUnstructuredGrid;

namespace vtkRuppertQuadraticTriangles
{
// The `VertexKind` of a mid-edge node: one past the engine's kinds
// (ruppert::VertexKind 0..4: input, segment split, triangle split, segment
// intersection, bounding box corner).
constexpr unsigned char MidEdgeVertexKind = 5;

RUPPERTMESHFILTERS_EXPORT vtkIdType Convert(vtkUnstructuredGrid* grid);
}
