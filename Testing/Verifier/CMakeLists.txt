# The independent mesh verifier: plain C++17, no engine code, used by every
# test that makes a mesh (link MeshVerifier, include "MeshVerifier.h").
add_library(MeshVerifier STATIC MeshVerifier.h MeshVerifier.cxx)
target_include_directories(MeshVerifier PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(MeshVerifier PUBLIC cxx_std_17)
# The exact orientation sign relies on each product and sum rounding on its
# own: no fused multiply-adds behind its back.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(MeshVerifier PRIVATE -ffp-contract=off)
endif()

# Works inside the project (Testing/ already found GTest) and when this folder
# is added on its own.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_executable(TestMeshVerifier TestMeshVerifier.cxx)
target_link_libraries(TestMeshVerifier PRIVATE MeshVerifier GTest::gtest_main)
gtest_discover_tests(TestMeshVerifier)
