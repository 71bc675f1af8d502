# Installed resources: scenarios, robot descriptions, meshes. The console finds them at
# bin/../share/teleop-console; from a build tree it falls back to this source folder.
foreach(dir scenarios robots models claims)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
    install(DIRECTORY ${dir} DESTINATION ${TELEOP_DATA_SUBDIR}
            PATTERN "*.py" EXCLUDE PATTERN "CMakeLists.txt" EXCLUDE)
  endif()
endforeach()
