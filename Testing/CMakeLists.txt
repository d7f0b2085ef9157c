find_package(GTest REQUIRED)
include(GoogleTest)

# pvpython for the folders whose tests are pvpython scripts (Plugin, Rendering).
if(RUPPERT_BUILD_VTK)
  if(TARGET ParaView::pvpython)
    set(ruppert_pvpython "$<TARGET_FILE:ParaView::pvpython>")
  else()
    find_program(RUPPERT_PVPYTHON pvpython REQUIRED)
    set(ruppert_pvpython "${RUPPERT_PVPYTHON}")
  endif()
endif()

# The virtual environment with Shewchuk's Triangle (PyPI `triangle`) and
# numpy that Testing/Domain and Testing/Quality compare with: made once under
# the build tree by the fixture test Domain.Venv (Testing/Domain/domain_venv.py),
# which the tests needing it require. Without pip or the package index it is
# SKIPPED (exit 77), and so are they. Here, not in Testing/Domain, because
# Testing/Quality needs it in the engine-only build too, where Testing/Domain
# (it needs the ruppert-mesh tool) is not added.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(ruppert_domain_venv "${CMAKE_BINARY_DIR}/domain-venv")
  add_test(NAME Domain.Venv
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/Domain/domain_venv.py ${ruppert_domain_venv})
  set_tests_properties(Domain.Venv PROPERTIES
    FIXTURES_SETUP domain-venv
    SKIP_RETURN_CODE 77
    TIMEOUT 300
    LABELS "domain;quality;triangle")
endif()

# CGAL is not needed by the product (the engine's exact predicates are its
# own): only by the folders that compare against it — CGAL/ (its mesher, for
# the CgalComparison test and the benchmark), Predicates/ (its exact kernel as
# the oracle of ours) and the benchmark's ruppert-bench. Without CGAL those are
# skipped and everything else is built and tested.
find_package(CGAL QUIET)
if(NOT CGAL_FOUND)
  message(STATUS "CGAL not found: skipping Testing/CGAL (CgalComparison), Testing/Predicates "
    "(the CGAL oracle of the exact predicates) and ruppert-bench with its smoke test")
endif()

# Each folder is one concern; it is added when present.
foreach(dir Verifier PolyFile Engine Predicates Fuzz Property Quality VTK CGAL Plugin Parallel Consumer Benchmarks Domain Python Parity Contract GUI Rendering Layout MeshInput)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    if(dir MATCHES "^(VTK|Plugin|Parallel|Consumer|Parity|Contract|GUI|Rendering|MeshInput)$" AND NOT RUPPERT_BUILD_VTK)
      continue()
    endif()
    if(dir MATCHES "^(CGAL|Predicates)$" AND NOT CGAL_FOUND)
      continue()
    endif()
    add_subdirectory(${dir})
  endif()
endforeach()
