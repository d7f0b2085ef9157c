# Tests of the ParaView plugin (Plugin/): pvpython scripts that load
# RuppertMesh.so into the builtin session and drive the proxies declared by
# Plugin/RuppertMesh.xml. None of them renders, so none needs a display.
#
# Each script is run as: pvpython <script> <RuppertMesh.so> <Data directory>
# and exits non-zero when a check fails; plugin_test_support.py holds the
# shared checks (a pvpython script's own directory is on sys.path).
if(NOT TARGET RuppertMesh)
  return()
endif()

# ruppert_pvpython: set once in Testing/CMakeLists.txt.

set(ruppert_plugin_tests
  TestPluginPolyFile        # .poly files via OpenDataFile -> Ruppert Mesh: angles, area, bounds
  TestPluginPolylineSource  # Poly Line Source and Programmable Source inputs at 30 degrees
  TestPluginBadInput        # collinear, coincident, NaN: one error, empty output, recovery
  TestPluginProxies         # the XML: labels, menu, domains, docs, every property's effect, reader factory
  TestPluginPlanesAndSeeds  # XZ-plane and tilted (Transform) inputs, Plane modes, Seeds input, point data carried
  TestPluginDomain          # the grid of polygons, two-surface .poly, HoleDetection, seeds after Transform, maps
)
foreach(test IN LISTS ruppert_plugin_tests)
  set(work_dir "${CMAKE_CURRENT_BINARY_DIR}/${test}")
  file(MAKE_DIRECTORY "${work_dir}")
  add_test(NAME Plugin.${test}
    COMMAND ${ruppert_pvpython} "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py"
      "$<TARGET_FILE:RuppertMesh>" "${PROJECT_SOURCE_DIR}/Data"
    WORKING_DIRECTORY "${work_dir}")
  # The independent verifier, for the scripts that hand it their meshes.
  set_tests_properties(Plugin.${test} PROPERTIES
    ENVIRONMENT "RUPPERT_VERIFY_MESH=$<TARGET_FILE:verify-mesh>")
endforeach()

# ParaView finds the plugin through PV_PLUGIN_PATH alone (no LoadPlugin), as
# the README tells users; the directory ParaView is given is the one that
# holds RuppertMesh/RuppertMesh.so, the layout of ParaView's own plugins.
add_test(NAME Plugin.LoadsFromPluginPath
  COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH
    "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:RuppertMesh>/.."
    ${ruppert_pvpython} "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginPath.py"
    "${PROJECT_SOURCE_DIR}/Data/letter-a.poly")

# `cmake --install` puts the plugin under <prefix>/<libdir>/paraview-5.11/plugins/
# RuppertMesh/, and the installed copy (install RUNPATH, not the build tree's)
# loads the same way. The prefix is a throw-away folder of the build tree.
set(ruppert_install_prefix "${CMAKE_CURRENT_BINARY_DIR}/install-prefix")
set(ruppert_installed_plugins
  "${ruppert_install_prefix}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
add_test(NAME Plugin.Install
  COMMAND ${CMAKE_COMMAND} --install "${CMAKE_BINARY_DIR}" --prefix "${ruppert_install_prefix}")
set_tests_properties(Plugin.Install PROPERTIES FIXTURES_SETUP ruppert_installed_plugin)
add_test(NAME Plugin.InstalledPluginLoads
  COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH
    "PV_PLUGIN_PATH=${ruppert_installed_plugins}"
    ${ruppert_pvpython} "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginPath.py"
    "${PROJECT_SOURCE_DIR}/Data/letter-a.poly")
set_tests_properties(Plugin.InstalledPluginLoads PROPERTIES
  FIXTURES_REQUIRED ruppert_installed_plugin)
