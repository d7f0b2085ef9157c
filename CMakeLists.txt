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
include(CTest)

# The engine: plain C++17, CGAL kernel predicates only (no VTK, no ParaView).
add_subdirectory(Filters/Engine)

# VTK module (Filters/), command line tool and ParaView plugin (Plugin/).
if(RUPPERT_BUILD_VTK AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/Filters/VTK.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/Filters/VTK.cmake)
endif()

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
