# remote_ideal_point: the analytic plant (a kinematic point against a spring-damper wall).
# Qt-free library + thin Qt plugin.
teleop_add_plugin(remote_ideal_point
  LIBRARY teleop_ideal_point
  LIBRARY_SOURCES src/ideal_point.cpp
  INFO_HEADER teleop/ideal_point/ideal_point.h
  INFO_FUNCTION teleop::ideal_point::block_info
  FACTORY teleop::ideal_point::make_remote)
