# feedback_measured_cosh: the paper's measurement-based hyperbolic-cosine force mapping
# (Scenario A). Qt-free library + thin Qt plugin.
teleop_add_folder_plugin(teleop_feedback_measured_cosh)
