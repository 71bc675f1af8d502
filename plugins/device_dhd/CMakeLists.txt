# device_dhd: Force Dimension omega.x / delta.x / sigma.x and the Novint Falcon through the Force
# Dimension SDK (DHD, with DRD for calibration). Built only when the SDK is found:
# -DFORCEDIMENSION_ROOT=<SDK dir with include/dhdc.h, include/drdc.h and lib/.../libdrd.so>.
# Without it the plugin is listed by `teleop-console --list-plugins` as missing, with the reason.

# teleop_dhd_library(<target> <include dir of dhdc.h/drdc.h> <libraries or targets...>)
# The Qt-free adapter compiled against a DHD/DRD API: the vendor's SDK here, the fake SDK in
# tests/plugins/haptic_sdks (the same source, so CI runs it without hardware).
function(teleop_dhd_library target sdk_include)
  set(dir ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  find_package(Threads REQUIRED)
  teleop_add_block_library(${target} SOURCES ${dir}/src/dhd_device.cpp INCLUDE_DIR ${dir}/include
    PRIVATE_INCLUDES ${sdk_include} PRIVATE_LINKS ${ARGN} Threads::Threads
    IDENTITY ${dir}/plugin.json)
endfunction()

set(FORCEDIMENSION_ROOT "" CACHE PATH "Force Dimension SDK root (include/drdc.h, lib/.../libdrd)")
find_path(FORCEDIMENSION_INCLUDE_DIR drdc.h HINTS ${FORCEDIMENSION_ROOT} PATH_SUFFIXES include)
set(fd_lib_dirs lib lib/release/lin-x86_64-gcc lib/release/lin-aarch64-gcc)
find_library(FORCEDIMENSION_DRD_LIBRARY NAMES drd
  HINTS ${FORCEDIMENSION_ROOT} PATH_SUFFIXES ${fd_lib_dirs})
find_library(FORCEDIMENSION_DHD_LIBRARY NAMES dhd
  HINTS ${FORCEDIMENSION_ROOT} PATH_SUFFIXES ${fd_lib_dirs})
if(NOT FORCEDIMENSION_INCLUDE_DIR OR NOT FORCEDIMENSION_DRD_LIBRARY OR NOT FORCEDIMENSION_DHD_LIBRARY)
  set(reason
      "not built: Force Dimension SDK not found (configure with -DFORCEDIMENSION_ROOT=<SDK dir>)")
  message(STATUS "device_dhd: ${reason}")
  teleop_plugin_unavailable(device_dhd REASON "${reason}")
  return()
endif()
message(STATUS "device_dhd: using ${FORCEDIMENSION_DRD_LIBRARY}")

# The SDK's static archives also need libusb and the C runtime's dl/rt/pthread on Linux.
find_library(FORCEDIMENSION_USB_LIBRARY NAMES usb-1.0)
set(fd_libs ${FORCEDIMENSION_DRD_LIBRARY} ${FORCEDIMENSION_DHD_LIBRARY} ${CMAKE_DL_LIBS})
if(FORCEDIMENSION_USB_LIBRARY)
  list(APPEND fd_libs ${FORCEDIMENSION_USB_LIBRARY})
endif()
teleop_dhd_library(teleop_dhd ${FORCEDIMENSION_INCLUDE_DIR} ${fd_libs})
teleop_add_folder_plugin(teleop_dhd)
