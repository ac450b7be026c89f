# Numeric kernels: Eigen only, no scenarios, no JSON, no threads.
add_library(mrcov_kernels STATIC density.cc orca.cc partition.cc partition_f32.cc partition_grid.cc
                                 partition_indexed.cc partition_route.cc polygon.cc robot_index.cc samples.cc
                                 velocity_obstacle.cc)
target_sources(mrcov_kernels PRIVATE orca_agent_lines.cc orca_obstacle.cc)
target_include_directories(mrcov_kernels PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrcov_kernels PUBLIC Eigen3::Eigen)
mrcov_precompile(mrcov_kernels <Eigen/Core>)
