// vtkRuppertPointData — carrying the input's point data onto the mesh.
//
// The point data part of vtkRuppertMeshFilter's output, in a file of its own.
// Every input point array is interpolated to each mesh vertex as a weighted
// combination of input points' values, by three rules: an input vertex is its
// input point; a vertex on an input segment is interpolated linearly between
// the segment's ends; any other vertex barycentrically in the triangle of the
// input's own constrained Delaunay triangulation (the engine run again,
// without refinement, over the convex hull) holding it, or at the closest
// point of that triangulation. The rules' geometry is explained with the code
// in the .cxx. A private header of the RuppertMesh::RuppertMeshFilters module
// (not installed, not wrapped): plain C++ over VTK data, no VTK class.
#pragma once

#include "vtkRuppertPlanarInput.h"

#include "RuppertMesher.h"
#include "vtkType.h"

#include <vector>

class vtkPointData;

namespace vtkRuppertPointData
{

// For every output vertex, the input point it came from (the first one when
// duplicates were merged), -1 for Steiner points.
std::vector<vtkIdType> inputIdsOfVertices(
  const ruppert::MeshOutput& mesh, const vtkRuppertPlanarInput::PlanarGraph& graph);

// The mesh's point data: every input array interpolated with the three rules,
// one vertex at a time.
void transferPointData(vtkPointData* inputData, const vtkRuppertPlanarInput::PlanarGraph& graph,
  const ruppert::MeshOptions& options, const ruppert::MeshOutput& mesh,
  const std::vector<vtkIdType>& vertexInputIds, vtkPointData* outputData);

} // namespace vtkRuppertPointData
