# Runs a command and checks its exit code and output.
#   cmake -DCMD="a;b;c" -DEXPECT_EXIT=2 -DEXPECT_REGEX="..." [-DFORBID_REGEX="..."]
#         [-DEXPECT_NO_PATH=<a file or folder that must not exist afterwards>] -P run_cli.cmake
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
include(${CMAKE_CURRENT_LIST_DIR}/../../support/script_checks.cmake)
expect_exit_and_output("${rc}" "${out}${err}" "${EXPECT_EXIT}" "${EXPECT_REGEX}")
if(DEFINED FORBID_REGEX AND "${out}${err}" MATCHES "${FORBID_REGEX}")
  message(FATAL_ERROR "output matches forbidden '${FORBID_REGEX}'")
endif()
if(DEFINED EXPECT_NO_PATH AND EXISTS "${EXPECT_NO_PATH}")
  message(FATAL_ERROR "${EXPECT_NO_PATH} exists: bad input must write no results")
endif()
