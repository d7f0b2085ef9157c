# Testing/Parity: the same inputs through RuppertMesh's six faces give the
# same mesh, bit for bit (issue 20): the tool ruppert-mesh, vtkRuppertMeshFilter
# in C++ (ruppert-parity-filter, ParityFilter.cxx), the ParaView plugin in
# pvpython, and the pip package's ruppertmesh.mesh(), ruppertmesh.triangulate()
# and ruppertmesh.vtk.mesh() (run_parity.py says how they are compared;
# parity_cases.py holds the inputs, the option sets and each face's spelling).
#
# Parity.Defaults gives every face no option at all: it holds the faces'
# defaults to one another (it fails while ruppertmesh.mesh() and
# ruppertmesh.vtk.mesh() default to min_angle=30 and the rest to 20; with
# mesh()'s default at 20 it passes). Parity.Options: every other option set,
# each with an explicit minimum angle. About 10 s and 35 s. Both need the pip package's venv (fixture
# python-venv of Testing/Python) and are SKIPPED (77) without it. No
# rendering, so no xvfb lock; the pvpython run is one process per test.
if(NOT TARGET ruppert-mesh OR NOT TARGET verify-mesh OR NOT TARGET RuppertMesh OR NOT ruppert_pvpython)
  message(STATUS "Testing/Parity: needs ruppert-mesh, verify-mesh, the plugin and pvpython; not added")
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_executable(ruppert-parity-filter ParityFilter.cxx)
target_link_libraries(ruppert-parity-filter PRIVATE
  RuppertMesh::RuppertMeshFilters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOLegacy VTK::IOXML)
vtk_module_autoinit(TARGETS ruppert-parity-filter MODULES
  RuppertMesh::RuppertMeshFilters VTK::IOLegacy VTK::IOXML)

# The venv Testing/Python makes (python_venv.py), by its path: a variable of
# that directory is not seen here.
set(ruppert_parity_venv "${CMAKE_BINARY_DIR}/python-venv")
set(ruppert_parity_all_sets
  q20 q30-area off-center hull box max-angle-110 no-relocation coarsen smooth-5 nesting no-boundary-steiner
  conforming)
string(JOIN "," ruppert_parity_sets ${ruppert_parity_all_sets})
foreach(test Defaults Options)
  if(test STREQUAL "Defaults")
    set(sets defaults)
  else()
    set(sets "${ruppert_parity_sets}")
  endif()
  add_test(NAME Parity.${test}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_parity.py
      --venv ${ruppert_parity_venv}
      --tool $<TARGET_FILE:ruppert-mesh>
      --filter $<TARGET_FILE:ruppert-parity-filter>
      --pvpython ${ruppert_pvpython}
      --plugin $<TARGET_FILE:RuppertMesh>
      --verifier $<TARGET_FILE:verify-mesh>
      --data ${PROJECT_SOURCE_DIR}/Data
      --work ${CMAKE_CURRENT_BINARY_DIR}/${test}
      --sets ${sets})
  set_tests_properties(Parity.${test} PROPERTIES
    FIXTURES_REQUIRED python-venv
    SKIP_RETURN_CODE 77
    TIMEOUT 240
    LABELS "parity;python")
endforeach()
