# feedback_virtual_spring_damper: the paper's virtualized force feedback, a spring-damper on the
# admittance motion error (Scenarios B and C). Qt-free library + thin Qt plugin.
teleop_add_plugin(feedback_virtual_spring_damper
  LIBRARY teleop_feedback_virtual_spring_damper
  LIBRARY_SOURCES src/virtual_spring_damper.cpp
  INFO_HEADER teleop/virtual_spring_damper/virtual_spring_damper.h
  INFO_FUNCTION teleop::virtual_spring_damper::block_info
  FACTORY teleop::virtual_spring_damper::make_feedback)
