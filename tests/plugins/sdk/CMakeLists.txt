# plugins/sdk's BlockIdentity.cmake: a block's plugin.json, read and checked (cmake -P).
add_test(NAME block_identity
  COMMAND ${CMAKE_COMMAND} -DSDK_DIR=${PROJECT_SOURCE_DIR}/plugins/sdk
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_block_identity.cmake)
