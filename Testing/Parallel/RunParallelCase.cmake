# RunParallelCase.cmake — one MPI case of the Ruppert Mesh filter (ctest):
#   1. the reference: pvbatch parallel_case.py on one process;
#   2. the same under mpiexec -np NP pvbatch --symmetric;
#   3. check_parallel.py compares the pieces with the reference (or, for the
#      error case, that every rank reported the error and gave no cells).
# Variables: PVBATCH PVPYTHON MPIEXEC PLUGIN DATA CASE NP GHOSTS AREA ANGLE
# MODE (exact|close, see check_parallel.py) WORK SOURCE_DIR VERIFY.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
  if(NOT rc EQUAL 0)
    string(REGEX REPLACE "[^\n]*INFO[^\n]*\n" "" err "${err}")
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message("${out}")
endfunction()

file(REMOVE_RECURSE "${WORK}")
set(mpi ${MPIEXEC} --allow-run-as-root --oversubscribe -np ${NP})
if(NOT CASE STREQUAL "error")
  # The reference on one process; refinement in parts ("bounded") with as
  # many threads as ranks, which makes the same parts.
  set(threads 1)
  if(CASE STREQUAL "bounded")
    set(threads ${NP})
  endif()
  run(${PVBATCH} ${SOURCE_DIR}/parallel_case.py ${PLUGIN} ${DATA} ${CASE} ${WORK}/serial 0 ${threads})
endif()
run(${mpi} ${PVBATCH} --symmetric ${SOURCE_DIR}/parallel_case.py ${PLUGIN} ${DATA} ${CASE} ${WORK}/mpi ${GHOSTS})
if(CASE STREQUAL "error")
  # Every rank reported the one error and gave an empty output.
  foreach(rank RANGE 1 ${NP})
    math(EXPR r "${rank} - 1")
    file(READ "${WORK}/mpi/status-${r}.txt" status)
    if(NOT status MATCHES "cells 0\n" OR NOT status MATCHES "errors 1\n" OR NOT status MATCHES "non-finite coordinate")
      message(FATAL_ERROR "rank ${r}: expected one error naming the non-finite point and no cells:\n${status}")
    endif()
  endforeach()
  message("all ${NP} ranks reported the error of rank 1's piece, with empty outputs")
else()
  set(ENV{RUPPERT_VERIFY_MESH} "${VERIFY}")
  run(${PVPYTHON} ${SOURCE_DIR}/check_parallel.py ${WORK}/serial ${WORK}/mpi ${AREA} ${ANGLE} ${GHOSTS} ${MODE})
endif()
