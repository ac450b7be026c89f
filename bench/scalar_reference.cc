#include "bench/scalar_reference.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace mrcov::scalar_reference {
namespace {

template <typename T>
int Nearest(T qx, T qy, const T* robot_x, const T* robot_y, Eigen::Index n_robots, T& best_d2) {
  int best = 0;
  best_d2 = std::numeric_limits<T>::infinity();
  for (Eigen::Index i = 0; i < n_robots; ++i) {
    const T dx = qx - robot_x[i];
    const T dy = qy - robot_y[i];
    const T d2 = dx * dx + dy * dy;
    if (d2 < best_d2) {
      best_d2 = d2;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace

void EvaluateDensity(const kernels::GaussianMixture& mixture,
                     const Eigen::Ref<const Eigen::ArrayXd>& x,
                     const Eigen::Ref<const Eigen::ArrayXd>& y,
                     Eigen::Ref<Eigen::ArrayXd> density) {
  for (Eigen::Index s = 0; s < x.size(); ++s) {
    double phi = 0.0;
    for (Eigen::Index c = 0; c < mixture.weight.size(); ++c) {
      const double sx = mixture.sigma_x[c];
      const double sy = mixture.sigma_y[c];
      const double rho = mixture.rho[c];
      const double dx = (x[s] - mixture.mean_x[c]) / sx;
      const double dy = (y[s] - mixture.mean_y[c]) / sy;
      const double q = (dx * dx - 2.0 * rho * dx * dy + dy * dy) / (1.0 - rho * rho);
      phi += mixture.weight[c] / (2.0 * std::numbers::pi * sx * sy * std::sqrt(1.0 - rho * rho)) *
             std::exp(-0.5 * q);
    }
    density[s] = phi;
  }
}

void AssignNearest(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                   const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                   const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                   const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                   Eigen::Ref<Eigen::ArrayXi> owner) {
  double d2 = 0.0;
  for (Eigen::Index s = 0; s < sample_x.size(); ++s) {
    owner[s] =
        Nearest(sample_x[s], sample_y[s], robot_x.data(), robot_y.data(), robot_x.size(), d2);
  }
}

void AssignNearestF32(const Eigen::Ref<const Eigen::ArrayXf>& sample_x,
                      const Eigen::Ref<const Eigen::ArrayXf>& sample_y,
                      const Eigen::Ref<const Eigen::ArrayXf>& robot_x,
                      const Eigen::Ref<const Eigen::ArrayXf>& robot_y,
                      Eigen::Ref<Eigen::ArrayXi> owner) {
  float d2 = 0.0f;
  for (Eigen::Index s = 0; s < sample_x.size(); ++s) {
    owner[s] =
        Nearest(sample_x[s], sample_y[s], robot_x.data(), robot_y.data(), robot_x.size(), d2);
  }
}

double AssignAndAccumulate(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                           const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                           const Eigen::Ref<const Eigen::ArrayXd>& sample_weight,
                           const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                           const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                           kernels::CellMomentsRef cells) {
  cells.mass.setZero();
  cells.moment_x.setZero();
  cells.moment_y.setZero();
  double objective = 0.0;
  for (Eigen::Index s = 0; s < sample_x.size(); ++s) {
    double d2 = 0.0;
    const int i =
        Nearest(sample_x[s], sample_y[s], robot_x.data(), robot_y.data(), robot_x.size(), d2);
    const double w = sample_weight[s];
    cells.mass[i] += w;
    cells.moment_x[i] += w * sample_x[s];
    cells.moment_y[i] += w * sample_y[s];
    objective += w * d2;
  }
  return objective;
}

double AssignAndAccumulateF32(const Eigen::Ref<const Eigen::ArrayXf>& sample_x,
                              const Eigen::Ref<const Eigen::ArrayXf>& sample_y,
                              const Eigen::Ref<const Eigen::ArrayXf>& sample_weight,
                              const Eigen::Ref<const Eigen::ArrayXf>& robot_x,
                              const Eigen::Ref<const Eigen::ArrayXf>& robot_y,
                              kernels::CellMomentsRef cells) {
  cells.mass.setZero();
  cells.moment_x.setZero();
  cells.moment_y.setZero();
  double objective = 0.0;
  for (Eigen::Index s = 0; s < sample_x.size(); ++s) {
    float d2 = 0.0f;
    const int i =
        Nearest(sample_x[s], sample_y[s], robot_x.data(), robot_y.data(), robot_x.size(), d2);
    const double w = sample_weight[s];
    cells.mass[i] += w;
    cells.moment_x[i] += w * static_cast<double>(sample_x[s]);
    cells.moment_y[i] += w * static_cast<double>(sample_y[s]);
    objective += w * static_cast<double>(d2);
  }
  return objective;
}

double Objective(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                 const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                 const Eigen::Ref<const Eigen::ArrayXd>& sample_weight,
                 const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                 const Eigen::Ref<const Eigen::ArrayXd>& robot_y) {
  double objective = 0.0;
  for (Eigen::Index s = 0; s < sample_x.size(); ++s) {
    double d2 = 0.0;
    Nearest(sample_x[s], sample_y[s], robot_x.data(), robot_y.data(), robot_x.size(), d2);
    objective += sample_weight[s] * d2;
  }
  return objective;
}

void ScoreCandidates(const Eigen::Ref<const Eigen::ArrayXd>& candidate_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& candidate_y,
                     const kernels::ThreatsRef& threats, double t_lim,
                     kernels::CandidateScoresRef scores) {
  const double inf = std::numeric_limits<double>::infinity();
  for (Eigen::Index c = 0; c < candidate_x.size(); ++c) {
    scores.free[c] = true;
    scores.gap[c] = inf;
    scores.first_contact[c] = inf;
    for (Eigen::Index b = 0; b < threats.rel_x.size(); ++b) {
      // Relative position p and relative velocity w = v_B - u.
      const double px = threats.rel_x[b];
      const double py = threats.rel_y[b];
      const double wx = threats.vel_x[b] - candidate_x[c];
      const double wy = threats.vel_y[b] - candidate_y[c];
      const double r = threats.radius[b];
      const double ww = wx * wx + wy * wy;
      const double pw = px * wx + py * wy;
      const double pp = px * px + py * py;
      // Time of closest approach, clamped to [0, t_lim], and the distance then (eq. 3.21).
      double t_min = ww > 0.0 ? -pw / ww : 0.0;
      if (t_min < 0.0) t_min = 0.0;
      if (t_min > t_lim) t_min = t_lim;
      const double cx = px + t_min * wx;
      const double cy = py + t_min * wy;
      const double d = std::sqrt(cx * cx + cy * cy);
      if (d - r < scores.gap[c]) scores.gap[c] = d - r;
      const bool clear = pp < r * r ? pw > 0.0 : d >= r;
      if (clear) continue;
      scores.free[c] = false;
      // First contact: the smaller root of ww t^2 + 2 pw t + (pp - r^2) = 0, or 0 if touching.
      double t_contact = 0.0;
      if (pp - r * r > 0.0) {
        const double disc = pw * pw - ww * (pp - r * r);
        t_contact = (-pw - std::sqrt(disc > 0.0 ? disc : 0.0)) / ww;
      }
      if (t_contact < scores.first_contact[c]) scores.first_contact[c] = t_contact;
    }
  }
}

Eigen::Index ChooseCandidate(const Eigen::Ref<const Eigen::ArrayXd>& candidate_x,
                             const Eigen::Ref<const Eigen::ArrayXd>& candidate_y,
                             double preferred_x, double preferred_y,
                             const kernels::CandidateScoresRef& scores) {
  Eigen::Index best = -1;
  double best_d2 = 0.0;
  for (Eigen::Index c = 0; c < candidate_x.size(); ++c) {
    if (!scores.free[c]) continue;
    const double dx = candidate_x[c] - preferred_x;
    const double dy = candidate_y[c] - preferred_y;
    const double d2 = dx * dx + dy * dy;
    if (best < 0 || d2 < best_d2) {
      best = c;
      best_d2 = d2;
    }
  }
  if (best >= 0) return best;
  best = 0;
  for (Eigen::Index c = 1; c < candidate_x.size(); ++c) {
    const double t = scores.first_contact[c];
    const double t_best = scores.first_contact[best];
    if (t > t_best || (t == t_best && scores.gap[c] > scores.gap[best])) best = c;
  }
  return best;
}

}  // namespace mrcov::scalar_reference
