# Tests of the VTK module (vtkRuppertMeshFilter, vtkTrianglePolyReader) and
# of the ruppert-mesh command line tool.
set(ruppert_vtk_test_definitions
  RUPPERT_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  RUPPERT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# A gtest executable NAME.cxx on the module, plus any extra libraries.
function(ruppert_vtk_gtest name)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE
    RuppertMesh::RuppertMeshFilters ${ARGN}
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
    GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${ruppert_vtk_test_definitions})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST)
endfunction()

ruppert_vtk_gtest(TestRuppertMeshFilter MeshVerifier)

# How the output arrays are made (issue 22): the triangle measures' own
# arctangent and the engine's vectors adopted by VTK arrays (the private
# headers Filters/vtkRuppertTriangleQuality.h, vtkRuppertAdoptedArrays.h).
ruppert_vtk_gtest(TestOutputArrays MeshVerifier)

# QuadraticTriangles: the filter's option and the conversion behind it (whose
# private header, Filters/vtkRuppertQuadraticTriangles.h, the test includes).
ruppert_vtk_gtest(TestQuadraticTriangles)

# The hole rules and seeds as geometry, through readers and Transform.
ruppert_vtk_gtest(TestDomainRules MeshVerifier VTK::FiltersGeneral VTK::IOXML VTK::CommonTransforms)

ruppert_vtk_gtest(TestSizeField)

# Mesh input (issue 21): Delaunay2D refined, the filter's output refined
# again, a size field on mesh input, bad cells.
ruppert_vtk_gtest(TestMeshInput MeshVerifier VTK::FiltersCore)

# Composite input (issue 21): a multiblock of two adjoining squares meshed as
# one conforming mesh, a region a block; bad leaves; clockwise mesh input.
ruppert_vtk_gtest(TestBlockInput MeshVerifier VTK::FiltersCore)

# Issue 14's options through the filter: SteinerPlacement with OffCenters,
# MaximumAngle, TraceFile, and the refusal statistics.
ruppert_vtk_gtest(TestRefinementOptions MeshVerifier)

# ruppert-mesh's report (Tools/StatsReport.h) on refusals and non-convergence.
# It reads the --stats JSON back with nlohmann/json, found here: the tool's own
# find_package is in Tools/CMakeLists.txt, whose imported targets this folder
# does not see.
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
ruppert_vtk_gtest(TestToolReport RuppertMeshTool MeshVerifier nlohmann_json::nlohmann_json)

# ruppert-mesh's legacy writer (Tools/LegacyGridWriter.h) against VTK's.
ruppert_vtk_gtest(TestToolWriters RuppertMeshTool MeshVerifier VTK::IOLegacy)

# The reader test compares against the engine's own parser, so it links the
# engine directly too.
add_executable(TestTrianglePolyReader TestTrianglePolyReader.cxx)
target_link_libraries(TestTrianglePolyReader PRIVATE
  RuppertMesh::RuppertMeshFilters RuppertEngine
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  GTest::gtest_main)
target_compile_definitions(TestTrianglePolyReader PRIVATE ${ruppert_vtk_test_definitions})
gtest_discover_tests(TestTrianglePolyReader DISCOVERY_MODE PRE_TEST)

# ruppert-mesh: each case runs the tool from CheckRuppertMesh.cmake, which
# checks the exit status, stdout/stderr and the --stats JSON.
set(ruppert_cli_cases
  stats-poly            # Data/letter-a.poly -> .vtu with --stats, JSON checked
  stats-lake            # Data/lake-like.poly -> .vtk, area bound
  circumcenters         # --circumcenters against the default off-centers
  placement             # --placement off-center|circumcenter|locally-optimal reaches the engine; --circumcenters its synonym
  max-angle             # --max-angle 120 reaches the engine; 50 is the engine's error (exit 1)
  trace                 # --trace: the CSV header and rows; an unwritable file (exit 1)
  refusals              # refused_* counts, first_refusals and the summary agree
  smooth                # --smooth 5 against no smoothing on lake-like at 30 degrees
  coarsen               # --coarsen: removed_steiner_points > 0 and fewer triangles; 0 without it
  no-boundary-steiner   # --no-boundary-steiner: the boundary keeps the input vertices
  size-array            # --size-array: a size field from a vertex attribute
  size-field            # --size-field: the size array from a background image
  quadratic             # --quadratic: .vtu and .vtk of quadratic triangles
  input-vtp             # a hand-written .vtp polyline square
  input-legacy-vtk      # a hand-written legacy .vtk polygon
  holes                 # --holes auto|nesting|seeds on two-surfaces.poly; the 3x3 grid: 18 triangles
  bad-holes             # --holes parity: a usage error
  threads               # -j 2 against -j 1 on lake-like at 30 degrees; -j 0 a usage error
  too-large             # -a 1e-12 on letter-a: refused before refining, one line naming the estimate
  max-memory            # --max-memory 1M refuses, none / 2G / 0 allow; bad sizes are usage errors
  help                  # --help: usage on stdout, exit 0
  quiet                 # --quiet: nothing on stdout
  bad-option            # unknown option
  missing-value         # -q without a value
  bad-number            # -a abc
  out-of-range          # -q 50
  wrong-arguments       # one file name only
  bad-extension         # OUTPUT.txt
  missing-input         # INPUT does not exist
  malformed-input       # a .poly with a bad line: file:line: reason
  degenerate-input      # collinear points: the engine's InputError
)
foreach(case IN LISTS ruppert_cli_cases)
  add_test(NAME ruppert-mesh.${case}
    COMMAND ${CMAKE_COMMAND}
      -DTOOL=$<TARGET_FILE:ruppert-mesh>
      -DCASE=${case}
      -DDATA_DIR=${PROJECT_SOURCE_DIR}/Data
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/${case}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckRuppertMesh.cmake)
endforeach()

# The tool must find ParaView's VTK libraries and our module at run time
# without LD_LIBRARY_PATH: its build-tree RUNPATH has to be enough.
add_test(NAME ruppert-mesh.runs-without-library-path
  COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH $<TARGET_FILE:ruppert-mesh> --help)
set_tests_properties(ruppert-mesh.runs-without-library-path PROPERTIES
  PASS_REGULAR_EXPRESSION "usage: ruppert-mesh")

# What ruppert-mesh writes must open in ParaView on this machine.
add_test(NAME ruppert-mesh.output-opens-in-paraview
  COMMAND ParaView::pvpython ${CMAKE_CURRENT_SOURCE_DIR}/ReadBackMesh.py
    $<TARGET_FILE:ruppert-mesh> ${PROJECT_SOURCE_DIR}/Data/letter-r.poly
    ${CMAKE_CURRENT_BINARY_DIR}/cli/read-back)
