# Command-line tests: they run the real mrcov binary.
mrcov_test(cli_test bad_input_test.cc output_test.cc plot_lock_test.cc read_only_test.cc
           resume_test.cc run_command_test.cc)
