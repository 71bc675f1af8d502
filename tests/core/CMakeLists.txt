add_executable(unit_core_tests
  mapping_test.cpp
  tremor_filter_test.cpp
  orientation_filter_test.cpp
  contact_classifier_test.cpp
  spsc_ring_test.cpp
  param_test.cpp
  param_fields_test.cpp
  safety_supervisor_test.cpp
  safety_halves_test.cpp
  passivity_test.cpp
  teleop_modes_test.cpp
  enum_names_test.cpp)
target_link_libraries(unit_core_tests PRIVATE teleop_core teleop_test_support GTest::gtest_main)
gtest_discover_tests(unit_core_tests DISCOVERY_TIMEOUT 60)
