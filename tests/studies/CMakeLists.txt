# Study tests: study files and grid expansion, field paths, the sweep runner in process, and
# `mrcov sweep` / `mrcov validate` run as a user runs them.
mrcov_test(studies_test json_path_test.cc streams_test.cc study_json_test.cc sweep_test.cc)
mrcov_test(sweep_cli_test sweep_cli_test.cc)
set(MRCOV_TEST_TIER cluster)
mrcov_test(shard_cli_test shard_cli_test.cc)
set(MRCOV_TEST_TIER unit)
# The golden hashes compare results, which a sanitizer build only reproduces slowly: its 1 400
# runs of the report studies took five minutes under AddressSanitizer, the largest single cost of
# CI. Release checks them; the code they exercise runs under the sanitizers in the other tests.
if(NOT MRCOV_SANITIZE)
  mrcov_test(golden_runs_test golden_runs_test.cc)
endif()

# With MPI: `mpirun -np R mrcov sweep` against the single-process sweep (mpi_sweep_test.py).
# Open MPI refuses to run as root without the two variables; CI runs as root.
if(MRCOV_WITH_MPI)
  foreach(case outputs bad-input world-size resume)
    add_test(NAME MpiSweep.${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep_test.py ${case}
                     --mrcov $<TARGET_FILE:mrcov> --mpirun ${MPIEXEC_EXECUTABLE}
                     --source ${PROJECT_SOURCE_DIR} --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/mpi_sweep)
    set_tests_properties(
      MpiSweep.${case}
      PROPERTIES LABELS cluster TIMEOUT 300 RESOURCE_LOCK mpi
                 ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endforeach()
endif()
