# feedback_virtual_spring_damper: the paper's virtualized force feedback, a spring-damper on the
# admittance motion error (Scenarios B and C). Qt-free library + thin Qt plugin.
teleop_add_folder_plugin(teleop_feedback_virtual_spring_damper)
