# cmake -DEXE=teleop-console -DOUT=<dir> -DCLAIMS=robustness-D.yaml [-DTRIALS=n] -P ...
# Scenario D's robustness (issue #20, docs/experiment.md): C and D over the same operators with
# the board 3x softer and 3x stiffer than the controllers' prior (2e4 N/m) and turned by 10 deg
# about the vertical (the surface comes 17.6 mm closer over the 100 mm of "ACG"). D must hold
# its peak bound (f_th + 3 N = 15 N) for every operator in every case (the claims file), C must
# exceed it for at least one operator in at least one case.
if(NOT TRIALS)
  set(TRIALS 4)
endif()
set(cases
  "soft|remote.board.stiffness=6666.67"
  "stiff|remote.board.stiffness=60000"
  "tilted|remote.board.normal=[-0.984808, 0.173648, 0]")
set(c_failed "")
set(d_failed "")
foreach(c ${cases})
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 name)
  list(GET parts 1 set)
  file(REMOVE_RECURSE ${OUT}/${name})
  execute_process(
    COMMAND ${EXE} --headless --batch --scenarios C,D --trials ${TRIALS} --jobs 2 --quiet
            --set ${set} --claims ${CLAIMS} --out ${OUT}/${name}
    RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: batch failed (exit ${rc}):\n${o}${e}")
  endif()
  file(READ ${OUT}/${name}/summary.json s)
  string(JSON n LENGTH "${s}" claims 0 results)
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(JSON text GET "${s}" claims 0 results ${i} text)
    string(JSON met GET "${s}" claims 0 results ${i} met)
    string(JSON value GET "${s}" claims 0 results ${i} value)
    if(NOT met)
      message(STATUS "${name}: NOT MET: ${text} (${value})")
      list(APPEND d_failed "${name}: ${text} (${value})")
    else()
      message(STATUS "${name}: met: ${text} (${value})")
    endif()
  endforeach()
  string(JSON c_min GET "${s}" scenarios C-virtual-feedback-saturation metrics peak_force_N min)
  message(STATUS "${name}: C's largest peak ${c_min} N")
  if(c_min LESS -15)
    list(APPEND c_failed "${name} (${c_min} N)")
  endif()
endforeach()
if(d_failed)
  message(FATAL_ERROR "D did not hold its bound: ${d_failed}")
endif()
if(NOT c_failed)
  message(FATAL_ERROR "C held 15 N for every operator in every case: the cases test nothing")
endif()
message(STATUS "C exceeded 15 N in: ${c_failed}")
