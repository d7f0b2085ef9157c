# Comparison with CGAL 5.5's Delaunay mesher (Mesh_2) on every closed Data/
# input: both meshes go through the independent verifier, and our triangle
# count is held against CGAL's. The table is written to this build folder
# (cgal-comparison.md and .csv).
#
# All CGAL mesher code sits in CgalReferenceMesher.cxx: the mesher's templates
# are slow to compile, so they are instantiated in one translation unit, in a
# library the benchmark (Testing/Benchmarks) links too.
find_package(CGAL REQUIRED)

add_library(CgalReferenceMesher STATIC CgalReferenceMesher.cxx)
target_include_directories(CgalReferenceMesher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CgalReferenceMesher PUBLIC RuppertEngine PRIVATE CGAL::CGAL)

add_executable(TestCgalComparison
  TestCgalComparison.cxx
  ${PROJECT_SOURCE_DIR}/Testing/Engine/EngineTestSupport.cxx
)
target_include_directories(TestCgalComparison PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Engine)
target_link_libraries(TestCgalComparison PRIVATE CgalReferenceMesher RuppertEngine MeshVerifier GTest::gtest_main)
target_compile_definitions(TestCgalComparison PRIVATE
  RUPPERT_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  RUPPERT_CGAL_TABLE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# One test: the table is only whole when every case ran in the same process.
add_test(NAME CgalComparison COMMAND TestCgalComparison)
set_tests_properties(CgalComparison PROPERTIES TIMEOUT 900)
