# The freehand scenario through the engine (issue 4): resources/scenarios/freehand.yaml run by
# teleop::Session on the real, linked blocks (no Qt plugins), and by the real binary.
add_executable(freehand_tests
  ${PROJECT_SOURCE_DIR}/tests/engine/builtin_registry.cpp
  freehand_registry.cpp
  freehand_engine_test.cpp
  freehand_blocks_test.cpp)
target_include_directories(freehand_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine)
target_link_libraries(freehand_tests PRIVATE
  teleop_engine teleop_operator teleop_passthrough teleop_feedback_direct
  teleop_replay teleop_ideal_point teleop_admittance teleop_feedback_measured_cosh
  teleop_feedback_virtual_spring_damper teleop_feedback_none
  teleop_test_support GTest::gtest_main)
target_compile_definitions(freehand_tests PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(freehand_tests DISCOVERY_TIMEOUT 60)

# The installed-style entry point: the console binary loads the plugins and runs the scenario.
add_test(NAME freehand.cli_runs
  COMMAND $<TARGET_FILE:teleop-console> --headless --quiet
          --scenario ${PROJECT_SOURCE_DIR}/resources/scenarios/freehand.yaml
          --out ${CMAKE_CURRENT_BINARY_DIR}/out/freehand)
