# cmake/RuppertMeshPython.cmake — the Python package `ruppertmesh`, included by
# Filters/VTK.cmake after vtk_module_build when VTK's Python wrapping is there.
#
#   from ruppertmesh import vtkRuppertMeshFilter, vtkTrianglePolyReader
#
# The package folder sits where ParaView keeps its own Python modules
# (VTK_PYTHONPATH, lib/python3/dist-packages), so that installing to ParaView's
# prefix puts it next to `paraview` and `vtkmodules`.
if(DEFINED VTK_PYTHONPATH)
  set(ruppert_default_python_dir "${VTK_PYTHONPATH}")
else()
  vtk_module_python_default_destination(ruppert_default_python_dir)
endif()
set(RUPPERT_PYTHON_SITE_PACKAGES "${ruppert_default_python_dir}" CACHE STRING
  "Folder, relative to the build tree and to the install prefix, that holds the Python package ruppertmesh")
mark_as_advanced(RUPPERT_PYTHON_SITE_PACKAGES)

# vtk_module_wrap_python makes one target per VTK module, named
# <library name>Python (RuppertMeshFiltersPython), so the target that stands
# for all of them needs another name. BUILD_STATIC OFF: a loadable extension
# module, with the static module library linked into it. BUILD_SHARED_LIBS is
# turned on inside this function only, where it just tells the wrapping that a
# shared extension module is wanted (it warns about static modules otherwise,
# but only their C++ SDK would be a problem, and nobody links the extension).
function(ruppert_wrap_python)
  set(BUILD_SHARED_LIBS ON)
  vtk_module_wrap_python(
    MODULES             RuppertMesh::RuppertMeshFilters
    TARGET              RuppertMesh::RuppertMeshPythonModules
    PYTHON_PACKAGE      ruppertmesh
    MODULE_DESTINATION  "${RUPPERT_PYTHON_SITE_PACKAGES}"
    BUILD_STATIC        OFF
    INSTALL_HEADERS     OFF
    WRAPPED_MODULES     ruppert_python_wrapped)
  if(NOT ruppert_python_wrapped)
    message(FATAL_ERROR "vtk_module_wrap_python wrapped nothing")
  endif()
endfunction()
ruppert_wrap_python()

# The package's __init__.py (cmake/ruppertmesh-init.py.in): the classes at
# the package level.
set(ruppert_python_package_dir "${PROJECT_BINARY_DIR}/${RUPPERT_PYTHON_SITE_PACKAGES}/ruppertmesh")
configure_file("${CMAKE_CURRENT_LIST_DIR}/ruppertmesh-init.py.in"
  "${ruppert_python_package_dir}/__init__.py" @ONLY)
install(FILES "${ruppert_python_package_dir}/__init__.py"
  DESTINATION "${RUPPERT_PYTHON_SITE_PACKAGES}/ruppertmesh"
  COMPONENT python)
