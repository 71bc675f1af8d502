add_library(teleop_ideal_point STATIC src/ideal_point.cpp)
target_include_directories(teleop_ideal_point PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_ideal_point PUBLIC teleop_core)

teleop_add_plugin(remote_ideal_point
  LIBRARY teleop_ideal_point
  INFO_HEADER teleop/ideal_point/ideal_point.h
  INFO_FUNCTION teleop::ideal_point::block_info
  FACTORY teleop::ideal_point::make_remote)
