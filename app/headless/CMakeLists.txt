# teleop-console: entry point and headless mode. Links QtCore only (never Widgets or OpenGL).
# The batch tables (results.csv, summary.json, quantiles) are a Qt-free library, unit-tested in
# tests/headless/batch.
add_library(teleop_batch_tables STATIC batch_results.cpp batch_summary.cpp batch_claims.cpp
  batch_sweep.cpp)
target_include_directories(teleop_batch_tables PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_batch_tables PUBLIC teleop_engine PRIVATE yaml-cpp)

add_executable(teleop-console main.cpp headless_run.cpp run_loop.cpp
  batch_plan.cpp batch_manifest.cpp batch_run.cpp batch_merge.cpp batch_slurm.cpp progress.cpp
  report_tool.cpp alignment_registration.cpp
  keystore_command.cpp)
target_link_libraries(teleop-console PRIVATE
  teleop_batch_tables teleop_plugin_host teleop_recording teleop_keystore teleop_engine
  Qt6::Core
  Threads::Threads)
target_compile_definitions(teleop-console PRIVATE TELEOP_VERSION="${PROJECT_VERSION}")
qt_add_resources(teleop-console default_scenario
  PREFIX "/scenarios"
  BASE ${PROJECT_SOURCE_DIR}/resources/scenarios
  FILES
    ${PROJECT_SOURCE_DIR}/resources/scenarios/C-virtual-feedback-saturation.yaml
    ${PROJECT_SOURCE_DIR}/resources/scenarios/ideal-wall-demo.yaml
    ${PROJECT_SOURCE_DIR}/resources/scenarios/ideal-wall-demo-stylus.csv)
install(TARGETS teleop-console RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
