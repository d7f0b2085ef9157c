// vtkRuppertOutputGrid — the engine's mesh as vtkRuppertMeshFilter's output.
//
// The output side of the filter, in a file of its own: the triangles back in
// the input's plane in 3D, the cell arrays measuring each one (MinAngle,
// MaxAngle, Area, RadiusEdgeRatio: vtkRuppertTriangleQuality.h) and Region,
// the point arrays VertexKind and InputPointId with the input's point data
// carried over (vtkRuppertPointData.h), one field array per engine
// statistic, the mesh edges on input segments and the plane used. A private header of the
// RuppertMesh::RuppertMeshFilters module (not installed, not wrapped).
#pragma once

#include "vtkRuppertPlanarInput.h"

#include "RuppertMesher.h"

class vtkPolyData;
class vtkUnstructuredGrid;

namespace vtkRuppertOutputGrid
{

// Lay `mesh` out in `grid` as the filter's class comment documents. The
// engine's triangles, regions and vertex kinds become VTK arrays without a
// copy (vtkRuppertAdoptedArrays.h) and its plane coordinates are released
// after their last use, so the grid does not come on top of the whole output.
void fillGrid(ruppert::MeshOutput& mesh, const vtkRuppertPlanarInput::PlanarGraph& graph, vtkPolyData* input,
  const ruppert::MeshOptions& options, vtkUnstructuredGrid* grid);

} // namespace vtkRuppertOutputGrid
