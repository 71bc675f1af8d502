# remote_ideal_point: the analytic plant (a kinematic point against a spring-damper wall).
# Qt-free library + thin Qt plugin.
teleop_add_folder_plugin(teleop_ideal_point)
