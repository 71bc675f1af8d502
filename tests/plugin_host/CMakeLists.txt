# Broken-plugin fixtures: built into their own folder, never on the console's search path.
foreach(fixture no_metadata wrong_iid api_mismatch bad_kind configure_error missing_symbol)
  set(t fixture_${fixture})
  # moc needs a distinct output per definition, so each fixture gets its own copy of the source
  configure_file(fixtures/fixture_plugins.cpp ${CMAKE_CURRENT_BINARY_DIR}/${t}/fixture_plugins.cpp COPYONLY)
  add_library(${t} MODULE ${CMAKE_CURRENT_BINARY_DIR}/${t}/fixture_plugins.cpp)
  string(TOUPPER ${fixture} def)
  target_compile_definitions(${t} PRIVATE FIXTURE_${def})
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
  target_link_libraries(${t} PRIVATE teleop_plugin_sdk)
  set_target_properties(${t} PROPERTIES AUTOMOC ON PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${TELEOP_FIXTURE_PLUGIN_DIR})
endforeach()
add_library(fixture_not_a_plugin MODULE fixtures/not_a_plugin.cpp)
set_target_properties(fixture_not_a_plugin PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${TELEOP_FIXTURE_PLUGIN_DIR})

add_executable(plugin_host_tests plugin_host_test.cpp)
target_link_libraries(plugin_host_tests PRIVATE teleop_plugin_host teleop_test_qt_main)
add_dependencies(plugin_host_tests
  fixture_no_metadata fixture_wrong_iid fixture_api_mismatch fixture_bad_kind
  fixture_configure_error fixture_missing_symbol fixture_not_a_plugin)
target_compile_definitions(plugin_host_tests PRIVATE
  TELEOP_FIXTURE_PLUGIN_DIR="${TELEOP_FIXTURE_PLUGIN_DIR}"
  TELEOP_TEST_PLUGIN_DIR="${TELEOP_PLUGIN_OUTPUT_DIR}"
  TELEOP_SOURCE_STYLUS="${PROJECT_SOURCE_DIR}/resources/scenarios/ideal-wall-demo-stylus.csv")
gtest_discover_tests(plugin_host_tests DISCOVERY_TIMEOUT 60)
