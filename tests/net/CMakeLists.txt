# Master <-> remote link: channel emulation, the local transport, link supervision (Qt-free).
add_executable(net_tests
  ${PROJECT_SOURCE_DIR}/tests/engine/builtin_registry.cpp
  net_test_util.cpp
  channel_test.cpp
  local_link_test.cpp
  supervision_test.cpp
  passivity_link_test.cpp)
target_link_libraries(net_tests PRIVATE
  teleop_engine teleop_replay teleop_ideal_point teleop_admittance
  teleop_feedback_measured_cosh teleop_feedback_virtual_spring_damper teleop_feedback_none
  teleop_test_support GTest::gtest_main)
target_include_directories(net_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine)
target_compile_definitions(net_tests PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(net_tests TEST_PREFIX "net." DISCOVERY_TIMEOUT 60)

# One master per remote (session binding) and the DDS Security keystore (docs/network.md).
if(TARGET teleop_net)
  add_executable(net_security_tests session_binding_test.cpp keystore_test.cpp
    dds_conversion_test.cpp)
  target_include_directories(net_security_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/net/src)
  target_link_libraries(net_security_tests PRIVATE teleop_net teleop_keystore teleop_net_types
                        teleop_test_helpers GTest::gtest_main)
  teleop_scaled_timeout(60)
  gtest_discover_tests(net_security_tests TEST_PREFIX "net." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS net TIMEOUT ${scaled_timeout})
endif()

# teleop-console keystore: bad arguments and a bad keystore are exit code 2 with a clear error.
if(TARGET teleop-console)
  set(ks_out ${CMAKE_CURRENT_BINARY_DIR}/keystore_cli)
  function(keystore_cli name exit regex)
    add_test(NAME net.keystore_cli_${name}
      COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:teleop-console>;keystore;${ARGN}"
              -DEXPECT_EXIT=${exit} "-DEXPECT_REGEX=${regex}"
              -P ${PROJECT_SOURCE_DIR}/tests/headless/cli/run_cli.cmake)
    set_tests_properties(net.keystore_cli_${name} PROPERTIES LABELS net)
    teleop_test_timeout(30 net.keystore_cli_${name})
  endfunction()
  keystore_cli(no_subcommand 2 "missing the subcommand")
  keystore_cli(unknown_option 2 "unknown option '--dayz'" create ${ks_out}/x --dayz 3)
  keystore_cli(bad_days 2 "--days: expected a number of days" create ${ks_out}/x --days 0)
  keystore_cli(role_needed 2 "give --role master, remote or observer"
               add-identity robot7 --keystore ${ks_out}/x)
  keystore_cli(bad_role 2 "unknown role 'admin'"
               add-identity robot7 --keystore ${ks_out}/none --role admin)
  keystore_cli(no_keystore 2 "none/private/ca.key.pem: missing"
               add-identity master --keystore ${ks_out}/none)
  keystore_cli(check_missing 2 "no such keystore directory" check master --keystore ${ks_out}/none)
  keystore_cli(help 0 "SROS2 layout" --help)
endif()

# Two processes over Cyclone DDS on loopback (unique domain and namespace per run). Real-time
# loops under a sanitizer's slowdown measure the sanitizer, not the link: registered only in
# plain builds (net_tests above runs everywhere).
if(TARGET teleop-remote AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_executable(net_ros_reader ros_reader.cpp)
  target_link_libraries(net_ros_reader PRIVATE teleop_net_types)
  foreach(mode normal kill noremote restart passivity)
    add_test(NAME net.dds_two_process_${mode}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_two_process.sh $<TARGET_FILE_DIR:teleop-console>
                     ${PROJECT_SOURCE_DIR}/resources/scenarios/ideal-wall-demo.yaml
                     ${CMAKE_CURRENT_BINARY_DIR}/dds_${mode} ${mode})
    set_tests_properties(net.dds_two_process_${mode} PROPERTIES LABELS net RESOURCE_LOCK cpu_realtime)
    teleop_test_timeout(60 net.dds_two_process_${mode})
  endforeach()
  # One master per remote and DDS Security, two and three processes (docs/network.md#security).
  add_executable(net_peer_probe peer_probe.cpp)
  target_include_directories(net_peer_probe PRIVATE ${PROJECT_SOURCE_DIR}/app/net/src)
  target_link_libraries(net_peer_probe PRIVATE teleop_net teleop_net_types)
  foreach(mode second_master rogue replay secure wire_forge wire_tamper)
    add_test(NAME net.dds_security_${mode}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_security.sh $<TARGET_FILE_DIR:teleop-console>
                     ${PROJECT_SOURCE_DIR}/resources/scenarios/ideal-wall-demo.yaml
                     ${CMAKE_CURRENT_BINARY_DIR}/dds_security_${mode} ${mode})
    # The wire tests need root (raw sockets on lo) and are skipped (77) without it.
    set_tests_properties(net.dds_security_${mode} PROPERTIES LABELS net RESOURCE_LOCK cpu_realtime
                         SKIP_RETURN_CODE 77)
    teleop_test_timeout(90 net.dds_security_${mode})
  endforeach()
  find_program(XVFB_RUN xvfb-run)
  if(TARGET teleop-gui AND XVFB_RUN)
    # The GUI as the DDS master (docs/network.md).
    add_test(NAME net.dds_gui_master
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_gui.sh $<TARGET_FILE_DIR:teleop-console>
                     ${PROJECT_SOURCE_DIR}/resources/scenarios/ideal-wall-demo.yaml
                     ${CMAKE_CURRENT_BINARY_DIR}/dds_gui)
    set_tests_properties(net.dds_gui_master PROPERTIES LABELS "net;gui" RESOURCE_LOCK cpu_realtime)
    teleop_test_timeout(90 net.dds_gui_master)
  endif()
endif()
if(TARGET teleop-remote)
  # Round-trip benchmark (docs/benchmarks.md); built, not run by ctest.
  add_executable(net_rtt_bench rtt_bench.cpp)
  target_include_directories(net_rtt_bench PRIVATE ${PROJECT_SOURCE_DIR}/app/net/src)
  target_link_libraries(net_rtt_bench PRIVATE teleop_net teleop_net_types)
endif()

# Issue #7's passivity test: scenario B (Simbody) over 50 ms + 50 ms with 10% loss, passivity
# off, po_pc and tdpa (docs/network.md#time-domain-passivity).
if(TARGET remote_simbody_arm)
  foreach(mode off po_pc tdpa)
    add_test(NAME net.passivity_scenario_b_${mode}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:teleop-console>
                     -DSCENARIO=${PROJECT_SOURCE_DIR}/resources/scenarios/B-virtual-feedback.yaml
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/passivity_b_${mode} -DMODE=${mode}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_passivity.cmake)
    set_tests_properties(net.passivity_scenario_b_${mode} PROPERTIES LABELS "net;sim")
    teleop_test_timeout(60 net.passivity_scenario_b_${mode})
  endforeach()
  # The shipped delay study: a limit cycle without passivity, at rest with po_pc.
  add_test(NAME net.delay_study_limit_cycle
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_delay_study.sh $<TARGET_FILE_DIR:teleop-console>
                   ${PROJECT_SOURCE_DIR}/resources/scenarios ${CMAKE_CURRENT_BINARY_DIR}/delay_study)
  set_tests_properties(net.delay_study_limit_cycle PROPERTIES LABELS "net;sim")
  teleop_test_timeout(60 net.delay_study_limit_cycle)
endif()
