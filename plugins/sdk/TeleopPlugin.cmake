# teleop_add_plugin(<target>
#     LIBRARY <qt-free library target>      the block implementation
#     INFO_HEADER <header>                  declares the BlockInfo function
#     INFO_FUNCTION <ns::function>          returns the BlockInfo (id, kind, version, params)
#     SOURCES <plugin.cpp>)                 the thin QObject plugin class
#
# Generates <target>.json from the library's BlockInfo at build time (one parameter table for the
# code, the metadata, the scenario loader and the GUI), then builds the Qt plugin module whose
# Q_PLUGIN_METADATA(FILE "<target>.json") embeds it.
function(teleop_add_plugin target)
  cmake_parse_arguments(P "" "LIBRARY;INFO_HEADER;INFO_FUNCTION" "SOURCES" ${ARGN})
  file(REMOVE ${TELEOP_PLUGIN_OUTPUT_DIR}/${target}.unavailable.json)  # built after all
  file(RELATIVE_PATH to_libdir /${TELEOP_PLUGIN_SUBDIR} /${CMAKE_INSTALL_LIBDIR})
  set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/metadata)
  set(json ${gen_dir}/${target}.json)
  set(TELEOP_INFO_HEADER ${P_INFO_HEADER})
  set(TELEOP_INFO_FUNCTION ${P_INFO_FUNCTION})
  configure_file(${TELEOP_SDK_DIR}/src/metadata_main.cpp.in ${gen_dir}/${target}_metadata.cpp @ONLY)
  add_executable(${target}_metadata ${gen_dir}/${target}_metadata.cpp)
  set_target_properties(${target}_metadata PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${gen_dir})
  target_link_libraries(${target}_metadata PRIVATE ${P_LIBRARY} teleop_plugin_sdk)
  add_custom_command(OUTPUT ${json}
    COMMAND ${target}_metadata ${json}
    DEPENDS ${target}_metadata
    COMMENT "Generating plugin metadata ${target}.json")
  add_custom_target(${target}_json DEPENDS ${json})

  add_library(${target} MODULE ${P_SOURCES})
  add_dependencies(${target} ${target}_json)
  target_include_directories(${target} PRIVATE ${gen_dir})
  # moc embeds the JSON: it must run after the JSON target (a file dependency alone let the
  # first build after a parameter-table change embed the previous metadata), and the plugin
  # source, which includes the moc output, is rebuilt when the JSON changes.
  set_source_files_properties(${P_SOURCES} PROPERTIES OBJECT_DEPENDS ${json})
  set_target_properties(${target} PROPERTIES
    AUTOMOC ON
    AUTOGEN_TARGET_DEPENDS "${target}_json;${json}"
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${TELEOP_PLUGIN_OUTPUT_DIR}
    # Installed plugins live in lib/teleop-console/plugins: reach the project's shared
    # libraries in lib/ relative to the plugin, so an unpacked tree works anywhere.
    INSTALL_RPATH "$ORIGIN/${to_libdir}")
  target_link_libraries(${target} PRIVATE teleop_plugin_sdk ${P_LIBRARY})
  install(TARGETS ${target} LIBRARY DESTINATION ${TELEOP_PLUGIN_SUBDIR})
endfunction()

# teleop_plugin_unavailable(<target> ID <id> KIND <kind> REASON <text>)
#
# For a plugin this build leaves out (its vendor SDK was not found): writes the marker
# <target>.unavailable.json ({"id", "kind", "reason"}) into the plugin folder and installs it, so
# `teleop-console --list-plugins` and the GUI's plugin list show the plugin as missing, and why.
function(teleop_plugin_unavailable target)
  cmake_parse_arguments(P "" "ID;KIND;REASON" "" ${ARGN})
  set(marker ${TELEOP_PLUGIN_OUTPUT_DIR}/${target}.unavailable.json)
  string(REPLACE "\\" "\\\\" reason "${P_REASON}")
  string(REPLACE "\"" "\\\"" reason "${reason}")
  file(WRITE ${marker} "{\"id\": \"${P_ID}\", \"kind\": \"${P_KIND}\", \"reason\": \"${reason}\"}\n")
  install(FILES ${marker} DESTINATION ${TELEOP_PLUGIN_SUBDIR})
endfunction()
