# The oracle of the engine's exact predicates: CGAL's exact kernel and exact
# rationals (GMP) on millions of near-degenerate queries at scales from 1e-150
# to 1e150 (TestPredicatesOracle.cxx says which). Added by Testing/ only when
# CGAL is found; the engine itself needs no CGAL.
find_package(CGAL REQUIRED)

add_executable(TestPredicatesOracle TestPredicatesOracle.cxx)
target_link_libraries(TestPredicatesOracle PRIVATE RuppertEngine CGAL::CGAL GTest::gtest_main)
# The oracle tests the engine's private Predicates.h and WideRangePredicates.h,
# which are beside its sources.
target_include_directories(TestPredicatesOracle PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Engine")
gtest_discover_tests(TestPredicatesOracle DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
