# remote_simbody_arm: the Simbody arm scene (teleop_sim) as a Remote block.
# Qt-free library (parameter table, validation, factory) + thin Qt plugin.
teleop_add_plugin(remote_simbody_arm
  LIBRARY teleop_remote_simbody_arm
  LIBRARY_SOURCES src/params.cpp src/remote.cpp
  LINKS teleop_sim
  INFO_HEADER teleop/remote_simbody_arm/remote_simbody_arm.h
  INFO_FUNCTION teleop::remote_simbody_arm::block_info
  FACTORY teleop::remote_simbody_arm::create)
