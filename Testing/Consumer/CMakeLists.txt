# Projects outside RuppertMesh: the CMake package (find_package(RuppertMesh)) and
# the Python package vtkruppertmesh, each used the way a user would.
#
# Consumer.Install installs this build into a throw-away prefix of the build
# tree; Consumer.InstalledPackage then configures, builds and runs Project/
# (an outside C++ program: vtkRuppertMeshFilter in a VTK pipeline and
# ruppert::generateMesh) against it, and Consumer.BuildTreePackage does the same
# against the build tree's package, <build>/lib/cmake/RuppertMesh.
set(ruppert_consumer_prefix "${CMAKE_CURRENT_BINARY_DIR}/consumer-prefix")
add_test(NAME Consumer.Install
  COMMAND ${CMAKE_COMMAND} --install "${CMAKE_BINARY_DIR}" --prefix "${ruppert_consumer_prefix}")
set_tests_properties(Consumer.Install PROPERTIES FIXTURES_SETUP ruppert_consumer_prefix)

set(ruppert_consumer_common_args
  "-DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Project"
  "-DGENERATOR=${CMAKE_GENERATOR}"
  "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
  "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}")

add_test(NAME Consumer.InstalledPackage
  COMMAND ${CMAKE_COMMAND} ${ruppert_consumer_common_args}
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed-package"
    "-DPREFIX=${ruppert_consumer_prefix}"
    "-DPACKAGE_DIR=${ruppert_consumer_prefix}/${RUPPERT_INSTALL_CMAKEDIR}"
    "-DFORBIDDEN_PATHS=${PROJECT_SOURCE_DIR}\\;${PROJECT_BINARY_DIR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunConsumer.cmake")
set_tests_properties(Consumer.InstalledPackage PROPERTIES
  FIXTURES_REQUIRED ruppert_consumer_prefix)

add_test(NAME Consumer.BuildTreePackage
  COMMAND ${CMAKE_COMMAND} ${ruppert_consumer_common_args}
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/build-tree-package"
    "-DPACKAGE_DIR=${PROJECT_BINARY_DIR}/${RUPPERT_INSTALL_CMAKEDIR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunConsumer.cmake")

# The Python package vtkruppertmesh (cmake/RuppertMeshPython.cmake), when built:
# TestPythonPackage.py imports it, meshes a polygon with a hole and a .poly
# file, and checks the meshes. It runs under pvpython from the build tree and
# from the install prefix, and under the plain Python the package was built for
# with ParaView's site-packages on PYTHONPATH.
if(NOT TARGET RuppertMeshFiltersPython)
  return()
endif()
set(ruppert_build_site_packages "${PROJECT_BINARY_DIR}/${RUPPERT_PYTHON_SITE_PACKAGES}")
set(ruppert_installed_site_packages "${ruppert_consumer_prefix}/${RUPPERT_PYTHON_SITE_PACKAGES}")
set(ruppert_python_test "${CMAKE_CURRENT_SOURCE_DIR}/TestPythonPackage.py")

add_test(NAME Consumer.PythonPackage.pvpython
  COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${ruppert_build_site_packages}"
    $<TARGET_FILE:ParaView::pvpython> "${ruppert_python_test}"
    "${ruppert_build_site_packages}" "${PROJECT_SOURCE_DIR}/Data")

add_test(NAME Consumer.PythonPackage.installed
  COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${ruppert_installed_site_packages}"
    $<TARGET_FILE:ParaView::pvpython> "${ruppert_python_test}"
    "${ruppert_installed_site_packages}" "${PROJECT_SOURCE_DIR}/Data")
set_tests_properties(Consumer.PythonPackage.installed PROPERTIES
  FIXTURES_REQUIRED ruppert_consumer_prefix)

# ParaView's own Python modules (vtkmodules) live in <ParaView prefix>/
# PARAVIEW_PYTHONPATH; Debian's python3 has that folder on its path already,
# another prefix would not.
if(TARGET Python3::Interpreter AND DEFINED ParaView_PREFIX_PATH AND DEFINED PARAVIEW_PYTHONPATH)
  add_test(NAME Consumer.PythonPackage.python3
    COMMAND ${CMAKE_COMMAND} -E env
      "PYTHONPATH=${ruppert_build_site_packages}:${ParaView_PREFIX_PATH}/${PARAVIEW_PYTHONPATH}"
      $<TARGET_FILE:Python3::Interpreter> "${ruppert_python_test}"
      "${ruppert_build_site_packages}" "${PROJECT_SOURCE_DIR}/Data")
endif()
