# Batch mode (issue 5, docs/batch.md): the statistics as unit tests, the command line as cmake -P
# scripts that drive teleop-console (like tests/headless/cli).
add_executable(batch_tests batch_tables_test.cpp batch_claims_test.cpp batch_sweep_test.cpp)
target_link_libraries(batch_tests PRIVATE teleop_batch_tables GTest::gtest_main)
gtest_discover_tests(batch_tests DISCOVERY_TIMEOUT 60)

set(exe $<TARGET_FILE:teleop-console>)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
set(scn ${PROJECT_SOURCE_DIR}/resources/scenarios)

# Multi-step checks (J=1 vs J=2, batch trial vs single run, shards + merge, prefixes).
function(batch_check name)
  add_test(NAME batch.${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=${exe} -DOUT=${out}/${name} -DSCN=${scn} -DMODE=${name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_batch.cmake)
  teleop_test_timeout(60 batch.${name})
endfunction()
batch_check(jobs_identical)
batch_check(trial_equals_single_run)
batch_check(reduced_logs)
batch_check(shards_merge_to_whole)
batch_check(prefix_tokens)
batch_check(error_trial_exit_1)

# Bad input: exit 2, the message, and nothing written.
function(batch_bad name regex)
  add_test(NAME batch.bad_${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${ARGN}" "-DEXPECT_REGEX=${regex}" -DOUT=${out}/bad_${name}
            -DSCN=${scn} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_bad.cmake)
endfunction()
set(b ${exe} --headless --batch --quiet --duration 1)
batch_bad(unknown_scenario "scenario 'nope': no such scenario; available scenarios: .*freehand.*ideal-wall-demo"
          ${b} --scenarios freehand,nope --out ${out}/bad_unknown_scenario)
batch_bad(shard_3_of_2 "--shard '3/2': expected i/n with 1 <= i <= n"
          ${b} --scenarios freehand --shard 3/2 --out ${out}/bad_shard_3_of_2)
batch_bad(trials_0 "--trials '0': expected an integer >= 1"
          ${b} --scenarios freehand --trials 0 --out ${out}/bad_trials_0)
batch_bad(jobs_0 "--jobs '0': expected an integer >= 1"
          ${b} --scenarios freehand --jobs 0 --out ${out}/bad_jobs_0)
batch_bad(bad_set "--set filter.window: value 0 is outside the range"
          ${b} --scenarios freehand --set filter.window=0 --out ${out}/bad_bad_set)
batch_bad(keep_logs "--keep-logs 'some': expected reduced or all"
          ${b} --scenarios freehand --keep-logs some --out ${out}/bad_keep_logs)
batch_bad(set_seed "--set seed=4: in batch mode trial k runs with seed BASE \\+ k"
          ${b} --scenarios freehand --set seed=4 --out ${out}/bad_set_seed)
batch_bad(listed_twice "scenario 'freehand' is listed twice"
          ${b} --scenarios freehand,${scn}/freehand.yaml --out ${out}/bad_listed_twice)
batch_bad(claims_missing "--claims 'nope': no such file"
          ${b} --scenarios freehand --claims nope --out ${out}/bad_claims_missing)
batch_bad(claims_scenarios "--claims 'paper': the batch does not run A-measured-feedback"
          ${b} --scenarios freehand --claims paper --out ${out}/bad_claims_scenarios)
batch_bad(claims_bad_key "claims_bad_key.yaml:7:5: key 'claims\\[0\\]\\.at_lest': unknown key"
          ${b} --scenarios freehand --claims ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/claims_bad_key.yaml
          --out ${out}/bad_claims_bad_key)

# Sweeps and Slurm scripts (issue 23): tests/headless/batch/check_sweep.cmake, one MODE each.
function(sweep_check name)
  add_test(NAME batch.${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=${exe} -DOUT=${out}/${name} -DMODE=${name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep.cmake)
endfunction()
sweep_check(sweep_tables)
sweep_check(sweep_point_equals_set)
sweep_check(sweep_shards_merge)
sweep_check(slurm_dry_run)
if(TARGET teleop-report)
  sweep_check(sweep_report)
endif()
batch_bad(sweep_no_values "--sweep 'filter.window=': empty value for key 'filter.window'"
          ${b} --scenarios freehand --sweep filter.window= --out ${out}/bad_sweep_no_values)
batch_bad(sweep_bad_value "--sweep point 1 \\(filter.window=0\\): --set filter.window: value 0 is outside the range"
          ${b} --scenarios freehand --sweep filter.window=1,0 --out ${out}/bad_sweep_bad_value)
batch_bad(sweep_seed "--sweep seed: trial k of every point runs with seed BASE \\+ k"
          ${b} --scenarios freehand --sweep seed=1,2 --out ${out}/bad_sweep_seed)
batch_bad(sweep_and_set "--sweep filter.window: also given as --set filter.window=2"
          ${b} --scenarios freehand --sweep filter.window=1,3 --set filter.window=2
          --out ${out}/bad_sweep_and_set)
batch_bad(sweep_zip_lengths "--sweep-zip: --sweep filter.window has 3 values but --sweep remote.sensor.noise_std has 2"
          ${b} --scenarios freehand --sweep remote.sensor.noise_std=0,0.1 --sweep filter.window=1,2,3
          --sweep-zip --out ${out}/bad_sweep_zip_lengths)
batch_bad(sweep_unbalanced "--sweep 'remote.sensor.bias={x: 1': unbalanced brackets"
          ${b} --scenarios freehand "--sweep" "remote.sensor.bias={x: 1" --out ${out}/bad_sweep_unbalanced)
batch_bad(slurm_jobs "--jobs: with --slurm every task uses the CPUs Slurm gives it"
          ${b} --scenarios freehand --slurm --jobs 2 --out ${out}/bad_slurm_jobs)
batch_bad(slurm_shards "--slurm-shards '5': expected an integer from 1 to the number of trials \\(2\\)"
          ${b} --scenarios freehand --trials 2 --slurm-dry-run --slurm-shards 5
          --out ${out}/bad_slurm_shards)
