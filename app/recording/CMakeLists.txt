# HDF5 episodes (docs/recording.md), on the HDF5 C API. Two Qt-free libraries:
#  - teleop_h5: handles, reading datasets with clear errors (core only; the replay device links
#    it);
#  - teleop_recording: the episode recorder (a TickSink on the run writer's thread), reader and
#    CSV export, which iterate the engine's tick field table (engine).
# pkg-config rather than FindHDF5: the project enables CXX only and FindHDF5 try-compiles C.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
add_library(teleop_h5 STATIC src/h5.cpp)
target_include_directories(teleop_h5 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_h5 PUBLIC teleop_core PkgConfig::HDF5)

add_library(teleop_recording STATIC src/episode_recorder.cpp src/async_recorder.cpp
  src/episode_reader.cpp src/episode_info.cpp src/csv_export.cpp)
target_link_libraries(teleop_recording PUBLIC teleop_h5 teleop_engine)
find_package(Threads REQUIRED)
target_link_libraries(teleop_recording PRIVATE Threads::Threads)
