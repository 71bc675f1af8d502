# teleop_test_helpers: header-only helpers any test binary may use (error_text.h, file_text.h).
add_library(teleop_test_helpers INTERFACE)
target_include_directories(teleop_test_helpers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
# teleop_test_support: the helpers, and linking it replaces the global operator new/delete of
# the test executable with counting versions (see alloc_guard.h).
add_library(teleop_test_support STATIC alloc_guard.cpp)
target_link_libraries(teleop_test_support PUBLIC teleop_test_helpers)
# teleop_test_qt_main: GoogleTest's main() with a QCoreApplication, for tests of Qt objects that
# need an event loop or QCoreApplication's paths (instead of GTest::gtest_main).
add_library(teleop_test_qt_main STATIC qt_gtest_main.cpp)
target_link_libraries(teleop_test_qt_main PUBLIC Qt6::Core GTest::gtest)
