# device_virtual_stylus: the Qt-free block (rate limit, workspace box, clutch, published force,
# no allocation on the tick path) and the lock-free shared state.
add_executable(virtual_stylus_tests virtual_stylus_test.cpp)
target_link_libraries(virtual_stylus_tests PRIVATE teleop_virtual_stylus teleop_test_support
                                                   GTest::gtest_main)
gtest_discover_tests(virtual_stylus_tests DISCOVERY_TIMEOUT 60)
