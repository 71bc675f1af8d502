# One folder per plugin: plugins/<kind>_<name>/ with a Qt-free library and a thin Qt plugin.
file(GLOB plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*_*)
list(SORT plugin_dirs)
foreach(dir ${plugin_dirs})
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT name IN_LIST TELEOP_SKIP_PLUGINS)
    add_subdirectory(${dir})
  endif()
endforeach()
