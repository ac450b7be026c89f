# Statistics tests: streaming statistics against two-pass references, quantiles and intervals
# against high-precision values and their defining identities.
mrcov_test(stats_test statistics_test.cc aggregate_test.cc over_robots_test.cc)
# The hypothesis tests against scipy and mpmath (hypothesis_reference.txt, written by
# hypothesis_reference.py) and the identities of the p-value type and the power functions.
mrcov_test(hypothesis_test hypothesis_test.cc)
# The choice of the one-sided test of "a > b" for a comparison: each branch's test and its p.
mrcov_test(greater_choice_test greater_choice_test.cc)
# The count-mean bootstrap interval, its samplers, and its coverage on the studies' collision
# counts: a simulation of thousands of samples, in the statistical tier.
set(MRCOV_TEST_TIER statistical)
mrcov_test(bootstrap_test bootstrap_test.cc)
set(MRCOV_TEST_TIER unit)
