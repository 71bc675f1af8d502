# libFuzzer targets (issue 10): the scenario loader and the replay CSV and HDF5 readers. Built only with
# -DTELEOP_BUILD_FUZZ=ON and clang (the `fuzz` preset); .ci/run runs each for FUZZ_SECONDS.
# Seed corpora: corpus/<target>/. docs/reliability.md describes the setup.
if(NOT TELEOP_BUILD_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TELEOP_BUILD_FUZZ needs clang (libFuzzer): use the `fuzz` preset")
endif()

add_executable(fuzz_scenario fuzz_scenario.cpp ${PROJECT_SOURCE_DIR}/tests/engine/builtin_registry.cpp)
target_include_directories(fuzz_scenario PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine)
target_link_libraries(fuzz_scenario PRIVATE
  teleop_engine teleop_replay teleop_ideal_point teleop_admittance
  teleop_feedback_measured_cosh teleop_feedback_virtual_spring_damper teleop_feedback_none)

add_executable(fuzz_replay_csv fuzz_replay_csv.cpp)
target_link_libraries(fuzz_replay_csv PRIVATE teleop_engine teleop_replay)

# Generates structurally valid HDF5 episodes from the input (see the file's header).
add_executable(fuzz_replay_h5 fuzz_replay_h5.cpp)
target_link_libraries(fuzz_replay_h5 PRIVATE teleop_replay teleop_h5)

foreach(t fuzz_scenario fuzz_replay_csv fuzz_replay_h5)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
