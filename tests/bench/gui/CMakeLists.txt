# GUI benchmark: prints figures (3D fps, plot repaint time, loop overruns with and without the
# GUI in the same run). Not a ctest: run it under xvfb-run, see docs/gui.md.
if(NOT TARGET teleop-gui)
  return()
endif()
set(CMAKE_AUTOMOC ON)
add_executable(bench_gui bench_gui.cpp)
find_package(Qt6 COMPONENTS Test REQUIRED)
target_link_libraries(bench_gui PRIVATE teleop-gui Qt6::Test)
