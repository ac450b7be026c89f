# libFuzzer targets for the readers of everything a user can hand mrcov: scenario files, study
# files with command-line changes, runs.csv / timing.csv rows of a shard, trace files, a sweep's
# journal. Built only with clang and MRCOV_FUZZ=ON (the "sanitize" preset), linked with
# AddressSanitizer and UndefinedBehaviorSanitizer. Each is a CTest test of the fuzz tier that
# runs for a bounded time from its committed corpus (tests/fuzz/corpus/<target>/, seeded with the
# shipped files) and fails on any crash, leak, hang, uncaught exception or sanitizer report.
set(MRCOV_FUZZ_SECONDS 30 CACHE STRING "How long each fuzz test runs")
foreach(target scenario study runs_csv trace journal)
  add_executable(${target}_fuzz ${target}_fuzz.cc)
  target_link_libraries(${target}_fuzz PRIVATE mrcov_io)
  target_compile_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  # New inputs go to a scratch copy of the corpus, so a run never edits the committed one.
  add_test(NAME fuzz.${target}
           COMMAND ${CMAKE_COMMAND} -E env
                   ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:${target}_fuzz>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/${target} ${MRCOV_FUZZ_SECONDS})
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
