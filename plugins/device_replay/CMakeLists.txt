# device_replay: plays back a recorded stylus stream (CSV or HDF5 episode). Qt-free library +
# thin Qt plugin.
teleop_add_folder_plugin(teleop_replay PRIVATE_LINKS teleop_h5)
