# GUI tests (Qt Test) under Xvfb: QOpenGLWidget needs a real X server (not the offscreen QPA).
if(NOT TARGET teleop-gui)
  message(STATUS "tests/gui skipped: teleop-gui is not built")
  return()
endif()
# The loop runner against a headless run of the same scenario (no display needed).
add_executable(loop_runner_tests loop_runner_test.cpp)
target_link_libraries(loop_runner_tests PRIVATE teleop-gui teleop_test_qt_main)
target_compile_definitions(loop_runner_tests PRIVATE
  TELEOP_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/resources/scenarios")
gtest_discover_tests(loop_runner_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui)

find_package(Qt6 COMPONENTS Test)
if(NOT Qt6Test_FOUND)
  message(STATUS "tests/gui skipped: Qt6 Test not found")
  return()
endif()
set(CMAKE_AUTOMOC ON)
add_executable(test_gui test_gui.cpp)
target_link_libraries(test_gui PRIVATE teleop-gui Qt6::Test)
# The operator's console (#22): autoscale, editor, alignment gate, run-time modes, menus.
add_executable(test_gui_console test_gui_console.cpp)
target_link_libraries(test_gui_console PRIVATE teleop-gui Qt6::Test)
# Live parameters at a tick boundary (#18): Apply without a rebuild, and when it rebuilds.
add_executable(test_gui_live test_gui_live.cpp)
target_link_libraries(test_gui_live PRIVATE teleop-gui Qt6::Test)
# Recording from the GUI and the episode timeline (issue 8); checks the file with python3-h5py.
add_executable(test_gui_recording test_gui_recording.cpp)
target_link_libraries(test_gui_recording PRIVATE teleop-gui Qt6::Test)
target_compile_definitions(test_gui_recording PRIVATE
  TELEOP_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/resources/scenarios"
  TELEOP_CHECK_EPISODE="${PROJECT_SOURCE_DIR}/tests/recording/check_episode.py")
find_program(XVFB_RUN xvfb-run)
if(NOT XVFB_RUN)
  message(STATUS "tests/gui: xvfb-run not found, GUI test not registered")
  return()
endif()
add_test(NAME gui.MainWindow
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:test_gui>)
teleop_test_timeout(180 gui.MainWindow)
set_tests_properties(gui.MainWindow PROPERTIES LABELS gui
  ENVIRONMENT "XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg-config")
add_test(NAME gui.LiveApply
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:test_gui_live>)
teleop_test_timeout(120 gui.LiveApply)
set_tests_properties(gui.LiveApply PROPERTIES LABELS gui
  ENVIRONMENT "XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg-live;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg-live-config")
add_test(NAME gui.Console
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:test_gui_console>)
set_tests_properties(gui.Console PROPERTIES LABELS gui
  ENVIRONMENT "XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg-console;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg-console-config;TELEOP_GUI_SHOTS=${CMAKE_CURRENT_BINARY_DIR}/shots")
execute_process(COMMAND /usr/bin/python3 -c "import h5py, numpy" RESULT_VARIABLE h5py_missing
                OUTPUT_QUIET ERROR_QUIET)
if(h5py_missing)
  message(STATUS "tests/gui: /usr/bin/python3 has no h5py (python3-h5py): gui.Recording skipped")
  return()
endif()
add_test(NAME gui.Recording
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:test_gui_recording>)
teleop_test_timeout(120 gui.Recording)
set_tests_properties(gui.Recording PROPERTIES LABELS gui
  ENVIRONMENT "XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg-rec;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg-rec-config")
