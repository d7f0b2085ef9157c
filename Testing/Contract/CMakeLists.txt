# Testing/Contract: every face of RuppertMesh against the one table of
# options (Filters/Engine/MeshOptionTable.h) and of statistics
# (MeshStatisticTable.h), as `ruppert-mesh --describe` prints them (issue 20).
# A face that disagrees with a table fails here, with a line naming the
# option or statistic and both values:
#   Contract.PluginXml  Plugin/RuppertMesh.xml (hand-written): properties,
#                       commands, default_values, range, enumeration and
#                       boolean domains; no property the table lacks
#   Contract.Tool       ruppert-mesh: --help, ranges (out of range: exit 2,
#                       one line), choice names and aliases, --stats JSON keys
#                       and its "options" defaults
#   Contract.Filter     vtkRuppertMeshFilter (C++, through the VTK wrapping
#                       vtkruppertmesh in pvpython): Get defaults, clamping
#                       setters, field data arrays and their types
# The Python package's face is python/tests/test_contract.py, run by
# Python.Tests (Testing/Python), which hands it the tool (RUPPERT_MESH_TOOL).
# No rendering: no xvfb lock. About 1 s, 3 s and 2 s.
if(NOT TARGET ruppert-mesh)
  message(STATUS "Testing/Contract: needs the ruppert-mesh tool; not added")
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_test(NAME Contract.PluginXml
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_plugin_xml.py
    $<TARGET_FILE:ruppert-mesh> ${PROJECT_SOURCE_DIR}/Plugin/RuppertMesh.xml)

set(ruppert_contract_work "${CMAKE_CURRENT_BINARY_DIR}/Tool")
add_test(NAME Contract.Tool
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_tool.py
    $<TARGET_FILE:ruppert-mesh> ${PROJECT_SOURCE_DIR}/Data ${ruppert_contract_work})
set(ruppert_contract_tests Contract.PluginXml Contract.Tool)

if(ruppert_pvpython AND TARGET RuppertMeshFiltersPython)
  add_test(NAME Contract.Filter
    COMMAND ${ruppert_pvpython} ${CMAKE_CURRENT_SOURCE_DIR}/check_filter.py
      "${PROJECT_BINARY_DIR}/${RUPPERT_PYTHON_SITE_PACKAGES}" $<TARGET_FILE:ruppert-mesh> ${PROJECT_SOURCE_DIR}/Data)
  list(APPEND ruppert_contract_tests Contract.Filter)
else()
  message(STATUS "Testing/Contract: no pvpython or VTK Python wrapping; Contract.Filter not added")
endif()
set_tests_properties(${ruppert_contract_tests} PROPERTIES
  TIMEOUT 120
  LABELS "contract")
