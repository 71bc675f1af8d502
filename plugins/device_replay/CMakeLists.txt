add_library(teleop_replay STATIC src/replay_device.cpp)
target_include_directories(teleop_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_replay PUBLIC teleop_core PRIVATE teleop_h5)

teleop_add_plugin(device_replay
  LIBRARY teleop_replay
  INFO_HEADER teleop/replay/replay_device.h
  INFO_FUNCTION teleop::replay::block_info
  FACTORY teleop::replay::make_device)
