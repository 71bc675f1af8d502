# The paper's experiment in reduced form (issue 5, docs/experiment.md): 3 seeded trials of A, B,
# C and freehand writing one letter on the Simbody arm, through the real batch mode and the real
# report; asserts the ordering the model reproduces.
if(NOT TARGET teleop-report OR NOT TARGET remote_simbody_arm)
  return()
endif()
add_test(NAME experiment.reduced_batch
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:teleop-console>
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/reduced -P ${CMAKE_CURRENT_SOURCE_DIR}/check_reduced.cmake)
set_tests_properties(experiment.reduced_batch PROPERTIES LABELS sim)
teleop_test_timeout(240 experiment.reduced_batch)
