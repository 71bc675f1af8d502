# device_replay: plays back a recorded stylus stream (CSV or HDF5 episode). Qt-free library +
# thin Qt plugin.
teleop_add_plugin(device_replay
  LIBRARY teleop_replay
  LIBRARY_SOURCES src/replay_device.cpp
  PRIVATE_LINKS teleop_h5
  INFO_HEADER teleop/replay/replay_device.h
  INFO_FUNCTION teleop::replay::block_info
  FACTORY teleop::replay::make_device)
