# remote_simbody_arm: the Simbody arm scene (teleop_sim) as a Remote block.
# Qt-free library (parameter table, validation, factory) + thin Qt plugin.
teleop_add_folder_plugin(teleop_remote_simbody_arm LINKS teleop_sim)
