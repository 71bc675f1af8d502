# packaging/: what users install. CPack builds a Debian package (DEB) and a relocatable tarball
# (TGZ) from the install rules of the whole project (see docs/packaging.md):
#   bin/teleop-console                      the console (RPATH $ORIGIN/../lib)
#   bin/teleop-remote                       the robot-side server of networked runs
#   lib/teleop-console/libteleop-gui.so     the GUI, a private library (dlopen()ed by the console)
#   lib/libteleop-*.so                      public project shared libraries, if any
#   lib/teleop-console/plugins/*.so         plugins (RPATH $ORIGIN/../.. = lib/)
#   share/teleop-console/                   scenarios, robots, models (resources/)
#   share/doc/teleop-console/               README, docs/*.md, copyright, changelog.gz
#   share/applications, share/metainfo, share/icons/hicolor, share/man/man1
# This file is added before resources/ and tests/, after app/ (so app/gui's targets exist).

set(TELEOP_DOC_SUBDIR ${CMAKE_INSTALL_DATADIR}/doc/teleop-console)
set(gen ${CMAKE_CURRENT_BINARY_DIR})

# --- desktop entry, AppStream metainfo, icons -------------------------------------------------
set(TELEOP_APPSTREAM_ID org.teleopconsole.TeleopConsole)
install(FILES teleop-console.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
configure_file(${TELEOP_APPSTREAM_ID}.metainfo.xml ${gen}/${TELEOP_APPSTREAM_ID}.metainfo.xml @ONLY)
install(FILES ${gen}/${TELEOP_APPSTREAM_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)

set(icon_svg ${CMAKE_CURRENT_SOURCE_DIR}/icons/teleop-console.svg)
set(hicolor ${CMAKE_INSTALL_DATADIR}/icons/hicolor)
install(FILES ${icon_svg} DESTINATION ${hicolor}/scalable/apps)
find_program(TELEOP_RSVG_CONVERT rsvg-convert)  # librsvg2-bin (packaging/install-deps.sh)
set(pngs)
if(TELEOP_RSVG_CONVERT)
  foreach(size 16 24 32 48 64 128 256)
    set(png ${gen}/icons/${size}x${size}/teleop-console.png)
    add_custom_command(OUTPUT ${png}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}/icons/${size}x${size}
      COMMAND ${TELEOP_RSVG_CONVERT} -w ${size} -h ${size} -o ${png} ${icon_svg}
      DEPENDS ${icon_svg}
      COMMENT "Rendering ${size}x${size} icon" VERBATIM)
    install(FILES ${png} DESTINATION ${hicolor}/${size}x${size}/apps)
    list(APPEND pngs ${png})
  endforeach()
else()
  message(WARNING "rsvg-convert not found (librsvg2-bin): packages get the SVG icon only")
endif()

# --- man page, generated from --help and --version -------------------------------------------
find_program(TELEOP_HELP2MAN help2man)
find_program(TELEOP_GZIP gzip)
set(manpage)
# teleop_man_page(EXE NAME): <gen>/EXE.1.gz from EXE --help and --version, installed in man1.
# Run as "EXE" from PATH so the synopsis shows the command, not the build path; no display, so
# teleop-console's --help never tries the GUI.
function(teleop_man_page exe name)
  set(page ${gen}/${exe}.1.gz)
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
            PATH=$<TARGET_FILE_DIR:${exe}>:/usr/bin:/bin
            ${TELEOP_HELP2MAN} --no-info --no-discard-stderr --name ${name}
            --section 1 --include ${CMAKE_CURRENT_SOURCE_DIR}/${exe}.h2m
            --output ${gen}/${exe}.1 ${exe}
    COMMAND ${TELEOP_GZIP} -9nf ${gen}/${exe}.1
    DEPENDS ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/${exe}.h2m
    COMMENT "Generating the man page ${exe}.1 (help2man)" VERBATIM)
  install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  set(manpage ${manpage} ${page} PARENT_SCOPE)
endfunction()
if(TELEOP_HELP2MAN AND TELEOP_GZIP)
  teleop_man_page(teleop-console "haptic bilateral teleoperation console")
  if(TARGET teleop-remote)
    teleop_man_page(teleop-remote "robot side of a networked Teleop Console session (Cyclone DDS)")
  endif()
else()
  message(WARNING "help2man or gzip not found: packages get no man page")
endif()

# --- documentation ----------------------------------------------------------------------------
configure_file(changelog.in ${gen}/changelog @ONLY)
add_custom_command(OUTPUT ${gen}/changelog.gz
  COMMAND sh -c "${TELEOP_GZIP} -9nc ${gen}/changelog > ${gen}/changelog.gz"
  DEPENDS ${gen}/changelog
  COMMENT "Compressing the Debian changelog" VERBATIM)
add_custom_target(teleop_package_files ALL DEPENDS ${pngs} ${manpage} ${gen}/changelog.gz)
install(FILES ${PROJECT_SOURCE_DIR}/README.md copyright ${gen}/changelog.gz
        DESTINATION ${TELEOP_DOC_SUBDIR})
file(GLOB doc_pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
list(FILTER doc_pages EXCLUDE REGEX "\\.head\\.md$")  # generator input of scenarios.md
install(FILES ${doc_pages} DESTINATION ${TELEOP_DOC_SUBDIR}/docs)  # README links docs/*.md

# --- project shared libraries and executables, whoever adds them -------------------------------
# Every shared library (outside tests/) and every executable under app/ must end up in the
# packages. Their own CMakeLists normally install them (app/gui does); for any that does not,
# this fallback installs it at install time -- libraries into lib/ with RPATH $ORIGIN,
# executables into bin/ with RPATH $ORIGIN/../lib -- so a new one can never be left out.
function(teleop_collect_targets dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    teleop_collect_targets(${sub} more)
    list(APPEND targets ${more})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()
teleop_collect_targets(${PROJECT_SOURCE_DIR} all_targets)
set(TELEOP_PACKAGED_SHARED_LIBS)
set(TELEOP_PUBLIC_SHARED_LIBS)  # installed into lib/, on the linker path (ldconfig trigger)
set(TELEOP_NEEDS_QPA OFF)
foreach(t IN LISTS all_targets)
  get_target_property(type ${t} TYPE)
  get_target_property(src ${t} SOURCE_DIR)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${src})
  if(type STREQUAL "SHARED_LIBRARY" AND NOT rel MATCHES "^tests(/|$)")
    list(APPEND TELEOP_PACKAGED_SHARED_LIBS ${t})
    get_target_property(private ${t} TELEOP_PRIVATE_LIBRARY)
    if(NOT private)
      list(APPEND TELEOP_PUBLIC_SHARED_LIBS ${t})
    endif()
    set(dest ${CMAKE_INSTALL_LIBDIR})
    set(rpath "$ORIGIN")
    set(files "\"$<TARGET_FILE:${t}>\" \"$<TARGET_SONAME_FILE:${t}>\"")
    set(perms "OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ")
  elseif(type STREQUAL "EXECUTABLE" AND rel MATCHES "^app/")
    set(dest ${CMAKE_INSTALL_BINDIR})
    file(RELATIVE_PATH to_lib /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
    set(rpath "$ORIGIN/${to_lib}")
    set(files "\"$<TARGET_FILE:${t}>\"")
    set(perms "OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE")
  else()
    continue()
  endif()
  get_target_property(libs ${t} LINK_LIBRARIES)
  if(libs MATCHES "Qt6::(Gui|Widgets|OpenGL)")
    set(TELEOP_NEEDS_QPA ON)  # Qt GUI apps need a platform plugin, which no ELF NEEDED names
  endif()
  install(CODE "
    set(_root \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}\")
    file(GLOB_RECURSE _found \"\${_root}/$<TARGET_FILE_NAME:${t}>\")  # anywhere below
    if(NOT _found)
      message(STATUS \"packaging: ${t} has no install rule; installing it into ${dest}\")
      file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${dest}\" TYPE FILE
           PERMISSIONS ${perms} FILES ${files})
      set(_f \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${dest}/$<TARGET_FILE_NAME:${t}>\")
      file(READ_ELF \"\${_f}\" RUNPATH _rp RPATH _rp2)
      string(LENGTH \"\${_rp}\${_rp2}\" _old)
      string(LENGTH \"${rpath}\" _new)
      if(_old GREATER_EQUAL _new)  # an ELF RPATH can only be rewritten in place
        file(RPATH_SET FILE \"\${_f}\" NEW_RPATH \"${rpath}\")
      elseif(_old GREATER 0)
        message(WARNING \"packaging: cannot set RPATH ${rpath} on \${_f}; give ${t} an install rule\")
      endif()
      if(CMAKE_INSTALL_DO_STRIP)
        execute_process(COMMAND \"${CMAKE_STRIP}\" \"\${_f}\")
      endif()
    endif()")
endforeach()
if(TELEOP_PACKAGED_SHARED_LIBS)
  message(STATUS "packaging: project shared libraries: ${TELEOP_PACKAGED_SHARED_LIBS}")
endif()

# --- CPack: DEB and TGZ -----------------------------------------------------------------------
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_PACKAGE_NAME teleop-console)
set(CPACK_PACKAGE_VENDOR "The Teleop Console developers")
set(CPACK_PACKAGE_CONTACT "The Teleop Console developers <teleop-console@example.invalid>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "haptic bilateral teleoperation console for admittance-controlled robots")
set(CPACK_PACKAGE_HOMEPAGE_URL ${PROJECT_HOMEPAGE_URL})
set(CPACK_RESOURCE_FILE_README ${PROJECT_SOURCE_DIR}/README.md)
set(CPACK_STRIP_FILES ON)  # RelWithDebInfo builds: ship stripped binaries
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/packages)
set(CPACK_OUTPUT_CONFIG_FILE ${PROJECT_BINARY_DIR}/CPackConfig.cmake)

# Tarball: teleop-console-<version>-Linux.tar.gz with bin/ lib/ share/ under one top folder.
set(CPACK_ARCHIVE_FILE_NAME teleop-console-${PROJECT_VERSION}-Linux)

# Debian package: /usr prefix, dependencies from dpkg-shlibdeps (Debian's Qt, Simbody, OSG,
# yaml-cpp, ...; nothing bundled). dpkg-shlibdeps resolves our own libraries through their
# $ORIGIN RPATHs inside the staged package, so no private search directories are needed.
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${PROJECT_HOMEPAGE_URL})
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The summary line comes from CPACK_PACKAGE_DESCRIPTION_SUMMARY; CPack indents this body.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
"Teleop Console maps a haptic stylus 1:1 onto the end effector of a robot
under admittance control, filters tremor, saturates the reference per axis
once the contact force exceeds a threshold, and renders force feedback either
from the measured force or virtualised from the admittance motion error.

Devices, controllers, feedback strategies and remote plants (an analytic
point robot and a Simbody UR5e-class arm) are plugins; scenarios are YAML
files. A headless mode runs them as fast as possible and writes per-tick logs
and the metrics of the method.")
# A shared library in lib/ is on the linker path: activate the ldconfig trigger (as debhelper
# does; lintian: lacks-ldconfig-trigger). Private libraries in lib/teleop-console/ (the GUI,
# TELEOP_PRIVATE_LIBRARY) do not need it (lintian: package-has-unnecessary-activation-of-
# ldconfig-trigger), so today's package has no trigger.
if(TELEOP_PUBLIC_SHARED_LIBS)
  file(WRITE ${gen}/triggers "activate-noawait ldconfig\n")
  set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${gen}/triggers)
endif()
set(deb_depends)
if(TELEOP_NEEDS_QPA)
  list(APPEND deb_depends qt6-qpa-plugins)
endif()
string(JOIN ", " CPACK_DEBIAN_PACKAGE_DEPENDS ${deb_depends})
include(CPack)
