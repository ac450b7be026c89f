# Engine tests: one file per engine source, plus the determinism and reference-scenario checks.
mrcov_test(engine_test avoidance_methods_test.cc avoidance_test.cc determinism_test.cc kinematics_test.cc model_test.cc
           neighbour_index_test.cc nominal_path_test.cc partition_route_test.cc reference_scenario_test.cc
           obstacle_motion_test.cc rng_test.cc run_test.cc step_test.cc validate_test.cc)
target_sources(engine_test PRIVATE combinations_test.cc max_neighbors_test.cc static_obstacles_test.cc)
target_sources(engine_test PRIVATE orca_polygon_lines_test.cc reactive_obstacles_test.cc)
target_sources(engine_test PRIVATE hypot_exceeds_test.cc)

# The memory estimate against measured allocations: replaces the global allocation functions, a
# program of its own (not under the sanitizers, which need those functions themselves).
if(NOT MRCOV_SANITIZE)
  mrcov_test(resources_test resources_test.cc ../support/allocation_counter.cc)
endif()

# Sensing: range, field of view, per-robot observation, velocity noise and the Kalman filter;
# the filter's error against the finite difference's over seeds, in the statistical tier.
mrcov_test(sensing_test sensing_test.cc)
set(MRCOV_TEST_TIER statistical)
mrcov_test(sensing_statistical_test sensing_statistical_test.cc)
set(MRCOV_TEST_TIER unit)
target_sources(engine_test PRIVATE shared_grids_test.cc)
