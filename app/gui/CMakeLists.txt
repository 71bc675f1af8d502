# teleop-gui: the operator GUI as a shared library. teleop-console dlopen()s it in GUI mode, so
# the executable itself never links Widgets, OpenGL or OSG (see tests/headless/cli layering).
find_package(Qt6 COMPONENTS Widgets OpenGLWidgets PrintSupport)
find_package(QCustomPlotQt6 QUIET)
find_package(assimp QUIET)
find_package(urdfdom QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSG IMPORTED_TARGET openscenegraph-osgViewer openscenegraph-osgGA
                    openscenegraph-osgDB openscenegraph-osgUtil openscenegraph-osg)
endif()
if(NOT Qt6Widgets_FOUND OR NOT Qt6OpenGLWidgets_FOUND OR NOT QCustomPlotQt6_FOUND OR NOT assimp_FOUND
   OR NOT urdfdom_FOUND OR NOT OSG_FOUND)
  message(WARNING "teleop-gui not built: needs Qt6 Widgets/OpenGLWidgets, QCustomPlotQt6, assimp, "
                  "urdfdom and OpenSceneGraph (packaging/install-deps.sh installs them)")
  return()
endif()

set(CMAKE_AUTOMOC ON)
add_library(teleop-gui SHARED
  gui_main.cpp main_window.cpp main_window_menus.cpp main_window_episodes.cpp main_window_util.cpp
  loop_runner.cpp plot_dock.cpp plot_style.cpp wrench_plot.cpp loop_plot.cpp params_dock.cpp teleop_panel.cpp
  scene_view.cpp urdf_model.cpp recording_control.cpp episode_timeline.cpp safety_status.cpp)
target_include_directories(teleop-gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop-gui PUBLIC
  teleop_plugin_host teleop_engine teleop_recording teleop_plugin_sdk_gui Qt6::Widgets Qt6::OpenGLWidgets Qt6::PrintSupport
  QCustomPlotQt6::QCustomPlotQt6 assimp::assimp urdfdom::urdfdom_model PkgConfig::OSG)
find_package(Threads REQUIRED)
target_link_libraries(teleop-gui PRIVATE Threads::Threads)
# A private library of the console (dlopen()ed, linked by nothing else): it lives in
# lib/teleop-console/, not on the linker path, in the build tree as in the install tree.
set(TELEOP_GUI_SUBDIR "${TELEOP_PRIVATE_LIBDIR}")
set_target_properties(teleop-gui PROPERTIES
  OUTPUT_NAME teleop-gui
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${TELEOP_GUI_SUBDIR}
  INSTALL_RPATH "$ORIGIN;$ORIGIN/.."  # lib/teleop-console (teleop-core, teleop-engine), lib/
  TELEOP_PRIVATE_LIBRARY ON)      # packaging/: no ldconfig trigger for it
install(TARGETS teleop-gui LIBRARY DESTINATION ${TELEOP_GUI_SUBDIR})
set(TELEOP_GUI_BUILT ON PARENT_SCOPE)
# teleop-console finds this library at <exe dir>/../${TELEOP_GUI_SUBDIR}.
target_compile_definitions(teleop-console PRIVATE TELEOP_GUI_LIBDIR="${TELEOP_GUI_SUBDIR}")
target_compile_definitions(teleop-gui PRIVATE TELEOP_VERSION="${PROJECT_VERSION}")
