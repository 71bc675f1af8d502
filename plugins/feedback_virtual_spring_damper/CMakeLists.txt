# feedback_virtual_spring_damper: the paper's virtualized force feedback, a spring-damper on the
# admittance motion error (Scenarios B and C). Qt-free library + thin Qt plugin.
add_library(teleop_feedback_virtual_spring_damper STATIC src/virtual_spring_damper.cpp)
target_include_directories(teleop_feedback_virtual_spring_damper
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_feedback_virtual_spring_damper PUBLIC teleop_core)

teleop_add_plugin(feedback_virtual_spring_damper
  LIBRARY teleop_feedback_virtual_spring_damper
  INFO_HEADER teleop/virtual_spring_damper/virtual_spring_damper.h
  INFO_FUNCTION teleop::virtual_spring_damper::block_info
  FACTORY teleop::virtual_spring_damper::make_feedback)
