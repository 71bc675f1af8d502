# Unit tests of the interaction controller (admittance, gravity compensation, reference
# saturation) and the feedback strategies, plus a load test of their Qt plugin modules.
add_executable(test_unit_control
  admittance_filter_test.cpp
  controller_test.cpp
  gravity_compensation_test.cpp
  saturation_test.cpp
  feedback_test.cpp
  params_test.cpp
  alloc_test.cpp
)
target_link_libraries(test_unit_control PRIVATE
  teleop_admittance
  teleop_feedback_measured_cosh
  teleop_feedback_virtual_spring_damper
  teleop_feedback_none
  teleop_test_support
  GTest::gtest_main)
gtest_discover_tests(test_unit_control)

add_executable(test_control_plugins plugin_load_test.cpp)
target_link_libraries(test_control_plugins PRIVATE teleop_plugin_sdk GTest::gtest_main)
set(control_plugins controller_admittance feedback_measured_cosh feedback_virtual_spring_damper
    feedback_none)
add_dependencies(test_control_plugins ${control_plugins})
foreach(p ${control_plugins})
  string(TOUPPER ${p} up)
  target_compile_definitions(test_control_plugins PRIVATE "PLUGIN_${up}=\"$<TARGET_FILE:${p}>\"")
endforeach()
gtest_discover_tests(test_control_plugins)
