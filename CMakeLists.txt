cmake_minimum_required(VERSION 3.16)
project(RuppertMesh VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(RUPPERT_BUILD_VTK "Build the VTK filter module, the ruppert-mesh tool and the ParaView plugin" ON)
# The Python module ruppertmesh (python/): the engine and a nanobind binding,
# no VTK. pyproject.toml turns it on (and VTK, the tests and the C++ package
# off), so `pip install .` builds only Filters/Engine and python/.
option(RUPPERT_BUILD_PYTHON "Build the Python module ruppertmesh (python/)" OFF)
option(RUPPERT_INSTALL_CXX_PACKAGE "Install the engine library, its headers and the CMake package RuppertMesh" ON)
if(RUPPERT_BUILD_VTK AND NOT RUPPERT_INSTALL_CXX_PACKAGE)
  # The VTK module's export set names the engine: it is installed with it.
  message(FATAL_ERROR "RUPPERT_INSTALL_CXX_PACKAGE=OFF needs RUPPERT_BUILD_VTK=OFF (the VTK module exports the engine)")
endif()
include(CTest)
include(GNUInstallDirs)

# Where `cmake --install` puts the CMake package (RuppertMeshConfig.cmake and
# the exported targets); the build tree gets the same layout under
# <build>/<this>, so an outside project can use either. Filters/VTK.cmake
# passes it to vtk_module_build, which exports the VTK module there.
set(RUPPERT_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/RuppertMesh")
# The public headers of the engine and of the VTK module go to one folder.
set(RUPPERT_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/RuppertMesh")

# The engine: plain C++17 and the standard library (no CGAL, no VTK, no ParaView).
add_subdirectory(Filters/Engine)

# VTK module (Filters/), command line tool and ParaView plugin (Plugin/).
if(RUPPERT_BUILD_VTK AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/Filters/VTK.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/Filters/VTK.cmake)
endif()

# The Python module, built by pip through scikit-build-core (pyproject.toml).
if(RUPPERT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(RUPPERT_INSTALL_CXX_PACKAGE)
  # The installed CMake package RuppertMesh: find_package(RuppertMesh) gives
  # RuppertMesh::RuppertEngine (the engine alone) and, when the VTK module is
  # built, RuppertMesh::RuppertMeshFilters. Both are static libraries, so their
  # link dependencies (the engine, threads, VTK) are part of the export;
  # cmake/RuppertMeshConfig.cmake.in finds threads and ParaView's VTK for them.
  install(TARGETS RuppertEngine EXPORT RuppertMeshTargets
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  # The engine's public headers are the folder Filters/Engine/include, all of
  # it (Filters/Engine/CMakeLists.txt says which and why).
  install(DIRECTORY Filters/Engine/include/
    DESTINATION "${RUPPERT_INSTALL_INCLUDEDIR}"
    FILES_MATCHING PATTERN "*.h")
  if(NOT TARGET RuppertMesh::RuppertMeshFilters)
    # Without the VTK module nobody else installs the export set; with it,
    # vtk_module_build (Filters/VTK.cmake) exports and installs the same set
    # to the same file, RuppertMesh-targets.cmake.
    export(EXPORT RuppertMeshTargets NAMESPACE RuppertMesh::
      FILE "${PROJECT_BINARY_DIR}/${RUPPERT_INSTALL_CMAKEDIR}/RuppertMesh-targets.cmake")
    install(EXPORT RuppertMeshTargets NAMESPACE RuppertMesh::
      DESTINATION "${RUPPERT_INSTALL_CMAKEDIR}"
      FILE "RuppertMesh-targets.cmake")
  endif()
  # The config file refers only to files beside it, so one copy serves the build
  # tree (<build>/<RUPPERT_INSTALL_CMAKEDIR>) and the install tree.
  set(RUPPERT_CONFIG_HAS_VTK_MODULE OFF)
  if(TARGET RuppertMesh::RuppertMeshFilters)
    set(RUPPERT_CONFIG_HAS_VTK_MODULE ON)
  endif()
  include(CMakePackageConfigHelpers)
  configure_package_config_file(cmake/RuppertMeshConfig.cmake.in
    "${PROJECT_BINARY_DIR}/${RUPPERT_INSTALL_CMAKEDIR}/RuppertMeshConfig.cmake"
    INSTALL_DESTINATION "${RUPPERT_INSTALL_CMAKEDIR}"
    NO_SET_AND_CHECK_MACRO NO_CHECK_REQUIRED_COMPONENTS_MACRO)
  # 0.x: a new minor version may change the API.
  write_basic_package_version_file(
    "${PROJECT_BINARY_DIR}/${RUPPERT_INSTALL_CMAKEDIR}/RuppertMeshConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)
  install(FILES
      "${PROJECT_BINARY_DIR}/${RUPPERT_INSTALL_CMAKEDIR}/RuppertMeshConfig.cmake"
      "${PROJECT_BINARY_DIR}/${RUPPERT_INSTALL_CMAKEDIR}/RuppertMeshConfigVersion.cmake"
    DESTINATION "${RUPPERT_INSTALL_CMAKEDIR}")
endif()

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
