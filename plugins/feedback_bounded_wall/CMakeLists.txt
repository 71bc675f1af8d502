# feedback_bounded_wall: scenario D's feedback (issue #20): the virtualized spring-damper, a
# virtual wall at the force bound while the controller holds the reference, and an energy tank
# on the haptic port. Qt-free library + thin Qt plugin.
add_library(teleop_feedback_bounded_wall STATIC src/energy_tank.cpp src/bounded_wall.cpp)
target_include_directories(teleop_feedback_bounded_wall PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_feedback_bounded_wall PUBLIC teleop_core)

teleop_add_plugin(feedback_bounded_wall
  LIBRARY teleop_feedback_bounded_wall
  INFO_HEADER teleop/bounded_wall/bounded_wall.h
  INFO_FUNCTION teleop::bounded_wall::block_info
  FACTORY teleop::bounded_wall::make_feedback)
