find_package(GTest REQUIRED)
include(GoogleTest)

# Each folder is one concern; it is added when present.
foreach(dir Verifier PolyFile Engine Fuzz Property VTK CGAL Plugin Consumer Benchmarks GUI Rendering)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    if(dir MATCHES "^(VTK|Plugin|Consumer|GUI|Rendering)$" AND NOT RUPPERT_BUILD_VTK)
      continue()
    endif()
    add_subdirectory(${dir})
  endif()
endforeach()
