cmake_minimum_required(VERSION 3.25)
project(mrcov VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every program (mrcov, tests, benchmarks) lands at the top of the build tree.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(MRCOV_NATIVE "Compile for the build machine's instruction set (-march=native)" ON)
option(MRCOV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MRCOV_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MRCOV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MRCOV_BUILD_PYTHON "Build the Python package mrcov (pybind11)" ON)
option(MRCOV_WITH_MPI "Build mrcov with MPI: mpirun spreads a sweep over processes" OFF)

# Results must not depend on the compiler fusing multiply-adds differently in the scalar
# reference and the vectorised kernels: contraction off, never -ffast-math.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
# GCC's SLP vectoriser fuses anyway: it turned AgentLine's leg direction, a product minus a
# product beside a product plus a product, into one vfmaddsub with contraction off (GCC 12.2),
# so that orca's lines depended on how GCC packed the code around them; bench_run and
# bench_scale measured no difference without it. Its loop vectoriser can fuse alike (a loop
# over interleaved x and y): the NoFusedMultiplyAdd test scans the compiled kernels and engine.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-tree-slp-vectorize)
endif()
# Square roots correctly rounded on every instruction set. Eigen's default fast math gives
# AVX-512 builds a reciprocal-root approximation for vectors of doubles (AVX2 and SSE use the
# exact instruction); a last-bit difference in the VO's free test (distance >= radius) at the
# cone's boundary then changed which candidates were free often enough to move statistics: in
# studies/many_obstacles/waypoints_10.json, robot 3's contacts under vo averaged 15.7 with the
# approximation and 18.6 without, over the same 1000 seeds.
add_compile_definitions(EIGEN_FAST_MATH=0)
# GCC 12 reports false "may be used uninitialized" warnings inside its own AVX-512 intrinsic
# headers when Eigen vectorises (GCC bug 105593), and false -Wrestrict warnings on ordinary
# std::string concatenation at -O3 (GCC bug 105329); neither says anything about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-maybe-uninitialized -Wno-restrict)
endif()
if(MRCOV_NATIVE)
  add_compile_options(-march=native)
endif()
if(MRCOV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets (tests/fuzz): clang only; every library gets libFuzzer's coverage
# instrumentation, the fuzz programs its driver.
option(MRCOV_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(MRCOV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MRCOV_FUZZ needs clang (the sanitize preset uses it)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The libraries go into the Python module too, a shared object: position-independent code, without
# the semantic interposition that would keep GCC from inlining our own functions into each other.
if(MRCOV_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
  # Debian's Python, where python3-numpy is installed, rather than whichever python3 comes
  # first on PATH (a pyenv or virtualenv one may lack numpy or differ in ABI).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 2.10 REQUIRED CONFIG)
endif()

# Nearly every translation unit parses Eigen, and the I/O layer nlohmann/json too: about two
# seconds each at -O3, most of a build's time. A precompiled header per target parses them once;
# the code generated is the same.
option(MRCOV_PRECOMPILED_HEADERS "Precompile the Eigen and nlohmann/json headers per target" ON)
function(mrcov_precompile target)
  if(MRCOV_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
if(MRCOV_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)  # the MPI tests are a script
endif()

# The git commit is provenance for every summary the engine writes; regenerated on each build.
set(MRCOV_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(
  mrcov_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${MRCOV_GENERATED_DIR}/mrcov/git_commit.h -P
          ${PROJECT_SOURCE_DIR}/scripts/cmake/git_commit.cmake
  BYPRODUCTS ${MRCOV_GENERATED_DIR}/mrcov/git_commit.h)

add_subdirectory(kernels)
add_subdirectory(engine)

if(MRCOV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(MRCOV_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
