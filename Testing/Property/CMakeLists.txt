# Property tests: thousands of random messy PSLGs (TestRandomPslgs), the
# inputs the other meshers are known to fail on, rebuilt
# (TestPeerFailureInputs), and aborting from the progress callback
# (TestAbort). Every mesh goes through the verifier (Testing/Verifier) by way
# of the fuzz checks (Testing/Fuzz/FuzzChecks.h).
add_executable(TestProperties
  PropertySupport.h PropertySupport.cxx
  TestRandomPslgs.cxx
  TestPeerFailureInputs.cxx)
target_link_libraries(TestProperties PRIVATE FuzzChecks GTest::gtest_main)
gtest_discover_tests(TestProperties DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Apart, because it replaces the global operator new to count allocations.
add_executable(TestAbortLeaks TestAbort.cxx)
target_link_libraries(TestAbortLeaks PRIVATE RuppertEngine MeshVerifier GTest::gtest_main)
gtest_discover_tests(TestAbortLeaks DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
