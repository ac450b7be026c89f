# Kernel tests: closed forms and brute-force references, one file per kernel source.
mrcov_test(kernels_test density_test.cc partition_test.cc polygon_test.cc samples_test.cc
           velocity_obstacle_test.cc)
