// Avoidance layer: each method's decision time against the number of neighbours, and ORCA on
// two 1000-agent navigation runs, one thread: a circle (RVO2's Circle example at 1000 agents)
// and a dense swap.
//
// Decision: robot 0 at the centre of `neighbours` robots evenly on a ring of radius 3 moving
// toward it (a crowd every neighbour of which is a threat); engine::Avoid decides for every
// robot, and the time is per robot decision (robot-step). Circle and dense swap: whole
// engine::Steps of the navigation run; counters give the whole step and the avoidance stage
// alone per agent-step, for comparison with RVO2's doStep (neighbour search,
// computeNewVelocity, update).

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "bench/bench_common.h"
#include "engine/model.h"
#include "engine/state.h"
#include "engine/step.h"

namespace mrcov::bench {
namespace {

constexpr engine::AvoidanceMethod kMethods[] = {
    engine::AvoidanceMethod::kVelocityObstacle, engine::AvoidanceMethod::kReciprocal,
    engine::AvoidanceMethod::kHybridReciprocal, engine::AvoidanceMethod::kOptimalReciprocal,
    engine::AvoidanceMethod::kArtificialPotentialField};
const char* const kMethodNames[] = {"vo", "rvo", "hrvo", "orca", "apf"};

engine::Scenario Crowd(engine::AvoidanceMethod method, int neighbours) {
  engine::Scenario s;
  s.bound = {{-20, -20}, {-20, 20}, {20, 20}, {20, -20}};
  s.obstacles.clear();
  s.robots.radius = 0.5;
  s.robots.starts = {{0, 0}};
  s.task.kind = engine::TaskKind::kNavigation;
  s.task.goals = {{5, 0}};
  for (int j = 0; j < neighbours; ++j) {
    const double angle = 2.0 * std::numbers::pi * j / neighbours;
    s.robots.starts.push_back({3 * std::cos(angle), 3 * std::sin(angle)});
    s.task.goals.push_back({-3 * std::cos(angle), -3 * std::sin(angle)});
  }
  s.avoidance.method = method;
  s.avoidance.safety_margin = 10;
  s.avoidance.orca.max_neighbors = neighbours;
  return s;
}

void Decision(benchmark::State& bench_state) {
  const auto m = static_cast<size_t>(bench_state.range(0));
  const int neighbours = static_cast<int>(bench_state.range(1));
  const engine::Model model =
      engine::Compile(Crowd(kMethods[m], neighbours), engine::Algorithm::kModified);
  engine::State state = engine::MakeState(model, 1);
  engine::Scratch scratch = engine::MakeScratch(model);
  engine::PartitionAndGoals(model, state, scratch);
  engine::PreferredVelocity(model, state, scratch);
  // Every robot heading for the centre at half speed: each sees all others closing in.
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    state.velocity_x[i] = -0.25 * state.x[i];
    state.velocity_y[i] = -0.25 * state.y[i];
  }
  for (auto _ : bench_state) {
    engine::Avoid(model, state, scratch);
    benchmark::DoNotOptimize(scratch.next_velocity_x.data());
  }
  bench_state.SetLabel(kMethodNames[m]);
  Rate(bench_state, "decisions/s", static_cast<double>(model.n_robots));
  bench_state.counters["seconds_per_decision"] = benchmark::Counter(
      static_cast<double>(model.n_robots),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(Decision)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {1, 2, 5, 10, 20, 50}})
    ->ArgNames({"method", "neighbours"});

// RVO2's agent parameters of its Circle example, radius 1.5 and v_max 2, for 1000 agents going
// to `goals` from `starts` in a bound far enough not to matter.
engine::Scenario OrcaNavigation(double half_side) {
  engine::Scenario s;
  s.bound = {{-half_side, -half_side},
             {-half_side, half_side},
             {half_side, half_side},
             {half_side, -half_side}};
  s.dt = 0.25;
  s.iterations = 5000;  // the circle takes about 4800 steps at the preferred speed
  s.density = {engine::DensityComponent{.mean = {0, 0}, .sigma = {half_side, half_side}}};
  s.samples.grid_cells = {4, 4};
  s.obstacles.clear();
  s.patrol.enabled = false;
  s.robots.radius = 1.5;
  s.robots.speed_max = 2;
  s.robots.starts.clear();
  s.task.kind = engine::TaskKind::kNavigation;
  s.task.preferred_jitter = 1e-4;
  s.avoidance.method = engine::AvoidanceMethod::kOptimalReciprocal;
  s.avoidance.clearance = 0;
  s.avoidance.orca = {
      .neighbor_dist = 15, .max_neighbors = 10, .time_horizon = 10, .time_horizon_obst = 10};
  return s;
}

// RVO2's Circle at 1000 agents: spacing about 3.8 on a circle of radius 600, each agent going to
// the antipodal point.
engine::Scenario Circle1000() {
  constexpr int kAgents = 1000;
  engine::Scenario s = OrcaNavigation(700);
  for (int i = 0; i < kAgents; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / kAgents;
    s.robots.starts.push_back({600 * std::cos(angle), 600 * std::sin(angle)});
    s.task.goals.push_back({-600 * std::cos(angle), -600 * std::sin(angle)});
  }
  return s;
}

// A dense swap of 1000 agents: two blocks of 25 columns by 20 rows, centres 4 apart (a gap of one
// radius between neighbours), 20 apart at the middle, each agent going to its mirror image in
// the other block: the two blocks meet head-on and every agent has its ten nearest neighbours
// within neighborDist for most of the run.
engine::Scenario DenseSwap1000() {
  constexpr int kColumns = 25;
  constexpr int kRows = 20;
  constexpr double kSpacing = 4.0;
  constexpr double kInnerEdge = 10.0;
  engine::Scenario s = OrcaNavigation(400);
  s.iterations = 1000;  // the blocks meet after 10 steps and are still jammed at 1000
  for (double side : {-1.0, 1.0}) {
    for (int c = 0; c < kColumns; ++c) {
      for (int r = 0; r < kRows; ++r) {
        const double x = side * (kInnerEdge + kSpacing * c);
        const double y = kSpacing * (r - 0.5 * (kRows - 1));
        s.robots.starts.push_back({x, y});
        s.task.goals.push_back({-x, y});
      }
    }
  }
  return s;
}

// Whole engine::Steps of a navigation run, restarted when it ends (outside the timing).
void StepsOf(benchmark::State& bench_state, const engine::Scenario& scenario) {
  const engine::Model model = engine::Compile(scenario, engine::Algorithm::kModified);
  engine::State state = engine::MakeState(model, 1);
  engine::Scratch scratch = engine::MakeScratch(model);
  engine::PartitionAndGoals(model, state, scratch);
  engine::StageProfile profile;
  for (auto _ : bench_state) {
    engine::Step(model, state, scratch, &profile);
    if (state.k == model.iterations || state.all_arrived_iteration >= 0) {
      bench_state.PauseTiming();
      state = engine::MakeState(model, 1);
      engine::PartitionAndGoals(model, state, scratch);
      bench_state.ResumeTiming();
    }
  }
  const double agent_steps = static_cast<double>(profile.steps) * model.n_robots;
  Rate(bench_state, "agent-steps/s", static_cast<double>(model.n_robots));
  bench_state.counters["avoid_us_per_agent_step"] =
      1e6 * profile.seconds[static_cast<int>(engine::Stage::kAvoid)] / agent_steps;
  double total = 0.0;
  for (double s : profile.seconds) total += s;
  bench_state.counters["step_us_per_agent_step"] = 1e6 * total / agent_steps;
}

void OrcaCircle1000(benchmark::State& bench_state) { StepsOf(bench_state, Circle1000()); }
BENCHMARK(OrcaCircle1000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void OrcaDenseSwap1000(benchmark::State& bench_state) { StepsOf(bench_state, DenseSwap1000()); }
BENCHMARK(OrcaDenseSwap1000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace mrcov::bench
