# Bad batch input: the command exits 2, prints the expected message and writes nothing.
#   cmake -DCMD="a;b;c" -DEXPECT_REGEX="..." -DOUT=<its --out> -P run_bad.cmake
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc STREQUAL "2")
  message(FATAL_ERROR "exit code ${rc}, expected 2")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "output does not match '${EXPECT_REGEX}'")
endif()
if(EXISTS ${OUT})
  message(FATAL_ERROR "${OUT} was created although the input was rejected")
endif()
