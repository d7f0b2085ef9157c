<?xml version="1.0" ?>
<!--
  GUI test of the RuppertMesh plugin, played by ParaView's own test player (QtTesting), as ctest runs it
  (CMakeLists.txt; each option below takes two dashes):
    PV_PLUGIN_PATH=<build>/lib/paraview-5.11/plugins xvfb-run -a -s "-screen 0 1280x1024x24" paraview -dr
      -data-directory=<repo>/Data -baseline-directory=<repo>/Testing/GUI -test-directory=<dir>
      -test-script=<repo>/Testing/GUI/RuppertMeshFromMenu.xml -exit
  Each pqevent is a user action on the named Qt object; each pqcheck compares a Qt property of an object
  with the expected text. paraview exits non-zero when an object, a menu entry or a combo box item is
  missing or a pqcheck fails. A pqcompareview that fails only prints "The following event FAILED" and
  playback goes on (exit status 0): ctest fails the test on that line (FAIL_REGULAR_EXPRESSION).
  $PARAVIEW_DATA_ROOT and $PARAVIEW_TEST_BASELINE_DIR are the data and baseline directories given above.
-->
<pqevents>
  <!-- File > Open: the plugin's Triangle PSLG reader takes the .poly file; Apply. -->
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_File" />
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileOpen" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/letter-a.poly" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/informationDock/informationWidgetFrame/informationScrollArea/qt_scrollarea_viewport/informationWidget/dataType" property="text" arguments="Polygonal Mesh" />

  <!-- Filters > Mesh Generation > Ruppert Mesh, Minimum Angle 30 in the panel's text box, Apply. -->
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters" command="activate" arguments="Mesh Generation" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Mesh Generation" command="activate" arguments="RuppertMesh" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/MinimumAngle/DoubleRangeWidget/DoubleLineEdit" command="set_string" arguments="30" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/MinimumAngle/DoubleRangeWidget/DoubleLineEdit" property="text" arguments="30" />
  <!-- The active source is now the filter: its output is the triangle mesh. -->
  <pqcheck object="pqClientMainWindow/informationDock/informationWidgetFrame/informationScrollArea/qt_scrollarea_viewport/informationWidget/dataType" property="text" arguments="Unstructured Grid" />

  <!-- Colour by the MinAngle cell array (the combo box lists only arrays the output has). -->
  <pqevent object="pqClientMainWindow/variableToolbar/displayColor/Variables" command="activated" arguments="MinAngle" />
  <pqcheck object="pqClientMainWindow/variableToolbar/displayColor/Variables" property="currentText" arguments="MinAngle" />

  <!-- The render view at a fixed size against the baseline picture: the mesh is there, coloured. -->
  <pqevent object="pqClientMainWindow/variableToolbar/actionScalarBarVisibility" command="set_boolean" arguments="false" />
  <pqevent object="pqClientMainWindow/axesToolbar/actionShowOrientationAxes" command="set_boolean" arguments="false" />
  <pqcompareview object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" baseline="$PARAVIEW_TEST_BASELINE_DIR/RuppertMeshFromMenu.png" width="400" height="400" threshold="10" />
</pqevents>
