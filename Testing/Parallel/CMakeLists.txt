# Testing/Parallel: the filter under MPI the way ParaView users run it
# (pvbatch, and a pvpython client on mpiexec -np 2 pvserver). The union of
# the ranks' pieces must be the one-process mesh, and pass the independent
# verifier; an error on one rank must be an error on all, never a hang.
# The machine has 2 cores: the MPI tests oversubscribe them, so they hold the
# resource lock "mpi" and count as 2 processors; the cases are small.
if(NOT TARGET RuppertMesh OR NOT TARGET verify-mesh)
  return()
endif()
find_program(RUPPERT_MPIEXEC mpiexec)
find_program(RUPPERT_PVBATCH pvbatch)
find_program(RUPPERT_PVSERVER pvserver)
if(NOT RUPPERT_MPIEXEC OR NOT RUPPERT_PVBATCH OR NOT RUPPERT_PVSERVER)
  message(STATUS "Testing/Parallel: mpiexec, pvbatch or pvserver not found; MPI tests not added")
  return()
endif()

# name        case   ranks ghost levels area (or "loop") angle  reference (check_parallel.py)
set(ruppert_parallel_cases
  "SliceNp2     slice  2     1            loop           25     close"
  "SliceNp3     slice  3     0            loop           25     close"
  "PolyNp3      poly   3     1            32.856         30     exact"
  "BoundedNp2   bounded 2    1            0.96           30     parts"
  "BoundedNp3   bounded 3    0            0.96           30     parts"
  "ErrorNp3     error  3     0            0              0      -")
foreach(entry IN LISTS ruppert_parallel_cases)
  string(REGEX REPLACE " +" ";" fields "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 case)
  list(GET fields 2 ranks)
  list(GET fields 3 ghosts)
  list(GET fields 4 area)
  list(GET fields 5 angle)
  list(GET fields 6 mode)
  add_test(NAME Parallel.${name}
    COMMAND ${CMAKE_COMMAND}
      -DPVBATCH=${RUPPERT_PVBATCH} -DPVPYTHON=${ruppert_pvpython} -DMPIEXEC=${RUPPERT_MPIEXEC}
      -DPLUGIN=$<TARGET_FILE:RuppertMesh> -DDATA=${PROJECT_SOURCE_DIR}/Data -DCASE=${case} -DNP=${ranks}
      -DGHOSTS=${ghosts} -DAREA=${area} -DANGLE=${angle} -DMODE=${mode} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DVERIFY=$<TARGET_FILE:verify-mesh>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/RunParallelCase.cmake)
  set_tests_properties(Parallel.${name} PROPERTIES
    RESOURCE_LOCK mpi PROCESSORS 2 TIMEOUT 300 LABELS "mpi")
endforeach()

add_test(NAME Parallel.ClientServer
  COMMAND ${ruppert_pvpython} ${CMAKE_CURRENT_SOURCE_DIR}/client_server.py
    $<TARGET_FILE:RuppertMesh> ${RUPPERT_MPIEXEC} ${RUPPERT_PVSERVER} ${CMAKE_CURRENT_BINARY_DIR}/ClientServer)
set_tests_properties(Parallel.ClientServer PROPERTIES
  ENVIRONMENT "RUPPERT_VERIFY_MESH=$<TARGET_FILE:verify-mesh>"
  RESOURCE_LOCK mpi PROCESSORS 2 TIMEOUT 300 LABELS "mpi")
