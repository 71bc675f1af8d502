# device_virtual_stylus: a stylus driven from the GUI's pad (no hardware needed). The block is a
# Qt-free library; the pad is QtWidgets code inside the plugin module (sdk/gui_panel.h), built
# when teleop_plugin_sdk_gui exists. The headless console loads the plugin but never asks for the
# pad, so no widget is ever created there.
add_library(teleop_virtual_stylus STATIC src/virtual_stylus.cpp)
target_include_directories(teleop_virtual_stylus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_virtual_stylus PUBLIC teleop_core)

set(panel_sources)
if(TARGET teleop_plugin_sdk_gui)
  set(panel_sources panel/stylus_panel.cpp panel/stylus_panel.h)
endif()
teleop_add_plugin(device_virtual_stylus
  LIBRARY teleop_virtual_stylus
  INFO_HEADER teleop/virtual_stylus/virtual_stylus.h
  INFO_FUNCTION teleop::vstylus::block_info
  SOURCES plugin.cpp ${panel_sources})
if(TARGET teleop_plugin_sdk_gui)
  target_include_directories(device_virtual_stylus PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/panel)
  target_link_libraries(device_virtual_stylus PRIVATE teleop_plugin_sdk_gui)
  target_compile_definitions(device_virtual_stylus PRIVATE TELEOP_VSTYLUS_PANEL)
endif()
