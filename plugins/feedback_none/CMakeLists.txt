# feedback_none: renders no force (baseline / unilateral teleoperation).
add_library(teleop_feedback_none STATIC src/no_feedback.cpp)
target_include_directories(teleop_feedback_none PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_feedback_none PUBLIC teleop_core)

teleop_add_plugin(feedback_none
  LIBRARY teleop_feedback_none
  INFO_HEADER teleop/no_feedback/no_feedback.h
  INFO_FUNCTION teleop::no_feedback::block_info
  FACTORY teleop::no_feedback::make_feedback)
