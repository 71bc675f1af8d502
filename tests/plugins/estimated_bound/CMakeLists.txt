# Unit tests of scenario D's blocks (issue #20): the surface estimator, the predictive bound,
# the estimated_bound controller, the energy tank and the bounded_wall feedback (analytic cases,
# closed loops on a point robot, broken parameters, no allocation in step()), plus a load test of
# their Qt plugin modules.
add_executable(test_unit_bound
  surface_estimator_test.cpp
  tracking_model_test.cpp
  predictive_bound_test.cpp
  estimated_bound_controller_test.cpp
  bounded_wall_test.cpp
)
target_link_libraries(test_unit_bound PRIVATE
  teleop_estimated_bound
  teleop_feedback_bounded_wall
  teleop_feedback_virtual_spring_damper
  teleop_test_support
  GTest::gtest_main)
gtest_discover_tests(test_unit_bound)
