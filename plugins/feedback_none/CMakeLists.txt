# feedback_none: renders no force (baseline / unilateral teleoperation).
teleop_add_folder_plugin(teleop_feedback_none)
