#include "engine/io/findings.h"

#include <cmath>
#include <cstdio>

#include "engine/greater_test.h"
#include "engine/io/input_error.h"
#include "engine/statistics.h"

namespace mrcov::io {
namespace {

using nlohmann::json;

std::string Format(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b, c, d);
  return buffer;
}

// A cell of a report study, named by axis values: {"safety_margin": 20} style objects.
struct Cell {
  std::string study;
  json at = json::object();
  std::string algorithm = "modified";
  int robot = -1;  // 0-based, for per-robot metrics
};

class Lookup {
 public:
  explicit Lookup(const ReportStudies& studies) : studies_(studies) {}

  const Reference& Study(const std::string& name) const {
    const auto it = studies_.find(name);
    if (it == studies_.end()) {
      throw InputError("report: expected the summary of study \"" + name + "\", found none");
    }
    return it->second;
  }

  bool Has(const Cell& cell, const std::string& name) const {
    const Reference& reference = Study(cell.study);
    const ReferenceCell* found = reference.Find(PointAt(reference, cell.at), cell.algorithm);
    return found && found->Find(name, cell.robot);
  }

  const ReferenceMetric& Metric(const Cell& cell, const std::string& name) const {
    const Reference& reference = Study(cell.study);
    const size_t point = PointAt(reference, cell.at);
    const ReferenceCell* found = reference.Find(point, cell.algorithm);
    const ReferenceMetric* metric = found ? found->Find(name, cell.robot) : nullptr;
    if (!metric) {
      throw InputError(reference.file, "results",
                       "the statistic " + name + " at " + cell.at.dump() + " " + cell.algorithm,
                       "none");
    }
    return *metric;
  }

  // The comparison of `metric` between two cells of one study, as the study declared it.
  const ReferenceComparison* Comparison(const std::string& metric, const Cell& a,
                                        const Cell& b) const {
    const Reference& reference = Study(a.study);
    const size_t point_a = PointAt(reference, a.at);
    const size_t point_b = PointAt(reference, b.at);
    for (const ReferenceComparison& c : reference.comparisons) {
      if (c.metric == metric && c.a.point == point_a && c.a.algorithm == a.algorithm &&
          c.a.robot == a.robot && c.b.point == point_b && c.b.algorithm == b.algorithm &&
          c.b.robot == b.robot) {
        return &c;
      }
    }
    return nullptr;
  }

 private:
  const ReportStudies& studies_;
};

Finding Make(const std::string& id, const std::string& claim, double level) {
  Finding f;
  f.id = id;
  f.claim = claim;
  f.level = level;
  return f;
}

// The larger of two p-values (an intersection-union test rejects when every part does). At equal
// log10 an exact p is the larger: the bound's p is below it.
engine::PValue Larger(const engine::PValue& a, const engine::PValue& b) {
  if (a.log10 != b.log10) return a.log10 > b.log10 ? a : b;
  return a.bound ? b : a;
}

// The power of the test, by the normal approximation on the mean effect per run (`effect`, in
// words `what`: "difference" per run, or a fraction's "margin" below its bound).
std::string PowerOf(double effect, double sd, int64_t runs, double level, double report_effect,
                    const char* what = "difference") {
  std::string text;
  if (effect > 0 && sd > 0 && std::isfinite(sd)) {
    const int64_t needed = engine::RunsForPower(effect, sd, level, 0.8);
    text = std::string("observed ") + what +
           Format(" = %.3g: power %.2f at %.0f runs; 80%% power from %.0f runs", effect,
                  engine::NormalPower(effect, sd, runs, level), static_cast<double>(runs),
                  static_cast<double>(needed));
  } else if (effect > 0) {
    text = std::string("observed ") + what + Format(" = %.3g with no spread", effect);
  } else {
    text = "no effect in the claimed direction observed";
  }
  if (report_effect > 0 && sd > 0 && std::isfinite(sd)) {
    text += Format("; the report's effect %.3g: power %.2f", report_effect,
                   engine::NormalPower(report_effect, sd, runs, level));
  }
  return text;
}

constexpr const char* kPairedWhy =
    "paired: at each seed both sides faced the same obstacle noise (common random numbers), so "
    "the per-seed differences carry the comparison";
constexpr const char* kCountsWhy =
    "collision counts are mostly 0 with a long tail: a rank test assumes no distribution "
    "(mid-ranks for the ties)";

// H1: metric(a) > metric(b) at `level`, on the study's comparison of the two cells when it is
// paired, else on the two samples. `report_effect`: the report's difference of five-run means.
Finding Greater(const std::string& id, const std::string& claim, const Lookup& look,
                const std::string& metric, const Cell& a, const Cell& b, double level,
                double report_effect = 0.0) {
  Finding f = Make(id, claim, level);
  const ReferenceMetric& ma = look.Metric(a, metric);
  const ReferenceMetric& mb = look.Metric(b, metric);
  const bool counts = ma.nonzero >= 0;
  const ReferenceComparison* c = look.Comparison(metric, a, b);
  if (!c && look.Study(a.study).streams == "common") {
    // The two cells' runs share their streams: not independent samples.
    throw InputError(look.Study(a.study).file, "comparisons",
                     "a comparison of " + metric + " between " + a.at.dump() + " " + a.algorithm +
                         " and " + b.at.dump() + " " + b.algorithm +
                         " (declare it in the study file)",
                     "none");
  }
  const bool paired = c && c->paired;
  // The differences are read only by the paired tests.
  static const ReferenceComparison kUnpaired;
  const ReferenceComparison& comparison = paired ? *c : kUnpaired;
  const engine::GreaterTestResult tested =
      engine::TestGreater({.paired = paired,
                           .counts = counts,
                           .differences = comparison.differences,
                           .difference = comparison.difference,
                           .a_histogram = ma.histogram,
                           .a_summary = ma.sample,
                           .b_histogram = mb.histogram,
                           .b_summary = mb.sample});
  switch (tested.kind) {
    case engine::GreaterTestKind::kWilcoxonSignedRank:
      f.test = "one-sided Wilcoxon signed-rank test on the per-seed differences of " + metric;
      f.why = std::string(kPairedWhy) + "; " + kCountsWhy;
      break;
    case engine::GreaterTestKind::kPairedT:
      f.test = "one-sided paired t-test on the per-seed differences of " + metric;
      f.why = std::string(kPairedWhy) +
              "; a continuous metric over thousands of pairs: the mean difference is close to "
              "normal";
      break;
    case engine::GreaterTestKind::kMannWhitney:
      if (ma.histogram.empty() || mb.histogram.empty()) {
        throw InputError(look.Study(a.study).file, "results", "histograms of " + metric,
                         "none (a summary older than the rank tests)");
      }
      f.test = "one-sided Mann-Whitney U test of " + metric;
      f.why = std::string("unpaired: the two cells' runs have independent streams; ") + kCountsWhy;
      break;
    case engine::GreaterTestKind::kWelch:
      f.test = "one-sided Welch t-test of " + metric;
      f.why = "unpaired: independent streams; a continuous metric over thousands of runs";
      break;
  }
  f.p = tested.p;
  f.runs = paired ? c->pairs : std::min(ma.sample.n, mb.sample.n);
  const double effect = paired ? c->difference.mean : ma.sample.mean - mb.sample.mean;
  const double sd = paired ? c->difference.sd : std::hypot(ma.sample.sd, mb.sample.sd);
  f.holds = f.p.Below(level);
  f.evidence = Format("%.3g vs %.3g per run (n = %.0f); mean difference %.3g", ma.sample.mean,
                      mb.sample.mean, static_cast<double>(f.runs), effect);
  if (c && c->counts) {
    f.evidence += Format("; runs where only the first had any: %.0f, only the second: %.0f",
                         static_cast<double>(c->a_only), static_cast<double>(c->b_only));
  }
  f.power = PowerOf(effect, sd, f.runs, level, report_effect);
  return f;
}

// H1: the fraction of runs with any collision is below the bound, in every cell given.
Finding Rare(const std::string& id, const std::string& claim, const Lookup& look,
             const std::vector<std::pair<std::string, Cell>>& cases, double level) {
  Finding f = Make(id, claim, level);
  f.p = engine::ExactPValue(0.0);
  f.test = Format("exact binomial test of H1: fraction of runs with a collision < %.2f",
                  kRareCollisionBound);
  f.why = "the number of runs with a collision is binomial whatever the counts' distribution";
  double weakest = INFINITY;
  for (const auto& [label, cell] : cases) {
    const ReferenceMetric& m = look.Metric(cell, "total_collisions");
    f.p = Larger(f.p, engine::BinomialBelow(m.nonzero, m.sample.n, kRareCollisionBound));
    f.runs = m.sample.n;
    const double fraction = static_cast<double>(m.nonzero) / static_cast<double>(m.sample.n);
    weakest = std::min(weakest, kRareCollisionBound - fraction);
    f.evidence += (f.evidence.empty() ? "" : "; ") + label +
                  Format(": %.0f of %.0f runs", static_cast<double>(m.nonzero),
                         static_cast<double>(m.sample.n));
  }
  f.holds = f.p.Below(level);
  const double sd = std::sqrt(kRareCollisionBound * (1 - kRareCollisionBound));
  f.power = PowerOf(weakest, sd, f.runs, level, 0.0, "margin below the bound");
  return f;
}

// Table 4.9's claim on one cell, modified algorithm: robot 5 has more collisions than every
// other robot, each pair compared run by run.
Finding RobotFiveCollidesMost(const Lookup& look, const Cell& cell, double level) {
  Finding f =
      Make("start_08_robot5_most",
           "With the obstacle starting at [0, 8], robot 5 collides most (Table 4.9)", level);
  f.test =
      "one-sided Wilcoxon signed-rank tests on the per-run differences, robot 5 against each "
      "other robot (largest p reported)";
  f.why = std::string("paired: the robots of one run; ") + kCountsWhy;
  f.p = engine::ExactPValue(0.0);
  Cell five = cell;
  five.robot = 4;
  const ReferenceMetric& r5 = look.Metric(five, "collisions");
  bool most = true;
  double smallest_effect = INFINITY;
  double its_sd = 0.0;
  // Every other robot of the cell (the report's scenario has five).
  int robots = 0;
  while (robots < 1000) {
    Cell next = cell;
    next.robot = robots;
    if (!look.Has(next, "collisions")) break;
    ++robots;
  }
  for (int robot = 0; robot < robots; ++robot) {
    if (robot == five.robot) continue;
    Cell other = cell;
    other.robot = robot;
    const ReferenceComparison* c = look.Comparison("collisions", five, other);
    if (!c) {
      throw InputError(look.Study(cell.study).file, "comparisons",
                       Format("collisions of robot 5 against robot %.0f", robot + 1.0), "none");
    }
    f.p = Larger(f.p, engine::WilcoxonSignedRankGreater(c->differences));
    f.runs = c->pairs;
    const ReferenceMetric& m = look.Metric(other, "collisions");
    most = most && r5.sample.mean > m.sample.mean;
    if (c->difference.mean < smallest_effect) {
      smallest_effect = c->difference.mean;
      its_sd = c->difference.sd;
    }
    f.evidence += (robot ? ", " : "") + Format("R%.0f %.3g", robot + 1.0, m.sample.mean);
  }
  f.evidence = Format("R5 %.3g vs ", r5.sample.mean) + f.evidence + " per run";
  f.holds = f.p.Below(f.level);
  f.power = PowerOf(smallest_effect, its_sd, f.runs, level, 2.8) + " (closest robot)";
  if (!f.holds) {
    f.remark = most ? Format(
                          "Robot 5 has the most collisions in these %.0f runs as well, but not "
                          "significantly more than every other robot at this level.",
                          static_cast<double>(f.runs))
                    : "Robot 5 does not have the most collisions in these runs.";
  }
  return f;
}

Finding IterationsFinding(const Lookup& look, double level) {
  Finding f =
      Make("iterations_50_incomplete",
           "50 iterations leave coverage incomplete; 500 and 1000 complete it (§4.4.1)", level);
  const Cell k50{"iterations", {{"iterations", 50}}};
  const Cell k500{"iterations", {{"iterations", 500}}};
  const Cell k1000{"iterations", {{"iterations", 1000}}};
  const ReferenceMetric& c50 = look.Metric(k50, "coverage_complete");
  const ReferenceMetric& c500 = look.Metric(k500, "coverage_complete");
  const ReferenceMetric& c1000 = look.Metric(k1000, "coverage_complete");
  f.test =
      "exact binomial tests: complete fraction < 0.05 at 50, incomplete fraction < 0.05 at "
      "500 and 1000 (largest p reported)";
  f.why = "completion is a yes/no outcome per run: binomial";
  auto complete = [](const ReferenceMetric& m) {
    return static_cast<int64_t>(std::llround(m.sample.mean * static_cast<double>(m.sample.n)));
  };
  f.p =
      Larger(engine::BinomialBelow(complete(c50), c50.sample.n, 0.05),
             Larger(engine::BinomialBelow(c500.sample.n - complete(c500), c500.sample.n, 0.05),
                    engine::BinomialBelow(c1000.sample.n - complete(c1000), c1000.sample.n, 0.05)));
  f.runs = c50.sample.n;
  f.holds = f.p.Below(f.level);
  f.evidence = Format("complete in %.3f, %.3f, %.3f of runs", c50.sample.mean, c500.sample.mean,
                      c1000.sample.mean) +
               Format("; completion at iteration %.1f (1000 iterations)",
                      look.Metric(k1000, "completion_iteration").sample.mean);
  const double weakest =
      0.05 - std::max({c50.sample.mean, 1 - c500.sample.mean, 1 - c1000.sample.mean});
  f.power = PowerOf(weakest, std::sqrt(0.05 * 0.95), f.runs, level, 0.0, "margin below the bound");
  return f;
}

// "Does not collide more" as a test that can reject: non-inferiority with the margin the report
// could resolve, one collision in its five runs (0.2 per run).
constexpr double kReportResolution = 0.2;

Finding MarginTwentyFinding(const Lookup& look, double level) {
  Finding f = Make("margin_20_no_worse_longer",
                   "A safety margin of 20 does not collide more than 5, and its paths are longer "
                   "(Table 4.13)",
                   level);
  const Cell m20{"safety_margin", {{"avoidance.safety_margin", 20}}};
  const Cell m5{"safety_margin", {{"avoidance.safety_margin", 5}}};
  const ReferenceMetric& c20 = look.Metric(m20, "total_collisions");
  const ReferenceMetric& c5 = look.Metric(m5, "total_collisions");
  const ReferenceComparison* c = look.Comparison("total_collisions", m20, m5);
  const Finding longer = Greater("", "", look, "path_length", m20, m5, level);
  // H1: mean(collisions at 20 - at 5) < the margin.
  engine::PValue no_more;
  double effect = 0.0;
  double sd = 0.0;
  std::string design;
  if (c && c->paired) {
    effect = kReportResolution - c->difference.mean;
    sd = c->difference.sd;
    no_more = engine::PairedTGreater({c->pairs, effect, sd});
    design = "paired t-test on the per-seed differences";
  } else {
    effect = kReportResolution - (c20.sample.mean - c5.sample.mean);
    sd = std::hypot(c20.sample.sd, c5.sample.sd);
    no_more = engine::WelchGreater({c5.sample.n, c5.sample.mean + kReportResolution, c5.sample.sd},
                                   c20.sample);
    design = "Welch t-test";
  }
  f.test = "one-sided " + design +
           Format(" of non-inferiority, total collisions at 20 - at 5 < %.1f per run",
                  kReportResolution);
  f.test += " (one collision in the report's five runs); " + longer.test + " (largest p reported)";
  f.why =
      "non-inferiority, since \"does not collide more\" needs a test that can reject; the "
      "mean difference of counts over thousands of runs is close to normal; path length: "
      "a continuous metric";
  f.p = Larger(no_more, longer.p);
  f.runs = longer.runs;
  f.holds = no_more.Below(level) && longer.p.Below(level);
  f.evidence = Format("collisions %.3g vs %.3g per run (non-inferiority p ", c20.sample.mean,
                      c5.sample.mean) +
               (no_more.bound ? "" : "= ") + engine::FormatPValue(no_more) + "); path length " +
               longer.evidence;
  f.power = "collisions: " + PowerOf(effect, sd, f.runs, level, 0.0, "distance below the margin") +
            "; path length: " + longer.power;
  return f;
}

}  // namespace

size_t PointAt(const Reference& reference, const json& at) {
  std::vector<size_t> matches;
  for (size_t p = 0; p < reference.point_values.size(); ++p) {
    bool all = true;
    for (auto it = at.begin(); it != at.end(); ++it) {
      const json& values = reference.point_values[p];
      all = all && values.contains(it.key()) && values.at(it.key()) == *it;
    }
    if (all) matches.push_back(p);
  }
  if (matches.size() != 1) {
    throw InputError(reference.file, "points", "one point with the values " + at.dump(),
                     std::to_string(matches.size()));
  }
  return matches[0];
}

std::vector<FollowUpFinding> EvaluateFollowUps(const ReportStudies& studies) {
  const Lookup look(studies);
  std::vector<FollowUpFinding> findings;
  for (const char* study : kFollowUpStudies) {
    if (studies.count(study) == 0) continue;
    // start_08_robot5: Table 4.9's test and level on the follow-up's one point.
    findings.push_back({study, RobotFiveCollidesMost(look, {study}, 1e-3)});
  }
  return findings;
}

std::vector<Finding> EvaluateFindings(const ReportStudies& studies) {
  const Lookup look(studies);
  std::vector<Finding> findings;
  constexpr double kStrong = 1e-6;
  constexpr double kLevel = 1e-3;
  const json a1 = {{"obstacles[0].aggressiveness", 1}};
  const json a5 = {{"obstacles[0].aggressiveness", 5}};
  const json a9 = {{"obstacles[0].aggressiveness", 9}};

  findings.push_back(Greater("vo_beats_baseline",
                             "The existing algorithm collides more than the modified one at "
                             "aggressiveness 1 (Tables 4.3, 4.4)",
                             look, "total_collisions",
                             {"existing_vs_modified", json::object(), "existing"},
                             {"existing_vs_modified", json::object(), "modified"}, kStrong, 52.6));

  findings.push_back(
      Rare("vo_rare_at_1_and_5",
           "With VO, collisions are rare at aggressiveness 1 and 5 (Tables 4.4, 4.5)", look,
           {{"a = 1", {"aggressiveness", a1}}, {"a = 5", {"aggressiveness", a5}}}, kLevel));

  findings.push_back(Greater(
      "aggressiveness_9_collides_more",
      "At aggressiveness 9 the modified algorithm collides more than at 5 (Table 4.6)", look,
      "total_collisions", {"aggressiveness", a9}, {"aggressiveness", a5}, kLevel, 3.6));

  findings.push_back(
      Greater("margin_1_collides_more",
              "A safety margin of 1 collides more than the reference margin of 5 (Table 4.12)",
              look, "total_collisions", {"safety_margin", {{"avoidance.safety_margin", 1}}},
              {"safety_margin", {{"avoidance.safety_margin", 5}}}, kStrong, 26.8));

  findings.push_back(
      RobotFiveCollidesMost(look, {"start_position", {{"obstacles[0].start", {0, 8}}}}, kLevel));

  findings.push_back(
      Rare("start_23_none",
           "With the obstacle starting at [2, 3], there are about no collisions (Table 4.8)", look,
           {{"[2, 3]", {"start_position", {{"obstacles[0].start", {2, 3}}}}}}, kLevel));

  findings.push_back(IterationsFinding(look, kLevel));
  findings.push_back(MarginTwentyFinding(look, kLevel));
  return findings;
}

}  // namespace mrcov::io
