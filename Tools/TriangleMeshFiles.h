// TriangleMeshFiles.h — a Triangle mesh (.node + .ele, optional .area) as a
// vtkUnstructuredGrid, for ruppert-mesh's mesh input (Triangle's -r).
//
// The formats, as documented with Triangle:
//   .ele   <#triangles> <nodes per triangle (3 or 6)> <#attributes>
//          <triangle id> <node> <node> <node> [3 more nodes] [attributes]
//   .area  <#triangles>
//          <triangle id> <maximum area>     (-1 or any value <= 0: no bound)
// The .node file of the same name gives the vertices (read by the engine's
// TrianglePolyFile.h); node ids are the ones written there (0- or 1-based).
// Only the three corners of a 6-node triangle are used. The grid gets the
// point array NodeAttribute<i> per vertex attribute, the cell array
// TriangleAttribute<i> per triangle attribute and, with an .area file, the
// cell array TriangleMaxArea. Malformed files throw Failure (kExitInput)
// with "<file>:<line>: <reason>".
#pragma once

#include "vtkSmartPointer.h"

#include <string>

class vtkUnstructuredGrid;

namespace ruppert_mesh
{

// The cell array a .area file becomes.
constexpr const char* kTriangleMaxArea = "TriangleMaxArea";

// `elePath` names the .ele file; the .node (required) and .area (optional)
// files are found beside it under the same name.
vtkSmartPointer<vtkUnstructuredGrid> readTriangleMesh(const std::string& elePath);

} // namespace ruppert_mesh
