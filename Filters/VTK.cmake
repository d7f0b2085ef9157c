# Filters/VTK.cmake — the VTK side of RuppertMesh, included by the top-level
# CMakeLists.txt when RUPPERT_BUILD_VTK is ON.
#
# Everything is built against the VTK that ships inside ParaView 5.11
# (Debian's paraview-dev): a standalone libvtk9-dev cannot be installed next
# to python3-paraview. Listing components keeps find_package(ParaView) from
# asking for Qt, HDF5 and every third-party development package; the three
# listed here are also what a ParaView plugin (Plugin/) needs.
include(GNUInstallDirs) # vtk_module_build's default destinations need it
find_package(ParaView 5.11 REQUIRED
  COMPONENTS RemotingCore RemotingServerManager VTKExtensionsCore)
# The VTK modules the filter module and the ruppert-mesh tool use. VTK_DIR
# now points into ParaView's package, so this is ParaView's own VTK.
find_package(VTK REQUIRED
  COMPONENTS CommonCore CommonDataModel CommonExecutionModel FiltersCore ParallelCore IOLegacy IOXML
  OPTIONAL_COMPONENTS WrappingPythonCore Python)
# What the filter module itself links (Filters/vtk.module): an outside project
# that links the installed module finds these (cmake/RuppertMeshConfig.cmake.in).
set(RUPPERT_CONFIG_VTK_COMPONENTS CommonCore CommonDataModel CommonExecutionModel FiltersCore ParallelCore)

# The VTK module RuppertMesh::RuppertMeshFilters (Filters/vtk.module): the
# filter and the .poly reader. It is scanned and built here, once, so that
# both the command line tool and the ParaView plugin can use it; the plugin
# passes it to paraview_add_plugin(... MODULES RuppertMesh::RuppertMeshFilters)
# which adds the client-server wrapping. The module is a static library
# (position-independent) unless BUILD_SHARED_LIBS is ON, so the tool needs no
# run-time path to it; a loadable plugin needs BUILD_SHARED_LIBS ON where
# paraview_add_plugin is called, or paraview_plugin_build makes it static too.
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_LIST_DIR}/vtk.module"
  REQUEST_MODULES   RuppertMesh::RuppertMeshFilters
  PROVIDES_MODULES  ruppert_vtk_modules
  HIDE_MODULES_FROM_CACHE ON)
#
# `cmake --install` installs it for outside projects: the static library, its
# headers in <prefix>/include/RuppertMesh next to the engine's, and the export
# set RuppertMeshTargets (with the engine, which the top-level CMakeLists.txt
# adds to it) as RuppertMesh-targets.cmake beside RuppertMeshConfig.cmake; the
# build tree gets the same files under <build>/lib/cmake/RuppertMesh.
vtk_module_build(
  MODULES             ${ruppert_vtk_modules}
  PACKAGE             RuppertMesh
  INSTALL_EXPORT      RuppertMeshTargets
  INSTALL_HEADERS     ON
  HEADERS_DESTINATION "${RUPPERT_INSTALL_INCLUDEDIR}"
  CMAKE_DESTINATION   "${RUPPERT_INSTALL_CMAKEDIR}"
  ENABLE_WRAPPING     ON)

# Python: the package `vtkruppertmesh` (vtkRuppertMeshFilter, vtkTrianglePolyReader;
# not `ruppertmesh`, the pip package's name, which it would hide or be hidden by),
# importable from pvpython, or from the Python ParaView was built for with
# ParaView's site-packages on its path. The module library is static, so the
# Python extension module is a shared library with the module's classes (and
# the engine) linked into it; ParaView's VTK comes from its shared libraries.
# It lands in <build>/<RUPPERT_PYTHON_SITE_PACKAGES>/vtkruppertmesh/ and installs
# to <prefix>/<RUPPERT_PYTHON_SITE_PACKAGES>/vtkruppertmesh/.
option(RUPPERT_WRAP_PYTHON "Build the Python package vtkruppertmesh (the VTK classes)" ON)
if(RUPPERT_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore)
  include("${PROJECT_SOURCE_DIR}/cmake/RuppertMeshPython.cmake")
endif()

# The command line tool ruppert-mesh and its library RuppertMeshTool
# (Tools/CMakeLists.txt), which link the module above.
add_subdirectory("${PROJECT_SOURCE_DIR}/Tools" "${PROJECT_BINARY_DIR}/Tools")

# The ParaView plugin RuppertMesh (Plugin/paraview.plugin, Plugin/CMakeLists.txt):
# paraview_plugin_build adds Plugin/ as a subdirectory, which turns
# BUILD_SHARED_LIBS on for itself and links the module above into the plugin.
# The plugin lands in <build>/lib/paraview-5.11/plugins/RuppertMesh/RuppertMesh.so
# and installs to <prefix>/lib/paraview-5.11/plugins/RuppertMesh/, the layout
# of ParaView's own plugins (for the prefix /usr, GNUInstallDirs makes that
# lib/<multiarch>/paraview-5.11/plugins, where Debian's ParaView looks).
if(EXISTS "${PROJECT_SOURCE_DIR}/Plugin/paraview.plugin")
  paraview_plugin_scan(
    PLUGIN_FILES            "${PROJECT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS        ruppert_paraview_plugins
    ENABLE_BY_DEFAULT       ON
    HIDE_PLUGINS_FROM_CACHE ON)
  paraview_plugin_build(
    PLUGINS              ${ruppert_paraview_plugins}
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    INSTALL_HEADERS      OFF)
endif()
