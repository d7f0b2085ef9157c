# Engine tests: the expansion arithmetic, predicates, triangulation, constraints, repair, domains,
# refinement on every Data/ input, the grading benchmark (nested squares).
# Every mesh is checked by the independent verifier (Testing/Verifier).
add_executable(TestEngine
  TestExactArithmetic.cxx
  TestPredicates.cxx
  TestTriangulation.cxx
  TestInputRepair.cxx
  TestDomains.cxx
  TestNesting.cxx
  TestParallelMesher.cxx
  TestOptionCombinations.cxx
  TestRefinement.cxx
  TestMaxAngle.cxx
  TestCoarsening.cxx
  TestDataInputs.cxx
  TestGrading.cxx
  TestSmoothing.cxx
  TestMemoryEstimate.cxx
  EngineTestSupport.cxx
)
target_link_libraries(TestEngine PRIVATE RuppertEngine MeshVerifier GTest::gtest_main)
# The tests reach into the engine (Predicates.h, Triangulation.h,
# MeshEstimate.h, ...): its private headers, beside its sources.
target_include_directories(TestEngine PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Engine")
target_compile_definitions(TestEngine PRIVATE RUPPERT_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
gtest_discover_tests(TestEngine DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
