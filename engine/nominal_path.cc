#include "engine/nominal_path.h"

#include "engine/model.h"
#include "engine/state.h"
#include "engine/step.h"

namespace mrcov::engine {
namespace {

void Record(const State& state, NominalPath& path) {
  path.x.col(state.k) = state.x;
  path.y.col(state.k) = state.y;
  path.goal_x.col(state.k) = state.goal_x;
  path.goal_y.col(state.k) = state.goal_y;
  path.objective[state.k] = state.objective;
  path.position_error[state.k] = state.position_error;
}

}  // namespace

bool NominalPathApplies(const Model& model) {
  // Noisy starts make every seed's path its own.
  return !model.navigation && model.start_noise == 0.0 && model.sample_kind == SampleKind::kGrid &&
         model.n_robots * (Eigen::Index{model.iterations} + 1) <= kNominalPathMaxEntries;
}

NominalPath ComputeNominalPath(const Model& model) {
  Model without_avoidance = model;
  without_avoidance.avoidance = AvoidanceMethod::kNone;
  without_avoidance.nominal_path.reset();  // the path is what this run computes
  const Eigen::Index n = model.n_robots;
  const Eigen::Index columns = Eigen::Index{model.iterations} + 1;
  NominalPath path;
  for (Eigen::ArrayXXd* a : {&path.x, &path.y, &path.goal_x, &path.goal_y}) a->resize(n, columns);
  path.objective.resize(columns);
  path.position_error.resize(columns);
  State state = MakeState(without_avoidance, 0);
  Scratch scratch = MakeScratch(without_avoidance);
  Sense(without_avoidance, state);
  PartitionAndGoals(without_avoidance, state, scratch);
  Record(state, path);
  for (int k = 0; k < model.iterations; ++k) {
    Step(without_avoidance, state, scratch);
    Record(state, path);
  }
  return path;
}

std::shared_ptr<const NominalPath> NominalPathCache::Get(const Model& model) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!path_) path_ = std::make_shared<const NominalPath>(ComputeNominalPath(model));
  return path_;
}

void NominalPathCache::Release() {
  const std::lock_guard<std::mutex> lock(mutex_);
  path_.reset();
}

}  // namespace mrcov::engine
