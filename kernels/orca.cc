#include "kernels/orca.h"

#include <algorithm>
#include <cmath>

namespace mrcov::kernels {

namespace {

// RVO2's RVO_EPSILON: below this |sin| of the angle between two unit directions, lines count as
// parallel. Kept at RVO2's float-sized value so that the same lines take the same branches.
constexpr double kParallel = 1e-5;

Vec2d operator+(Vec2d a, Vec2d b) { return {a.x + b.x, a.y + b.y}; }
Vec2d operator-(Vec2d a, Vec2d b) { return {a.x - b.x, a.y - b.y}; }
Vec2d operator*(double s, Vec2d a) { return {s * a.x, s * a.y}; }
Vec2d operator/(Vec2d a, double s) { return {a.x / s, a.y / s}; }
double Dot(Vec2d a, Vec2d b) { return a.x * b.x + a.y * b.y; }
double Det(Vec2d a, Vec2d b) { return a.x * b.y - a.y * b.x; }
double Norm(Vec2d a) { return std::sqrt(Dot(a, a)); }
Vec2d Normalized(Vec2d a) { return a / Norm(a); }

// By how much v lies on the forbidden (right) side of the line; <= 0 when permitted.
double Violation(const OrcaLine& line, Vec2d v) { return Det(line.direction, line.point - v); }

// w, the relative velocity seen from the centre of a cut-off circle (|w| = w_length > 0), taken
// onto the circle: u moves it there radially, and the line's direction, w turned clockwise, is
// tangent there with the outside of the circle, the permitted side, on its left.
struct Projection {
  Vec2d direction;
  Vec2d u;
};

Projection OntoCutoffCircle(Vec2d w, double w_length, double cutoff_radius) {
  const Vec2d unit_w = w / w_length;
  return {{unit_w.y, -unit_w.x}, (cutoff_radius - w_length) * unit_w};
}

// RVO2's linearProgram1: the best velocity on line `index` inside the disc and the permitted
// sides of lines [0, index). The line meets the disc in point + t direction for t in
// [-p.d - sqrt(D), -p.d + sqrt(D)], D = (p.d)^2 + r^2 - |p|^2; each earlier line cuts that
// interval at its crossing. False when nothing is left.
bool LinearProgram1(std::span<const OrcaLine> lines, int index, double radius, Vec2d optimum,
                    bool direction_opt, Vec2d& result) {
  const OrcaLine& line = lines[index];
  const double along = Dot(line.point, line.direction);
  const double discriminant = along * along + radius * radius - Dot(line.point, line.point);
  if (discriminant < 0.0) return false;  // the line misses the disc
  const double root = std::sqrt(discriminant);
  double t_left = -along - root;
  double t_right = -along + root;
  for (int i = 0; i < index; ++i) {
    const OrcaLine& other = lines[i];
    const double denominator = Det(line.direction, other.direction);
    const double numerator = Det(other.direction, line.point - other.point);
    if (std::fabs(denominator) <= kParallel) {
      // Parallel: the whole line is on one side of the other.
      if (numerator < 0.0) return false;
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0.0) {
      t_right = std::min(t_right, t);
    } else {
      t_left = std::max(t_left, t);
    }
    if (t_left > t_right) return false;
  }
  if (direction_opt) {
    // The end of the interval furthest along the optimum's direction (ties to the left end).
    const double t = Dot(optimum, line.direction) > 0.0 ? t_right : t_left;
    result = line.point + t * line.direction;
  } else {
    // The point of the interval nearest the optimum.
    const double t = std::clamp(Dot(line.direction, optimum - line.point), t_left, t_right);
    result = line.point + t * line.direction;
  }
  return true;
}

}  // namespace

OrcaLine AgentLine(const AgentPair& pair, double time_horizon, double time_step) {
  const Vec2d rel = pair.rel_position;
  const Vec2d w_rel = pair.velocity_a - pair.velocity_b;
  const double dist_sq = Dot(rel, rel);
  const double radius = pair.combined_radius;
  const double radius_sq = radius * radius;
  OrcaLine line;
  Vec2d u;
  if (dist_sq > radius_sq) {
    // w: from the cut-off centre rel / tau to the relative velocity.
    const double inv_horizon = 1.0 / time_horizon;
    const Vec2d w = w_rel - inv_horizon * rel;
    const double w_length_sq = Dot(w, w);
    const double w_dot_rel = Dot(w, rel);
    // Behind the cut-off centre and inside the angle of the legs seen from it (cos of the angle
    // between w and -rel above radius / |rel|): the cut-off circle is nearest.
    if (w_dot_rel < 0.0 && w_dot_rel * w_dot_rel > radius_sq * w_length_sq) {
      const Projection p = OntoCutoffCircle(w, std::sqrt(w_length_sq), radius * inv_horizon);
      line.direction = p.direction;
      u = p.u;
    } else {
      // The leg on w's side: rel turned by +-asin(radius / |rel|) and scaled to unit length
      // (cos = leg / |rel|, sin = radius / |rel|). The right leg is reversed so that the
      // permitted side, outside the cone, is on the left of either.
      const double leg = std::sqrt(dist_sq - radius_sq);
      if (Det(rel, w) > 0.0) {
        line.direction = {(rel.x * leg - rel.y * radius) / dist_sq,
                          (rel.x * radius + rel.y * leg) / dist_sq};
      } else {
        line.direction = {-(rel.x * leg + rel.y * radius) / dist_sq,
                          -(-rel.x * radius + rel.y * leg) / dist_sq};
      }
      // From w_rel to its foot on the leg.
      u = Dot(w_rel, line.direction) * line.direction - w_rel;
    }
  } else {
    // Overlapping: the cut-off circle of one step, which the pair must leave by the next.
    const double inv_step = 1.0 / time_step;
    const Vec2d w = w_rel - inv_step * rel;
    const Projection p = OntoCutoffCircle(w, Norm(w), radius * inv_step);
    line.direction = p.direction;
    u = p.u;
  }
  line.point = pair.velocity_a + pair.share * u;
  return line;
}

Program2Result LinearProgram2(std::span<const OrcaLine> lines, double max_speed, Vec2d optimum,
                              bool direction_opt) {
  // Start from the unconstrained optimum in the disc; in direction mode `optimum` is a unit
  // vector and the optimum is on the rim.
  Vec2d result = optimum;
  if (direction_opt) {
    result = max_speed * optimum;
  } else if (Dot(optimum, optimum) > max_speed * max_speed) {
    result = max_speed * Normalized(optimum);
  }
  const int n = static_cast<int>(lines.size());
  for (int i = 0; i < n; ++i) {
    if (Violation(lines[i], result) > 0.0) {
      // The new optimum is on line i; on failure keep the one that satisfied lines [0, i).
      const Vec2d before = result;
      if (!LinearProgram1(lines, i, max_speed, optimum, direction_opt, result)) {
        return {before, i};
      }
    }
  }
  return {result, n};
}

Vec2d LinearProgram3(std::span<const OrcaLine> lines, int fixed_lines, int begin_line,
                     double max_speed, Vec2d velocity, std::vector<OrcaLine>& scratch) {
  // Incremental 3-D linear program in (v, d): minimise d subject to every line violated by at
  // most d. Whenever line i is violated by more than the current d, the new optimum violates
  // line i and the worst earlier line equally: it lies where each earlier line j's violation is
  // at most line i's, the half-plane beyond their bisector (the midline when they are parallel
  // and opposed; none when parallel and alike, as j is then never the worse), together with the
  // fixed lines held exactly. Going as far as possible into line i's permitted side, along its
  // normal, within those half-planes is the 2-D program in direction mode.
  const int n = static_cast<int>(lines.size());
  double distance = 0.0;
  for (int i = begin_line; i < n; ++i) {
    const OrcaLine& line = lines[i];
    if (!(Violation(line, velocity) > distance)) continue;  // (NaN counts as met, as in RVO2)
    scratch.assign(lines.begin(), lines.begin() + fixed_lines);
    for (int j = fixed_lines; j < i; ++j) {
      const OrcaLine& other = lines[j];
      OrcaLine bisector;
      const double determinant = Det(line.direction, other.direction);
      if (std::fabs(determinant) <= kParallel) {
        if (Dot(line.direction, other.direction) > 0.0) continue;
        bisector.point = 0.5 * (line.point + other.point);
      } else {
        bisector.point =
            line.point +
            (Det(other.direction, line.point - other.point) / determinant) * line.direction;
      }
      bisector.direction = Normalized(other.direction - line.direction);
      scratch.push_back(bisector);
    }
    // In exact arithmetic the current velocity is feasible for this program, so a failure is
    // rounding, and the velocity is kept (as RVO2 does).
    const Vec2d normal = {-line.direction.y, line.direction.x};
    const Program2Result projected = LinearProgram2(scratch, max_speed, normal, true);
    if (projected.satisfied == static_cast<int>(scratch.size())) velocity = projected.velocity;
    distance = Violation(line, velocity);
  }
  return velocity;
}

Vec2d SolveOrca(std::span<const OrcaLine> lines, int fixed_lines, double max_speed, Vec2d preferred,
                std::vector<OrcaLine>& scratch) {
  const Program2Result result = LinearProgram2(lines, max_speed, preferred, false);
  if (result.satisfied == static_cast<int>(lines.size())) return result.velocity;
  return LinearProgram3(lines, fixed_lines, result.satisfied, max_speed, result.velocity, scratch);
}

}  // namespace mrcov::kernels
