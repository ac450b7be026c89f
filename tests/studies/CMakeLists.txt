# Study tests: study files and grid expansion, field paths, the sweep runner in process, and
# `mrcov sweep` / `mrcov validate` run as a user runs them.
mrcov_test(studies_test json_path_test.cc streams_test.cc study_json_test.cc sweep_test.cc)
mrcov_test(sweep_cli_test sweep_cli_test.cc)
set(MRCOV_TEST_TIER cluster)
mrcov_test(shard_cli_test shard_cli_test.cc)
set(MRCOV_TEST_TIER unit)
mrcov_test(golden_runs_test golden_runs_test.cc)
