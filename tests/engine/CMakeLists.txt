add_executable(engine_tests
  builtin_registry.cpp
  scenario_loader_test.cpp
  session_test.cpp
  safety_session_test.cpp
  replay_csv_test.cpp
  run_writer_test.cpp
  tick_fields_test.cpp
  metrics_test.cpp
  teleop_session_test.cpp
  fuzz_regression_test.cpp
  event_log_test.cpp
  link_supervisor_test.cpp
  split_safety_test.cpp
  retune_session_test.cpp)
target_link_libraries(engine_tests PRIVATE
  teleop_engine teleop_replay teleop_ideal_point teleop_admittance
  teleop_feedback_measured_cosh teleop_feedback_virtual_spring_damper teleop_feedback_none
  teleop_test_support GTest::gtest_main)
target_include_directories(engine_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
target_compile_definitions(engine_tests PRIVATE
  TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60)
