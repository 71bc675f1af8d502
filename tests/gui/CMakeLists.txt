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
# gui_test(NAME TARGET XDG [SECONDS s] [ENV VAR=value...]): ctest NAME runs TARGET under Xvfb at
# 1280x800 with its own XDG data and config homes (XDG, XDG-config in this build folder), so the
# tests' saved settings and scenarios never meet.
function(gui_test name target xdg)
  cmake_parse_arguments(arg "" "SECONDS" "ENV" ${ARGN})
  add_test(NAME ${name}
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:${target}>)
  set(env "XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/${xdg}"
          "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/${xdg}-config" ${arg_ENV})
  set_tests_properties(${name} PROPERTIES LABELS gui ENVIRONMENT "${env}")
  if(arg_SECONDS)
    teleop_test_timeout(${arg_SECONDS} ${name})
  endif()
endfunction()
gui_test(gui.MainWindow test_gui xdg SECONDS 180)
gui_test(gui.LiveApply test_gui_live xdg-live SECONDS 120)
gui_test(gui.Console test_gui_console xdg-console
         ENV "TELEOP_GUI_SHOTS=${CMAKE_CURRENT_BINARY_DIR}/shots")
execute_process(COMMAND /usr/bin/python3 -c "import h5py, numpy" RESULT_VARIABLE h5py_missing
                OUTPUT_QUIET ERROR_QUIET)
if(h5py_missing)
  message(STATUS "tests/gui: /usr/bin/python3 has no h5py (python3-h5py): gui.Recording skipped")
  return()
endif()
gui_test(gui.Recording test_gui_recording xdg-rec SECONDS 120)
