# The setup of the batch-mode check scripts (check_batch.cmake, check_sweep.cmake): a fresh
# scratch folder ${OUT}, the fake report tool (never the real, slow one unless a MODE unsets it)
# and the shared checks (run(), same(), expect_match()).
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(ENV{TELEOP_REPORT_TOOL} ${CMAKE_CURRENT_LIST_DIR}/fake_report.sh)
include(${CMAKE_CURRENT_LIST_DIR}/../../support/script_checks.cmake)
