# Testing/Layout: rules on the shape of the sources rather than on what they
# do. Functions one can hold: no C++ function in Filters/ (the engine
# included), Tools/ or python/ (the module ruppertmesh._core) longer than RUPPERT_MAX_FUNCTION_LINES lines, from its
# signature to its closing brace (function_lengths.py, which measures with
# PyPI's lizard).
#
# Layout.Venv (fixture layout-venv) makes the venv with lizard once under the
# build tree, the way Domain.Venv makes the Triangle one
# (Testing/Domain/domain_venv.py); without venv, pip or the package index it
# and Layout.FunctionLengths are SKIPPED (exit 77), never passed. Both carry
# the label `layout`: `ctest -L layout` runs them, `ctest -LE layout` leaves
# them out.
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "Testing/Layout: needs a Python 3 interpreter; not added")
  return()
endif()

# The longest a function may be, in lines: the one place that says it.
set(RUPPERT_MAX_FUNCTION_LINES 120)

set(ruppert_layout_venv "${CMAKE_BINARY_DIR}/layout-venv")
add_test(NAME Layout.Venv
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/function_lengths.py setup ${ruppert_layout_venv})
set_tests_properties(Layout.Venv PROPERTIES
  FIXTURES_SETUP layout-venv
  SKIP_RETURN_CODE 77
  TIMEOUT 300
  LABELS "layout")

add_test(NAME Layout.FunctionLengths
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/function_lengths.py check
    --venv ${ruppert_layout_venv} --max-lines ${RUPPERT_MAX_FUNCTION_LINES}
    --root ${PROJECT_SOURCE_DIR} Filters Tools python)
set_tests_properties(Layout.FunctionLengths PROPERTIES
  FIXTURES_REQUIRED layout-venv
  SKIP_RETURN_CODE 77
  TIMEOUT 120
  LABELS "layout")
