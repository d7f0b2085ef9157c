# cmake/RuppertMeshPython.cmake — the Python package `vtkruppertmesh` (the VTK
# wrapping of the filter module), included by Filters/VTK.cmake after
# vtk_module_build when VTK's Python wrapping is there.
#
#   from vtkruppertmesh import vtkRuppertMeshFilter, vtkTrianglePolyReader
#
# Not `ruppertmesh`: that is the pip package (pyproject.toml, python/), and
# two packages of one name hide each other on sys.path (issue 20). A user of
# pvpython may want both: `ruppertmesh.mesh(...)` on numpy arrays and these
# classes in a VTK pipeline.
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
  "Folder, relative to the build tree and to the install prefix, that holds the Python package vtkruppertmesh")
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
    PYTHON_PACKAGE      vtkruppertmesh
    MODULE_DESTINATION  "${RUPPERT_PYTHON_SITE_PACKAGES}"
    BUILD_STATIC        OFF
    INSTALL_HEADERS     OFF
    WRAPPED_MODULES     ruppert_python_wrapped)
  if(NOT ruppert_python_wrapped)
    message(FATAL_ERROR "vtk_module_wrap_python wrapped nothing")
  endif()
endfunction()
ruppert_wrap_python()

# A build tree configured before the rename still holds the old package
# folder <site-packages>/ruppertmesh (its __init__.py imports
# .RuppertMeshFilters): it would hide the pip package for every test that puts
# the build's site-packages on PYTHONPATH, so it goes.
set(ruppert_old_package_dir "${PROJECT_BINARY_DIR}/${RUPPERT_PYTHON_SITE_PACKAGES}/ruppertmesh")
if(EXISTS "${ruppert_old_package_dir}/__init__.py")
  file(READ "${ruppert_old_package_dir}/__init__.py" ruppert_old_init)
  if(ruppert_old_init MATCHES "from \\.RuppertMeshFilters import")
    message(STATUS "Removing the VTK wrapping's old package folder ${ruppert_old_package_dir} (now vtkruppertmesh)")
    file(REMOVE_RECURSE "${ruppert_old_package_dir}")
  endif()
endif()

# The package's __init__.py (cmake/vtkruppertmesh-init.py.in): the classes at
# the package level.
set(ruppert_python_package_dir "${PROJECT_BINARY_DIR}/${RUPPERT_PYTHON_SITE_PACKAGES}/vtkruppertmesh")
configure_file("${CMAKE_CURRENT_LIST_DIR}/vtkruppertmesh-init.py.in"
  "${ruppert_python_package_dir}/__init__.py" @ONLY)
install(FILES "${ruppert_python_package_dir}/__init__.py"
  DESTINATION "${RUPPERT_PYTHON_SITE_PACKAGES}/vtkruppertmesh"
  COMPONENT python)
