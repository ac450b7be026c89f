# Kernel tests: closed forms and brute-force references, one file per kernel source.
mrcov_test(kernels_test density_test.cc orca_agent_lines_test.cc orca_obstacle_test.cc orca_test.cc
           partition_indexed_test.cc partition_test.cc polygon_test.cc robot_index_rings_test.cc
           robot_index_test.cc samples_test.cc velocity_obstacle_test.cc)

# Replaces the global allocation functions: a program of its own (not under the sanitizers,
# which need those functions themselves).
if(NOT MRCOV_SANITIZE)
  mrcov_test(index_allocation_test index_allocation_test.cc ../support/allocation_counter.cc)
endif()

# No fused multiply-add in the compiled kernels and engine (tests/kernels/no_fused_multiply_add.py
# says why): GCC on x86-64, where objdump reads the objects.
find_program(MRCOV_OBJDUMP objdump)
find_package(Python3 COMPONENTS Interpreter)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND MRCOV_OBJDUMP AND Python3_Interpreter_FOUND)
  add_test(NAME NoFusedMultiplyAdd
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/no_fused_multiply_add.py
                   ${MRCOV_OBJDUMP} $<TARGET_FILE:mrcov_kernels> $<TARGET_FILE:mrcov_engine>
                   $<TARGET_FILE:mrcov_sweep>)
  set(fused_label unit)
  if(MRCOV_SANITIZE)
    set(fused_label sanitizer)
  endif()
  set_tests_properties(NoFusedMultiplyAdd PROPERTIES LABELS ${fused_label})
endif()
