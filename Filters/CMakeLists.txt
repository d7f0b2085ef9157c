# The VTK module RuppertMesh::RuppertMeshFilters (see vtk.module), built by
# vtk_module_build from Filters/VTK.cmake. The engine (Filters/Engine, target
# RuppertEngine) is a private dependency: no engine header appears in the
# module's public headers, so the client-server and Python wrappers never see it.
vtk_module_add_module(RuppertMesh::RuppertMeshFilters
  CLASSES
    vtkRuppertMeshFilter
    vtkTrianglePolyReader
  # The QuadraticTriangles conversion: a plain function, not a VTK class, so
  # its header is private (neither installed nor wrapped).
  SOURCES
    vtkRuppertQuadraticTriangles.cxx
    vtkRuppertSizeField.cxx
  PRIVATE_HEADERS
    vtkRuppertQuadraticTriangles.h
    vtkRuppertSizeField.h)
vtk_module_link(RuppertMesh::RuppertMeshFilters PRIVATE RuppertEngine)
