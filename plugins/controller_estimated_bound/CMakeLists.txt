# controller_estimated_bound: scenario D (issue #20). The admittance controller's filter and
# gravity compensation (teleop_admittance) with an online surface estimate and a predictive
# force bound instead of the reference saturation. teleop_estimated_bound is Qt-free; the plugin
# module is a thin QObject forwarding to make_controller().
teleop_add_folder_plugin(teleop_estimated_bound LINKS teleop_admittance)
