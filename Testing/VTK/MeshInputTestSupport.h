// MeshInputTestSupport.h — what the mesh input tests (TestMeshInput,
// TestBlockInput) share beyond FilterTestSupport.h: a point cloud
// triangulated by vtkDelaunay2D, the triangulation users feed the filter.
#pragma once

#include "vtkDelaunay2D.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

namespace filtertest
{

// vtkDelaunay2D of `cloud`'s points (its point data carried along).
inline vtkSmartPointer<vtkPolyData> delaunayOf(vtkPolyData* cloud)
{
  vtkNew<vtkDelaunay2D> delaunay;
  delaunay->SetInputData(cloud);
  delaunay->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(delaunay->GetOutput());
  return out;
}

} // namespace filtertest
