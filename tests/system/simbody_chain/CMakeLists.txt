# The whole chain on the Simbody arm (issue 3): contact, gravity compensation, protective stop,
# chalk break, determinism.
if(NOT TARGET teleop_remote_simbody_arm)
  return()
endif()
add_executable(engine_sim_tests simbody_session_test.cpp ${PROJECT_SOURCE_DIR}/tests/engine/builtin_registry.cpp)
target_link_libraries(engine_sim_tests PRIVATE
  teleop_engine teleop_replay teleop_ideal_point teleop_admittance teleop_remote_simbody_arm
  teleop_feedback_measured_cosh teleop_feedback_virtual_spring_damper teleop_feedback_none
  GTest::gtest_main)
target_compile_definitions(engine_sim_tests PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(engine_sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim)
target_include_directories(engine_sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine)
