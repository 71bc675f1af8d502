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

# The DDS Security keystore (SROS2 layout) with OpenSSL's libcrypto, which Cyclone's security
# plugins use too: CA, identities, signed governance and permissions, and the checks run
# before DDS gets them. Qt-free and DDS-free (teleop-console keystore, tests).
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
add_library(teleop_keystore STATIC src/keystore.cpp src/keystore_check.cpp src/openssl_util.cpp)
target_include_directories(teleop_keystore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_keystore PRIVATE OpenSSL::Crypto)

# Debian ships the builtin DDS Security plugins outside the linker path (libddsc0debian).
find_path(DDS_SECURITY_PLUGIN_DIR libdds_security_auth.so
          PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian
                /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib
          NO_DEFAULT_PATH)
if(NOT DDS_SECURITY_PLUGIN_DIR)
  message(WARNING "DDS Security plugins (libdds_security_auth.so) not found: "
                  "transport.dds.security will fail at run time")
  set(DDS_SECURITY_PLUGIN_DIR /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian)
endif()

add_library(teleop_net STATIC src/dds_link.cpp src/dds_common.cpp src/remote_server.cpp
                              src/session_binding.cpp)
target_include_directories(teleop_net PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(teleop_net PUBLIC teleop_engine teleop_keystore PRIVATE teleop_net_types)
target_compile_definitions(teleop_net PRIVATE
                           TELEOP_DDS_SECURITY_DIR="${DDS_SECURITY_PLUGIN_DIR}")
teleop_block_identity(teleop_net ${CMAKE_CURRENT_SOURCE_DIR}/dds_transport.json)

add_executable(teleop-remote src/remote_main.cpp)
target_link_libraries(teleop-remote PRIVATE teleop_net teleop_plugin_host Qt6::Core)
target_compile_definitions(teleop-remote PRIVATE TELEOP_VERSION="${PROJECT_VERSION}")
install(TARGETS teleop-remote RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Not installed yet: the package would need its man page and lintian review (docs/network.md).
