# teleop_plugin_host: plugin discovery and loading (QtCore only).
add_library(teleop_plugin_host STATIC src/plugin_host.cpp src/scenario_paths.cpp src/run_options.cpp)
target_include_directories(teleop_plugin_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_plugin_host PUBLIC teleop_engine teleop_plugin_sdk Qt6::Core)
target_compile_definitions(teleop_plugin_host PRIVATE
  TELEOP_BUILD_PLUGIN_DIR="${TELEOP_PLUGIN_OUTPUT_DIR}"
  TELEOP_BUILD_TREE_DIR="${PROJECT_BINARY_DIR}"
  TELEOP_PLUGIN_SUBDIR="${TELEOP_PLUGIN_SUBDIR}"
  TELEOP_DATA_SUBDIR="${TELEOP_DATA_SUBDIR}"
  TELEOP_SOURCE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
