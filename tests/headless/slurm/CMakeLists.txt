# A swept batch on a real one-node Slurm cluster started for the test (issue 23): munged,
# slurmctld and slurmd as root with a configuration, state and ports of their own in the build
# tree (slurm_cluster.sh), stopped by their pid files. Skipped (exit 77, "SKIP: ..." in the
# output) where they cannot run: not root, or slurm-wlm/munge not installed.
add_test(NAME slurm.batch_on_cluster
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_batch_test.sh $<TARGET_FILE:teleop-console>
          ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(slurm.batch_on_cluster PROPERTIES SKIP_RETURN_CODE 77 LABELS cluster
                     RUN_SERIAL TRUE)
