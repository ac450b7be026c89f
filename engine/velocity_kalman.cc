#include "engine/velocity_kalman.h"

namespace mrcov::engine {

void KalmanTracks::Resize(Eigen::Index tracks) {
  for (Eigen::ArrayXd* a : {&position_x, &position_y, &velocity_x, &velocity_y, &pp, &pv, &vv}) {
    a->setZero(tracks);
  }
}

void KalmanStart(KalmanTracks& tracks, Eigen::Index t, double z0x, double z0y, double z1x,
                 double z1y, double r, double dt) {
  tracks.position_x[t] = z1x;
  tracks.position_y[t] = z1y;
  tracks.velocity_x[t] = (z1x - z0x) / dt;
  tracks.velocity_y[t] = (z1y - z0y) / dt;
  // p = z1 and v = (z1 - z0) / dt with independent measurement errors of variance r.
  tracks.pp[t] = r;
  tracks.pv[t] = r / dt;
  tracks.vv[t] = 2.0 * r / (dt * dt);
}

void KalmanUpdate(KalmanTracks& tracks, Eigen::Index t, double zx, double zy, double q, double r,
                  double dt) {
  // Predict: x' = F x, P' = F P F^T + Q with F = [[1, dt], [0, 1]] and the discrete white
  // acceleration noise Q = q^2 [[dt^4 / 4, dt^3 / 2], [dt^3 / 2, dt^2]].
  const double q2 = q * q;
  const double dt2 = dt * dt;
  const double pp =
      tracks.pp[t] + 2.0 * dt * tracks.pv[t] + dt2 * tracks.vv[t] + q2 * dt2 * dt2 / 4;
  const double pv = tracks.pv[t] + dt * tracks.vv[t] + q2 * dt2 * dt / 2;
  const double vv = tracks.vv[t] + q2 * dt2;
  const double px = tracks.position_x[t] + dt * tracks.velocity_x[t];
  const double py = tracks.position_y[t] + dt * tracks.velocity_y[t];
  // Update with the measured position (H = [1, 0]): gain K = P' H^T / (H P' H^T + r).
  const double s = pp + r;
  const double kp = pp / s;
  const double kv = pv / s;
  const double ix = zx - px;
  const double iy = zy - py;
  tracks.position_x[t] = px + kp * ix;
  tracks.position_y[t] = py + kp * iy;
  tracks.velocity_x[t] += kv * ix;
  tracks.velocity_y[t] += kv * iy;
  // P = (I - K H) P'.
  tracks.pp[t] = (1.0 - kp) * pp;
  tracks.pv[t] = (1.0 - kp) * pv;
  tracks.vv[t] = vv - kv * pv;
}

}  // namespace mrcov::engine
