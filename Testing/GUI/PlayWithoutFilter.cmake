# cmake -P PlayWithoutFilter.cmake: plays a copy of RuppertMeshFromMenu.xml
# whose Filters > Mesh Generation entry names a filter that does not exist,
# and checks that paraview says so and exits non-zero.
#   -DSCRIPT=<RuppertMeshFromMenu.xml> -DWORK_DIR=<dir> -DPLUGIN_PATH=<dir>
#   -DXVFB_RUN=<xvfb-run> -DPARAVIEW=<paraview> -DDATA_DIR=<repo>/Data
foreach(variable SCRIPT WORK_DIR PLUGIN_PATH XVFB_RUN PARAVIEW DATA_DIR)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "PlayWithoutFilter.cmake needs -D${variable}=...")
  endif()
endforeach()

file(READ "${SCRIPT}" events)
set(entry "command=\"activate\" arguments=\"RuppertMesh\"")
string(FIND "${events}" "${entry}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${SCRIPT} has no menu event ${entry}")
endif()
string(REPLACE "${entry}" "command=\"activate\" arguments=\"NoSuchRuppertFilter\"" events "${events}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(broken "${WORK_DIR}/NoSuchRuppertFilter.xml")
file(WRITE "${broken}" "${events}")

execute_process(
  COMMAND ${CMAKE_COMMAND} -E env "PV_PLUGIN_PATH=${PLUGIN_PATH}"
    "${XVFB_RUN}" -a -s "-screen 0 1280x1024x24"
    "${PARAVIEW}" --dr "--data-directory=${DATA_DIR}" "--test-directory=${WORK_DIR}"
    "--test-script=${broken}" --exit
  WORKING_DIRECTORY "${WORK_DIR}"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output
  TIMEOUT 150)
message("${output}")
if(status EQUAL 0)
  message(FATAL_ERROR "paraview exited 0 although the menu has no NoSuchRuppertFilter")
endif()
if(NOT output MATCHES "couldn't find action +\"NoSuchRuppertFilter\"")
  message(FATAL_ERROR "paraview exited with '${status}' but did not report the missing menu entry")
endif()
message("paraview reported the missing filter and exited with status ${status}, as it must")
