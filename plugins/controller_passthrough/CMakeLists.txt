# controller_passthrough: no interaction control, the command is the operator's pose (used by the
# freehand scenario, where the "robot" is the operator's own pen). It reuses the admittance
# plugin's tool-gravity compensation so the reported force matches that controller's exactly.
add_library(teleop_passthrough STATIC src/passthrough.cpp)
target_include_directories(teleop_passthrough PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_passthrough PUBLIC teleop_core PRIVATE teleop_admittance)

teleop_add_plugin(controller_passthrough
  LIBRARY teleop_passthrough
  INFO_HEADER teleop/passthrough/passthrough.h
  INFO_FUNCTION teleop::passthrough::block_info
  FACTORY teleop::passthrough::make_controller)
