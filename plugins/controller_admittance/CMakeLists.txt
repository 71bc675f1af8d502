# controller_admittance: admittance control with tool gravity compensation and reference
# saturation (paper, "Robot interaction control"). teleop_admittance is Qt-free; the plugin module
# is the thin QObject that teleop_add_plugin() generates, forwarding to make_controller().
teleop_add_folder_plugin(teleop_admittance)
