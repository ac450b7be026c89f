# The sharded sweep on a real Slurm cluster: a one-node cluster started for the test, the shards
# as a job array and the merge as a job after it (scripts/slurm/), against the unsharded sweep.
# Tier cluster, in the Release build: the sanitizer build runs the unit tier alone. One at a
# time (the daemons take the machine's two CPUs), and under the test's own 300 s for the jobs.
if(NOT MRCOV_SANITIZE)
  add_test(NAME SlurmTest.ShardedSweepOnAJobArrayMergesIntoTheUnshardedSweep
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:mrcov>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp)
  set_tests_properties(SlurmTest.ShardedSweepOnAJobArrayMergesIntoTheUnshardedSweep PROPERTIES
                       LABELS cluster RESOURCE_LOCK slurm TIMEOUT 420)
endif()
