# teleop_test_support: helpers shared by test binaries. Linking it replaces the global operator
# new/delete of the test executable with counting versions (see alloc_guard.h).
add_library(teleop_test_support STATIC alloc_guard.cpp)
target_include_directories(teleop_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
