#include "engine/resources.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <utility>
#include <vector>

#include "engine/model.h"

namespace mrcov::engine {
namespace {

// Bytes per sample of each array the samples are held in (see model.cc, state.cc, kernels).
constexpr double kGridCellBytes = 16.0;   // the centres of every cell, reserved while gridding
constexpr double kSampleBytes = 24.0;     // x, y and weight
constexpr double kRowsBytes = 32.0;       // the grid rows' four prefix sums
constexpr double kTilesBytes = 40.0;      // tiles: x, y, weight, source, with padding
constexpr double kUniformDrawBytes = 24;  // three uniforms per sample, while drawing
constexpr double kCandidateModelBytes = 16.0;
constexpr double kCandidateRunBytes = 72.0;  // the scratch's nine arrays and heap
constexpr double kRobotRunBytes = 8.0 * 64;  // state, scratch and index per robot
constexpr double kThreatRunBytes = 8.0 * 6;
constexpr double kRunBaseBytes = 64.0 * 1024;
// The nominal path: x, y and the goal per robot and iteration, H and the error per iteration.
constexpr double kNominalRobotBytes = 4 * 8;
constexpr double kNominalRowBytes = 2 * 8;
// A vertex of the bound: the compiled polygon's arrays (vertices, normals, offsets) and, on a
// run, an ORCA line for each edge of the bound. A static polygon's vertex also has the model's
// copy of the scenario and the copies compiling it makes (128 bytes measured at 1e5 vertices).
constexpr double kVertexModelBytes = 8.0 * 8;
constexpr double kStaticVertexBytes = 8.0 * 20;
constexpr double kBoundEdgeRunBytes = 8.0 * 12;
// An obstacle track (per obstacle, or per robot and obstacle): estimate, observation and
// the Kalman filter's five terms, besides its window of positions.
constexpr double kTrackBytes = 8.0 * 11;
// A trace row: the binary columns, then the CSV text (about 25 characters a field).
constexpr double kTraceRobotBytes = 4 * 8 + 1 + 5 * 25.0;
constexpr double kTraceObstacleBytes = 4 * 8 + 1 + 5 * 25.0;
constexpr double kTraceRowBytes = 4 + 2 * 8 + 3 * 25.0;

uint64_t ToBytes(double bytes) {
  if (!(bytes < 1.8e19)) return UINT64_MAX;
  return static_cast<uint64_t>(std::ceil(bytes));
}

// Upper estimate of the grid centres inside the bound: the bounding box's cells times the
// polygon's share of it, plus a row and a column of cells cut by its edges.
double GridSampleCount(const Scenario& s) {
  const double cells_x = s.samples.grid_cells[0];
  const double cells_y = s.samples.grid_cells[1];
  double min_x = s.bound[0][0], max_x = min_x, min_y = s.bound[0][1], max_y = min_y;
  double twice_area = 0.0;
  for (size_t v = 0; v < s.bound.size(); ++v) {
    const Vec2& a = s.bound[v];
    const Vec2& b = s.bound[(v + 1) % s.bound.size()];
    min_x = std::min(min_x, a[0]);
    max_x = std::max(max_x, a[0]);
    min_y = std::min(min_y, a[1]);
    max_y = std::max(max_y, a[1]);
    twice_area += a[0] * b[1] - b[0] * a[1];
  }
  const double box = (max_x - min_x) * (max_y - min_y);
  const double share = box > 0 ? std::min(1.0, std::abs(twice_area) / 2 / box) : 1.0;
  return std::min(cells_x * cells_y, cells_x * cells_y * share + 2 * (cells_x + cells_y));
}

bool DensityDrifts(const Scenario& s) {
  for (const DensityComponent& d : s.density) {
    if (d.mean_velocity != Vec2{0.0, 0.0}) return true;
  }
  return false;
}

struct Terms {
  MemoryEstimate estimate;
  void Add(uint64_t MemoryEstimate::*part, const char* field, double bytes) {
    const uint64_t b = ToBytes(bytes);
    estimate.*part = estimate.*part > UINT64_MAX - b ? UINT64_MAX : estimate.*part + b;
    if (b > estimate.dominant_bytes) {
      estimate.dominant_bytes = b;
      estimate.dominant = field;
    }
  }
};

std::string FormatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

}  // namespace

MemoryEstimate EstimateMemory(const Scenario& s, bool trace) {
  Terms t;
  const double robots = static_cast<double>(s.robots.starts.size());
  const double obstacles = static_cast<double>(s.obstacles.size());
  const PartitionRoute route = s.samples.partition;
  const bool may_tile = route == PartitionRoute::kAuto || route == PartitionRoute::kRobotIndex;
  const bool drifts = DensityDrifts(s);
  if (s.samples.kind == SampleKind::kGrid) {
    const double cells = static_cast<double>(s.samples.grid_cells[0]) * s.samples.grid_cells[1];
    const double n = GridSampleCount(s);
    const bool may_walk =
        !drifts && (route == PartitionRoute::kAuto || route == PartitionRoute::kGridRows);
    t.Add(&MemoryEstimate::shared, "samples.grid_cells",
          kGridCellBytes * cells + kSampleBytes * n + (may_walk ? kRowsBytes * n : 0.0) +
              (may_tile ? kTilesBytes * n : 0.0));
    if (drifts) {
      t.Add(&MemoryEstimate::per_run, "samples.grid_cells",
            8.0 * n + (may_tile ? kTilesBytes * n : 0.0));
    }
  } else {
    const double n = s.samples.uniform_count;
    t.Add(&MemoryEstimate::per_run, "samples.uniform_count",
          (kUniformDrawBytes + kSampleBytes + (may_tile ? kTilesBytes : 0.0)) * n);
  }
  const double candidates =
      2.0 + static_cast<double>(s.avoidance.speeds) * static_cast<double>(s.avoidance.headings);
  t.Add(&MemoryEstimate::shared, "avoidance.speeds", kCandidateModelBytes * candidates);
  t.Add(&MemoryEstimate::per_run, "avoidance.speeds", kCandidateRunBytes * candidates);
  const double history =
      s.sensing.velocity_estimator == VelocityEstimator::kLeastSquares ? s.sensing.window : 2;
  const double tracks =
      obstacles * (s.sensing.obstacle_observation == ObstacleObservation::kPerRobot ? robots : 1);
  t.Add(&MemoryEstimate::per_run, "sensing.window", (16.0 * history + kTrackBytes) * tracks);
  double static_vertices = 0.0;
  for (const StaticObstacleDef& o : s.static_obstacles) {
    static_vertices += 1.0 + static_cast<double>(o.vertices.size());
  }
  t.Add(&MemoryEstimate::shared, "static_obstacles",
        kStaticVertexBytes * static_vertices +
            (s.samples.kind == SampleKind::kGrid && !s.static_obstacles.empty()
                 ? 4.0 * GridSampleCount(s)
                 : 0.0));
  const double bound_vertices = static_cast<double>(s.bound.size());
  t.Add(&MemoryEstimate::shared, "bound", kVertexModelBytes * bound_vertices);
  t.Add(&MemoryEstimate::per_run, "bound", kBoundEdgeRunBytes * bound_vertices);
  t.Add(&MemoryEstimate::per_run, "robots.starts",
        kRunBaseBytes + kRobotRunBytes * robots + kThreatRunBytes * (robots + obstacles));
  if (trace) {
    const double rows = static_cast<double>(s.iterations) + 1;
    t.Add(&MemoryEstimate::per_run, "iterations",
          rows * (kTraceRowBytes + kTraceRobotBytes * robots + kTraceObstacleBytes * obstacles));
  }
  return t.estimate;
}

uint64_t NominalPathBytes(const Scenario& s) {
  const double columns = static_cast<double>(s.iterations) + 1;
  const double entries = static_cast<double>(s.robots.starts.size()) * columns;
  if (s.task.kind != TaskKind::kCoverage || s.samples.kind != SampleKind::kGrid ||
      entries > static_cast<double>(kNominalPathMaxEntries)) {
    return 0;
  }
  return ToBytes(kNominalRobotBytes * entries + kNominalRowBytes * columns);
}

uint64_t EstimateBytes(const Scenario& scenario, bool trace) {
  const MemoryEstimate e = EstimateMemory(scenario, trace);
  return e.shared > UINT64_MAX - e.per_run ? UINT64_MAX : e.shared + e.per_run;
}

namespace {

// What one observation of a least-squares window costs in the fit of each iteration, in
// sample-robot pairs (both slopes: about 8 ns against the fused kernel's 0.17 ns a pair).
constexpr double kFittedEntryWork = 50.0;

struct Work {
  double total = 0.0;
  // Per iteration:
  double partition = 0.0;
  double avoidance = 0.0;  // against the robots and the moving obstacles
  double statics = 0.0;    // against the static obstacles, a polygon by its edges
  double sensing = 0.0;    // the velocity estimates: a least-squares fit runs over its window
  double PerIteration() const { return partition + avoidance + statics + sensing; }
};

Work WorkOf(const Scenario& s) {
  const double robots = static_cast<double>(s.robots.starts.size());
  const double obstacles = static_cast<double>(s.obstacles.size());
  const double samples =
      s.samples.kind == SampleKind::kGrid ? GridSampleCount(s) : s.samples.uniform_count;
  const double candidates =
      2.0 + static_cast<double>(s.avoidance.speeds) * static_cast<double>(s.avoidance.headings);
  double static_parts = 0.0;
  for (const StaticObstacleDef& o : s.static_obstacles) {
    static_parts += 1.0 + static_cast<double>(o.vertices.size());
  }
  const double tracks =
      obstacles * (s.sensing.obstacle_observation == ObstacleObservation::kPerRobot ? robots : 1);
  const double fitted =
      s.sensing.velocity_estimator == VelocityEstimator::kLeastSquares
          ? std::min(static_cast<double>(s.sensing.window), static_cast<double>(s.iterations) + 1)
          : 1.0;
  Work w;
  w.partition = samples * robots;
  w.avoidance = robots * candidates * (robots + obstacles);
  w.statics = robots * candidates * static_parts;
  w.sensing = kFittedEntryWork * tracks * fitted;
  w.total = samples + static_cast<double>(s.iterations) * w.PerIteration();
  return w;
}

}  // namespace

double EstimateWork(const Scenario& scenario) { return WorkOf(scenario).total; }

std::string FormatBytes(uint64_t bytes) {
  static const char* const kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double value = static_cast<double>(bytes);
  int unit = 0;
  while (value >= 1024.0 && unit < 6) {
    value /= 1024.0;
    ++unit;
  }
  char buffer[32];
  if (unit == 0) {
    std::snprintf(buffer, sizeof buffer, "%llu B", static_cast<unsigned long long>(bytes));
  } else {
    std::snprintf(buffer, sizeof buffer, value < 10 ? "%.1f %s" : "%.0f %s", value, kUnits[unit]);
  }
  return buffer;
}

namespace {

std::optional<Problem> CheckTotal(uint64_t total, const MemoryEstimate& e, int concurrent,
                                  const ResourceLimits& limits, uint64_t paths = 0) {
  if (limits.memory_bytes == kUnlimitedMemory || total <= limits.memory_bytes) return std::nullopt;
  std::string found = "about " + FormatBytes(total) + " (" + e.dominant + ": " +
                      FormatBytes(e.dominant_bytes) +
                      (concurrent > 1 ? ", per run " + FormatBytes(e.per_run) + " x " +
                                            std::to_string(concurrent) + " runs at once"
                                      : std::string()) +
                      (paths > 0 ? ", nominal paths " + FormatBytes(paths) : std::string()) + ")";
  return Problem{e.dominant,
                 "a scenario whose runs fit in the memory limit of " +
                     FormatBytes(limits.memory_bytes) + " (--memory-limit BYTES|unlimited)",
                 found};
}

std::optional<Problem> CheckWork(const Scenario& s, const ResourceLimits& limits) {
  const Work w = WorkOf(s);
  if (w.total <= limits.work_per_run) return std::nullopt;
  const bool samples = s.samples.kind == SampleKind::kGrid;
  // The field of the largest term, unless the iterations alone are beyond reason.
  const std::pair<double, const char*> terms[] = {
      {w.partition, samples ? "samples.grid_cells" : "samples.uniform_count"},
      {w.avoidance, "avoidance.speeds"},
      {w.statics, "static_obstacles"},
      {w.sensing, "sensing.window"}};
  const char* field =
      s.iterations > 1000000
          ? "iterations"
          : std::max_element(std::begin(terms), std::end(terms), [](const auto& a, const auto& b) {
              return a.first < b.first;
            })->second;
  return Problem{field,
                 "a run of at most " + FormatNumber(limits.work_per_run) +
                     " operations (iterations x (samples x robots + candidates x robots x "
                     "(threats + static obstacles' edges) + 50 x tracks x sensing.window))",
                 "about " + FormatNumber(w.total) + " operations (" + std::to_string(s.iterations) +
                     " iterations x " + FormatNumber(w.PerIteration()) + ")"};
}

}  // namespace

std::optional<Problem> CheckResources(const Scenario& s, bool trace, int concurrent,
                                      const ResourceLimits& limits) {
  if (std::optional<Problem> p = CheckWork(s, limits)) return p;
  const MemoryEstimate e = EstimateMemory(s, trace);
  const double total =
      static_cast<double>(e.shared) +
      static_cast<double>(std::max(concurrent, 1)) * static_cast<double>(e.per_run);
  return CheckTotal(ToBytes(total), e, std::max(concurrent, 1), limits);
}

std::optional<StudyResourceProblem> CheckStudyResources(const Study& study, int threads,
                                                        const ResourceLimits& limits) {
  const size_t jobs = JobCount(study);
  const int concurrent = static_cast<int>(std::min<size_t>(std::max(threads, 1), jobs));
  double shared = 0.0;
  double per_run = 0.0;
  size_t costliest = 0;
  // The nominal paths (engine/nominal_path.h): a sweep keeps one per model of more than one
  // seed while that model's runs are in flight; the jobs run in order, model by model, so at
  // most one model per run in flight holds one, and the run computing a path holds a second
  // run's state meanwhile.
  const size_t models = study.points.size() * study.algorithms.size();
  const double holders = static_cast<double>(std::min<size_t>(concurrent, models));
  double path = 0.0;
  std::vector<size_t> firsts;  // points whose samples are not an earlier point's
  for (size_t p = 0; p < study.points.size(); ++p) {
    const Scenario& s = study.points[p].scenario;
    if (std::optional<Problem> problem = CheckWork(s, limits)) {
      return StudyResourceProblem{p, *problem};
    }
    const MemoryEstimate e = EstimateMemory(s, false);
    bool seen = false;
    for (size_t f : firsts) seen = seen || SameSamples(study.points[f].scenario, s);
    // The candidate set is each model's own; the samples are shared by the points' models.
    const double candidates =
        kCandidateModelBytes *
        (2.0 + static_cast<double>(s.avoidance.speeds) * static_cast<double>(s.avoidance.headings));
    shared += static_cast<double>(study.algorithms.size()) * candidates;
    if (!seen) {
      firsts.push_back(p);
      shared += static_cast<double>(e.shared) - candidates;
    }
    if (static_cast<double>(e.per_run) > per_run) {
      per_run = static_cast<double>(e.per_run);
      costliest = p;
    }
    if (study.seed_count > 1) path = std::max(path, static_cast<double>(NominalPathBytes(s)));
    const double paths = path * holders;
    const uint64_t total =
        ToBytes(shared + per_run * concurrent + paths + (path > 0 ? per_run : 0.0));
    if (limits.memory_bytes != kUnlimitedMemory && total > limits.memory_bytes) {
      // Name the point that tipped it over, or the costliest run when that is what grew.
      const bool runs_grew = costliest == p || seen;
      const size_t named = runs_grew ? costliest : p;
      const MemoryEstimate whole = EstimateMemory(study.points[named].scenario, false);
      std::optional<Problem> problem = CheckTotal(total, whole, concurrent, limits, ToBytes(paths));
      return StudyResourceProblem{named, *problem};
    }
  }
  return std::nullopt;
}

}  // namespace mrcov::engine
