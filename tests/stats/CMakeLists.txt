# Statistics tests: streaming statistics against two-pass references, quantiles and intervals
# against high-precision values and their defining identities.
mrcov_test(stats_test statistics_test.cc aggregate_test.cc)
