# Testing/Python: the Python package ruppertmesh (pyproject.toml, python/)
# as a user gets it: pip-installed from the source tree into a venv under the
# build tree, then python/tests run by pytest (differential against PyPI
# `triangle`, the adapters with PyPI vtk, pyvista and meshio, bad input).
# Every mesh the tests make goes through verify-mesh.
#
# Python.Venv (fixture) makes the venv once and reinstalls ruppertmesh when
# its sources change (a build of the engine: a few minutes on 2 cores).
# Without venv, pip or the package index it is SKIPPED, and so is
# Python.Tests: exit 77 with "SKIPPED: ...", never a pass.
if(NOT TARGET verify-mesh)
  message(STATUS "Testing/Python: needs verify-mesh; not added")
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(ruppert_python_venv "${CMAKE_BINARY_DIR}/python-venv")

add_test(NAME Python.Venv
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_venv.py ${PROJECT_SOURCE_DIR} ${ruppert_python_venv})
set_tests_properties(Python.Venv PROPERTIES
  FIXTURES_SETUP python-venv
  SKIP_RETURN_CODE 77
  TIMEOUT 2400
  LABELS "python")

# About 40 s once the venv exists.
add_test(NAME Python.Tests
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py
    ${PROJECT_SOURCE_DIR} ${ruppert_python_venv} $<TARGET_FILE:verify-mesh>)
# The adapters' tests render off screen (pyvista): one rendering test at a
# time, as Testing/Rendering and Testing/GUI (RESOURCE_LOCK xvfb).
set_tests_properties(Python.Tests PROPERTIES
  FIXTURES_REQUIRED python-venv
  RESOURCE_LOCK xvfb
  SKIP_RETURN_CODE 77
  TIMEOUT 300
  LABELS "python")
# python/tests/test_contract.py holds the package to the tool's --describe
# (the option and statistic tables, issue 20); without the tool it skips those.
if(TARGET ruppert-mesh)
  set_tests_properties(Python.Tests PROPERTIES ENVIRONMENT "RUPPERT_MESH_TOOL=$<TARGET_FILE:ruppert-mesh>")
endif()

# ruppertmesh.vtk under ParaView's pvpython and its VTK (the venv's
# site-packages appended to its path): with the VTK build only.
if(RUPPERT_BUILD_VTK AND ruppert_pvpython)
  set(ruppert_python_site "${ruppert_python_venv}/lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
  add_test(NAME Python.ParaViewAdapter
    COMMAND ${ruppert_pvpython} ${CMAKE_CURRENT_SOURCE_DIR}/pvpython_adapter.py
      ${ruppert_python_site} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:verify-mesh> ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(Python.ParaViewAdapter PROPERTIES
    FIXTURES_REQUIRED python-venv
    SKIP_RETURN_CODE 77
    TIMEOUT 120
    LABELS "python")
endif()

# Issue 20: the pip package `ruppertmesh` and the build's VTK wrapping
# `vtkruppertmesh` (cmake/RuppertMeshPython.cmake) in one pvpython, the
# build's site-packages first on sys.path and the venv's last: each is the
# right one, and neither folder holds the other's name.
if(RUPPERT_BUILD_VTK AND ruppert_pvpython AND TARGET RuppertMeshFiltersPython)
  add_test(NAME Python.BothPackages
    COMMAND ${ruppert_pvpython} ${CMAKE_CURRENT_SOURCE_DIR}/pvpython_both_packages.py
      "${PROJECT_BINARY_DIR}/${RUPPERT_PYTHON_SITE_PACKAGES}" ${ruppert_python_site} ${PROJECT_SOURCE_DIR}/Data)
  set_tests_properties(Python.BothPackages PROPERTIES
    FIXTURES_REQUIRED python-venv
    SKIP_RETURN_CODE 77
    TIMEOUT 120
    LABELS "python")
endif()
