# cmake -DEXE=teleop-console -DOUT=<dir> -P check_reduced.cmake
# Runs `--batch --scenarios A,B,C,freehand --trials 3` writing "A" and checks summary.json.
file(REMOVE_RECURSE ${OUT})
execute_process(
  COMMAND ${EXE} --headless --batch --scenarios A,B,C,freehand --trials 3 --jobs 2 --quiet
          --duration 12 --set device.text=A --out ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "batch failed (exit ${rc}):\n${o}${e}")
endif()
file(READ ${OUT}/summary.json s)

# median(<var> <scenario stem> <metric>)
function(median var stem metric)
  string(JSON m GET "${s}" scenarios ${stem} metrics ${metric} median)
  set(${var} ${m} PARENT_SCOPE)
endfunction()
function(outcomes var stem kind)
  string(JSON n GET "${s}" scenarios ${stem} outcomes ${kind})
  set(${var} ${n} PARENT_SCOPE)
endfunction()
# check(<description> <condition>...)
function(check what)
  if(NOT (${ARGN}))
    message(FATAL_ERROR "experiment ordering violated: ${what}\n${s}")
  endif()
  message(STATUS "ok: ${what}")
endfunction()

median(md_b B-virtual-feedback md_N)
median(md_c C-virtual-feedback-saturation md_N)
median(df_b B-virtual-feedback delta_fmax_N)
median(df_c C-virtual-feedback-saturation delta_fmax_N)
median(md_f freehand md_N)
median(peak_c C-virtual-feedback-saturation peak_force_N)
outcomes(stops_c C-virtual-feedback-saturation safety_stop)
outcomes(ok_c C-virtual-feedback-saturation success)

check("B's median MD (${md_b} N) > C's (${md_c} N)" md_b GREATER md_c)
check("B's median delta-f (${df_b} N) > C's (${df_c} N)" df_b GREATER df_c)
check("C: 3 successes, no safety stop" stops_c EQUAL 0 AND ok_c EQUAL 3)
check("B's median MD (${md_b} N) >= 20 N and delta-f (${df_b} N) >= 40 N" md_b GREATER_EQUAL 20
      AND df_b GREATER_EQUAL 40)
check("C's median delta-f (${df_c} N) <= 15 N" df_c LESS_EQUAL 15)
# C's mean sits near the saturation plateau f_th (1 + K_eq/K_e) ~ 12.4 N (docs/experiment.md).
check("C's median MD (${md_c} N) < 6 N" md_c LESS 6)
# f_th = 12 N bounds C's peak up to the transition overshoot.
check("C's median peak (${peak_c} N) within f_th + 6 N" peak_c GREATER -18)
check("freehand reproduces the human mean (MD ${md_f} N)" md_f LESS 1.0)
foreach(f report.html figures/stacked-force-ABC.png figures/side-by-side-chalk.png
          figures/device-force-C-virtual-feedback-saturation.png results.csv)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "missing ${OUT}/${f}")
  endif()
endforeach()
