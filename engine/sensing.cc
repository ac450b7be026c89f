#include "engine/sensing.h"

#include <algorithm>

#include "engine/rng.h"
#include "engine/velocity_kalman.h"

namespace mrcov::engine {
namespace {

// Least-squares slope of the last `count` observations against time (one per dt).
double FittedSlope(const Eigen::ArrayXXd& history, Eigen::Index obstacle, int newest, int count,
                   double dt) {
  const int length = static_cast<int>(history.rows());
  const double mean_t = 0.5 * (count - 1);
  double mean_p = 0.0;
  for (int j = 0; j < count; ++j) mean_p += history((newest - j + length) % length, obstacle);
  mean_p /= count;
  double numerator = 0.0;
  double denominator = 0.0;
  for (int j = 0; j < count; ++j) {
    const double t = (count - 1 - j) - mean_t;  // the newest observation is the latest time
    numerator += t * (history((newest - j + length) % length, obstacle) - mean_p);
    denominator += t * t;
  }
  return numerator / (denominator * dt);
}

// Component c of the observation noise of `observer` (a robot, or kSharedObserver) on obstacle
// o at this iteration: 0 and 1 the position's x and y, 2 and 3 the velocity's.
double ObservationNormal(const State& state, uint64_t observer, Eigen::Index o, uint64_t c) {
  return CounterNormal(state.seed, Stream::kObstacleObservation, static_cast<uint64_t>(state.k),
                       observer, static_cast<uint64_t>(o), c);
}

}  // namespace

Sight SightOf(const Model& model, const State& state, Eigen::Index i) {
  Sight sight;
  sight.range2 = model.sensing_range * model.sensing_range;
  sight.limited_field_of_view = model.limited_field_of_view;
  if (sight.limited_field_of_view) {
    sight.heading_x = std::cos(state.heading[i]);
    sight.heading_y = std::sin(state.heading[i]);
    sight.cos_half = model.cos_half_field_of_view;
  }
  return sight;
}

bool SeesActiveObstacle(const Model& model, const State& state, Eigen::Index i) {
  const Sight sight = SightOf(model, state, i);
  for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
    if (state.obstacle_active[o] &&
        sight.Sees(state.obstacle_x[o] - state.x[i], state.obstacle_y[o] - state.y[i])) {
      return true;
    }
  }
  return false;
}

void ObservePerRobot(const Model& model, State& state, int newest) {
  const Eigen::Index m = model.n_obstacles;
  const double noise = model.observation_noise;
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    const uint64_t observer = model.observer_word[static_cast<size_t>(i)];
    for (Eigen::Index o = 0; o < m; ++o) {
      double ox = state.obstacle_x[o];
      double oy = state.obstacle_y[o];
      if (noise > 0.0) {
        ox += noise * ObservationNormal(state, observer, o, 0);
        oy += noise * ObservationNormal(state, observer, o, 1);
      }
      const Eigen::Index t = i * m + o;
      state.history_x(newest, t) = ox;
      state.history_y(newest, t) = oy;
      state.observed_x[t] = ox;
      state.observed_y[t] = oy;
    }
  }
}

void EstimateVelocity(const Model& model, State& state, Eigen::Index t, int newest,
                      int observations) {
  const int length = model.history_length;
  const int count = std::min(observations, length);
  double vx = 0.0;
  double vy = 0.0;
  if (count >= 2) {
    switch (model.velocity_estimator) {
      case VelocityEstimator::kFiniteDifference: {
        const int previous = (newest - 1 + length) % length;
        vx = (state.history_x(newest, t) - state.history_x(previous, t)) / model.dt;
        vy = (state.history_y(newest, t) - state.history_y(previous, t)) / model.dt;
        break;
      }
      case VelocityEstimator::kLeastSquares:
        vx = FittedSlope(state.history_x, t, newest, count, model.dt);
        vy = FittedSlope(state.history_y, t, newest, count, model.dt);
        break;
      case VelocityEstimator::kKalman: {
        KalmanTracks& kalman = state.kalman;
        const double r = model.kalman_measurement_variance;
        if (observations == 2) {
          const int previous = (newest - 1 + length) % length;
          KalmanStart(kalman, t, state.history_x(previous, t), state.history_y(previous, t),
                      state.history_x(newest, t), state.history_y(newest, t), r, model.dt);
        } else {
          KalmanUpdate(kalman, t, state.history_x(newest, t), state.history_y(newest, t),
                       model.kalman_process_noise, r, model.dt);
        }
        vx = kalman.velocity_x[t];
        vy = kalman.velocity_y[t];
        break;
      }
    }
  }
  if (model.obstacle_velocity_noise > 0.0) {
    const Eigen::Index m = model.n_obstacles;
    const bool shared = model.obstacle_observation == ObstacleObservation::kShared;
    const uint64_t observer =
        shared ? kSharedObserver : model.observer_word[static_cast<size_t>(t / m)];
    const Eigen::Index o = shared ? t : t % m;
    vx += model.obstacle_velocity_noise * ObservationNormal(state, observer, o, 2);
    vy += model.obstacle_velocity_noise * ObservationNormal(state, observer, o, 3);
  }
  state.estimated_velocity_x[t] = vx;
  state.estimated_velocity_y[t] = vy;
}

}  // namespace mrcov::engine
