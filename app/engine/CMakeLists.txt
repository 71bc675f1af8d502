# teleop_engine: scenarios, sessions (the tick), transports, metrics and run output. Qt-free:
# plugins reach it through BlockRegistry, which the QtCore plugin host fills. One shared library
# (libteleop-engine.so) for teleop-console, the GUI, teleop-remote and transport plugins, so
# there is one registry and one engine per process.
add_library(teleop_engine SHARED
  src/registry.cpp
  src/remote_query.cpp
  src/scenario_loader.cpp
  src/scenario_writer.cpp
  src/scenario_sections.cpp
  src/session.cpp
  src/retune.cpp
  src/master_station.cpp
  src/event_log.cpp
  src/link_supervisor.cpp
  src/remote_link.cpp
  src/remote_endpoint.cpp
  src/local_link.cpp
  src/fault_injection.cpp
  src/metrics.cpp
  src/handwriting.cpp
  src/run_writer.cpp
  src/tick_fields.cpp
  src/async_writer.cpp
)
target_include_directories(teleop_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(teleop_engine PUBLIC teleop_core Threads::Threads PRIVATE yaml-cpp)
teleop_private_shared_library(teleop_engine teleop-engine)
teleop_block_identity(teleop_engine ${CMAKE_CURRENT_SOURCE_DIR}/local_transport.json)
