# ruppert-bench: one benchmark case, one mesher (our engine, CGAL's Mesh_2 or
# vtkRuppertMeshFilter) per process; run_benchmarks.py runs every case as a
# separate process, adds Triangle (PyPI) from a virtual environment and writes
# the Markdown table. Built by default; ctest runs only a smoke run with tiny
# sizes (it asserts that every mesher runs and a table comes out, nothing
# about times).
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# ruppert-bench runs CGAL's mesher beside ours, so it needs CGAL (Testing/
# adds the CGAL folder, whose CgalReferenceMesher it links, only then).
if(TARGET CgalReferenceMesher)
  add_executable(ruppert-bench ruppert-bench.cxx)
  # CGAL::CGAL for <CGAL/version.h>; the mesher itself is Testing/CGAL's CgalReferenceMesher.
  target_link_libraries(ruppert-bench PRIVATE CgalReferenceMesher RuppertEngine CGAL::CGAL)
  if(TARGET RuppertMesh::RuppertMeshFilters)
    target_link_libraries(ruppert-bench PRIVATE
      RuppertMesh::RuppertMeshFilters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
    target_compile_definitions(ruppert-bench PRIVATE RUPPERT_BENCH_HAS_VTK)
  endif()
  set_target_properties(ruppert-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

  set(ruppert_bench_meshers ours cgal)
  if(TARGET RuppertMesh::RuppertMeshFilters)
    list(APPEND ruppert_bench_meshers ours-vtk ours-cli)
  endif()
  string(REPLACE ";" "," ruppert_bench_meshers "${ruppert_bench_meshers}")
  add_test(NAME Benchmark.Smoke
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.py --smoke
      --bench $<TARGET_FILE:ruppert-bench> --data ${PROJECT_SOURCE_DIR}/Data
      --meshers ${ruppert_bench_meshers} --output ${CMAKE_CURRENT_BINARY_DIR}/benchmark-smoke.md)
  # The script exits non-zero unless every mesher gave a mesh on every smoke
  # case and the table was written.
  set_tests_properties(Benchmark.Smoke PROPERTIES TIMEOUT 300)

  # faces_bench.py (issue 22): every face (engine, tool, C++ filter, pvbatch
  # with the plugin, ruppertmesh.mesh() and triangulate()), Triangle and the
  # Delaunay floor at the 100-triangle size only, one run each; the script
  # exits 1 unless every face gave a mesh with triangles, 77 (skipped) when
  # the python-venv (Testing/Python's fixture) cannot import ruppertmesh,
  # triangle and numpy. Nothing about times is asserted.
  find_program(RUPPERT_PVBATCH pvbatch)
  if(TARGET RuppertMesh::RuppertMeshFilters AND TARGET ruppert-mesh AND TARGET RuppertMesh AND RUPPERT_PVBATCH)
    add_test(NAME Benchmark.FacesSmoke
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/faces_bench.py --check --sizes 100 --repeat 1
        --bench $<TARGET_FILE:ruppert-bench> --cli $<TARGET_FILE:ruppert-mesh>
        --plugin $<TARGET_FILE:RuppertMesh> --pvbatch ${RUPPERT_PVBATCH}
        --venv ${CMAKE_BINARY_DIR}/python-venv --output ${CMAKE_CURRENT_BINARY_DIR}/faces-smoke.md)
    set_tests_properties(Benchmark.FacesSmoke PROPERTIES
      FIXTURES_REQUIRED python-venv
      SKIP_RETURN_CODE 77
      TIMEOUT 120)
  else()
    message(STATUS "Benchmark.FacesSmoke needs the VTK filter, ruppert-mesh, the plugin and pvbatch; not added")
  endif()
else()
  message(STATUS "CGAL not found: ruppert-bench and Benchmark.Smoke are not built")
endif()

# grading.py (the nested-squares grading benchmark, README "Grading") must keep
# running against the tool: system Python, so no Triangle and no PNG here; the
# assertions about vertex counts are the Grading.* engine tests.
if(TARGET ruppert-mesh)
  add_test(NAME Benchmark.GradingScript
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/grading.py --binary $<TARGET_FILE:ruppert-mesh>
      --no-triangle --no-png)
  set_tests_properties(Benchmark.GradingScript PROPERTIES TIMEOUT 120
    PASS_REGULAR_EXPRESSION "\\| 1e\\+06 \\| 6\\.00 \\| [0-9]+ \\| [0-9]+ \\|")
endif()

# quality_vs_peers.py (issue 14's measurement, README "Measured") must keep
# running against the tool: two small inputs (a Fourier blob and a glyph),
# both meshers, every mesh of ours through verify-mesh; the script exits 1
# when a run or a verification fails, 77 (skipped) without the Triangle venv
# that Testing/Domain's Domain.Venv fixture makes. Nothing about the ratios is
# asserted here.
if(TARGET ruppert-mesh AND TARGET verify-mesh AND EXISTS ${PROJECT_SOURCE_DIR}/Testing/Domain/CMakeLists.txt)
  add_test(NAME Benchmark.QualityVsPeersScript
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/quality_vs_peers.py
      --tool $<TARGET_FILE:ruppert-mesh> --verifier $<TARGET_FILE:verify-mesh>
      --venv ${CMAKE_BINARY_DIR}/domain-venv --data ${PROJECT_SOURCE_DIR}/Data
      --only curved-blob-s1-h8-64,letter-a --convergence 34 --work ${CMAKE_CURRENT_BINARY_DIR}/quality-vs-peers)
  set_tests_properties(Benchmark.QualityVsPeersScript PROPERTIES
    FIXTURES_REQUIRED domain-venv
    SKIP_RETURN_CODE 77
    TIMEOUT 120
    PASS_REGULAR_EXPRESSION "verify-mesh: [1-9][0-9]* meshes of ours passed, 0 runs failed")
endif()
