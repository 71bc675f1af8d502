# device_openhaptics: a 3D Systems Touch / Touch X / Phantom through the OpenHaptics HD API.
# Built only when the SDK is found: -DOPENHAPTICS_ROOT=<dir with include/HD/hd.h and lib/libHD.so>
# (or the SDK's own OH_SDK_BASE environment variable, or the system paths). Without it the plugin
# is listed by `teleop-console --list-plugins` as missing, with the reason.

# teleop_openhaptics_library(<target> <include dir of HD/hd.h> <HD library or target>)
# The Qt-free adapter compiled against an HD API: the vendor's SDK here, the fake SDK in
# tests/plugins/haptic_sdks (the same source, so CI runs it without hardware).
function(teleop_openhaptics_library target hd_include hd_library)
  set(dir ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  teleop_add_block_library(${target} SOURCES ${dir}/src/openhaptics_device.cpp
    INCLUDE_DIR ${dir}/include PRIVATE_INCLUDES ${hd_include} PRIVATE_LINKS ${hd_library}
    IDENTITY ${dir}/plugin.json)
endfunction()

set(OPENHAPTICS_ROOT "" CACHE PATH "OpenHaptics SDK root (include/HD/hd.h, lib/libHD.so)")
find_path(OPENHAPTICS_INCLUDE_DIR HD/hd.h
  HINTS ${OPENHAPTICS_ROOT} $ENV{OH_SDK_BASE} PATH_SUFFIXES include)
find_library(OPENHAPTICS_HD_LIBRARY NAMES HD
  HINTS ${OPENHAPTICS_ROOT} $ENV{OH_SDK_BASE} PATH_SUFFIXES lib lib64 lib/x86_64-linux-gnu)
if(NOT OPENHAPTICS_INCLUDE_DIR OR NOT OPENHAPTICS_HD_LIBRARY)
  set(reason "not built: OpenHaptics SDK not found (configure with -DOPENHAPTICS_ROOT=<SDK dir>)")
  message(STATUS "device_openhaptics: ${reason}")
  teleop_plugin_unavailable(device_openhaptics REASON "${reason}")
  return()
endif()
message(STATUS "device_openhaptics: using ${OPENHAPTICS_HD_LIBRARY}")

teleop_openhaptics_library(teleop_openhaptics ${OPENHAPTICS_INCLUDE_DIR} ${OPENHAPTICS_HD_LIBRARY})
teleop_add_folder_plugin(teleop_openhaptics)
