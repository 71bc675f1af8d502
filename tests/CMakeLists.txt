find_package(GTest REQUIRED)
include(GoogleTest)
# Broken-plugin fixtures (tests/plugin_host) are built here; tests/headless/cli uses them too.
set(TELEOP_FIXTURE_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugin_host/fixture_plugins)
set(TELEOP_SKIP_TESTS "" CACHE STRING "Test folders not to build (developer convenience)")

# Test timeouts: each test states the time it needs in a plain build; sanitizer presets set
# TELEOP_TEST_TIMEOUT_SCALE to the slowdown they allow for (docs/reliability.md), one number for
# the whole suite. Tests without a timeout get ctest's default (the test preset's, a hang guard).
set(TELEOP_TEST_TIMEOUT_SCALE 1 CACHE STRING "Multiplier on every test's TIMEOUT (sanitizer presets)")
if(NOT TELEOP_TEST_TIMEOUT_SCALE MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "TELEOP_TEST_TIMEOUT_SCALE '${TELEOP_TEST_TIMEOUT_SCALE}': expected an integer >= 1")
endif()
## teleop_test_timeout(SECONDS TEST...): TIMEOUT of each TEST = SECONDS x TELEOP_TEST_TIMEOUT_SCALE.
function(teleop_test_timeout seconds)
  math(EXPR scaled "${seconds} * ${TELEOP_TEST_TIMEOUT_SCALE}")
  set_tests_properties(${ARGN} PROPERTIES TIMEOUT ${scaled})
endfunction()
## teleop_scaled_timeout(SECONDS): sets scaled_timeout in the caller, for gtest_discover_tests()'s
## PROPERTIES (discovered tests cannot be named at configure time): `TIMEOUT ${scaled_timeout}`.
function(teleop_scaled_timeout seconds)
  math(EXPR scaled "${seconds} * ${TELEOP_TEST_TIMEOUT_SCALE}")
  set(scaled_timeout ${scaled} PARENT_SCOPE)
endfunction()

# The tests mirror the source tree (tests/<layer>/<component>: core/, engine/, recording/, net/,
# headless/cli, plugins/control, ...; cross-layer ones in system/, benchmarks in bench/). A folder
# with a CMakeLists.txt registers its own targets with gtest_discover_tests; a layer folder
# without one is a grouping whose subfolders are added in turn.
## teleop_add_test_folders(DIR): adds every test folder below DIR.
function(teleop_add_test_folders parent)
  file(GLOB dirs LIST_DIRECTORIES true ${parent}/*)
  list(SORT dirs)
  foreach(dir ${dirs})
    if(NOT IS_DIRECTORY ${dir})
      continue()
    endif()
    file(RELATIVE_PATH name ${CMAKE_CURRENT_SOURCE_DIR} ${dir})
    if(name IN_LIST TELEOP_SKIP_TESTS)
      continue()
    elseif(NOT EXISTS ${dir}/CMakeLists.txt)
      teleop_add_test_folders(${dir})
      continue()
    endif()
    # A TIMEOUT set directly would not scale: every timeout goes through teleop_test_timeout().
    file(STRINGS ${dir}/CMakeLists.txt direct REGEX "[ (]TIMEOUT +[0-9$]")
    list(FILTER direct EXCLUDE REGEX "TIMEOUT +\\$\\{scaled_timeout\\}")
    if(direct)
      message(FATAL_ERROR "tests/${name}/CMakeLists.txt sets a TIMEOUT directly ('${direct}'): "
                          "use teleop_test_timeout(SECONDS TEST...) so sanitizer builds scale it")
    endif()
    add_subdirectory(${dir} ${CMAKE_CURRENT_BINARY_DIR}/${name})
  endforeach()
endfunction()
teleop_add_test_folders(${CMAKE_CURRENT_SOURCE_DIR})
