# transport_dds: the master <-> remote link over Cyclone DDS as a transport plugin. The link
# itself is app/net's teleop_net (shared with teleop-remote, the robot side); this module only
# registers it, so no front end links DDS or registers the transport by hand.
if(NOT TARGET teleop_net)
  return()
endif()
teleop_add_plugin(transport_dds
  LIBRARY teleop_net
  INFO_HEADER teleop/net/dds.h
  INFO_FUNCTION teleop::net::dds_transport_info
  SOURCES plugin.cpp)
