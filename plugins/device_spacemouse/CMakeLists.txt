# device_spacemouse: a 3Dconnexion SpaceMouse (via spacenavd + libspnav) as a 6-DoF
# rate-controlled input without force feedback. Built only when libspnav is found
# (Debian: libspnav-dev; at run time libspnav0 and the spacenavd daemon).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(SPNAV QUIET spnav)
endif()
find_library(SPNAV_LIBRARY NAMES spnav HINTS ${SPNAV_LIBRARY_DIRS})
find_path(SPNAV_INCLUDE_DIR spnav.h HINTS ${SPNAV_INCLUDE_DIRS})
# spnav.h includes X11/Xlib.h when libspnav was built with X11 support (Debian's is).
find_path(SPNAV_X11_INCLUDE_DIR X11/Xlib.h)
if(NOT SPNAV_LIBRARY OR NOT SPNAV_INCLUDE_DIR OR NOT SPNAV_X11_INCLUDE_DIR)
  message(STATUS "device_spacemouse: libspnav not found (libspnav-dev), plugin not built")
  return()
endif()
message(STATUS "device_spacemouse: using ${SPNAV_LIBRARY}")

# Qt-free block library: the rate integrator (no libspnav) + the Device talking to spacenavd.
teleop_add_folder_plugin(teleop_spacemouse
  PRIVATE_INCLUDES ${SPNAV_INCLUDE_DIR} ${SPNAV_X11_INCLUDE_DIR} PRIVATE_LINKS ${SPNAV_LIBRARY})
