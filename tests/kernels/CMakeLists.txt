# Kernel tests: closed forms and brute-force references, one file per kernel source.
mrcov_test(kernels_test density_test.cc orca_agent_lines_test.cc orca_obstacle_test.cc orca_test.cc
           partition_indexed_test.cc partition_test.cc polygon_test.cc robot_index_rings_test.cc
           robot_index_test.cc samples_test.cc velocity_obstacle_test.cc)

# Replaces the global allocation functions: a program of its own (not under the sanitizers,
# which need those functions themselves).
if(NOT MRCOV_SANITIZE)
  mrcov_test(index_allocation_test index_allocation_test.cc ../support/allocation_counter.cc)
endif()
