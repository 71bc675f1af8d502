# teleop-report (app/report): reading layer unit tests, and the executable on a small batch
# fixture made from real runs (fixture/, regenerated with make_fixture.py: 5 trials of the
# Simbody arm and the freehand board, logs at 10 Hz, traces every 10th tick, first 15 s).
if(NOT TARGET teleop-report)
  message(STATUS "tests/report skipped: teleop-report is not built")
  return()
endif()
add_executable(report_tests report_reading_test.cpp report_output_test.cpp
                            report_population_test.cpp sweep_data_test.cpp)
target_link_libraries(report_tests PRIVATE teleop_report_lib teleop_test_helpers GTest::gtest_main)
add_test(NAME report.unit COMMAND report_tests --gtest_filter=-ReportImages.*)

set(exe $<TARGET_FILE:teleop-report>)
set(fixture ${CMAKE_CURRENT_SOURCE_DIR}/fixture)
set(work ${CMAKE_CURRENT_BINARY_DIR}/out)
# report_test(name mode exit regex html_regex [NO_HTML regex...] [FIXTURE dir])
function(report_test name mode exit regex html_regex)
  cmake_parse_arguments(arg "" "FIXTURE" "NO_HTML" ${ARGN})
  if(NOT arg_FIXTURE)
    set(arg_FIXTURE ${fixture})
  endif()
  add_test(NAME report.${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=${exe} -DFIXTURE=${arg_FIXTURE} -DWORK=${work}/${name}
            -DMODE=${mode} -DEXPECT_EXIT=${exit} "-DEXPECT_REGEX=${regex}"
            "-DEXPECT_HTML_REGEX=${html_regex}" "-DEXPECT_NO_HTML_REGEX=${arg_NO_HTML}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_report.cmake)
endfunction()

# A batch without claims or traits: no claims or operators section, no paired figure.
report_test(fixture_report ok 0 "report .*report.html \\(14 figures, 0 missing\\)"
            "Paper vs ours;Handwriting;stroke breaks;C-virtual-feedback-saturation;48.32;trials/freehand/seed-1/;population-distributions.png;outcome-counts.png"
            NO_HTML "<h2>Claims" "<h2>Operators" "paired-" "not met")
add_test(NAME report.fixture_images
  COMMAND ${CMAKE_COMMAND} -E env TELEOP_REPORT_BATCH=${work}/fixture_report
          TELEOP_REPORT_MIN_IMAGES=12 $<TARGET_FILE:report_tests> --gtest_filter=ReportImages.*)
set_tests_properties(report.fixture_images PROPERTIES DEPENDS report.fixture_report)

report_test(malformed_results_exit_2 bad_line3 2
            "results.csv:3: 13 cells, but the header has 14 columns" "")
report_test(missing_trials_still_reports no_trials 0
            "warning: .*/trials: missing, no figure from the trial logs;figure missing: .*chalk trace"
            "Paper vs ours;Figures not drawn;force figure;Trials</h2>;seed-1/")
report_test(malformed_summary_exit_2 bad_summary 2 "summary.json:[34]: invalid JSON" "")
report_test(malformed_trial_log_still_reports bad_trial_log 0
            "warning: .*B-virtual-feedback/seed-1/log.csv:5: column 't': 'oops' is not a number;figure missing: B"
            "Trial files that could not be used;seed-1/log.csv:5: column")
# fixture_population/: results.csv and summary.json (with claims) of a real batch of 20
# operators (issue 17), no trials/: `teleop-console --headless --batch --scenarios A,B,C,freehand
# --trials 20 --jobs 2` at 0b9cb13, resources/claims/paper.yaml.
set(population ${CMAKE_CURRENT_SOURCE_DIR}/fixture_population)
report_test(population_report ok 0
            "report .*report.html \\(4 figures, [0-9]+ missing\\)"
            "<h2>Claims</h2>;13 of 16 met;✗ not met;C: for every operator, C&#39;s MD below B&#39;s;<h2>Operators</h2>;target_force_device;population-distributions.png;paired-md_N-C-virtual-feedback-saturation-vs-B-virtual-feedback.png;outcome-counts.png;deviation-bars.png"
            FIXTURE ${population})
add_test(NAME report.population_images
  COMMAND ${CMAKE_COMMAND} -E env TELEOP_REPORT_BATCH=${work}/population_report
          TELEOP_REPORT_MIN_IMAGES=4 $<TARGET_FILE:report_tests> --gtest_filter=ReportImages.*)
set_tests_properties(report.population_images PROPERTIES DEPENDS report.population_report)
report_test(malformed_claims_still_reports bad_claims 0
            "warning: .*summary.json: key 'claims\\[0\\].results': expected an array"
            "<h2>Claims</h2>;could not be read;no readable claim results;population-distributions.png"
            NO_HTML "✓ met" FIXTURE ${population})
set(run_cli ${PROJECT_SOURCE_DIR}/tests/headless/cli/run_cli.cmake)
add_test(NAME report.usage_exit_2
  COMMAND ${CMAKE_COMMAND} "-DCMD=${exe}" -DEXPECT_EXIT=2 "-DEXPECT_REGEX=usage: teleop-report BATCH_DIR"
          -P ${run_cli})
add_test(NAME report.missing_dir_exit_2
  COMMAND ${CMAKE_COMMAND} "-DCMD=${exe};${work}/nope" -DEXPECT_EXIT=2
          "-DEXPECT_REGEX=out/nope: no such directory" -P ${run_cli})
