# teleop_plugin_sdk: the Qt plugin interfaces and the metadata format (QtCore only). Transport
# plugins create engine links, so the SDK sits on the (Qt-free, shared) engine library.
add_library(teleop_plugin_sdk STATIC src/metadata.cpp include/teleop/sdk/plugin.h)
target_include_directories(teleop_plugin_sdk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_plugin_sdk PUBLIC teleop_engine teleop_core Qt6::Core)

set(TELEOP_SDK_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
include(${CMAKE_CURRENT_SOURCE_DIR}/BlockIdentity.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/TeleopPlugin.cmake)

# teleop_plugin_sdk_gui: for the widget code of plugins that offer a panel to the operator GUI
# (gui_panel.h; the plugin module itself stays on QtCore and loads that code on demand).
# QtWidgets; only defined when Qt6 Widgets is available.
find_package(Qt6 QUIET COMPONENTS Widgets)
if(Qt6Widgets_FOUND)
  add_library(teleop_plugin_sdk_gui INTERFACE)
  target_link_libraries(teleop_plugin_sdk_gui INTERFACE teleop_plugin_sdk Qt6::Widgets)
endif()
