mrcov_test(findings_test findings_test.cc)
mrcov_test(check_test check_test.cc)
mrcov_test(report_test report_test.cc)
