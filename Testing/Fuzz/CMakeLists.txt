# Fuzzing: the checks the fuzz targets make (FuzzChecks), their replay as
# regression tests in every build (TestFuzzRegressions: the findings in
# regressions/, the Data/ seeds, random bytes), and, with
# -DRUPPERT_BUILD_FUZZERS=ON and clang, the libFuzzer targets themselves
# (scripts/run-sanitizers.sh builds and runs them).
add_library(FuzzChecks STATIC FuzzChecks.h FuzzChecks.cxx)
target_link_libraries(FuzzChecks PUBLIC RuppertEngine MeshVerifier)
target_include_directories(FuzzChecks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(TestFuzzRegressions TestFuzzRegressions.cxx TestMalformedPolyFiles.cxx)
target_link_libraries(TestFuzzRegressions PRIVATE FuzzChecks GTest::gtest_main)
target_compile_definitions(TestFuzzRegressions PRIVATE
  RUPPERT_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  RUPPERT_FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/regressions")
gtest_discover_tests(TestFuzzRegressions DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The seed corpus of FuzzEngine, made from Data/*.poly.
add_executable(make-engine-seeds MakeEngineSeeds.cxx)
target_link_libraries(make-engine-seeds PRIVATE FuzzChecks)

option(RUPPERT_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(RUPPERT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RUPPERT_BUILD_FUZZERS needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
  endif()
  foreach(target FuzzPolyParser FuzzEngine)
    add_executable(${target} ${target}.cxx)
    target_link_libraries(${target} PRIVATE FuzzChecks)
    # -fsanitize=fuzzer links libFuzzer's main; the rest of the build already
    # carries the sanitizer flags of the build (scripts/run-sanitizers.sh).
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
