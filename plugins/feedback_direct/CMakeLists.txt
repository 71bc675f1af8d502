# feedback_direct: renders the measured reaction force itself on the device (freehand scenario:
# what the pen feels is what the board pushes). Qt-free library + thin Qt plugin.
add_library(teleop_feedback_direct STATIC src/direct_feedback.cpp)
target_include_directories(teleop_feedback_direct PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_feedback_direct PUBLIC teleop_core)

teleop_add_plugin(feedback_direct
  LIBRARY teleop_feedback_direct
  INFO_HEADER teleop/direct_feedback/direct_feedback.h
  INFO_FUNCTION teleop::direct_feedback::block_info
  FACTORY teleop::direct_feedback::make_feedback)
