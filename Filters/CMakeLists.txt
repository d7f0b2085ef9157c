# The VTK module RuppertMesh::RuppertMeshFilters (see vtk.module), built by
# vtk_module_build from Filters/VTK.cmake. The engine (Filters/Engine, target
# RuppertEngine) is a private dependency: no engine header appears in the
# module's public headers, so the client-server and Python wrappers never see it.
vtk_module_add_module(RuppertMesh::RuppertMeshFilters
  CLASSES
    vtkRuppertMeshFilter
    vtkTrianglePolyReader
  # The filter's parts in plain C++, not VTK classes, so their headers are
  # private (neither installed nor wrapped): the engine's vectors adopted by
  # VTK arrays, the composite input's leaves as one grid, the mesh input, the
  # planar input (plane, PSLG, seeds), the point data transfer, the
  # triangles' measures, the QuadraticTriangles conversion, the size field,
  # the TraceFile CSV, and the gathering and spreading of pieces under MPI.
  SOURCES
    vtkRuppertAdoptedArrays.cxx
    vtkRuppertBlockInput.cxx
    vtkRuppertDistributed.cxx
    vtkRuppertMeshInput.cxx
    vtkRuppertOutputGrid.cxx
    vtkRuppertPlanarInput.cxx
    vtkRuppertPointData.cxx
    vtkRuppertQuadraticTriangles.cxx
    vtkRuppertSizeField.cxx
    vtkRuppertTraceFile.cxx
    vtkRuppertTriangleQuality.cxx
  PRIVATE_HEADERS
    vtkRuppertAdoptedArrays.h
    vtkRuppertBlockInput.h
    vtkRuppertDistributed.h
    vtkRuppertMeshInput.h
    vtkRuppertOutputGrid.h
    vtkRuppertPlanarInput.h
    vtkRuppertPointData.h
    vtkRuppertQuadraticTriangles.h
    vtkRuppertSizeField.h
    vtkRuppertTraceFile.h
    vtkRuppertTriangleQuality.h)
vtk_module_link(RuppertMesh::RuppertMeshFilters PRIVATE RuppertEngine)
# Linking the engine gives its public headers (Filters/Engine/include); the
# filter also drives the parallel refinement itself (ParallelMesher.h, under
# MPI with HilbertCurve.h), which are the engine's private headers.
vtk_module_include(RuppertMesh::RuppertMeshFilters PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Engine")
