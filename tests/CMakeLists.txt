# GoogleTest suite, mirroring the source tree: one folder per layer, one test file per source.
include(GoogleTest)

# mrcov_test(name sources...): a test program linked against the whole engine, told where the
# mrcov binary and the source tree are, registered test by test with CTest under the tier
# MRCOV_TEST_TIER names (a CTest label: unit by default; statistical for the regression tests on
# the statistics, cluster for sharded sweeps and their merge, tests/cluster/ on a real Slurm
# cluster too), so that `ctest -L TIER` runs one.
set(MRCOV_TEST_TIER unit)
function(mrcov_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE mrcov_io GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MRCOV_BINARY="$<TARGET_FILE:mrcov>"
                                             MRCOV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             MRCOV_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  add_dependencies(${name} mrcov)
  # In a sanitizer build the unit tier is the sanitizer tier (one label: gtest_discover_tests
  # would split a list of them into separate properties).
  set(label ${MRCOV_TEST_TIER})
  if(MRCOV_SANITIZE AND MRCOV_TEST_TIER STREQUAL "unit")
    set(label sanitizer)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${label})
endfunction()

foreach(layer kernels engine io cli plot studies stats findings bench docs cluster)
  # The kernel-versus-scalar-reference tests link the benchmarks' scalar references.
  if(layer STREQUAL "bench" AND NOT MRCOV_BUILD_BENCH)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
if(MRCOV_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(MRCOV_FUZZ)
  add_subdirectory(fuzz)
endif()
