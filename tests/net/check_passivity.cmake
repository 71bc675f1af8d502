# Runs scenario B over 50 ms + 50 ms with 10% loss and checks metrics.json: the run succeeds, the
# contact force stays bounded and, with passivity on, the observer energies stay non-negative
# (within 0.5% of the energy that went through the master port: one tick's prediction error per
# encoder count, docs/network.md). B presses hard enough to snap the chalk in bending, so the
# chalk is made unbreakable and the force bound is checked directly. Args: EXE,
# SCENARIO, OUT, MODE.
execute_process(
  COMMAND ${EXE} --headless --quiet --scenario ${SCENARIO} --out ${OUT}
          --set transport.delay_ms=50 --set transport.loss=0.1
          --set passivity.mode=${MODE} --set passivity.power_scale=100
          --set remote.chalk.flexural_strength=1e9
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit code ${rc}\n${out}\n${err}")
endif()
file(READ ${OUT}/metrics.json m)
string(JSON outcome GET "${m}" outcome)
string(JSON peak GET "${m}" peak_force_N)
if(NOT outcome STREQUAL "success")
  message(FATAL_ERROR "outcome ${outcome}")
endif()
# The operator of seed 1 pushes B to the stylus's end stop, ~110 N without a delay; the delayed,
# lossy link must keep the force below the 150 N protective stop with a margin.
if(peak LESS -135 OR peak GREATER 135)
  message(FATAL_ERROR "contact force not bounded: peak ${peak} N")
endif()
if(MODE STREQUAL "off")
  string(JSON has ERROR_VARIABLE missing GET "${m}" passivity_mode)
  if(NOT missing)
    message(FATAL_ERROR "passivity fields in metrics.json with passivity off")
  endif()
  file(STRINGS ${OUT}/log.csv header LIMIT_COUNT 1)
  if(header MATCHES "E_obs")
    message(FATAL_ERROR "passivity columns in log.csv with passivity off")
  endif()
  message(STATUS "off: peak ${peak} N")
  return()
endif()
string(JSON e_in GET "${m}" passivity_E_in_J)
string(JSON min_obs GET "${m}" passivity_min_E_obs_J)
string(JSON min_remote GET "${m}" passivity_min_E_obs_remote_J)
# CMake has no floating-point comparison with exponents: let Python compare.
execute_process(COMMAND /usr/bin/python3 -c
  "import sys; e,o,r=map(float,sys.argv[1:]); sys.exit(0 if o >= -5e-3*e and r >= -5e-3*100*e else 1)"
  ${e_in} ${min_obs} ${min_remote} RESULT_VARIABLE ok)
if(NOT ok EQUAL 0)
  message(FATAL_ERROR "observer energy went negative: min ${min_obs} J (remote ${min_remote} J), input ${e_in} J")
endif()
file(STRINGS ${OUT}/log.csv header LIMIT_COUNT 1)
if(NOT header MATCHES "E_in,E_out,E_obs,E_diss,alpha,E_obs_remote,E_diss_remote$")
  message(FATAL_ERROR "log.csv header without the passivity columns: ${header}")
endif()
message(STATUS "${MODE}: peak ${peak} N, min E_obs ${min_obs} J, remote ${min_remote} J, E_in ${e_in} J")
