# The alignment gate in the shipped scenarios (issue #22): each simulated scenario is registered
# so that its operator's first engage is aligned, and the gate changes nothing but the event.
if(NOT TARGET teleop_remote_simbody_arm OR NOT TARGET teleop_estimated_bound)
  return()
endif()
add_executable(shipped_alignment_tests shipped_alignment_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/engine/builtin_registry.cpp
  ${PROJECT_SOURCE_DIR}/tests/system/freehand/freehand_registry.cpp)
target_include_directories(shipped_alignment_tests PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/engine ${PROJECT_SOURCE_DIR}/tests/system/freehand)
target_link_libraries(shipped_alignment_tests PRIVATE
  teleop_engine teleop_operator teleop_passthrough teleop_feedback_direct teleop_replay
  teleop_ideal_point teleop_admittance teleop_estimated_bound teleop_feedback_bounded_wall teleop_remote_simbody_arm
  teleop_feedback_measured_cosh teleop_feedback_virtual_spring_damper teleop_feedback_none
  GTest::gtest_main)
target_compile_definitions(shipped_alignment_tests PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(shipped_alignment_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim)
