# controller_admittance: admittance control with tool gravity compensation and reference
# saturation (paper, "Robot interaction control"). teleop_admittance is Qt-free; the plugin module
# is the thin QObject that teleop_add_plugin() generates, forwarding to make_controller().
teleop_add_plugin(controller_admittance
  LIBRARY teleop_admittance
  LIBRARY_SOURCES src/admittance_filter.cpp src/gravity_compensation.cpp
                  src/reference_saturation.cpp src/held_inputs.cpp src/controller.cpp
  INFO_HEADER teleop/admittance/controller.h
  INFO_FUNCTION teleop::admittance::block_info
  FACTORY teleop::admittance::make_controller)
