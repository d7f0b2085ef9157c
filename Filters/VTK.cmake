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
  COMPONENTS CommonCore CommonDataModel CommonExecutionModel IOLegacy IOXML)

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
vtk_module_build(
  MODULES           ${ruppert_vtk_modules}
  PACKAGE           RuppertMesh
  INSTALL_HEADERS   OFF
  ENABLE_WRAPPING   ON)

# The command line tool: reader -> vtkRuppertMeshFilter -> writer.
add_executable(ruppert-mesh "${PROJECT_SOURCE_DIR}/Tools/ruppert-mesh.cxx")
target_link_libraries(ruppert-mesh PRIVATE
  RuppertMesh::RuppertMeshFilters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::IOLegacy VTK::IOXML)
vtk_module_autoinit(TARGETS ruppert-mesh MODULES
  RuppertMesh::RuppertMeshFilters VTK::IOLegacy VTK::IOXML)
set_target_properties(ruppert-mesh PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
install(TARGETS ruppert-mesh RUNTIME DESTINATION bin)
