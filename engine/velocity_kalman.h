#pragma once
// The constant-velocity Kalman filter of sensing.velocity_estimator "kalman" (docs/model.md,
// section 10): per track and axis a state (position, velocity), measured by the observed
// position. Both axes share the model and the measurement noise, so they share the covariance.

#include <Eigen/Core>

namespace mrcov::engine {

struct KalmanTracks {
  Eigen::ArrayXd position_x;  // (n_tracks) filtered position
  Eigen::ArrayXd position_y;  // (n_tracks)
  Eigen::ArrayXd velocity_x;  // (n_tracks) filtered velocity
  Eigen::ArrayXd velocity_y;  // (n_tracks)
  // The covariance [[pp, pv], [pv, vv]] of either axis.
  Eigen::ArrayXd pp;  // (n_tracks)
  Eigen::ArrayXd pv;  // (n_tracks)
  Eigen::ArrayXd vv;  // (n_tracks)

  void Resize(Eigen::Index tracks);
};

// Starts track t from its first two observations z0 (one dt earlier) and z1: the position z1,
// the velocity their difference over dt, with the covariance of that two-point estimate under
// measurement variance r.
void KalmanStart(KalmanTracks& tracks, Eigen::Index t, double z0x, double z0y, double z1x,
                 double z1y, double r, double dt);

// One predict-and-update of track t with the observation z: white acceleration of standard
// deviation q over dt, measurement variance r.
void KalmanUpdate(KalmanTracks& tracks, Eigen::Index t, double zx, double zy, double q, double r,
                  double dt);

}  // namespace mrcov::engine
