# controller_passthrough: no interaction control, the command is the operator's pose (used by the
# freehand scenario, where the "robot" is the operator's own pen). It reuses the admittance
# plugin's tool-gravity compensation so the reported force matches that controller's exactly.
teleop_add_plugin(controller_passthrough
  LIBRARY teleop_passthrough
  LIBRARY_SOURCES src/passthrough.cpp
  PRIVATE_LINKS teleop_admittance
  INFO_HEADER teleop/passthrough/passthrough.h
  INFO_FUNCTION teleop::passthrough::block_info
  FACTORY teleop::passthrough::make_controller)
