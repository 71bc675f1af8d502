# Source hygiene (CONTRIBUTING.md): every C++ source is clang-formatted (.clang-format: Google,
# 100 columns) and no source file is over 600 lines. Skipped (77) without clang-format.
find_program(CLANG_FORMAT NAMES clang-format clang-format-14)
add_test(NAME style.clang_format
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${CLANG_FORMAT} -DCHECK=format
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_style.cmake)
add_test(NAME style.file_length
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DCHECK=length -DMAX_LINES=600
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_style.cmake)
set_tests_properties(style.clang_format style.file_length PROPERTIES LABELS style
                     SKIP_REGULAR_EXPRESSION "SKIPPED:")
