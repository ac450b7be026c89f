# Engine core: model, state, step, avoidance, metrics, rng. Kernels and Eigen only.
add_library(mrcov_engine STATIC aggregate.cc avoidance.cc avoidance_apf.cc avoidance_orca.cc avoidance_sampled.cc bootstrap.cc collision_rows.cc hypothesis.cc kinematics.cc metrics.cc model.cc nominal_path.cc obstacle_avoidance.cc obstacle_motion.cc resources.cc run.cc state.cc
                                statistics.cc
                                step.cc validate.cc)
# Sensing beyond the shared observation: range, field of view, per-robot tracks, the Kalman filter.
target_sources(mrcov_engine PRIVATE sensing.cc velocity_kalman.cc)
target_sources(mrcov_engine PRIVATE static_obstacles.cc)
# The robots' bucket grid, built once a step for every stage that queries it.
target_sources(mrcov_engine PRIVATE robot_grid.cc)
# The one-sided test of "a > b" that fits a comparison, for every table and finding.
target_sources(mrcov_engine PRIVATE greater_test.cc)
target_include_directories(mrcov_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrcov_engine PUBLIC mrcov_kernels)
mrcov_precompile(mrcov_engine <Eigen/Core>)

# The batch runner: the one user of oneTBB.
add_library(mrcov_sweep STATIC batch.cc comparison.cc sweep.cc)
target_link_libraries(mrcov_sweep PUBLIC mrcov_engine PRIVATE TBB::tbb)
mrcov_precompile(mrcov_sweep <Eigen/Core>)

# I/O layer: the only user of nlohmann_json.
add_library(mrcov_io STATIC io/comparison_json.cc io/files.cc io/findings.cc io/json_path.cc io/json_reader.cc io/output_folder.cc io/provenance.cc io/reference_json.cc
                            io/run_journal.cc io/run_json.cc io/runs_csv.cc io/scenario_json.cc io/sha256.cc io/shards.cc io/study_json.cc
                            io/sweep_output.cc io/trace_csv.cc)
target_link_libraries(mrcov_io PUBLIC mrcov_sweep nlohmann_json::nlohmann_json)
add_dependencies(mrcov_io mrcov_git_commit)
target_include_directories(mrcov_io PRIVATE ${MRCOV_GENERATED_DIR})
target_compile_definitions(mrcov_io PRIVATE MRCOV_VERSION="${PROJECT_VERSION}")
mrcov_precompile(mrcov_io <Eigen/Core> <nlohmann/json.hpp>)

add_executable(mrcov cli/main.cc cli/arguments.cc cli/command_check.cc cli/command_plot.cc
                     cli/command_report.cc cli/report_avoidance.cc cli/report_scale.cc cli/report_tests.cc cli/report_world.cc
                     cli/command_run.cc cli/command_sweep.cc cli/interrupt.cc cli/progress.cc
                     cli/study_arguments.cc cli/study_page.cc cli/launcher.cc)
target_link_libraries(mrcov PRIVATE mrcov_io mrcov_plot)
mrcov_precompile(mrcov <Eigen/Core> <nlohmann/json.hpp>)
# Under mpirun a sweep spreads its runs over the ranks (cli/cluster.h); MPI stays out of the
# engine's libraries.
if(MRCOV_WITH_MPI)
  target_sources(mrcov PRIVATE cli/cluster_mpi.cc)
  target_link_libraries(mrcov PRIVATE MPI::MPI_CXX)
  # The C API only: the deprecated C++ bindings' headers do not compile warning-free.
  target_compile_definitions(mrcov PRIVATE MRCOV_WITH_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
else()
  target_sources(mrcov PRIVATE cli/cluster_alone.cc)
endif()

# Figures (SVG), drawn from runs and sweeps; engine core only, no JSON.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plot/CMakeLists.txt)
  add_subdirectory(plot)
endif()

# The Python package (pybind11), off in the sanitizer build, whose runtime Python cannot load.
if(MRCOV_BUILD_PYTHON)
  add_subdirectory(python)
endif()
