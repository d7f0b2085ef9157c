# Triangle .poly/.node reading and writing (Filters/Engine/include/TrianglePolyFile.h).
add_executable(TestTrianglePolyFile TestTrianglePolyFile.cxx)
target_link_libraries(TestTrianglePolyFile PRIVATE RuppertEngine GTest::gtest_main)
gtest_discover_tests(TestTrianglePolyFile)
