# Runs a command and checks its exit code and output.
#   cmake -DCMD="a;b;c" -DEXPECT_EXIT=2 -DEXPECT_REGEX="..." [-DFORBID_REGEX="..."]
#         [-DEXPECT_NO_PATH=<a file or folder that must not exist afterwards>] -P run_cli.cmake
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT "${rc}" STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_EXIT}")
endif()
foreach(re IN LISTS EXPECT_REGEX)
  if(NOT "${out}${err}" MATCHES "${re}")
    message(FATAL_ERROR "output does not match '${re}'")
  endif()
endforeach()
if(DEFINED FORBID_REGEX AND "${out}${err}" MATCHES "${FORBID_REGEX}")
  message(FATAL_ERROR "output matches forbidden '${FORBID_REGEX}'")
endif()
if(DEFINED EXPECT_NO_PATH AND EXISTS "${EXPECT_NO_PATH}")
  message(FATAL_ERROR "${EXPECT_NO_PATH} exists: bad input must write no results")
endif()
