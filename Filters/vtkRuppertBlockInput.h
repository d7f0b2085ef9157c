// vtkRuppertBlockInput — a composite input (vtkMultiBlockDataSet,
// vtkPartitionedDataSet, vtkPartitionedDataSetCollection) as one
// vtkUnstructuredGrid for the mesh input (vtkRuppertMeshInput.h).
//
// Each leaf is one region: its cells get the region array (RegionArrayName,
// or Region when that is empty) with the leaf's own values of that array
// when it has it (one component), else with the leaf's index among the
// leaves (first leaf 0, in the tree's depth-first order, empty leaves
// counted, so the numbers do not shift when a block is empty). The leaves
// are appended with their coincident points merged (exactly equal
// coordinates), so blocks that share a border share its points and mesh as
// one conforming mesh: the border is a region border and stays a chain of
// mesh edges. Point and cell arrays that every leaf has are carried over.
//
// The combined grid is an unstructured grid, so MeshInput Auto refines its
// 2D cells (a leaf's polygons are cells of its region, not regions of
// their own); Constrain every edge reads them as a PSLG as for one grid.
//
// A leaf that is not a vtkPolyData or vtkUnstructuredGrid, or that has a 3D
// cell, is a vtkRuppertPlanarInput::GraphError of one line naming the leaf.
// A private header of the RuppertMesh::RuppertMeshFilters module.
#pragma once

#include "vtkSmartPointer.h"

class vtkCompositeDataSet;
class vtkUnstructuredGrid;

namespace vtkRuppertBlockInput
{

// The leaves of `input` as one grid with the region array named
// `regionArray` (null or empty: Region). See the file comment.
vtkSmartPointer<vtkUnstructuredGrid> combineBlocks(vtkCompositeDataSet* input, const char* regionArray);

} // namespace vtkRuppertBlockInput
