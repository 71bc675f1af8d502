# device_spacemouse (built only when libspnav is found): rate integration, the no-daemon error,
# and the device against a scripted fake spacenavd on a private socket ($SPNAV_SOCKET).
if(NOT TARGET teleop_spacemouse)
  return()
endif()
add_executable(spacemouse_tests rate_input_test.cpp spacemouse_device_test.cpp)
target_link_libraries(spacemouse_tests PRIVATE teleop_spacemouse teleop_test_support
                                               GTest::gtest_main)
gtest_discover_tests(spacemouse_tests DISCOVERY_TIMEOUT 60)
