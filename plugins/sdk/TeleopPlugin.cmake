# teleop_add_block_library(<target>
#     SOURCES <src>...                      the Qt-free block implementation (a static library)
#     [INCLUDE_DIR <dir>]                   its public headers (default: ./include)
#     [LINKS <targets>...]                  public dependencies besides teleop_core
#     [PRIVATE_LINKS <targets>...]          private ones (vendor SDKs, libraries of the .cpp only)
#     [PRIVATE_INCLUDES <dirs>...]          private include directories
#     [IDENTITY <json>])                    the block's identity (teleop_block_identity())
#
# The Qt-free library of a plugin; teleop_add_plugin(LIBRARY_SOURCES) calls it, and so do the
# haptic adapters that are also built against fake SDKs in tests/plugins/haptic_sdks.
function(teleop_add_block_library target)
  cmake_parse_arguments(L "" "INCLUDE_DIR;IDENTITY" "SOURCES;LINKS;PRIVATE_LINKS;PRIVATE_INCLUDES"
                        ${ARGN})
  if(NOT L_SOURCES)
    message(FATAL_ERROR "teleop_add_block_library(${target}): SOURCES is required")
  endif()
  if(NOT L_INCLUDE_DIR)
    set(L_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
  endif()
  add_library(${target} STATIC ${L_SOURCES})
  target_include_directories(${target} PUBLIC ${L_INCLUDE_DIR} PRIVATE ${L_PRIVATE_INCLUDES})
  target_link_libraries(${target} PUBLIC teleop_core ${L_LINKS} PRIVATE ${L_PRIVATE_LINKS})
  if(L_IDENTITY)
    teleop_block_identity(${target} ${L_IDENTITY})
  endif()
endfunction()

# teleop_add_plugin(<kind>_<name>
#     LIBRARY <qt-free library target>      the block implementation: an existing target, or
#     [LIBRARY_SOURCES <src>...]            with these, the one to create (teleop_add_block_library:
#     [LINKS <targets>...]                    LINKS, PRIVATE_LINKS, INCLUDE_DIR and PRIVATE_INCLUDES
#     [PRIVATE_LINKS <targets>...]            are passed on)
#     [INCLUDE_DIR <dir>]
#     [PRIVATE_INCLUDES <dirs>...]
#     [IDENTITY <json>]
#     INFO_HEADER <header>                  declares the BlockInfo function and the factory
#     INFO_FUNCTION <ns::function>          returns the BlockInfo (id, kind, version, params)
#     FACTORY <ns::function>                (values, ctx) -> std::unique_ptr<block>
#   | SOURCES <plugin.cpp>)                 a hand-written QObject plugin class instead
#
# Generates <target>.json from the library's BlockInfo at build time (one parameter table for the
# code, the metadata, the scenario loader and the GUI), then builds the Qt plugin module whose
# Q_PLUGIN_METADATA(FILE "<target>.json") embeds it. With FACTORY the plugin class is generated
# from plugins/sdk/src/plugin_main.cpp.in for the interface of <kind> (the target's prefix);
# SOURCES is for a plugin that does more than forward create() (e.g. one with a GUI panel).
function(teleop_add_plugin target)
  cmake_parse_arguments(P "" "LIBRARY;INFO_HEADER;INFO_FUNCTION;FACTORY;INCLUDE_DIR;IDENTITY"
                        "SOURCES;LIBRARY_SOURCES;LINKS;PRIVATE_LINKS;PRIVATE_INCLUDES" ${ARGN})
  if(P_FACTORY AND P_SOURCES OR NOT P_FACTORY AND NOT P_SOURCES)
    message(FATAL_ERROR "teleop_add_plugin(${target}): give FACTORY or SOURCES, not both")
  endif()
  if(NOT P_LIBRARY)
    message(FATAL_ERROR "teleop_add_plugin(${target}): LIBRARY is required")
  endif()
  if(P_LIBRARY_SOURCES)
    teleop_add_block_library(${P_LIBRARY} SOURCES ${P_LIBRARY_SOURCES} INCLUDE_DIR "${P_INCLUDE_DIR}"
      LINKS ${P_LINKS} PRIVATE_LINKS ${P_PRIVATE_LINKS} PRIVATE_INCLUDES ${P_PRIVATE_INCLUDES}
      IDENTITY "${P_IDENTITY}")
  elseif(P_LINKS OR P_PRIVATE_LINKS OR P_INCLUDE_DIR OR P_PRIVATE_INCLUDES OR P_IDENTITY)
    message(FATAL_ERROR "teleop_add_plugin(${target}): LINKS, PRIVATE_LINKS, INCLUDE_DIR, "
                        "PRIVATE_INCLUDES and IDENTITY go with LIBRARY_SOURCES")
  endif()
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

  if(P_FACTORY)
    string(REGEX MATCH "^(device|controller|feedback|remote)_" prefix ${target})
    if(NOT prefix)
      message(FATAL_ERROR "teleop_add_plugin(${target}): the name must be <kind>_<name> with kind "
                          "device, controller, feedback or remote")
    endif()
    string(REGEX REPLACE "_$" "" kind ${prefix})
    string(SUBSTRING ${kind} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${kind} 1 -1 rest)
    string(TOUPPER ${kind} kind_upper)
    set(TELEOP_PLUGIN_TARGET ${target})
    set(TELEOP_PLUGIN_CLASS ${target}_plugin)
    set(TELEOP_PLUGIN_BLOCK ${first}${rest})
    set(TELEOP_PLUGIN_INTERFACE ${first}${rest}Plugin)
    set(TELEOP_PLUGIN_IID TELEOP_${kind_upper}_PLUGIN_IID)
    set(TELEOP_PLUGIN_FACTORY ${P_FACTORY})
    set(P_SOURCES ${gen_dir}/${target}_plugin.cpp)
    configure_file(${TELEOP_SDK_DIR}/src/plugin_main.cpp.in ${P_SOURCES} @ONLY)
  endif()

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
    INSTALL_RPATH "$ORIGIN/..;$ORIGIN/${to_libdir}")
  target_link_libraries(${target} PRIVATE teleop_plugin_sdk ${P_LIBRARY})
  install(TARGETS ${target} LIBRARY DESTINATION ${TELEOP_PLUGIN_SUBDIR})
endfunction()

# teleop_plugin_unavailable(<target> REASON <text>)
#
# For the plugin of the calling folder when this build leaves it out (its vendor SDK was not
# found): writes the marker <target>.unavailable.json ({"id", "kind", "reason"}, id and kind from
# the folder's plugin.json) into the plugin folder and installs it, so
# `teleop-console --list-plugins` and the GUI's plugin list show the plugin as missing, and why.
function(teleop_plugin_unavailable target)
  cmake_parse_arguments(P "" "REASON" "" ${ARGN})
  teleop_read_block_identity(${CMAKE_CURRENT_SOURCE_DIR}/plugin.json P)
  set(marker ${TELEOP_PLUGIN_OUTPUT_DIR}/${target}.unavailable.json)
  teleop_quoted_string(reason "${P_REASON}")
  file(WRITE ${marker} "{\"id\": \"${P_ID}\", \"kind\": \"${P_KIND}\", \"reason\": ${reason}}\n")
  install(FILES ${marker} DESTINATION ${TELEOP_PLUGIN_SUBDIR})
endfunction()
