# controller_passthrough: no interaction control, the command is the operator's pose (used by the
# freehand scenario, where the "robot" is the operator's own pen). It reuses the admittance
# plugin's tool-gravity compensation so the reported force matches that controller's exactly.
teleop_add_folder_plugin(teleop_passthrough PRIVATE_LINKS teleop_admittance)
