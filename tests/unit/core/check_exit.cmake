# cmake -DEXPECTED=<code> -DCMD="prog;arg;..." [-DEXPECT_STDERR=text] -P check_exit.cmake
# Runs CMD and fails unless it exits with EXPECTED (and stderr contains EXPECT_STDERR).
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL EXPECTED)
  message(FATAL_ERROR "exit ${rc}, expected ${EXPECTED}: ${err}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr lacks '${EXPECT_STDERR}': ${err}")
endif()
message(STATUS "exit ${rc} as expected: ${err}")
