# teleop_net: the `dds` transport of the master <-> remote link over Eclipse Cyclone DDS, with
# ROS 2-compatible topic and type names (docs/network.md). Kept out of the engine and core so
# they stay DDS-free. Qt-free; teleop-remote (the robot-side server) adds the QtCore plugin host.
enable_language(C)  # idlc generates C sources; they are compiled here only (teleop_net_types)
find_package(CycloneDDS REQUIRED GLOBAL)
idlc_generate(TARGET teleop_net_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/teleop_net.idl
              DEFAULT_EXTENSIBILITY final)
# The generated C types once, as a static library (tests link it for their plain DDS reader).
add_library(teleop_net_types STATIC)
target_link_libraries(teleop_net_types PRIVATE teleop_net_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(teleop_net_types PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

add_library(teleop_net STATIC src/dds_link.cpp src/dds_common.cpp src/remote_server.cpp)
target_include_directories(teleop_net PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(teleop_net PUBLIC teleop_engine PRIVATE teleop_net_types)

add_executable(teleop-remote src/remote_main.cpp)
target_link_libraries(teleop-remote PRIVATE teleop_net teleop_plugin_host Qt6::Core)
target_compile_definitions(teleop-remote PRIVATE TELEOP_VERSION="${PROJECT_VERSION}")
install(TARGETS teleop-remote RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Not installed yet: the package would need its man page and lintian review (docs/network.md).
