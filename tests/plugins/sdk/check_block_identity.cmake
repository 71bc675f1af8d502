# block_identity: a well-formed plugin.json becomes the header that block_info() returns, quotes
# and backslashes escaped; each broken one stops the configuration with an error naming the file
# and the key. Run with -DSDK_DIR=<plugins/sdk> -DWORK_DIR=<scratch dir>.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/../../support/script_checks.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

set(good [=[{
  "id": "wall_probe",
  "kind": "remote",
  "version": "2.3.4",
  "description": "A \"quoted\" wall; C:\\path",
  "capabilities": {"simulated": "true", "surface.normal": "wall.normal"}
}]=])
file(WRITE ${WORK_DIR}/good/plugin.json "${good}")
include(${SDK_DIR}/BlockIdentity.cmake)
teleop_write_block_identity(${WORK_DIR}/good/plugin.json ${WORK_DIR}/good/block_identity.h)
file(READ ${WORK_DIR}/good/block_identity.h header)
foreach(expected
    [=[kBlockId = "wall_probe";]=]
    [=[.kind = teleop::BlockKind::kRemote,]=]
    [=[.version = "2.3.4",]=]
    [=[.description = "A \"quoted\" wall; C:\\path",]=]
    [=[.capabilities = {{"simulated", "true"}, {"surface.normal", "wall.normal"}}};]=])
  string(FIND "${header}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "block_identity.h lacks '${expected}':\n${header}")
  endif()
endforeach()

# broken(<name> <json text> <regex of the error>): reading <json text> fails with that error.
function(broken name text regex)
  set(json ${WORK_DIR}/${name}/plugin.json)
  if(NOT text STREQUAL "")
    file(WRITE ${json} "${text}")
  endif()
  file(WRITE ${WORK_DIR}/${name}/read.cmake
       "cmake_minimum_required(VERSION 3.25)\ninclude(${SDK_DIR}/BlockIdentity.cmake)\nteleop_read_block_identity(${json} B)\n")
  execute_process(COMMAND ${CMAKE_COMMAND} -P ${WORK_DIR}/${name}/read.cmake
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "${name}: reading ${json} succeeded")
  endif()
  string(REGEX REPLACE "[ \n]+" " " err "${err}")  # CMake wraps its messages
  expect_match("${err}" "${name}/plugin.json: ${regex}")
endfunction()

set(ok_head [=["id": "probe", "kind": "device", "version": "1.0.0"]=])
broken(no_version [=[{"id": "probe", "kind": "device", "description": "d"}]=] "key 'version'")
broken(empty_id [=[{"id": "", "kind": "device", "version": "1.0.0", "description": "d"}]=]
       "key 'id'")
broken(bad_id "{\"id\": \"Probe-1\", \"kind\": \"device\", \"version\": \"1.0.0\", \"description\": \"d\"}"
       "key 'id': 'Probe-1' is not a lower-case identifier")
broken(bad_kind "{\"id\": \"probe\", \"kind\": \"sensor\", \"version\": \"1.0.0\", \"description\": \"d\"}"
       "key 'kind': 'sensor' is none of device")
broken(bad_version "{\"id\": \"probe\", \"kind\": \"device\", \"version\": \"1.0\", \"description\": \"d\"}"
       "key 'version': '1.0' is not major.minor.patch")
broken(not_json "{${ok_head}, \"description\": d}" "not a JSON object \\(.*Line 1, Column")
broken(capabilities_list "{${ok_head}, \"description\": \"d\", \"capabilities\": [\"simulated\"]}"
       "key 'capabilities': an object of strings is required")
broken(capability_bool "{${ok_head}, \"description\": \"d\", \"capabilities\": {\"simulated\": true}}"
       "key 'capabilities.simulated': a string is required")
broken(missing_file "" "no such file")
