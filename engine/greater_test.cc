#include "engine/greater_test.h"

namespace mrcov::engine {

GreaterTestResult TestGreater(const GreaterTestInputs& in) {
  if (in.paired && in.counts) {
    return {GreaterTestKind::kWilcoxonSignedRank, WilcoxonSignedRankGreater(in.differences)};
  }
  if (in.paired) return {GreaterTestKind::kPairedT, PairedTGreater(in.difference)};
  if (in.counts) {
    return {GreaterTestKind::kMannWhitney, MannWhitneyGreater(in.a_histogram, in.b_histogram)};
  }
  return {GreaterTestKind::kWelch, WelchGreater(in.a_summary, in.b_summary)};
}

const char* GreaterTestName(GreaterTestKind kind) {
  switch (kind) {
    case GreaterTestKind::kWilcoxonSignedRank:
      return "Wilcoxon signed-rank (paired)";
    case GreaterTestKind::kPairedT:
      return "paired t";
    case GreaterTestKind::kMannWhitney:
      return "Mann-Whitney U";
    case GreaterTestKind::kWelch:
      return "Welch t";
  }
  return "";
}

}  // namespace mrcov::engine
