// `mrcov check`: reruns a study and tests every mean against reference statistics.
//
// The rerun uses the seeds after the reference's (base + count onwards), so the two samples are
// independent. For each metric, |mean - reference mean| <= z * SE with
// SE = sqrt(s_ref^2 / n_ref + s^2 / n), s = max(s_ref, s_new): the larger standard deviation
// guards a small rerun that happened to miss a rare event. z is the Bonferroni bound for a
// family-wise false-alarm rate alpha (default 1e-3) over all compared metrics.

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/cli/commands.h"
#include "engine/cli/interrupt.h"
#include "engine/cli/progress.h"
#include "engine/cli/study_arguments.h"
#include "engine/hypothesis.h"
#include "engine/io/input_error.h"
#include "engine/io/reference_json.h"
#include "engine/io/sweep_output.h"
#include "engine/study_totals.h"
#include "engine/sweep.h"

namespace mrcov::cli {
namespace {

struct Shift {
  std::string where;
  double reference = 0.0;
  double now = 0.0;
  double z = 0.0;
};

double ParseAlpha(const std::string& text) {
  try {
    size_t used = 0;
    const double alpha = std::stod(text, &used);
    if (used == text.size() && alpha > 0 && alpha < 1) return alpha;
  } catch (const std::exception&) {
  }
  throw io::InputError("command line: --alpha: expected a probability in (0, 1), found \"" + text +
                       "\"");
}

void CheckShape(const engine::Study& study, const io::Reference& ref) {
  if (ref.study != study.name) {
    throw io::InputError(ref.file, "study.name", "\"" + study.name + "\", the study checked",
                         "\"" + ref.study + "\"");
  }
  if (ref.point_labels.size() != study.points.size()) {
    throw io::InputError(ref.file, "points",
                         std::to_string(study.points.size()) + " points, as the study has",
                         std::to_string(ref.point_labels.size()));
  }
  for (size_t p = 0; p < study.points.size(); ++p) {
    if (ref.point_labels[p] != io::PointLabel(study, p)) {
      throw io::InputError(ref.file, "points[" + std::to_string(p) + "].label",
                           "\"" + io::PointLabel(study, p) + "\"",
                           "\"" + ref.point_labels[p] + "\"");
    }
    for (engine::Algorithm algorithm : study.algorithms) {
      if (!ref.Find(p, engine::AlgorithmName(algorithm))) {
        throw io::InputError(
            ref.file, "results",
            "point " + std::to_string(p) + " with " + engine::AlgorithmName(algorithm), "none");
      }
    }
  }
}

}  // namespace

int CheckCommand(const std::vector<std::string>& args) {
  StudyArguments a = ParseStudyArguments(args, "check", {"--reference", "--alpha"});
  if (!a.extra.count("--reference")) {
    throw io::InputError("command line: check: expected --reference FILE, found nothing");
  }
  const double alpha = a.extra.count("--alpha") ? ParseAlpha(a.extra["--alpha"]) : 1e-3;
  if (!a.changes.seed_count) a.changes.seed_count = 1000;
  a.changes.comparisons = false;  // check compares means with the reference, not cells
  const io::Reference ref = io::LoadReference(a.extra["--reference"]);
  std::vector<engine::Study> studies = LoadStudies(a);
  if (studies.size() != 1) {
    throw io::InputError("command line: check: expected one study, found a suite of " +
                         std::to_string(studies.size()));
  }
  engine::Study& study = studies[0];
  CheckShape(study, ref);
  study.base_seed = ref.base_seed + static_cast<uint64_t>(ref.seed_count);

  const std::vector<engine::Model> models = engine::CompileStudy(study);
  engine::StudyTotals totals(study);  // no comparisons: a.changes dropped them
  Progress progress(study.name);
  engine::SweepOptions options;
  options.threads = a.threads;
  options.stop = StopOnInterrupt();
  options.on_result = [&](const engine::JobResult& r) { totals.Add(r); };
  options.on_progress = [&](size_t done, size_t total) { progress.Update(done, total); };
  const engine::SweepOutcome outcome = engine::RunSweep(study, models, options);
  if (!outcome.missing.empty()) {
    std::fprintf(stderr, "%s: interrupted after %zu of %zu runs; nothing checked\n",
                 study.name.c_str(), outcome.finished, outcome.total);
    return InterruptExitCode();
  }

  // Pair every metric with its reference, then test them as one family.
  struct Pair {
    std::string where;
    engine::SampleSummary reference, now;
  };
  std::vector<Pair> pairs;
  for (size_t p = 0; p < study.points.size(); ++p) {
    for (size_t alg = 0; alg < study.algorithms.size(); ++alg) {
      const char* algorithm = engine::AlgorithmName(study.algorithms[alg]);
      const io::ReferenceCell& ref_cell = *ref.Find(p, algorithm);
      for (const engine::MetricStats& m :
           totals.cells[p * study.algorithms.size() + alg].metrics()) {
        const io::ReferenceMetric* r = ref_cell.Find(m.name, m.robot);
        if (!r || r->sample.n == 0 || m.stats.count() == 0) continue;
        pairs.push_back({io::PointLabel(study, p) + " " + algorithm + " " + m.name +
                             (m.robot >= 0 ? " robot " + std::to_string(m.robot + 1) : ""),
                         r->sample, io::SummaryOf(m.stats)});
      }
    }
  }
  const double z = engine::BonferroniZ(alpha, static_cast<int64_t>(pairs.size()));
  std::vector<Shift> shifts;
  for (const Pair& pair : pairs) {
    const double s = std::max(pair.reference.sd, pair.now.sd);
    const double se = s * std::sqrt(1.0 / pair.reference.n + 1.0 / pair.now.n);
    const double delta = pair.now.mean - pair.reference.mean;
    // A metric constant in both samples may differ only in its last bits.
    const double tolerance = se > 0 ? z * se : 1e-9 * std::max(1.0, std::abs(pair.reference.mean));
    if (std::abs(delta) > tolerance) {
      shifts.push_back(
          {pair.where, pair.reference.mean, pair.now.mean, se > 0 ? delta / se : INFINITY});
    }
  }
  std::printf("%s: %zu metrics of %zu runs (seeds %llu..%llu) against %s (%d seeds, commit %s)\n",
              study.name.c_str(), pairs.size(), outcome.finished,
              static_cast<unsigned long long>(study.base_seed),
              static_cast<unsigned long long>(study.base_seed + study.seed_count - 1),
              ref.file.c_str(), ref.seed_count, ref.commit.c_str());
  std::printf("tolerance |delta| <= z * SE, z = %.3f (Bonferroni, family-wise alpha %g)\n", z,
              alpha);
  for (const Shift& s : shifts) {
    std::printf("MOVED %s: reference %.6g, now %.6g, delta/SE %.2f\n", s.where.c_str(), s.reference,
                s.now, s.z);
  }
  if (!shifts.empty()) {
    std::printf("%zu of %zu metrics moved\n", shifts.size(), pairs.size());
    return 1;
  }
  std::printf("no metric moved\n");
  return 0;
}

}  // namespace mrcov::cli
