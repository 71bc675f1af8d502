# The packages as a user gets them: cpack DEB + TGZ, installed runs from the extracted .deb and
# the unpacked tarball, desktop/AppStream validation, lintian (packaging/test-package.sh).
add_test(NAME package
  COMMAND ${PROJECT_SOURCE_DIR}/packaging/test-package.sh ${PROJECT_BINARY_DIR})
set_tests_properties(package PROPERTIES LABELS package RUN_SERIAL ON)
teleop_test_timeout(300 package)
if(TARGET teleop-gui)  # built: the package must hold it in lib/teleop-console/
  set_tests_properties(package PROPERTIES ENVIRONMENT "TELEOP_EXPECT_GUI=1")
endif()
