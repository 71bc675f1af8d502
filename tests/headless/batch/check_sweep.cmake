# Sweep and Slurm-script checks of batch mode (issue 23), one per MODE (tests/headless/batch/CMakeLists.txt):
#   cmake -DEXE=teleop-console -DOUT=<scratch dir> -DMODE=<name> [-DREPORT=teleop-report]
#         -P check_sweep.cmake
include(${CMAKE_CURRENT_LIST_DIR}/batch_checks.cmake)  # ${OUT}, fake report, run() ...

set(batch --headless --batch --duration 1 --scenarios freehand,ideal-wall-demo --trials 2)
# Two keys, one a vector: 2 x 2 points, the last key varying fastest.
set(grid --sweep remote.sensor.noise_std=0,0.2
         "--sweep" "remote.sensor.bias=[0,0,0],[0,0,0.5]")

if(MODE STREQUAL "sweep_tables")
  run(0 o ${batch} ${grid} --jobs 2 --out ${OUT}/s)
  expect_match("${o}" "trial 16/16 [a-z-]+ point [0-3] seed [12]: success")
  file(READ ${OUT}/s/results.csv csv)
  expect_match("${csv}" "^scenario,trial,seed,outcome,point,remote.sensor.noise_std,remote.sensor.bias,sim_seconds,")
  # Point-major rows; every point sees seeds 1 and 2; vectors quoted.
  expect_match("${csv}" "\nfreehand,0,1,success,0,0,\"\\[0,0,0\\]\",[^\n]*\nfreehand,1,2,success,0,0,\"\\[0,0,0\\]\",")
  expect_match("${csv}" "\nideal-wall-demo,1,2,success,3,0.2,\"\\[0,0,0.5\\]\",[^\n]*\n$")
  file(READ ${OUT}/s/summary.json js)
  expect_match("${js}" "\"sweep\": {\"mode\": \"product\", \"keys\": \\[\"remote.sensor.noise_std\", \"remote.sensor.bias\"\\], \"points\": 4}")
  expect_match("${js}" "{\"point\": 1, \"folder\": \"points/point-1\", \"values\": {\"remote.sensor.noise_std\": \"0\", \"remote.sensor.bias\": \"\\[0,0,0.5\\]\"},")
  foreach(p 0 1 2 3)
    foreach(f results.csv summary.json trials/freehand/seed-2/log.csv)
      if(NOT EXISTS ${OUT}/s/points/point-${p}/${f})
        message(FATAL_ERROR "points/point-${p}/${f} missing")
      endif()
    endforeach()
  endforeach()
  # --jobs does not change a byte; --sweep-zip pairs the lists (2 points).
  run(0 o ${batch} ${grid} --jobs 1 --out ${OUT}/s1 --quiet)
  foreach(f results.csv summary.json points/point-2/summary.json points/point-3/trials/ideal-wall-demo/seed-1/log.csv)
    same(${OUT}/s/${f} ${OUT}/s1/${f})
  endforeach()
  run(0 o ${batch} ${grid} --sweep-zip --out ${OUT}/zip --quiet)
  file(READ ${OUT}/zip/results.csv zcsv)
  expect_match("${zcsv}" "\nideal-wall-demo,1,2,success,1,0.2,\"\\[0,0,0.5\\]\",[^\n]*\n$")

elseif(MODE STREQUAL "sweep_point_equals_set")
  # A point's folder is the batch that --set with the point's values writes, byte for byte.
  run(0 o ${batch} ${grid} --out ${OUT}/s --quiet)
  run(0 o ${batch} --set remote.sensor.noise_std=0.2 "--set" "remote.sensor.bias=[0,0,0]"
      --out ${OUT}/plain --quiet)
  foreach(f results.csv trials/freehand/seed-1/log.csv trials/ideal-wall-demo/seed-2/events.jsonl)
    same(${OUT}/plain/${f} ${OUT}/s/points/point-2/${f})
  endforeach()
  # ... and differs from another point (the swept value reaches the trial).
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/plain/results.csv
                  ${OUT}/s/points/point-0/results.csv RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    message(FATAL_ERROR "points 0 and 2 have the same results: the sweep value was not applied")
  endif()

elseif(MODE STREQUAL "sweep_shards_merge")
  run(0 o ${batch} ${grid} --out ${OUT}/whole --quiet)
  foreach(i 1 2 3)
    run(0 o ${batch} ${grid} --shard ${i}/3 --out ${OUT}/s${i} --quiet --no-report)
  endforeach()
  if(EXISTS ${OUT}/s1/report.html)
    message(FATAL_ERROR "--no-report ran the report")
  endif()
  run(0 o --merge ${OUT}/s3 ${OUT}/s1 ${OUT}/s2 --out ${OUT}/merged)
  expect_match("${o}" "merged +16 trial")
  foreach(f results.csv summary.json points/point-3/results.csv points/point-3/summary.json
            points/point-1/trials/freehand/seed-2/log.csv)
    same(${OUT}/whole/${f} ${OUT}/merged/${f})
  endforeach()
  # A missing shard: the merge names its trials, and (with a Slurm folder) the rerun command.
  file(MAKE_DIRECTORY ${OUT}/partial/slurm)
  file(WRITE ${OUT}/partial/slurm/submit.sh "#!/bin/sh\n")
  run(0 o --merge ${OUT}/s1 ${OUT}/s3 --out ${OUT}/partial)
  expect_match("${o}" "warning: merged 11 of the batch's 16 trials; missing 5:")
  expect_match("${o}" "shard 2/3: freehand point 0 seed 2, freehand point 1 seed 1, ideal-wall-demo point 1 seed 2, ideal-wall-demo point 2 seed 1, freehand point 3 seed 2")
  expect_match("${o}" "rerun them \\(and merge again\\) with: .*partial/slurm/submit.sh 1\n")
  # A shard of another sweep is refused.
  run(0 o ${batch} --sweep remote.sensor.noise_std=0,0.3 --shard 2/2 --out ${OUT}/other --quiet)
  run(2 o --merge ${OUT}/s1 ${OUT}/other --out ${OUT}/refused)
  expect_match("${o}" "have different sweeps")

elseif(MODE STREQUAL "slurm_dry_run")
  run(0 o ${batch} ${grid} --slurm-dry-run --slurm-shards 3 "--slurm-opt" "--partition=lab --time=0:30:00"
      --out ${OUT}/cluster)
  expect_match("${o}" "#SBATCH --output=[^\n]*/cluster/slurm/logs/shard-%a.out")
  expect_match("${o}" "i=\\$\\(\\(SLURM_ARRAY_TASK_ID \\+ 1\\)\\)")
  expect_match("${o}" "--sweep remote.sensor.noise_std=0,0.2 --sweep 'remote.sensor.bias=\\[0,0,0\\],\\[0,0,0.5\\]'")
  expect_match("${o}" "--shard \"\\$i/3\" --jobs \"\\$cpus\" --no-report --out [^\n]*/cluster/shards/shard-\\$i")
  expect_match("${o}" "cpus=\\$\\{SLURM_CPUS_PER_TASK:-")
  expect_match("${o}" "--merge \"\\$\\{shards\\[@\\]\\}\" --out [^\n]*/cluster\n")
  expect_match("${o}" "tasks=\\$\\{1:-0-2\\}")
  expect_match("${o}" "sbatch --parsable --array=\"\\$tasks\" --partition=lab --time=0:30:00 ")
  expect_match("${o}" "--dependency=afterany:\"\\$array\"")
  if(EXISTS ${OUT}/cluster)
    message(FATAL_ERROR "--slurm-dry-run wrote ${OUT}/cluster")
  endif()

elseif(MODE STREQUAL "sweep_report")
  # The real report on a swept batch: per-point reports and the metric-vs-key figures.
  unset(ENV{TELEOP_REPORT_TOOL})
  run(0 o ${batch} --sweep remote.sensor.noise_std=0,0.1,0.3 --trials 2 --out ${OUT}/r)
  expect_match("${o}" "report  [^\n]*/r/report.html \\([1-9][0-9]* sweep figures, 3 point reports\\)")
  file(READ ${OUT}/r/report.html html)
  expect_match("${html}" "<h1>Sweep report</h1>")
  expect_match("${html}" "href=\"points/point-2/report.html\"")
  expect_match("${html}" "figures/sweep-remote.sensor.noise_std-md_N.png")
  foreach(f figures/sweep-remote.sensor.noise_std-md_N.png points/point-1/report.html)
    if(NOT EXISTS ${OUT}/r/${f})
      message(FATAL_ERROR "${f} missing")
    endif()
  endforeach()
  if(html MATCHES "sweep-remote.sensor.noise_std-sim_seconds")
    message(FATAL_ERROR "a constant metric (sim_seconds) was plotted")
  endif()

else()
  message(FATAL_ERROR "unknown MODE ${MODE}")
endif()
