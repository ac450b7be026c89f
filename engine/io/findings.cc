#include "engine/io/findings.h"

#include <cmath>
#include <cstdio>

#include "engine/hypothesis.h"
#include "engine/io/input_error.h"

namespace mrcov::io {
namespace {

std::string Format(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b, c, d);
  return buffer;
}

class Lookup {
 public:
  explicit Lookup(const ReportStudies& studies) : studies_(studies) {}

  const ReferenceMetric& Metric(const std::string& study, size_t point,
                                const std::string& algorithm, const std::string& name,
                                int robot = -1) const {
    const auto it = studies_.find(study);
    if (it == studies_.end()) {
      throw InputError("report: expected the summary of study \"" + study + "\", found none");
    }
    const ReferenceCell* cell = it->second.Find(point, algorithm);
    const ReferenceMetric* metric = cell ? cell->Find(name, robot) : nullptr;
    if (!metric) {
      throw InputError(it->second.file, "results",
                       "point " + std::to_string(point) + " " + algorithm + " " + name,
                       "no such statistic");
    }
    return *metric;
  }

 private:
  const ReportStudies& studies_;
};

Finding Make(const std::string& id, const std::string& claim) {
  Finding f;
  f.id = id;
  f.claim = claim;
  return f;
}

// H1: mean(a) > mean(b) at `level`.
Finding Greater(const std::string& id, const std::string& claim, const ReferenceMetric& a,
                const ReferenceMetric& b, double level, const std::string& what) {
  Finding f = Make(id, claim);
  f.p_value = engine::WelchGreater(a.sample, b.sample).value();
  f.level = level;
  f.holds = f.p_value < level;
  f.test = "one-sided Welch t-test, " + what;
  f.evidence = Format("%.3g vs %.3g (n = %.0f, %.0f)", a.sample.mean, b.sample.mean,
                      static_cast<double>(a.sample.n), static_cast<double>(b.sample.n));
  return f;
}

// H1: the fraction of runs with any collision is below the bound, for every metric given.
Finding Rare(const std::string& id, const std::string& claim,
             const std::vector<std::pair<std::string, const ReferenceMetric*>>& cases,
             double level) {
  Finding f = Make(id, claim);
  f.level = level;
  f.p_value = 0.0;
  f.test = Format("exact binomial test of H1: fraction of runs with a collision < %.2f",
                  kRareCollisionBound);
  for (const auto& [label, m] : cases) {
    const double p = engine::BinomialBelow(m->nonzero, m->sample.n, kRareCollisionBound).value();
    f.p_value = std::max(f.p_value, p);
    f.evidence += (f.evidence.empty() ? "" : "; ") + label +
                  Format(": %.0f of %.0f runs", static_cast<double>(m->nonzero),
                         static_cast<double>(m->sample.n));
  }
  f.holds = f.p_value < level;
  return f;
}

// Table 4.9's claim on one (study, point), modified algorithm: robot 5 has more collisions than
// every other robot, each pair tested.
Finding RobotFiveCollidesMost(const Lookup& look, const std::string& study, size_t point,
                              double level) {
  Finding f = Make("start_08_robot5_most",
                   "With the obstacle starting at [0, 8], robot 5 collides most (Table 4.9)");
  f.level = level;
  f.test = "one-sided Welch t-tests, robot 5 against each other robot (largest p reported)";
  f.p_value = 0.0;
  const ReferenceMetric& r5 = look.Metric(study, point, "modified", "collisions", 4);
  bool most = true;
  for (int robot = 0; robot < 4; ++robot) {
    const ReferenceMetric& other = look.Metric(study, point, "modified", "collisions", robot);
    f.p_value = std::max(f.p_value, engine::WelchGreater(r5.sample, other.sample).value());
    most = most && r5.sample.mean > other.sample.mean;
    f.evidence += (robot ? ", " : "") + Format("R%.0f %.3g", robot + 1.0, other.sample.mean);
  }
  f.evidence = Format("R5 %.3g vs ", r5.sample.mean) + f.evidence;
  f.holds = f.p_value < f.level;
  if (!f.holds) {
    f.remark = most ? Format(
                          "Robot 5 has the most collisions in these %.0f runs as well, but not "
                          "significantly more than every other robot at this level.",
                          static_cast<double>(r5.sample.n))
                    : "Robot 5 does not have the most collisions in these runs.";
  }
  return f;
}

}  // namespace

std::vector<FollowUpFinding> EvaluateFollowUps(const ReportStudies& studies) {
  const Lookup look(studies);
  std::vector<FollowUpFinding> findings;
  for (const char* study : kFollowUpStudies) {
    if (studies.count(study) == 0) continue;
    // start_08_robot5: Table 4.9's test and level on the follow-up's one point.
    findings.push_back({study, RobotFiveCollidesMost(look, study, 0, 1e-3)});
  }
  return findings;
}

std::vector<Finding> EvaluateFindings(const ReportStudies& studies) {
  const Lookup look(studies);
  std::vector<Finding> findings;
  constexpr double kStrong = 1e-6;
  constexpr double kLevel = 1e-3;

  findings.push_back(Greater("vo_beats_baseline",
                             "The existing algorithm collides more than the modified one at "
                             "aggressiveness 1 (Tables 4.3, 4.4)",
                             look.Metric("existing_vs_modified", 0, "existing", "total_collisions"),
                             look.Metric("existing_vs_modified", 0, "modified", "total_collisions"),
                             kStrong, "total collisions"));

  findings.push_back(
      Rare("vo_rare_at_1_and_5",
           "With VO, collisions are rare at aggressiveness 1 and 5 (Tables 4.4, 4.5)",
           {{"a = 1", &look.Metric("aggressiveness", 0, "modified", "total_collisions")},
            {"a = 5", &look.Metric("aggressiveness", 1, "modified", "total_collisions")}},
           kLevel));

  findings.push_back(
      Greater("aggressiveness_9_collides_more",
              "At aggressiveness 9 the modified algorithm collides more than at 5 (Table 4.6)",
              look.Metric("aggressiveness", 2, "modified", "total_collisions"),
              look.Metric("aggressiveness", 1, "modified", "total_collisions"), kLevel,
              "total collisions"));

  findings.push_back(
      Greater("margin_1_collides_more",
              "A safety margin of 1 collides more than the reference margin of 5 (Table 4.12)",
              look.Metric("safety_margin", 0, "modified", "total_collisions"),
              look.Metric("safety_margin", 1, "modified", "total_collisions"), kStrong,
              "total collisions"));

  findings.push_back(RobotFiveCollidesMost(look, "start_position", 2, kLevel));

  findings.push_back(Rare(
      "start_23_none",
      "With the obstacle starting at [2, 3], there are about no collisions (Table 4.8)",
      {{"[2, 3]", &look.Metric("start_position", 1, "modified", "total_collisions")}}, kLevel));

  {
    Finding f = Make("iterations_50_incomplete",
                     "50 iterations leave coverage incomplete; 500 and 1000 complete it (§4.4.1)");
    const ReferenceMetric& k50 = look.Metric("iterations", 0, "modified", "coverage_complete");
    const ReferenceMetric& k500 = look.Metric("iterations", 1, "modified", "coverage_complete");
    const ReferenceMetric& k1000 = look.Metric("iterations", 2, "modified", "coverage_complete");
    f.level = kLevel;
    f.test =
        "exact binomial tests: complete fraction < 0.05 at 50, incomplete fraction < 0.05 at "
        "500 and 1000 (largest p reported)";
    auto complete = [](const ReferenceMetric& m) {
      return static_cast<int64_t>(std::llround(m.sample.mean * static_cast<double>(m.sample.n)));
    };
    f.p_value = std::max(
        {engine::BinomialBelow(complete(k50), k50.sample.n, 0.05).value(),
         engine::BinomialBelow(k500.sample.n - complete(k500), k500.sample.n, 0.05).value(),
         engine::BinomialBelow(k1000.sample.n - complete(k1000), k1000.sample.n, 0.05).value()});
    f.holds = f.p_value < f.level;
    f.evidence =
        Format("complete in %.3f, %.3f, %.3f of runs", k50.sample.mean, k500.sample.mean,
               k1000.sample.mean) +
        Format("; completion at iteration %.1f (1000 iterations)",
               look.Metric("iterations", 2, "modified", "completion_iteration").sample.mean);
    findings.push_back(f);
  }

  {
    Finding f = Make("margin_20_no_worse_longer",
                     "A safety margin of 20 does not collide more than 5, and its paths are longer "
                     "(Table 4.13)");
    const ReferenceMetric& c20 = look.Metric("safety_margin", 2, "modified", "total_collisions");
    const ReferenceMetric& c5 = look.Metric("safety_margin", 1, "modified", "total_collisions");
    const ReferenceMetric& p20 = look.Metric("safety_margin", 2, "modified", "path_length");
    const ReferenceMetric& p5 = look.Metric("safety_margin", 1, "modified", "path_length");
    const double more_collisions = engine::WelchGreater(c20.sample, c5.sample).value();
    const double longer = engine::WelchGreater(p20.sample, p5.sample).value();
    f.level = kLevel;
    f.test =
        "one-sided Welch t-tests: collisions 20 > 5 must not be significant, path length "
        "20 > 5 must be (p reported: path length)";
    f.p_value = longer;
    f.holds = more_collisions >= kLevel && longer < kLevel;
    f.evidence = Format("collisions %.3g vs %.3g (p = %.2g); path length %.1f", c20.sample.mean,
                        c5.sample.mean, more_collisions, p20.sample.mean) +
                 Format(" vs %.1f", p5.sample.mean);
    findings.push_back(f);
  }
  return findings;
}

}  // namespace mrcov::io
