# The fast kernels against their scalar references (bench/scalar_reference), and the
# no-allocation guarantee of engine::Step.
mrcov_test(partition_kernel_test partition_kernel_test.cc)
target_link_libraries(partition_kernel_test PRIVATE mrcov_scalar_reference)

mrcov_test(density_kernel_test density_kernel_test.cc)
target_link_libraries(density_kernel_test PRIVATE mrcov_scalar_reference)

mrcov_test(velocity_obstacle_kernel_test velocity_obstacle_kernel_test.cc)
target_link_libraries(velocity_obstacle_kernel_test PRIVATE mrcov_scalar_reference)

# Replaces the global allocation functions: a program of its own (not under the sanitizers,
# which need those functions themselves).
if(NOT MRCOV_SANITIZE)
  mrcov_test(step_allocation_test step_allocation_test.cc ../support/allocation_counter.cc)
endif()
