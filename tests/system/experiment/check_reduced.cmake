# cmake -DEXE=teleop-console -DOUT=<dir> -P check_reduced.cmake
# The paper's experiment at CI's size: `--batch --scenarios A,B,C,freehand --trials 6`, the full
# "ACG" task, through the real batch mode and report. The batch checks the paper's claims
# (resources/claims/paper.yaml) over its six operators; every claim must hold except those the
# model does not reproduce at any size (docs/experiment.md, "What the model does not reproduce")
# and the freehand spread, which needs the full population of 20 operators.
file(REMOVE_RECURSE ${OUT})
execute_process(
  COMMAND ${EXE} --headless --batch --scenarios A,B,C,freehand --trials 6 --jobs 2 --quiet
          --out ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "batch failed (exit ${rc}):\n${o}${e}")
endif()
file(READ ${OUT}/summary.json s)
set(not_expected
  "writing: B's median RMS distance to the letters no worse than A's (successful trials)"
  "writing: A's median stroke breaks above C's"
  "freehand: operators differ, 10th-90th percentile of the mean force at least 2 N wide")

string(JSON n_sets ERROR_VARIABLE err LENGTH "${s}" claims)
if(err OR n_sets LESS 1)
  message(FATAL_ERROR "summary.json has no claims: the paper's claims file did not apply\n${s}")
endif()
string(JSON name GET "${s}" claims 0 name)
string(JSON n LENGTH "${s}" claims 0 results)
math(EXPR last "${n} - 1")
set(failed "")
foreach(i RANGE ${last})
  string(JSON text GET "${s}" claims 0 results ${i} text)
  string(JSON met GET "${s}" claims 0 results ${i} met)
  string(JSON value GET "${s}" claims 0 results ${i} value)
  list(FIND not_expected "${text}" known)
  if(met)
    message(STATUS "met:     ${text} (${value})")
  elseif(NOT known EQUAL -1)
    message(STATUS "not met (documented): ${text} (${value})")
  else()
    string(APPEND failed "\n  ${text}: ${value}")
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "${name}: claims not met at CI's size:${failed}")
endif()
# Paired by operator: trial k is the same simulated person in every scenario.
file(STRINGS ${OUT}/results.csv header LIMIT_COUNT 1)
foreach(col traits.target_force traits.device_force_ratio traits.delay traits.vision_delay
            traits.grip_stiffening traits.target_force_device)
  if(NOT header MATCHES "${col}")
    message(FATAL_ERROR "results.csv lacks the trait column ${col}: ${header}")
  endif()
endforeach()
foreach(f report.html figures/stacked-force-ABC.png figures/side-by-side-chalk.png
          figures/device-force-C-virtual-feedback-saturation.png results.csv)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "missing ${OUT}/${f}")
  endif()
endforeach()
