# HDF5 episodes (issue 8, docs/recording.md): recording, the ACT layout read back with Debian's
# python3-h5py, crash safety under SIGKILL, replay, the counterfactual re-run, CSV export and bad
# input. Command-line tests in the style of tests/headless/cli (cmake -P run_cli.cmake).
# The episode reader and the camera frames, Qt-free (tests/recording/episode_reader_test.cpp).
add_executable(episode_reader_tests episode_reader_test.cpp)
target_link_libraries(episode_reader_tests PRIVATE teleop_recording teleop_test_helpers
                      GTest::gtest_main)
gtest_discover_tests(episode_reader_tests DISCOVERY_TIMEOUT 60)
# The fuzz_replay_h5 regressions (tests/fuzz/regressions/replay_h5/), with the target's generator.
add_executable(fuzz_regression_h5_tests fuzz_regression_h5_test.cpp)
target_include_directories(fuzz_regression_h5_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
target_compile_definitions(fuzz_regression_h5_tests PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fuzz_regression_h5_tests PRIVATE teleop_replay teleop_h5 GTest::gtest_main)
gtest_discover_tests(fuzz_regression_h5_tests DISCOVERY_TIMEOUT 60)

set(exe $<TARGET_FILE:teleop-console>)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(run_cli ${PROJECT_SOURCE_DIR}/tests/headless/cli/run_cli.cmake)
set(demo ${PROJECT_SOURCE_DIR}/resources/scenarios/ideal-wall-demo.yaml)
# Debian's h5py installs for /usr/bin/python3 (docs: /work/shared/platform-notes.md).
set(py /usr/bin/python3)
execute_process(COMMAND ${py} -c "import h5py, numpy" RESULT_VARIABLE h5py_missing
                OUTPUT_QUIET ERROR_QUIET)

function(h5_cli name exit regex)
  add_test(NAME hdf5.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${ARGN}" -DEXPECT_EXIT=${exit} "-DEXPECT_REGEX=${regex}"
            -P ${run_cli})
endfunction()

# 6 s of the ideal-wall demo (saturation acts from t = 4.4 s): the reference episode.
set(run ${exe} --headless --scenario ${demo} --duration 6)
h5_cli(record 0 "episode +${out}/ep.h5 \\(6000 ticks, 300 rows at 50 Hz"
       ${run} --out ${out}/rec --record ${out}/ep.h5)
set_tests_properties(hdf5.record PROPERTIES FIXTURES_SETUP hdf5_episode)
h5_cli(record_rate_100 0 "episode .*\\(6000 ticks, 600 rows at 100 Hz"
       ${run} --out ${out}/rec100 --record ${out}/ep100.h5 --record-rate 100)
h5_cli(bad_record_rate 2 "--record-rate 33: expected a rate that divides the control rate 1000 Hz"
       ${run} --out ${out}/rate33 --record ${out}/rate33.h5 --record-rate 33)
h5_cli(record_rate_needs_record 2 "--record-rate needs --record" ${run} --record-rate 100)

# Replaying the episode reproduces its run byte for byte: through --replay-device, and through
# the replay plugin's `file:` directly.
h5_cli(replay_device 0 "operator +open loop: the device \\(replay\\) is replaced by device_replay"
       ${run} --out ${out}/replay --replay-device ${out}/ep.h5)
h5_cli(replay_file 0 "" ${run} --quiet --out ${out}/replay_file --set device.file=${out}/ep.h5)
set_tests_properties(hdf5.replay_device hdf5.replay_file PROPERTIES FIXTURES_REQUIRED hdf5_episode
                     FIXTURES_SETUP hdf5_replayed)
add_test(NAME hdf5.replay_reproduces_log
  COMMAND ${CMAKE_COMMAND} -E compare_files ${out}/rec/log.csv ${out}/replay/log.csv)
add_test(NAME hdf5.replay_file_reproduces_log
  COMMAND ${CMAKE_COMMAND} -E compare_files ${out}/rec/log.csv ${out}/replay_file/log.csv)
add_test(NAME hdf5.open_loop_in_metrics
  COMMAND ${CMAKE_COMMAND} "-DCMD=${CMAKE_COMMAND};-E;cat;${out}/replay/metrics.json;${out}/replay/events.jsonl"
          -DEXPECT_EXIT=0 "-DEXPECT_REGEX=\"operator_side\": \"open loop;\"kind\": \"operator_side\""
          -P ${run_cli})
set_tests_properties(hdf5.replay_reproduces_log hdf5.replay_file_reproduces_log
                     hdf5.open_loop_in_metrics PROPERTIES FIXTURES_REQUIRED "hdf5_episode;hdf5_replayed")

# Counterfactual: the same recorded operator input with saturation off, twice (byte-reproducible).
foreach(k a b)
  h5_cli(counterfactual_${k} 0 "" ${run} --quiet --out ${out}/cf_${k} --replay-device ${out}/ep.h5
         --set controller.saturation.enabled=false)
  set_tests_properties(hdf5.counterfactual_${k} PROPERTIES FIXTURES_REQUIRED hdf5_episode
                       FIXTURES_SETUP hdf5_counterfactual)
endforeach()
add_test(NAME hdf5.counterfactual_reproducible
  COMMAND ${CMAKE_COMMAND} -E compare_files ${out}/cf_a/log.csv ${out}/cf_b/log.csv)
set_tests_properties(hdf5.counterfactual_reproducible PROPERTIES
                     FIXTURES_REQUIRED "hdf5_episode;hdf5_counterfactual")

# CSV export.
h5_cli(export_csv 0 "exported +6000 rows" ${exe} --export-csv ${out}/ep.h5 --out ${out}/ep.csv)
set_tests_properties(hdf5.export_csv PROPERTIES FIXTURES_REQUIRED hdf5_episode)

# Bad input: exit 2, naming the file and the dataset. The broken episodes are in ${out}/bad.
# h5_bad_replay(NAME FILE REGEX): hdf5.NAME replays ${out}/bad/FILE and fails with REGEX.
function(h5_bad_replay name file regex)
  h5_cli(${name} 2 "${regex}" ${run} --out ${out}/${name} --replay-device ${out}/bad/${file})
endfunction()
# h5_bad_export(NAME FILE REGEX): hdf5.NAME exports ${out}/bad/FILE to CSV and fails with REGEX.
function(h5_bad_export name file regex)
  h5_cli(${name} 2 "${regex}" ${exe} --export-csv ${out}/bad/${file} --out ${out}/bad/${name}.csv)
endfunction()
h5_bad_replay(bad_not_hdf5 not_hdf5.h5 "not_hdf5.h5: cannot open the episode: not an HDF5 file")
h5_bad_replay(bad_missing_file nope.h5 "nope.h5: cannot open the episode: no such file")
h5_bad_export(bad_export_not_hdf5 not_hdf5.h5
              "not_hdf5.h5: cannot open the episode: not an HDF5 file")

if(h5py_missing)
  message(STATUS "tests/recording: /usr/bin/python3 has no h5py/numpy (python3-h5py): h5py tests skipped")
  return()
endif()
add_test(NAME hdf5.act_layout COMMAND ${py} ${here}/check_episode.py ${out}/ep.h5 --ticks 6000)
add_test(NAME hdf5.act_layout_100hz
  COMMAND ${py} ${here}/check_episode.py ${out}/ep100.h5 --ticks 6000 --decimation 10)
set_tests_properties(hdf5.act_layout PROPERTIES FIXTURES_REQUIRED hdf5_episode)
set_tests_properties(hdf5.act_layout_100hz PROPERTIES DEPENDS hdf5.record_rate_100)
add_test(NAME hdf5.counterfactual_differs_where_saturation_acts
  COMMAND ${py} ${here}/compare_logs.py ${out}/rec/log.csv ${out}/cf_a/log.csv)
set_tests_properties(hdf5.counterfactual_differs_where_saturation_acts PROPERTIES
                     FIXTURES_REQUIRED "hdf5_episode;hdf5_counterfactual")
add_test(NAME hdf5.export_csv_columns
  COMMAND ${py} -c "import sys; h = open(sys.argv[1]).readline().strip().split(','); n = sum(1 for _ in open(sys.argv[1])); ok = h[0] == 't' and 'raw/p_h/x' in h and 'raw/stylus_q/qw' in h and 'raw/events' in h and n == 6001; print(h[:6], n); sys.exit(0 if ok else 1)" ${out}/ep.csv)
set_tests_properties(hdf5.export_csv_columns PROPERTIES DEPENDS hdf5.export_csv)
add_test(NAME hdf5.sigkill
  COMMAND bash ${here}/sigkill.sh ${exe} ${demo} ${out}/sigkill ${py} ${here}/check_episode.py)
teleop_test_timeout(60 hdf5.sigkill)

add_test(NAME hdf5.make_bad COMMAND ${py} ${here}/make_bad.py ${out}/ep.h5 ${out}/bad)
set_tests_properties(hdf5.make_bad PROPERTIES FIXTURES_REQUIRED hdf5_episode FIXTURES_SETUP hdf5_bad)
h5_bad_replay(bad_truncated truncated.h5
              "truncated.h5: cannot open the episode: truncated or corrupt HDF5 file")
h5_bad_replay(bad_missing_dataset missing.h5 "missing.h5: dataset '/raw/stylus' is missing")
h5_bad_replay(bad_shape badshape.h5
              "badshape.h5: dataset '/raw/stylus': expected shape \\(N, 3\\), got \\(6000, 2\\)")
h5_bad_export(bad_export_truncated truncated.h5
              "truncated.h5: cannot open the episode: truncated or corrupt")
set_tests_properties(hdf5.bad_truncated hdf5.bad_missing_dataset hdf5.bad_export_truncated hdf5.bad_shape
                     hdf5.bad_not_hdf5 hdf5.bad_export_not_hdf5 PROPERTIES FIXTURES_REQUIRED hdf5_bad)
