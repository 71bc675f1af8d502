# One folder per plugin: plugins/<kind>_<name>/ with a Qt-free library and a thin Qt plugin.

# teleop_add_folder_plugin(<library> [LINKS <targets>...] [PRIVATE_LINKS <targets>...]
#                          [PRIVATE_INCLUDES <dirs>...])
#
# teleop_add_plugin() for the plugin of the calling folder, plugins/<kind>_<name>/, found by the
# plugins' convention:
#   - the plugin target is the folder's name, and plugin.json in the folder declares the block's
#     identity (BlockIdentity.cmake) with that kind and id;
#   - <library>, the Qt-free block library, is built from src/*.cpp with the public headers in
#     include/ (LINKS, PRIVATE_LINKS and PRIVATE_INCLUDES are passed on), unless it is already a
#     target (a vendor adapter built by the folder's own function);
#   - INFO_HEADER is the header under include/ that declares `BlockInfo block_info();`, and
#     INFO_FUNCTION and FACTORY are that function and the one the header declares as
#     `std::unique_ptr<...> <factory>(const ParamValues& ...`, in the header's namespace.
function(teleop_add_folder_plugin library)
  cmake_parse_arguments(F "" "" "LINKS;PRIVATE_LINKS;PRIVATE_INCLUDES" ${ARGN})
  get_filename_component(target ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(identity ${CMAKE_CURRENT_SOURCE_DIR}/plugin.json)
  teleop_read_block_identity(${identity} B)
  if(NOT target STREQUAL "${B_KIND}_${B_ID}")
    message(FATAL_ERROR "teleop_add_folder_plugin(${target}): ${identity} declares the "
                        "${B_KIND} '${B_ID}': the folder must be ${B_KIND}_${B_ID}")
  endif()
  set(include_dir ${CMAKE_CURRENT_SOURCE_DIR}/include)
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${include_dir}/*.h)
  list(SORT headers)
  set(info_header "")
  foreach(header ${headers})
    file(READ ${header} text)
    if(text MATCHES "BlockInfo block_info\\(\\);")
      set(info_header ${header})
      break()
    endif()
  endforeach()
  if(NOT info_header)
    message(FATAL_ERROR "teleop_add_folder_plugin(${target}): no header under include/ declares "
                        "BlockInfo block_info();")
  endif()
  if(NOT text MATCHES "namespace (teleop::[A-Za-z0-9_:]+) {")
    message(FATAL_ERROR "teleop_add_folder_plugin(${target}): ${info_header} has no namespace")
  endif()
  set(ns ${CMAKE_MATCH_1})
  if(NOT text MATCHES "std::unique_ptr<[A-Za-z0-9_:]+> ([A-Za-z0-9_]+)\\(const ParamValues&")
    message(FATAL_ERROR "teleop_add_folder_plugin(${target}): ${info_header} declares no factory "
                        "std::unique_ptr<...> <name>(const ParamValues& ...")
  endif()
  set(factory ${CMAKE_MATCH_1})
  file(RELATIVE_PATH info_include ${include_dir} ${info_header})
  set(library_args "")
  if(NOT TARGET ${library})
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
    list(SORT sources)
    set(library_args LIBRARY_SOURCES ${sources} LINKS ${F_LINKS} PRIVATE_LINKS ${F_PRIVATE_LINKS}
                     PRIVATE_INCLUDES ${F_PRIVATE_INCLUDES} IDENTITY ${identity})
  elseif(F_LINKS OR F_PRIVATE_LINKS OR F_PRIVATE_INCLUDES)
    message(FATAL_ERROR "teleop_add_folder_plugin(${target}): ${library} exists already; "
                        "LINKS, PRIVATE_LINKS and PRIVATE_INCLUDES go with a library it builds")
  endif()
  teleop_add_plugin(${target} LIBRARY ${library} ${library_args}
    INFO_HEADER ${info_include} INFO_FUNCTION ${ns}::block_info FACTORY ${ns}::${factory})
endfunction()

file(GLOB plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*_*)
list(SORT plugin_dirs)
foreach(dir ${plugin_dirs})
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT name IN_LIST TELEOP_SKIP_PLUGINS)
    add_subdirectory(${dir})
  endif()
endforeach()
