# The ParaView plugin RuppertMesh: the VTK module RuppertMesh::RuppertMeshFilters
# (built by Filters/VTK.cmake) plus its server-manager XML (RuppertMesh.xml),
# which declares the "Ruppert Mesh" filter and the Triangle .poly/.node reader.
#
# This directory is added by paraview_plugin_build (Filters/VTK.cmake). The
# plugin has to be a loadable shared library: paraview_add_plugin makes a
# static one unless BUILD_SHARED_LIBS is ON, so it is turned on here, for
# this directory only. The filter module itself stays a static,
# position-independent library and is linked into RuppertMesh.so, together
# with the client-server wrapping paraview_add_plugin generates for it.
set(BUILD_SHARED_LIBS ON)

# XML_DOCUMENTATION turns every <Documentation> element into the in-app help
# (a .qch embedded in the plugin); it needs Qt5 Help and xmlpatterns
# (qttools5-dev, qtxmlpatterns5-dev-tools), which scripts/setup.sh installs.
paraview_add_plugin(RuppertMesh
  VERSION             "${PROJECT_VERSION}"
  MODULES             RuppertMesh::RuppertMeshFilters
  SERVER_MANAGER_XML  RuppertMesh.xml
  XML_DOCUMENTATION   ON)
