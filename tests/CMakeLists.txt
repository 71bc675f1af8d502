find_package(GTest REQUIRED)
include(GoogleTest)
# Broken-plugin fixtures (tests/plugin_host) are built here; tests/cli uses them too.
set(TELEOP_FIXTURE_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugin_host/fixture_plugins)
set(TELEOP_SKIP_TESTS "" CACHE STRING "Test folders not to build (developer convenience)")

# Every test folder (unit/, engine/, sim/, ...) registers its own targets with gtest_discover_tests.
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT test_dirs)
foreach(dir ${test_dirs})
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT name IN_LIST TELEOP_SKIP_TESTS)
    add_subdirectory(${dir})
  endif()
endforeach()
