#include "engine/robot_grid.h"

#include <algorithm>
#include <cstring>

namespace mrcov::engine {
namespace {

// Whether the grid was built over exactly these positions: its copies of the points are the
// inputs bit for bit.
bool Holds(const kernels::RobotIndex& index, const Eigen::ArrayXd& x, const Eigen::ArrayXd& y) {
  const Eigen::Index n = x.size();
  if (index.n_points != n || index.x.size() < n) return false;
  const auto bytes = static_cast<size_t>(n) * sizeof(double);
  return std::memcmp(index.x.data(), x.data(), bytes) == 0 &&
         std::memcmp(index.y.data(), y.data(), bytes) == 0;
}

}  // namespace

double ContactSearch(const Model& model) {
  const double reach = 2.0 * model.robot_radius[0];
  return std::max(2.0 * reach, (reach + 2.0 * model.speed_max * model.dt) * (1.0 + 1e-9));
}

const kernels::RobotIndex& IndexRobots(const Model& model, const State& state, Scratch& scratch) {
  if (!Holds(scratch.robot_index, state.x, state.y)) {
    scratch.robot_index.Build(state.x, state.y, ContactSearch(model));
  }
  return scratch.robot_index;
}

}  // namespace mrcov::engine
