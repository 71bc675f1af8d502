# device_virtual_stylus: a stylus driven from the GUI's pad (no hardware needed).
#   teleop_virtual_stylus        Qt-free static library: the Device block and the shared state
#   device_virtual_stylus        the Qt plugin (QtCore only; implements sdk::GuiPanelPlugin)
#   teleop-vstylus-panel         the pad's widgets (QtWidgets), a private shared library in
#                                lib/teleop-console/ that the plugin dlopen()s only when the GUI
#                                asks for the panel: the headless console never loads QtWidgets.
teleop_add_plugin(device_virtual_stylus
  LIBRARY teleop_virtual_stylus
  LIBRARY_SOURCES src/virtual_stylus.cpp
  IDENTITY ${CMAKE_CURRENT_SOURCE_DIR}/plugin.json
  INFO_HEADER teleop/virtual_stylus/virtual_stylus.h
  INFO_FUNCTION teleop::vstylus::block_info
  SOURCES plugin.cpp)
target_link_libraries(device_virtual_stylus PRIVATE ${CMAKE_DL_LIBS})

if(TARGET teleop_plugin_sdk_gui)
  set(panel_subdir "${CMAKE_INSTALL_LIBDIR}/teleop-console")  # = plugin folder/..
  add_library(teleop-vstylus-panel SHARED panel/stylus_panel.cpp panel/stylus_panel.h
                                          panel/panel_entry.cpp)
  target_include_directories(teleop-vstylus-panel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/panel)
  target_link_libraries(teleop-vstylus-panel PRIVATE teleop_virtual_stylus teleop_plugin_sdk_gui)
  set_target_properties(teleop-vstylus-panel PROPERTIES
    AUTOMOC ON
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${panel_subdir}
    INSTALL_RPATH "$ORIGIN;$ORIGIN/.."  # lib/teleop-console (teleop-core, teleop-engine), lib/
    TELEOP_PRIVATE_LIBRARY ON)  # packaging/: off the linker path, no ldconfig trigger
  install(TARGETS teleop-vstylus-panel LIBRARY DESTINATION ${panel_subdir})
  add_dependencies(device_virtual_stylus teleop-vstylus-panel)
endif()
