# The paper's experiment at CI's size (issues 5 and 17, docs/experiment.md): 6 operators in A, B,
# C and freehand writing "ACG" on the Simbody arm, through the real batch mode and the real
# report; checks the paper's claims (resources/claims/paper.yaml) at that size.
if(NOT TARGET teleop-report OR NOT TARGET remote_simbody_arm)
  return()
endif()
add_test(NAME experiment.reduced_batch
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:teleop-console>
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/reduced -P ${CMAKE_CURRENT_SOURCE_DIR}/check_reduced.cmake)
set_tests_properties(experiment.reduced_batch PROPERTIES LABELS sim)
teleop_test_timeout(240 experiment.reduced_batch)

# Scenario D (issue #20): its bar over the operators is resources/claims/scenario-D.yaml (checked
# by any batch with C, D and freehand); this test checks its robustness to the board.
add_test(NAME experiment.robustness_D
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:teleop-console>
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/robustness-D
          -DCLAIMS=${CMAKE_CURRENT_SOURCE_DIR}/robustness-D.yaml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_robustness.cmake)
# 4 operators per case (24 trials, about a minute); docs/experiment.md gives the 20-operator run.
set_tests_properties(experiment.robustness_D PROPERTIES LABELS sim)
teleop_test_timeout(300 experiment.robustness_D)
