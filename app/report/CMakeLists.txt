# teleop-report: the batch report (issue 5). A separate executable that only reads files:
# Qt Widgets + QCustomPlot, never the engine, Simbody or OSG (tests/headless/cli layering). The headless
# console runs it after a batch from its own bin dir (build tree) or from
# <prefix>/lib/teleop-console/teleop-report (installed).
find_package(Qt6 COMPONENTS Widgets PrintSupport)
find_package(QCustomPlotQt6 QUIET)
if(NOT Qt6Widgets_FOUND OR NOT Qt6PrintSupport_FOUND OR NOT QCustomPlotQt6_FOUND)
  message(WARNING "teleop-report not built: needs Qt6 Widgets/PrintSupport and QCustomPlotQt6 "
                  "(packaging/install-deps.sh installs them)")
  return()
endif()

# The reading layer (csv, summary.json) and the figure/HTML writers, shared with tests/report.
add_library(teleop_report_lib STATIC
  csv_table.cpp batch_data.cpp claims_data.cpp trial_data.cpp figure_style.cpp plot_items.cpp
  force_figure.cpp device_force_figure.cpp passivity_figure.cpp chalk_figure.cpp bars_figure.cpp
  population_figures.cpp population_report.cpp report_figures.cpp html_tables.cpp
  html_population.cpp html_report.cpp sweep_data.cpp sweep_report.cpp)
target_include_directories(teleop_report_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_report_lib PUBLIC Qt6::Widgets Qt6::PrintSupport
                      QCustomPlotQt6::QCustomPlotQt6)

add_executable(teleop-report main.cpp)
target_link_libraries(teleop-report PRIVATE teleop_report_lib)
# Build tree: bin/ (CMAKE_RUNTIME_OUTPUT_DIRECTORY), next to teleop-console. Installed: a
# private helper in lib/teleop-console/; it links no project library, so no RPATH.
set_target_properties(teleop-report PROPERTIES INSTALL_RPATH "")
install(TARGETS teleop-report RUNTIME DESTINATION ${CMAKE_INSTALL_LIBDIR}/teleop-console)
