# Layering rules, checked on the sources and on the built executable:
#  - the core and the engine include no Qt and no Simbody headers;
#  - only sim/ includes Simbody; only app/net (and its tests) include Cyclone DDS;
#  - the headless executable does not link any GUI library;
#  - the batch report (REPORT_EXE, app/report) may use Qt Gui/Widgets but never the engine, the
#    core, Simbody or OSG: it only reads files.

# forbid_includes(<what> <regex> <files...>): fails with "<file><what>: <lines>" on the first
# file with an #include line matching <regex>.
function(forbid_includes what regex)
  foreach(f IN LISTS ARGN)
    file(STRINGS ${f} bad REGEX "${regex}")
    if(bad)
      message(FATAL_ERROR "${f}${what}: ${bad}")
    endif()
  endforeach()
endfunction()

# dynamic_section(<var> <executable>): its ELF dynamic section (readelf -d) into <var>.
function(dynamic_section var exe)
  execute_process(COMMAND readelf -d ${exe} OUTPUT_VARIABLE dyn RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "readelf failed on ${exe}")
  endif()
  set(${var} "${dyn}" PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE core_files ${SRC}/app/core/*.h ${SRC}/app/core/*.cpp ${SRC}/app/engine/*.h ${SRC}/app/engine/*.cpp)
forbid_includes(" breaks the layering" "#include *<(Q[A-Za-z]+|Simbody|SimTK|osg|dds/)"
                ${core_files})
file(GLOB_RECURSE all_files ${SRC}/app/*.h ${SRC}/app/*.cpp ${SRC}/plugins/*.h ${SRC}/plugins/*.cpp)
forbid_includes(" includes Simbody outside sim/"
                "#include *[<\"](Simbody|SimTKcommon|SimTKmath|simbody/)" ${all_files})
set(outside_net ${all_files})
list(FILTER outside_net EXCLUDE REGEX "/app/net/")
forbid_includes(" includes Cyclone DDS outside app/net" "#include *[<\"]dds/" ${outside_net})
dynamic_section(dyn ${EXE})
if(dyn MATCHES "Qt6Widgets|Qt6Gui|Qt6OpenGL|libosg|libGL|SimTK")
  message(FATAL_ERROR "the headless executable links a GUI or simulation library:\n${dyn}")
endif()
if(DEFINED REPORT_EXE)
  file(GLOB_RECURSE report_files ${SRC}/app/report/*.h ${SRC}/app/report/*.cpp)
  forbid_includes(": the batch report must not use the engine, core, Simbody or OSG"
                  "#include *[<\"](teleop/(engine|core|plugin_host|sdk)/|Simbody|SimTK|osg)"
                  ${report_files})
  dynamic_section(dyn ${REPORT_EXE})
  if(dyn MATCHES "SimTK|libosg|OpenThreads|yaml-cpp|libteleop")
    message(FATAL_ERROR "teleop-report links the engine or a simulation library:\n${dyn}")
  endif()
  # The engine and core are static libraries: look for their symbols, too.
  execute_process(COMMAND nm -C --defined-only ${REPORT_EXE} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm failed on ${REPORT_EXE}")
  endif()
  string(REGEX MATCHALL "[^\n]*teleop::[^\n]*" teleop_syms "${syms}")
  list(FILTER teleop_syms EXCLUDE REGEX "teleop::report::")
  if(teleop_syms)
    list(GET teleop_syms 0 first)
    message(FATAL_ERROR "teleop-report contains engine/core code, e.g. ${first}")
  endif()
endif()
message("layering OK")
