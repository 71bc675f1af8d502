# teleop_plugin_sdk: the Qt plugin interfaces and the metadata format (QtCore only).
add_library(teleop_plugin_sdk STATIC src/metadata.cpp include/teleop/sdk/plugin.h)
target_include_directories(teleop_plugin_sdk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_plugin_sdk PUBLIC teleop_core Qt6::Core)

set(TELEOP_SDK_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
include(${CMAKE_CURRENT_SOURCE_DIR}/TeleopPlugin.cmake)
