cmake_minimum_required(VERSION 3.25)
project(TeleopConsole VERSION 0.1.0 DESCRIPTION "Haptic bilateral teleoperation console"
        HOMEPAGE_URL "https://example.invalid/teleop-console" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(TELEOP_BUILD_TESTS "Build unit and integration tests" ON)
option(TELEOP_BUILD_BENCHMARKS "Build Google Benchmark targets" ON)
option(TELEOP_BUILD_SIM "Build the Simbody remote scene (sim/ and remote_simbody_arm)" ON)
option(TELEOP_BUILD_GUI "Build the operator GUI (app/gui); OFF for sanitizer builds" ON)
option(TELEOP_BUILD_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only: the fuzz preset)" OFF)
set(TELEOP_SKIP_PLUGINS "" CACHE STRING "Plugin folders not to build (developer convenience)")

include(GNUInstallDirs)
# The build tree mirrors the install tree, so the executable finds plugins and resources
# relative to itself in both (bin/../lib/teleop-console/plugins, bin/../share/teleop-console).
set(TELEOP_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/teleop-console/plugins")
set(TELEOP_DATA_SUBDIR "${CMAKE_INSTALL_DATADIR}/teleop-console")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(TELEOP_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${TELEOP_PLUGIN_SUBDIR}")
# The console's own shared libraries (teleop-core, teleop-engine, the GUI) are private: they live
# in lib/teleop-console/, off the linker path, and are found through RPATHs.
set(TELEOP_PRIVATE_LIBDIR "${CMAKE_INSTALL_LIBDIR}/teleop-console")
set(TELEOP_PRIVATE_LIB_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${TELEOP_PRIVATE_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../${TELEOP_PRIVATE_LIBDIR}")

## teleop_private_shared_library(<target> <output name>): one of the console's private shared
## libraries: built into and installed in lib/teleop-console/ (no ldconfig, no SONAME version).
function(teleop_private_shared_library target name)
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${TELEOP_PRIVATE_LIB_OUTPUT_DIR}
    INSTALL_RPATH "$ORIGIN"
    TELEOP_PRIVATE_LIBRARY ON)  # packaging/: no ldconfig trigger for it
  # Calls inside the library bind locally (no PLT through interposition): the tick stays as
  # fast as with a static library.
  target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  install(TARGETS ${target} LIBRARY DESTINATION ${TELEOP_PRIVATE_LIBDIR})
endfunction()

add_compile_options(-Wall -Wextra -Wpedantic)
# On in the presets (CI builds with them): the project's own code builds without a warning.
# Third-party headers are system includes, so their warnings never count.
option(TELEOP_WERROR "Treat warnings in the project's code as errors" OFF)
if(TELEOP_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Core)

add_subdirectory(app/core)
add_subdirectory(plugins/sdk)
add_subdirectory(app/engine)
add_subdirectory(app/recording)  # HDF5 episodes (C API)
add_subdirectory(app/plugin_host)
add_subdirectory(app/net)  # the dds transport and teleop-remote (Cyclone DDS)
if(TELEOP_BUILD_SIM)
  add_subdirectory(sim)
else()
  list(APPEND TELEOP_SKIP_PLUGINS remote_simbody_arm)
endif()
add_subdirectory(plugins)
add_subdirectory(app/headless)
if(TELEOP_BUILD_GUI AND EXISTS ${PROJECT_SOURCE_DIR}/app/gui/CMakeLists.txt)
  add_subdirectory(app/gui)
endif()
add_subdirectory(app/report)  # teleop-report, the batch report (Widgets + QCustomPlot only)
if(EXISTS ${PROJECT_SOURCE_DIR}/packaging/CMakeLists.txt)
  add_subdirectory(packaging)
endif()
add_subdirectory(resources)

if(TELEOP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
