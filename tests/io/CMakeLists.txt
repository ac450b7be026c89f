# I/O layer tests: the JSON form of a scenario, summaries, traces and files.
mrcov_test(io_test files_test.cc json_reader_test.cc reference_json_test.cc run_json_test.cc runs_csv_test.cc
                 scenario_json_test.cc sha256_test.cc sweep_output_test.cc trace_csv_test.cc)
