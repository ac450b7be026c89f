# Google Benchmark programs, one per layer, and the scalar references the kernels are timed
# (and tested) against. `bench/run` builds and runs them all.

# Scalar, obviously-correct kernels and the synthetic datasets; the tests link it too.
add_library(mrcov_scalar_reference STATIC scalar_reference.cc datasets.cc)
target_link_libraries(mrcov_scalar_reference PUBLIC mrcov_engine)

foreach(program bench_avoidance bench_density bench_partition bench_velocity_obstacle bench_step bench_run
        bench_scale)
  add_executable(${program} ${program}.cc)
  target_link_libraries(${program} PRIVATE mrcov_scalar_reference benchmark::benchmark_main)
endforeach()

# The sweep runner at 1 and 2 threads, on the committed reference study file.
add_executable(bench_sweep bench_sweep.cc)
target_link_libraries(bench_sweep PRIVATE mrcov_io benchmark::benchmark_main)
target_compile_definitions(bench_sweep PRIVATE MRCOV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The mrcov side of the peers' comparison: datasets, one Lloyd iteration, its time.
add_executable(bench_peers bench_peers.cc)
target_link_libraries(bench_peers PRIVATE mrcov_scalar_reference)

# The machine's bounds for the roofline: FMA contraction allowed in this file only.
find_package(Threads REQUIRED)
add_executable(bench_roofline bench_roofline.cc)
set_source_files_properties(bench_roofline.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=fast")
target_include_directories(bench_roofline PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_roofline PRIVATE benchmark::benchmark_main Threads::Threads)
