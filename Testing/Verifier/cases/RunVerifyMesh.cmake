# RunVerifyMesh.cmake — runs verify-mesh on one case and demands an exit status.
#   cmake -DTOOL=<verify-mesh> -DCASE=<file> -DEXPECT_EXIT=<n> -P RunVerifyMesh.cmake
# Prints "exit <n>", then the tool's stdout and stderr; fails (FATAL_ERROR)
# when the exit status is not EXPECT_EXIT. The caller's
# PASS_REGULAR_EXPRESSION checks what was printed.
execute_process(COMMAND "${TOOL}" "${CASE}" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("exit ${status}\n${out}${err}")
if(NOT status STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "verify-mesh exited with ${status}, expected ${EXPECT_EXIT}")
endif()
