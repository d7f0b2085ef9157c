<?xml version="1.0" ?>
<!--
  GUI test of refining the filter's own output (issue 21), played by ParaView's test player (QtTesting) as
  RuppertMeshFromMenu.xml is (see that file and CMakeLists.txt for the command line):
  File > Open Data/letter-a.poly, Ruppert Mesh (Minimum Angle 30, Maximum Area 0.05), Apply; then, with
  that filter's output (an unstructured grid) the active source, Filters > Mesh Generation > Ruppert Mesh
  once more (the entry is enabled only when the Input's DataTypeDomain takes vtkUnstructuredGrid; a
  disabled entry is "activated" without effect and without error, so the panel is checked to show a new
  filter: Maximum Area at its default 0, not the first filter's 0.05). Maximum Area 0.0125, Apply (Mesh
  Input Auto: the grid is a mesh to refine). The Information panel's cell counts are checked, 958 for the
  first mesh and 3,999 (as the panel writes it, digits grouped; the test runs with LC_ALL=C.UTF-8) for the
  refined one, and the render view (surface with edges) is compared with RefineFilterOutputFromMenu.png.
-->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_File" />
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileOpen" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/letter-a.poly" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/informationDock/informationWidgetFrame/informationScrollArea/qt_scrollarea_viewport/informationWidget/dataType" property="text" arguments="Polygonal Mesh" />

  <!-- The first Ruppert Mesh: Minimum Angle 30, Maximum Area 0.05. -->
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters" command="activate" arguments="Mesh Generation" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Mesh Generation" command="activate" arguments="RuppertMesh" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/MinimumAngle/DoubleRangeWidget/DoubleLineEdit" command="set_string" arguments="30" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/MaximumArea/DoubleLineEdit0" command="set_string" arguments="0.05" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/informationDock/informationWidgetFrame/informationScrollArea/qt_scrollarea_viewport/informationWidget/dataType" property="text" arguments="Unstructured Grid" />
  <pqcheck object="pqClientMainWindow/informationDock/informationWidgetFrame/informationScrollArea/qt_scrollarea_viewport/informationWidget/cellCount" property="text" arguments="958" />

  <!-- The second Ruppert Mesh, on the first one's output: Maximum Area 0.0125 (a quarter). -->
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters" command="activate" arguments="Mesh Generation" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Mesh Generation" command="activate" arguments="RuppertMesh" />
  <!-- A new filter is in the panel (Maximum Area at its default 0, not the first one's 0.05): the entry was
       enabled. A disabled entry is "activated" without effect and would leave the first filter there. -->
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/MaximumArea/DoubleLineEdit0" property="text" arguments="0" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/MinimumAngle/DoubleRangeWidget/DoubleLineEdit" command="set_string" arguments="30" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/MaximumArea/DoubleLineEdit0" command="set_string" arguments="0.0125" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/MaximumArea/DoubleLineEdit0" property="text" arguments="0.0125" />
  <pqcheck object="pqClientMainWindow/informationDock/informationWidgetFrame/informationScrollArea/qt_scrollarea_viewport/informationWidget/dataType" property="text" arguments="Unstructured Grid" />
  <pqcheck object="pqClientMainWindow/informationDock/informationWidgetFrame/informationScrollArea/qt_scrollarea_viewport/informationWidget/cellCount" property="text" arguments="3,999" />

  <!-- The refined mesh drawn with its edges, at a fixed size, against the baseline picture. -->
  <pqevent object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" command="activated" arguments="Surface With Edges" />
  <pqevent object="pqClientMainWindow/variableToolbar/actionScalarBarVisibility" command="set_boolean" arguments="false" />
  <pqevent object="pqClientMainWindow/axesToolbar/actionShowOrientationAxes" command="set_boolean" arguments="false" />
  <pqcompareview object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" baseline="$PARAVIEW_TEST_BASELINE_DIR/RefineFilterOutputFromMenu.png" width="400" height="400" threshold="10" />
</pqevents>
