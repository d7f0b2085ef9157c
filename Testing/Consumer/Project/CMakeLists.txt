# A project outside RuppertMesh that uses its CMake package, the way a user's
# own application would:
#
#   find_package(RuppertMesh REQUIRED)
#   target_link_libraries(app PRIVATE RuppertMesh::RuppertMeshFilters)
#
# Configure it with -DCMAKE_PREFIX_PATH=<RuppertMesh install prefix> (or
# -DRuppertMesh_DIR=<RuppertMesh build>/lib/cmake/RuppertMesh). Testing/Consumer/
# builds and runs it from ctest against a fresh install.
cmake_minimum_required(VERSION 3.16)
project(RuppertMeshConsumer LANGUAGES CXX)

find_package(RuppertMesh 0.1 REQUIRED)

# ctest passes the package folder it means to test, so that a RuppertMesh found
# anywhere else (another prefix, the build tree) fails the test instead of
# passing it for the wrong reason.
if(DEFINED RUPPERT_EXPECTED_PACKAGE_DIR)
  get_filename_component(found_dir "${RuppertMesh_DIR}" REALPATH)
  get_filename_component(expected_dir "${RUPPERT_EXPECTED_PACKAGE_DIR}" REALPATH)
  if(NOT found_dir STREQUAL expected_dir)
    message(FATAL_ERROR "found RuppertMesh in ${found_dir}, expected ${expected_dir}")
  endif()
endif()
if(NOT TARGET RuppertMesh::RuppertMeshFilters OR NOT TARGET RuppertMesh::RuppertEngine)
  message(FATAL_ERROR "the RuppertMesh package has no RuppertMeshFilters or RuppertEngine target")
endif()

# The VTK module for the VTK pipeline, the engine for the direct call, and the
# VTK classes main.cxx uses itself.
add_executable(ruppert-consumer main.cxx)
target_link_libraries(ruppert-consumer PRIVATE
  RuppertMesh::RuppertMeshFilters
  RuppertMesh::RuppertEngine
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
