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
set(TELEOP_SKIP_PLUGINS "" CACHE STRING "Plugin folders not to build (developer convenience)")

include(GNUInstallDirs)
# The build tree mirrors the install tree, so the executable finds plugins and resources
# relative to itself in both (bin/../lib/teleop-console/plugins, bin/../share/teleop-console).
set(TELEOP_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/teleop-console/plugins")
set(TELEOP_DATA_SUBDIR "${CMAKE_INSTALL_DATADIR}/teleop-console")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(TELEOP_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${TELEOP_PLUGIN_SUBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Core)

add_subdirectory(app/core)
add_subdirectory(plugins/sdk)
add_subdirectory(app/engine)
add_subdirectory(app/plugin_host)
if(TELEOP_BUILD_SIM)
  add_subdirectory(sim)
else()
  list(APPEND TELEOP_SKIP_PLUGINS remote_simbody_arm)
endif()
add_subdirectory(plugins)
add_subdirectory(app/headless)
if(EXISTS ${PROJECT_SOURCE_DIR}/app/gui/CMakeLists.txt)
  add_subdirectory(app/gui)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/packaging/CMakeLists.txt)
  add_subdirectory(packaging)
endif()
add_subdirectory(resources)

if(TELEOP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
