#pragma once
// The nominal path of a model: the robots' positions and partitions, k = 0..K, of the run in
// which avoidance never changes u*. Nothing else about a run moves the robots: u* and patrol
// depend on the robots alone and on whether the obstacles' nominal paths are in the bound,
// never on the obstacles' noise or the sensing. (An obstacle whose motion model can leave the
// bound at a time its noise or the robots decide, as a random walk or a pursuer that stops at
// the bound, makes patrol depend on that too. Results stay right: a run takes a partition from
// the path only while its x(k) is bit for bit the path's, and the partition is a pure function
// of x(k).) So every run of the model, whatever its seed,
// follows this path until the first step at which avoidance overrides some u*; the `existing`
// algorithm, without avoidance, follows it all the way. A run on grid samples (the model's own)
// takes the partition of x(k) from here while its x(k) is bit for bit the path's, which gives
// exactly the goals, objective and position error it would compute: the partition is a pure
// function of x(k), k and the model.

#include <Eigen/Core>
#include <memory>
#include <mutex>

namespace mrcov::engine {

struct Model;

struct NominalPath {
  Eigen::ArrayXXd x;              // (n_robots, K + 1) x_i(k), column k
  Eigen::ArrayXXd y;              // (n_robots, K + 1)
  Eigen::ArrayXXd goal_x;         // (n_robots, K + 1) C_i of the partition of x(k)
  Eigen::ArrayXXd goal_y;         // (n_robots, K + 1)
  Eigen::ArrayXd objective;       // (K + 1)
  Eigen::ArrayXd position_error;  // (K + 1)
};

// Paths longer than this (n_robots x (K + 1) positions) are not kept: 4 doubles each, 32 MB.
inline constexpr Eigen::Index kNominalPathMaxEntries = 1 << 20;

// Whether runs of `model` can take their partitions from its nominal path: grid samples (the
// same for every run) and a path within kNominalPathMaxEntries.
bool NominalPathApplies(const Model& model);

// The nominal path of one model, computed by the first run that asks for it and shared by the
// runs of every thread. Release() drops the cache's hold on it (the runs that hold it keep it),
// for when no run of the model is left; a later Get() computes it again.
class NominalPathCache {
 public:
  std::shared_ptr<const NominalPath> Get(const Model& model);
  void Release();

 private:
  std::mutex mutex_;
  std::shared_ptr<const NominalPath> path_;
};

// Computes the nominal path of `model` (one run without avoidance).
NominalPath ComputeNominalPath(const Model& model);

}  // namespace mrcov::engine
