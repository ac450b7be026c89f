// The choice of the one-sided test of "a > b" (engine/greater_test): each combination of paired
// and counts picks its test and returns exactly the p of calling that test directly, on inputs
// where the four tests give four different p-values (so a test run on the wrong inputs shows).

#include "engine/greater_test.h"

#include <gtest/gtest.h>

#include <string>

namespace mrcov::engine {
namespace {

const Histogram kDifferences = {{-1, 1}, {2, 3}, {3, 2}};
const SampleSummary kDifference = {.n = 6, .mean = 1.5, .sd = 1.2};
const Histogram kAHistogram = {{0, 3}, {1, 2}, {4, 1}};
const Histogram kBHistogram = {{0, 5}, {1, 1}};
const SampleSummary kASummary = {.n = 50, .mean = 2.0, .sd = 1.0};
const SampleSummary kBSummary = {.n = 40, .mean = 1.7, .sd = 1.5};

GreaterTestResult Choose(bool paired, bool counts) {
  return TestGreater({.paired = paired,
                      .counts = counts,
                      .differences = kDifferences,
                      .difference = kDifference,
                      .a_histogram = kAHistogram,
                      .a_summary = kASummary,
                      .b_histogram = kBHistogram,
                      .b_summary = kBSummary});
}

void ExpectSame(const PValue& found, const PValue& expected) {
  EXPECT_EQ(found.log10, expected.log10);
  EXPECT_EQ(found.bound, expected.bound);
}

TEST(GreaterTest, TheFourTestsDifferOnTheseInputs) {
  const PValue p[] = {WilcoxonSignedRankGreater(kDifferences), PairedTGreater(kDifference),
                      MannWhitneyGreater(kAHistogram, kBHistogram),
                      WelchGreater(kASummary, kBSummary)};
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) EXPECT_NE(p[i].log10, p[j].log10) << i << " " << j;
  }
}

TEST(GreaterTest, PairedCountsTakeTheSignedRankTestOfTheDifferences) {
  const GreaterTestResult r = Choose(true, true);
  EXPECT_EQ(r.kind, GreaterTestKind::kWilcoxonSignedRank);
  ExpectSame(r.p, WilcoxonSignedRankGreater(kDifferences));
}

TEST(GreaterTest, PairedContinuousTakesThePairedTTest) {
  const GreaterTestResult r = Choose(true, false);
  EXPECT_EQ(r.kind, GreaterTestKind::kPairedT);
  ExpectSame(r.p, PairedTGreater(kDifference));
}

TEST(GreaterTest, UnpairedCountsTakeTheRankSumTestOfTheHistograms) {
  const GreaterTestResult r = Choose(false, true);
  EXPECT_EQ(r.kind, GreaterTestKind::kMannWhitney);
  ExpectSame(r.p, MannWhitneyGreater(kAHistogram, kBHistogram));
}

TEST(GreaterTest, UnpairedContinuousTakesWelchsTest) {
  const GreaterTestResult r = Choose(false, false);
  EXPECT_EQ(r.kind, GreaterTestKind::kWelch);
  ExpectSame(r.p, WelchGreater(kASummary, kBSummary));
}

// The paired tests never read the sides, which a caller may leave empty.
TEST(GreaterTest, PairedTestsReadNoSide) {
  const Histogram none;
  const SampleSummary empty;
  for (const bool counts : {true, false}) {
    const GreaterTestResult r = TestGreater({.paired = true,
                                             .counts = counts,
                                             .differences = kDifferences,
                                             .difference = kDifference,
                                             .a_histogram = none,
                                             .a_summary = empty,
                                             .b_histogram = none,
                                             .b_summary = empty});
    ExpectSame(r.p, Choose(true, counts).p);
  }
}

TEST(GreaterTest, ShortNames) {
  EXPECT_EQ(std::string(GreaterTestName(GreaterTestKind::kWilcoxonSignedRank)),
            "Wilcoxon signed-rank (paired)");
  EXPECT_EQ(std::string(GreaterTestName(GreaterTestKind::kPairedT)), "paired t");
  EXPECT_EQ(std::string(GreaterTestName(GreaterTestKind::kMannWhitney)), "Mann-Whitney U");
  EXPECT_EQ(std::string(GreaterTestName(GreaterTestKind::kWelch)), "Welch t");
}

}  // namespace
}  // namespace mrcov::engine
