# Mesh input (issue 21): triangulations refined as Triangle's -r does, through
# the C++ filter (its Python wrapping), the plugin in pvpython and the tool,
# every mesh through verify-mesh, the count compared with PyPI triangle's
# -rq30 (the domain-venv fixture). See test_mesh_input.py.
# The adaptive loop (adaptive_loop.py): solve a steep front, estimate, mark,
# refine with AreaArrayName, four rounds; needs only pvpython, the plugin and
# the verifier (no X: the picture for docs/filter.md is a separate command).
if(ruppert_pvpython AND TARGET RuppertMesh AND TARGET verify-mesh)
  add_test(NAME MeshInput.AdaptiveLoop
    COMMAND ${ruppert_pvpython} ${CMAKE_CURRENT_SOURCE_DIR}/adaptive_loop.py
      $<TARGET_FILE:RuppertMesh> $<TARGET_FILE:verify-mesh> ${CMAKE_CURRENT_BINARY_DIR}/adaptive-work)
  set_tests_properties(MeshInput.AdaptiveLoop PROPERTIES TIMEOUT 120 LABELS "mesh-input")
endif()

# Composite input as the GUI builds it (GroupDatasets of two Delaunay2D
# squares), bad leaves, and a clockwise .node/.ele through the tool; every
# mesh through the verifier (test_block_input.py).
if(ruppert_pvpython AND TARGET RuppertMesh AND TARGET verify-mesh AND TARGET ruppert-mesh)
  add_test(NAME MeshInput.BlockInput
    COMMAND ${ruppert_pvpython} ${CMAKE_CURRENT_SOURCE_DIR}/test_block_input.py
      $<TARGET_FILE:RuppertMesh> $<TARGET_FILE:verify-mesh> $<TARGET_FILE:ruppert-mesh>
      ${CMAKE_CURRENT_BINARY_DIR}/block-work)
  set_tests_properties(MeshInput.BlockInput PROPERTIES TIMEOUT 120 LABELS "mesh-input")
endif()

# Files as ParaView saves them (appended raw data) read by the tool: a slice
# (.vtp), a mesh (.vtu) and a size field (.vti) (test_paraview_saved_files.py).
if(ruppert_pvpython AND TARGET verify-mesh AND TARGET ruppert-mesh)
  add_test(NAME MeshInput.ParaViewSavedFiles
    COMMAND ${ruppert_pvpython} ${CMAKE_CURRENT_SOURCE_DIR}/test_paraview_saved_files.py
      $<TARGET_FILE:ruppert-mesh> $<TARGET_FILE:verify-mesh> ${CMAKE_CURRENT_BINARY_DIR}/saved-work)
  set_tests_properties(MeshInput.ParaViewSavedFiles PROPERTIES TIMEOUT 120 LABELS "mesh-input;tool")
endif()

if(NOT ruppert_pvpython OR NOT TARGET RuppertMeshFiltersPython OR NOT TARGET RuppertMesh OR NOT ruppert_domain_venv)
  message(STATUS "Testing/MeshInput: needs pvpython, the VTK Python wrapping, the plugin and Python; not added")
  return()
endif()
set(ruppert_mesh_input_work "${CMAKE_CURRENT_BINARY_DIR}/work")
add_test(NAME MeshInput.RefineTriangulations
  COMMAND ${ruppert_pvpython} ${CMAKE_CURRENT_SOURCE_DIR}/test_mesh_input.py
    $<TARGET_FILE:RuppertMesh> ${PROJECT_SOURCE_DIR}/Data $<TARGET_FILE:verify-mesh> $<TARGET_FILE:ruppert-mesh>
    ${ruppert_domain_venv}/bin/python ${ruppert_mesh_input_work} "${PROJECT_BINARY_DIR}/${RUPPERT_PYTHON_SITE_PACKAGES}")
set_tests_properties(MeshInput.RefineTriangulations PROPERTIES
  FIXTURES_REQUIRED domain-venv
  TIMEOUT 300
  LABELS "mesh-input;triangle")

# Under MPI: the .vtu meshes the serial test writes, refined on one rank and
# on two (the same mesh), and a grid with a tetra (an error on every rank).
find_program(RUPPERT_MPIEXEC mpiexec)
find_program(RUPPERT_PVBATCH pvbatch)
if(RUPPERT_MPIEXEC AND RUPPERT_PVBATCH)
  set(ruppert_mpi_args $<TARGET_FILE:RuppertMesh> ${ruppert_mesh_input_work}/first-mesh.vtu
    ${ruppert_mesh_input_work}/tetra.vtu ${ruppert_mesh_input_work}/mpi-count.txt)
  add_test(NAME MeshInput.OneRank
    COMMAND ${RUPPERT_PVBATCH} ${CMAKE_CURRENT_SOURCE_DIR}/mesh_input_mpi.py ${ruppert_mpi_args})
  add_test(NAME MeshInput.TwoRanks
    COMMAND ${RUPPERT_MPIEXEC} --allow-run-as-root --oversubscribe -np 2
      ${RUPPERT_PVBATCH} ${CMAKE_CURRENT_SOURCE_DIR}/mesh_input_mpi.py ${ruppert_mpi_args})
  set_tests_properties(MeshInput.RefineTriangulations PROPERTIES FIXTURES_SETUP mesh-input-files)
  set_tests_properties(MeshInput.OneRank PROPERTIES FIXTURES_REQUIRED mesh-input-files FIXTURES_SETUP mesh-input-count)
  set_tests_properties(MeshInput.TwoRanks PROPERTIES FIXTURES_REQUIRED "mesh-input-files;mesh-input-count")
  set_tests_properties(MeshInput.OneRank MeshInput.TwoRanks PROPERTIES TIMEOUT 120 LABELS "mesh-input;mpi")
  # Two ranks oversubscribe the two cores: one MPI test at a time, as in
  # Testing/Parallel.
  set_tests_properties(MeshInput.TwoRanks PROPERTIES RESOURCE_LOCK mpi PROCESSORS 2)
endif()
