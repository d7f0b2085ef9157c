# RunConsumer.cmake — configure, build and run the outside project in
# Project/ against a RuppertMesh package, as `cmake -P` from ctest:
#
#   -DPROJECT_DIR=<Project/>  -DWORK_DIR=<fresh build folder>
#   -DPACKAGE_DIR=<folder holding RuppertMeshConfig.cmake>
#   -DPREFIX=<install prefix>  find the package through CMAKE_PREFIX_PATH,
#                              the way users do; without it, RuppertMesh_DIR
#   -DFORBIDDEN_PATHS=<a;b>    paths no installed CMake file may mention (the
#                              source and build trees of RuppertMesh)
#   -DGENERATOR, -DMAKE_PROGRAM, -DCXX_COMPILER, -DBUILD_TYPE: as RuppertMesh's
foreach(var PROJECT_DIR WORK_DIR PACKAGE_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "RunConsumer.cmake: ${var} is not set")
  endif()
endforeach()

if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()

# An installed package must not point back into the tree it was built in:
# once that is deleted, such a path breaks every consumer. (The test's prefix
# lies inside the build tree, so paths into the prefix are taken out first.)
if(FORBIDDEN_PATHS)
  file(GLOB package_files "${PACKAGE_DIR}/*.cmake")
  if(NOT package_files)
    message(FATAL_ERROR "no CMake files in ${PACKAGE_DIR}")
  endif()
  foreach(package_file IN LISTS package_files)
    file(READ "${package_file}" text)
    if(PREFIX)
      string(REPLACE "${PREFIX}/" "<prefix>/" text "${text}")
    endif()
    foreach(path IN LISTS FORBIDDEN_PATHS)
      string(FIND "${text}" "${path}/" at)
      if(NOT at EQUAL -1)
        message(FATAL_ERROR "${package_file} refers to ${path}")
      endif()
    endforeach()
  endforeach()
endif()

# A fresh configure every run: a cached RuppertMesh_DIR would hide a package
# that can no longer be found.
file(REMOVE_RECURSE "${WORK_DIR}")
set(configure_args
  -S "${PROJECT_DIR}" -B "${WORK_DIR}" -G "${GENERATOR}"
  "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
  "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
  "-DRUPPERT_EXPECTED_PACKAGE_DIR=${PACKAGE_DIR}")
if(MAKE_PROGRAM)
  list(APPEND configure_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
if(PREFIX)
  list(APPEND configure_args "-DCMAKE_PREFIX_PATH=${PREFIX}")
else()
  list(APPEND configure_args "-DRuppertMesh_DIR=${PACKAGE_DIR}")
endif()

function(run_step name)
  execute_process(COMMAND ${ARGN}
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${name}:\n${out}${err}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${name} failed (${status})")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("configure" "${CMAKE_COMMAND}" ${configure_args})
run_step("build" "${CMAKE_COMMAND}" --build "${WORK_DIR}")
# Static libraries only: nothing of RuppertMesh is needed at run time, and
# ParaView's VTK is found through the program's RUNPATH, not the environment.
run_step("run" "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH "${WORK_DIR}/ruppert-consumer")
if(NOT step_output MATCHES "all checks passed")
  message(FATAL_ERROR "ruppert-consumer did not report success")
endif()
