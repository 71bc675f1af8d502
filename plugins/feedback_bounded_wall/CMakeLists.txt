# feedback_bounded_wall: scenario D's feedback (issue #20): the virtualized spring-damper, a
# virtual wall at the force bound while the controller holds the reference, and an energy tank
# on the haptic port. Qt-free library + thin Qt plugin.
teleop_add_folder_plugin(teleop_feedback_bounded_wall)
