# Tests of the Simbody remote scene (teleop_sim) and its Remote block.
if(NOT TARGET teleop_remote_simbody_arm)  # TELEOP_BUILD_SIM=OFF
  return()
endif()
add_executable(test_sim
  sim_test_util.cpp
  test_arm_model.cpp
  test_scene_free_space.cpp
  test_scene_contact.cpp
  test_chalk.cpp
  test_scene_robustness.cpp
  test_scene_alloc.cpp
  test_remote_params.cpp)
target_link_libraries(test_sim PRIVATE teleop_remote_simbody_arm GTest::gtest_main)
gtest_discover_tests(test_sim DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim)
