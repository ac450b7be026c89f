# The report's findings, `mrcov check` and `mrcov report` on the reference statistics: the
# statistical tier.
set(MRCOV_TEST_TIER statistical)
mrcov_test(findings_test findings_test.cc)
mrcov_test(check_test check_test.cc)
mrcov_test(report_test report_test.cc)
