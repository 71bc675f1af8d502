# The haptic SDK adapters (plugins/device_openhaptics, plugins/device_dhd) built from their own
# sources against fakes of the SDKs' C APIs (fake_openhaptics/, fake_dhd/): units, frames,
# buttons, force clamping, the servo-loop bridge and every error path, without hardware or the
# vendors' SDKs (docs/devices.md says what the fakes model).
if(NOT COMMAND teleop_openhaptics_library OR NOT COMMAND teleop_dhd_library)
  return()
endif()
find_package(Threads REQUIRED)

add_library(fake_openhaptics STATIC fake_hd.cpp)
target_include_directories(fake_openhaptics PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/fake_openhaptics/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fake_openhaptics PUBLIC Threads::Threads)
teleop_openhaptics_library(teleop_openhaptics_fake
  ${CMAKE_CURRENT_SOURCE_DIR}/fake_openhaptics/include fake_openhaptics)

add_library(fake_dhd STATIC fake_dhd.cpp)
target_include_directories(fake_dhd PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/fake_dhd/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fake_dhd PUBLIC Threads::Threads)
teleop_dhd_library(teleop_dhd_fake ${CMAKE_CURRENT_SOURCE_DIR}/fake_dhd/include fake_dhd)

add_executable(device_tests
  servo_link_test.cpp openhaptics_test.cpp dhd_test.cpp device_session_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/engine/builtin_registry.cpp)
target_link_libraries(device_tests PRIVATE
  teleop_openhaptics_fake teleop_dhd_fake fake_openhaptics fake_dhd
  teleop_engine teleop_replay teleop_ideal_point teleop_admittance
  teleop_feedback_measured_cosh teleop_feedback_virtual_spring_damper teleop_feedback_none
  teleop_test_support GTest::gtest_main)
target_include_directories(device_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine)
target_compile_definitions(device_tests PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET teleop_remote_simbody_arm)  # the shipped touch-C / dhd-C scenarios run on the arm
  target_link_libraries(device_tests PRIVATE teleop_remote_simbody_arm)
  target_compile_definitions(device_tests PRIVATE TELEOP_HAVE_SIMBODY_ARM=1)
endif()
gtest_discover_tests(device_tests DISCOVERY_TIMEOUT 60)

# A build without the vendors' SDKs lists the adapters as missing, with the reason.
foreach(p openhaptics:OpenHaptics:OPENHAPTICS dhd:Force_Dimension:FORCEDIMENSION)
  string(REPLACE ":" ";" p "${p}")
  list(GET p 0 id)
  list(GET p 1 sdk)
  list(GET p 2 var)
  string(REPLACE "_" " " sdk "${sdk}")
  if(NOT TARGET device_${id} AND TARGET teleop-console)
    set(re "${id} +\\? +device +missing +[^ ]*device_${id}\\.unavailable\\.json")
    list(APPEND re "reason: not built: ${sdk} SDK not found \\(configure with -D${var}_ROOT")
    add_test(NAME devices.list_plugins_says_why_${id}_is_missing
      COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:teleop-console>;--list-plugins"
              -DEXPECT_EXIT=0 "-DEXPECT_REGEX=${re}"
              -P ${PROJECT_SOURCE_DIR}/tests/headless/cli/run_cli.cmake)
  endif()
endforeach()
