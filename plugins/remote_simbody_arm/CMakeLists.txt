# remote_simbody_arm: the Simbody arm scene (teleop_sim) as a Remote block.
# Qt-free library (parameter table, validation, factory) + thin Qt plugin.
add_library(teleop_remote_simbody_arm STATIC src/params.cpp src/remote.cpp)
target_include_directories(teleop_remote_simbody_arm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_remote_simbody_arm PUBLIC teleop_core teleop_sim)

teleop_add_plugin(remote_simbody_arm
  LIBRARY teleop_remote_simbody_arm
  INFO_HEADER teleop/remote_simbody_arm/remote_simbody_arm.h
  INFO_FUNCTION teleop::remote_simbody_arm::block_info
  FACTORY teleop::remote_simbody_arm::create)
