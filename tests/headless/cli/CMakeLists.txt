# Command-line behaviour of teleop-console, as a user sees it: exit codes, messages, outputs.
set(exe $<TARGET_FILE:teleop-console>)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
function(cli_test name exit regex)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${ARGN}" -DEXPECT_EXIT=${exit} "-DEXPECT_REGEX=${regex}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
endfunction()

cli_test(default_scenario_runs 0 "outcome +success;results +${out}/demo"
         ${exe} --headless --out ${out}/demo)
cli_test(bad_key_exit_2 2 "bad_key.yaml:4:3: key 'controller.stifness': unknown key; did you mean 'stiffness'"
         ${exe} --headless --scenario ${data}/bad_key.yaml --out ${out}/bad_key)
cli_test(bad_csv_exit_2 2 "bad_stylus.csv:3: column 'z': expected a finite number"
         ${exe} --headless --scenario ${data}/bad_csv.yaml --out ${out}/bad_csv)
cli_test(missing_scenario_exit_2 2 "nope.yaml: cannot open"
         ${exe} --headless --scenario ${data}/nope.yaml --out ${out}/nope)
cli_test(gui_option_headless_exit_2 2 "--screenshot is a GUI option; run without --headless"
         ${exe} --headless --screenshot ${out}/x.png)
# The alignment gate's registration (docs/gui.md): the shipped C is registered already (0 deg), the
# printed tool_rotation is the half turn about x; with an identity tool_rotation the gate is 180 deg off.
cli_test(register_alignment_of_c 0
         "gate measures 0.0 deg here;tool_rotation: \\[\\[1, 0, 0\\], \\[0, -1, 0\\], \\[0, 0, -1\\]\\]"
         ${exe} --headless --scenario C-virtual-feedback-saturation --register-alignment)
cli_test(register_alignment_unregistered 0 "gate measures 180.0 deg here"
         ${exe} --headless --scenario C-virtual-feedback-saturation --register-alignment
         --set "teleop.tool_rotation=[[1,0,0],[0,1,0],[0,0,1]]")
# Bad input (docs/reliability.md): exit 2, a message naming the file, line and key, no results.
function(cli_bad name regex)
  add_test(NAME cli.bad_${name}_exit_2
    COMMAND ${CMAKE_COMMAND} "-DCMD=${exe};--headless;--scenario;${data}/${name}.yaml;--out;${out}/bad_${name}"
            -DEXPECT_EXIT=2 "-DEXPECT_REGEX=${regex}" -DEXPECT_NO_PATH=${out}/bad_${name}/log.csv
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
endfunction()
cli_bad(syntax_error "syntax_error.yaml:[45]:[0-9]+: YAML syntax error")
cli_bad(wrong_type "wrong_type.yaml:5:9: key 'controller.mass': expected a list of 3 numbers")
cli_bad(out_of_range "out_of_range.yaml:4:11: key 'filter.window': value 100000 is outside the range")
cli_bad(unknown_section "unknown_section.yaml:3:1: key 'feedbak': unknown section; did you mean 'feedback'")
cli_bad(unknown_plugin
        "unknown_plugin.yaml:4:11: key 'remote.plugin': .*did you mean 'ideal_point'.*available: ")
cli_bad(missing_csv "missing_csv.yaml: key 'device': .*no_such_stylus.csv: cannot open the stylus file")
cli_bad(nonincreasing_csv "nonincreasing_stylus.csv:3: column 't': times must increase strictly")
# A plugin whose metadata was rejected (API version 99) is not available to scenarios.
add_test(NAME cli.bad_rejected_plugin_exit_2
  COMMAND ${CMAKE_COMMAND}
          "-DCMD=${exe};--headless;--plugin-path;${TELEOP_FIXTURE_PLUGIN_DIR};--scenario;${data}/rejected_plugin.yaml;--out;${out}/bad_rejected_plugin"
          -DEXPECT_EXIT=2 -DEXPECT_NO_PATH=${out}/bad_rejected_plugin/log.csv
          "-DEXPECT_REGEX=API version mismatch;rejected_plugin.yaml:4:11: key 'controller.plugin': unknown .*fixture_future"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
cli_test(bad_set_exit_2 2 "--set filter.window: value 0 is outside the range"
         ${exe} --headless --set filter.window=0 --out ${out}/bad_set)
cli_test(unknown_option_exit_2 2 "Unknown option"
         ${exe} --headless --frobnicate)
cli_test(safety_stop_exit_1 1 "outcome +safety_stop"
         ${exe} --headless --set safety.force_limit=5 --out ${out}/stop)
cli_test(version 0 "teleop-console [0-9]+\\.[0-9]+\\.[0-9]+" ${exe} --version)
cli_test(list_plugins_reports_failures 0
         "admittance +1\\.0\\.0 +controller +loaded;FAILED;reason: API version mismatch"
         ${exe} --list-plugins --plugin-path ${TELEOP_FIXTURE_PLUGIN_DIR})
# Transports are registry entries like every block kind: dds from its plugin, local built in.
cli_test(list_plugins_shows_transports 0
         "dds +1\\.0\\.0 +transport +loaded .*transport_dds\\.so;local +1\\.0\\.0 +transport +built-in"
         ${exe} --list-plugins)
cli_bad(unknown_transport
        "unknown_transport.yaml:[0-9]+:[0-9]+: key 'transport.plugin': unknown transport 'carrier_pigeon' \\(available here: dds, local\\)")

# Same seed and inputs give a byte-identical log.
add_test(NAME cli.same_seed_same_log
  COMMAND ${CMAKE_COMMAND} -E compare_files ${out}/seed_a/log.csv ${out}/seed_b/log.csv)
cli_test(seed_run_a 0 "" ${exe} --headless --quiet --seed 7 --set remote.sensor.noise_std=0.1 --out ${out}/seed_a)
cli_test(seed_run_b 0 "" ${exe} --headless --quiet --seed 7 --set remote.sensor.noise_std=0.1 --out ${out}/seed_b)
set_tests_properties(cli.same_seed_same_log PROPERTIES DEPENDS "cli.seed_run_a;cli.seed_run_b")

set(report_exe)
if(TARGET teleop-report)
  set(report_exe -DREPORT_EXE=$<TARGET_FILE:teleop-report>)
endif()
add_test(NAME layering
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DEXE=${exe} ${report_exe}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)

# The parameter reference in docs/scenarios.md is generated; check it matches the code (only when
# every plugin is built, since the reference lists them all).
if(TELEOP_BUILD_SIM AND NOT TELEOP_SKIP_PLUGINS)
  add_test(NAME docs.scenarios_reference_in_sync
    COMMAND ${CMAKE_COMMAND} -DEXE=${exe} -DDOC=${PROJECT_SOURCE_DIR}/docs/scenarios.md
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.cmake)
endif()

# The Simbody arm writing on the blackboard (issue 3), headless: success, trace written.
if(TARGET remote_simbody_arm)
  cli_test(simbody_demo_runs 0 "outcome +success;saturation activation"
           ${exe} --headless --scenario ${PROJECT_SOURCE_DIR}/resources/scenarios/simbody-wall-demo.yaml
           --out ${out}/simbody)
  add_test(NAME cli.simbody_demo_trace_written
    COMMAND ${CMAKE_COMMAND} -DFILE=${out}/simbody/trace.csv -DMIN_LINES=1000
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_lines.cmake)
  set_tests_properties(cli.simbody_demo_trace_written PROPERTIES DEPENDS cli.simbody_demo_runs)
endif()

# The virtual stylus headless: no pad, so the stylus holds still at its start, disengaged; the
# run succeeds without touching the board (and never creates a widget).
if(TARGET remote_simbody_arm AND TARGET device_virtual_stylus)
  cli_test(virtual_stylus_headless_holds_still 0 "outcome +success;0 saturation activation"
           ${exe} --headless --scenario ${PROJECT_SOURCE_DIR}/resources/scenarios/virtual-stylus.yaml
           --duration 2 --out ${out}/virtual_stylus)
endif()

# Headless mode maps no GUI library at run time, even with every plugin loaded (the virtual
# stylus's pad lives in a library its plugin dlopen()s only for the GUI): glibc's loader log.
add_test(NAME cli.headless_loads_no_gui_library
  COMMAND sh -c "out=$(LD_DEBUG=files \"$0\" --headless --list-plugins 2>&1) || exit 3; \
echo \"$out\" | grep -q 'device_virtual_stylus' || exit 2; \
echo \"$out\" | grep -q 'libQt6Core' || exit 2; \
! echo \"$out\" | grep -E 'file=[^ ]*(libQt6Widgets|libQt6Gui|libQt6OpenGL|libosg|vstylus-panel)'"
          ${exe})
