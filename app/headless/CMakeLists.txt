# teleop-console: entry point and headless mode. Links QtCore only (never Widgets or OpenGL).
add_executable(teleop-console main.cpp headless_run.cpp run_loop.cpp)
target_link_libraries(teleop-console PRIVATE teleop_plugin_host teleop_engine Qt6::Core)
target_compile_definitions(teleop-console PRIVATE TELEOP_VERSION="${PROJECT_VERSION}")
qt_add_resources(teleop-console default_scenario
  PREFIX "/scenarios"
  BASE ${PROJECT_SOURCE_DIR}/resources/scenarios
  FILES
    ${PROJECT_SOURCE_DIR}/resources/scenarios/ideal-wall-demo.yaml
    ${PROJECT_SOURCE_DIR}/resources/scenarios/ideal-wall-demo-stylus.csv)
install(TARGETS teleop-console RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
