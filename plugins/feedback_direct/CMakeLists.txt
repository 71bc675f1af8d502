# feedback_direct: renders the measured reaction force itself on the device (freehand scenario:
# what the pen feels is what the board pushes). Qt-free library + thin Qt plugin.
teleop_add_folder_plugin(teleop_feedback_direct)
