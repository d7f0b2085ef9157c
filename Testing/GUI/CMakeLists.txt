# GUI test of the ParaView plugin: ParaView's own test player (QtTesting)
# plays RuppertMeshFromMenu.xml in the real paraview client under Xvfb:
# File > Open Data/letter-a.poly, Filters > Mesh Generation > Ruppert Mesh,
# Minimum Angle 30, Apply, colour by MinAngle, and the render view compared
# with RuppertMeshFromMenu.png. The plugin is found through PV_PLUGIN_PATH,
# as the README tells users.
#
# Every test that needs an X server takes RESOURCE_LOCK xvfb: one
# X run at a time (Testing/xvfb-run-free.sh also lets Xvfb choose a free display).
if(NOT TARGET RuppertMesh)
  return()
endif()

find_program(RUPPERT_PARAVIEW paraview)
# xvfb-run-free.sh lets Xvfb pick a free display itself (-displayfd), so no
# two X runs on the machine can collide on one display as `xvfb-run -a` can.
find_program(RUPPERT_XVFB Xvfb)
if(RUPPERT_XVFB)
  set(RUPPERT_XVFB_RUN "${PROJECT_SOURCE_DIR}/Testing/xvfb-run-free.sh")
endif()
if(NOT RUPPERT_PARAVIEW OR NOT RUPPERT_XVFB_RUN)
  message(WARNING "paraview or xvfb-run not found: the GUI tests are not added "
    "(scripts/setup.sh installs both)")
  return()
endif()

set(ruppert_gui_script "${CMAKE_CURRENT_SOURCE_DIR}/RuppertMeshFromMenu.xml")
set(ruppert_gui_work "${CMAKE_CURRENT_BINARY_DIR}/RuppertMeshFromMenu")
file(MAKE_DIRECTORY "${ruppert_gui_work}")

# --dr: no user settings; --exit: quit when the script is played. paraview's
# exit status is non-zero when an event cannot be played or a pqcheck fails;
# a failed pqcompareview only prints "The following event FAILED", hence the
# FAIL_REGULAR_EXPRESSION. The image paraview took is left in the work
# directory (RuppertMeshFromMenu.png, and .diff.png when it differs).
set(ruppert_gui_command
  "${RUPPERT_XVFB_RUN}" -a -s "-screen 0 1280x1024x24"
  "${RUPPERT_PARAVIEW}" --dr
    "--data-directory=${PROJECT_SOURCE_DIR}/Data"
    "--baseline-directory=${CMAKE_CURRENT_SOURCE_DIR}")

add_test(NAME GUI.RuppertMeshFromMenu
  COMMAND ${CMAKE_COMMAND} -E env "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:RuppertMesh>/.."
    ${ruppert_gui_command} "--test-directory=${ruppert_gui_work}"
    "--test-script=${ruppert_gui_script}" --exit
  WORKING_DIRECTORY "${ruppert_gui_work}")
set_tests_properties(GUI.RuppertMeshFromMenu PROPERTIES
  FAIL_REGULAR_EXPRESSION "event FAILED"
  RESOURCE_LOCK xvfb
  TIMEOUT 180)

# Issue 21: the filter's output refined again in the GUI. Ruppert Mesh on
# letter-a.poly (30 degrees, area 0.05), then Ruppert Mesh on its output (an
# unstructured grid: the menu entry is enabled only when the Input's
# DataTypeDomain takes vtkUnstructuredGrid), area 0.0125; the Information
# panel's cell counts (958, then 3,999) and the view against
# RefineFilterOutputFromMenu.png. LC_ALL fixes the panel's digit grouping.
set(ruppert_gui_refine_work "${CMAKE_CURRENT_BINARY_DIR}/RefineFilterOutputFromMenu")
file(MAKE_DIRECTORY "${ruppert_gui_refine_work}")
add_test(NAME GUI.RefineFilterOutputFromMenu
  COMMAND ${CMAKE_COMMAND} -E env "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:RuppertMesh>/.."
    LC_ALL=C.UTF-8
    ${ruppert_gui_command} "--test-directory=${ruppert_gui_refine_work}"
    "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/RefineFilterOutputFromMenu.xml" --exit
  WORKING_DIRECTORY "${ruppert_gui_refine_work}")
set_tests_properties(GUI.RefineFilterOutputFromMenu PROPERTIES
  FAIL_REGULAR_EXPRESSION "event FAILED"
  RESOURCE_LOCK xvfb
  TIMEOUT 180)

# The same script with the menu entry renamed must fail: paraview's exit
# status does tell a missing filter, so the test above can fail.
add_test(NAME GUI.MissingFilterFails
  COMMAND ${CMAKE_COMMAND}
    "-DSCRIPT=${ruppert_gui_script}"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/MissingFilterFails"
    "-DPLUGIN_PATH=$<TARGET_FILE_DIR:RuppertMesh>/.."
    "-DXVFB_RUN=${RUPPERT_XVFB_RUN}"
    "-DPARAVIEW=${RUPPERT_PARAVIEW}"
    "-DDATA_DIR=${PROJECT_SOURCE_DIR}/Data"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/PlayWithoutFilter.cmake")
set_tests_properties(GUI.MissingFilterFails PROPERTIES
  RESOURCE_LOCK xvfb
  TIMEOUT 180)
