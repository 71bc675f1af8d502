# Simulated operator: glyphs, determinism, freehand calibration, device clamping, closed loop.
add_executable(operator_tests
  glyphs_test.cpp
  freehand_test.cpp
  device_test.cpp
  population_test.cpp
)
target_link_libraries(operator_tests PRIVATE teleop_operator teleop_test_helpers GTest::gtest_main)
gtest_discover_tests(operator_tests DISCOVERY_TIMEOUT 60)

# Prints freehand calibration figures for a range of seeds (used to tune docs/operator.md).
add_executable(operator_freehand_report freehand_report.cpp)
target_link_libraries(operator_freehand_report PRIVATE teleop_operator)

# The plugin module itself: QPluginLoader, metadata, instance.
add_executable(operator_plugin_tests plugin_load_test.cpp)
target_link_libraries(operator_plugin_tests PRIVATE teleop_operator teleop_plugin_sdk Qt6::Core
                                                    GTest::gtest_main)
target_compile_definitions(operator_plugin_tests PRIVATE
  TELEOP_OPERATOR_PLUGIN_FILE="$<TARGET_FILE:device_simulated_operator>")
add_dependencies(operator_plugin_tests device_simulated_operator)
gtest_discover_tests(operator_plugin_tests DISCOVERY_TIMEOUT 60)
