# Tools/: the command line tool ruppert-mesh, reader -> vtkRuppertMeshFilter
# -> writer. Added by Filters/VTK.cmake once the VTK module
# RuppertMesh::RuppertMeshFilters is built (the tool needs it).
#
# Its options are parsed with CLI11 and its --stats JSON written with
# nlohmann/json (Debian's libcli11-dev and nlohmann-json3-dev, header-only).
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)

# The tool's parts are a static library of their own so that tests
# (Testing/VTK/TestToolReport.cxx) can call them; not installed.
add_library(RuppertMeshTool STATIC
  AppendedDataReaders.cxx
  CommandLine.cxx
  InputReaders.cxx
  LegacyGridWriter.cxx
  StatsReport.cxx
  TableDescription.cxx
  TriangleMeshFiles.cxx
  VtkMessages.cxx
  XmlGridWriter.cxx)
target_include_directories(RuppertMeshTool PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(RuppertMeshTool
  PUBLIC RuppertMesh::RuppertMeshFilters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  # MeshOptionTable.h (CommandLine.h's defaults) and MeshStatisticTable.h:
  # the options and statistics the tool spells.
  RuppertEngine
  # The writers' headers derive from VTK's writers.
  PUBLIC VTK::IOCore VTK::IOLegacy VTK::IOXML
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)

# The XML readers switch off expat's reparse deferral (AppendedDataReaders.h:
# Debian 12's expat has it, and VTK 9.2 then cannot read raw appended data).
# Debian's VTK uses the system expat, so the tool calls the same library.
find_package(EXPAT REQUIRED)
include(CheckSymbolExists)
set(CMAKE_REQUIRED_INCLUDES "${EXPAT_INCLUDE_DIRS}")
set(CMAKE_REQUIRED_LIBRARIES EXPAT::EXPAT)
check_symbol_exists(XML_SetReparseDeferralEnabled "expat.h" RUPPERT_EXPAT_HAS_REPARSE_DEFERRAL)
unset(CMAKE_REQUIRED_INCLUDES)
unset(CMAKE_REQUIRED_LIBRARIES)
target_link_libraries(RuppertMeshTool PRIVATE EXPAT::EXPAT)
target_compile_definitions(RuppertMeshTool PRIVATE
  RUPPERT_EXPAT_HAS_REPARSE_DEFERRAL=$<BOOL:${RUPPERT_EXPAT_HAS_REPARSE_DEFERRAL}>)

add_executable(ruppert-mesh ruppert-mesh.cxx)
target_link_libraries(ruppert-mesh PRIVATE
  RuppertMeshTool
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::IOLegacy VTK::IOXML)
vtk_module_autoinit(TARGETS ruppert-mesh MODULES
  RuppertMesh::RuppertMeshFilters VTK::IOLegacy VTK::IOXML)
# <build>/bin/ruppert-mesh, where the tests, the scripts and the README look.
set_target_properties(ruppert-mesh PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
install(TARGETS ruppert-mesh RUNTIME DESTINATION bin)
