# feedback_direct: renders the measured reaction force itself on the device (freehand scenario:
# what the pen feels is what the board pushes). Qt-free library + thin Qt plugin.
teleop_add_plugin(feedback_direct
  LIBRARY teleop_feedback_direct
  LIBRARY_SOURCES src/direct_feedback.cpp
  INFO_HEADER teleop/direct_feedback/direct_feedback.h
  INFO_FUNCTION teleop::direct_feedback::block_info
  FACTORY teleop::direct_feedback::make_feedback)
