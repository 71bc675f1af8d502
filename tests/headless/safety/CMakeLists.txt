# Fault injection through the headless binary (docs/safety.md): each fault of the `faults:`
# section on the ideal-wall demo ends in its documented safe state, and log.csv, trace.csv,
# events.jsonl and metrics.json are complete and parseable afterwards. No Simbody: these run in
# the ASan stage too.
if(NOT TARGET teleop-console)
  return()
endif()
set(demo ${PROJECT_SOURCE_DIR}/resources/scenarios/ideal-wall-demo.yaml)
function(fault_test name exit outcome check)
  add_test(NAME safety.cli_${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:teleop-console> -DSCENARIO=${demo}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name} "-DSETS=duration=6;${ARGN}"
            -DEXPECT_EXIT=${exit} -DEXPECT_OUTCOME=${outcome} -DEXPECT_CHECK=${check}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
  teleop_test_timeout(60 safety.cli_${name})
endfunction()
fault_test(no_fault 0 success "")
fault_test(device_dropout 0 success device_stale
           faults.device_dropout.start=4 faults.device_dropout.duration=0.5)
fault_test(device_nan 0 success device_stale faults.device_nan.start=4 faults.device_nan.duration=0.1)
fault_test(ft_spike 1 safety_stop force_limit faults.ft_spike.start=4 faults.ft_spike.duration=0.01)
fault_test(ft_freeze 1 safety_stop ft_frozen faults.ft_freeze.start=4 faults.ft_freeze.duration=1
           safety.ft_frozen_ticks=100 remote.sensor.noise_std=0.05)
fault_test(ft_nan 1 safety_stop ft_non_finite faults.ft_nan.start=4 faults.ft_nan.duration=0.01)
fault_test(remote_stall 0 success remote_stall
           faults.remote_stall.start=4 faults.remote_stall.duration=0.5)
fault_test(clock_overrun 0 success device_stale
           faults.clock_overrun.start=4 faults.clock_overrun.duration=0.05)
