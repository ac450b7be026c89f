#pragma once
// The one-sided test of H1 "a > b" that fits a comparison, chosen in one place for REPORT.md,
// every study page's comparisons table and the findings: on the per-seed differences a - b
// when the two sides are paired (they share their seeds' random streams), on the two samples
// otherwise; a rank test for counts, a t-test for continuous metrics (docs/statistics.md).

#include "engine/histogram.h"
#include "engine/hypothesis.h"

namespace mrcov::engine {

enum class GreaterTestKind {
  kWilcoxonSignedRank,  // paired counts: WilcoxonSignedRankGreater on the differences
  kPairedT,             // paired: PairedTGreater on the differences' summary
  kMannWhitney,         // unpaired counts: MannWhitneyGreater on the two histograms
  kWelch,               // unpaired: WelchGreater on the two summaries
};

// What the choice and its test read. Only the paired tests read the differences and only the
// unpaired ones the sides' samples, so a caller may pass empty ones for the kind it will not
// get (a paired comparison's cell need not record the metric at all).
struct GreaterTestInputs {
  bool paired = false;
  bool counts = false;
  const Histogram& differences;     // paired counts: the integer differences a - b
  const SampleSummary& difference;  // paired: the summary of the differences a - b
  const Histogram& a_histogram;     // unpaired counts: side a's values
  const SampleSummary& a_summary;   // unpaired: side a's sample
  const Histogram& b_histogram;
  const SampleSummary& b_summary;
};

struct GreaterTestResult {
  GreaterTestKind kind = GreaterTestKind::kWelch;
  PValue p;
};

// The test that fits (paired, counts), run on the inputs it reads; p exactly as that test's own
// function gives it.
GreaterTestResult TestGreater(const GreaterTestInputs& in);

// The test's short name, as the comparisons tables print it: "Wilcoxon signed-rank (paired)",
// "paired t", "Mann-Whitney U", "Welch t".
const char* GreaterTestName(GreaterTestKind kind);

}  // namespace mrcov::engine
