# feedback_none: renders no force (baseline / unilateral teleoperation).
teleop_add_plugin(feedback_none
  LIBRARY teleop_feedback_none
  LIBRARY_SOURCES src/no_feedback.cpp
  INFO_HEADER teleop/no_feedback/no_feedback.h
  INFO_FUNCTION teleop::no_feedback::block_info
  FACTORY teleop::no_feedback::make_feedback)
