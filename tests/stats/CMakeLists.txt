# Statistics tests: streaming statistics against two-pass references, quantiles and intervals
# against high-precision values and their defining identities.
mrcov_test(stats_test statistics_test.cc aggregate_test.cc)
# The BCa bootstrap interval, its samplers, and its coverage on the studies' collision counts.
mrcov_test(bootstrap_test bootstrap_test.cc)
