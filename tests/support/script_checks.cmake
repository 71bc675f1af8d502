# Checks shared by the `cmake -P` test scripts (tests/headless/batch/check_*.cmake,
# tests/headless/cli/run_cli.cmake, tests/report/run_report.cmake): include() it.

# expect_exit_and_output(<exit code> <output> <expected exit code> <regexes>): fails unless the
# exit code is the expected one and the output matches every regex of the list.
function(expect_exit_and_output rc text expect regexes)
  if(NOT "${rc}" STREQUAL "${expect}")
    message(FATAL_ERROR "exit code ${rc}, expected ${expect}")
  endif()
  foreach(re IN LISTS regexes)
    if(NOT "${text}" MATCHES "${re}")
      message(FATAL_ERROR "output does not match '${re}'")
    endif()
  endforeach()
endfunction()

# run(<expected exit> <output var> args...): runs ${EXE} with args, checks the exit code and
# sets <output var> to its stdout and stderr.
function(run expect var)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc STREQUAL "${expect}")
    message(FATAL_ERROR "teleop-console ${ARGN}\nexit code ${rc}, expected ${expect}\n${o}${e}")
  endif()
  set(${var} "${o}${e}" PARENT_SCOPE)
endfunction()

# same(<file a> <file b>): fails unless the two files are byte for byte the same.
function(same a b)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${a} ${b} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${a} and ${b} differ")
  endif()
endfunction()

# expect_match(<text> <regex>): fails, showing the text, unless it matches.
function(expect_match text regex)
  if(NOT "${text}" MATCHES "${regex}")
    message(FATAL_ERROR "output does not match '${regex}':\n${text}")
  endif()
endfunction()
