#include "kernels/orca_obstacle.h"

#include <cmath>
#include <limits>

namespace mrcov::kernels {

namespace {

// RVO2's RVO_EPSILON, the tolerance of its covered test: kept at its float-sized value so that
// the same edges are skipped.
constexpr double kCovered = 1e-5;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

Vec2d operator+(Vec2d a, Vec2d b) { return {a.x + b.x, a.y + b.y}; }
Vec2d operator-(Vec2d a, Vec2d b) { return {a.x - b.x, a.y - b.y}; }
Vec2d operator-(Vec2d a) { return {-a.x, -a.y}; }
Vec2d operator*(double s, Vec2d a) { return {s * a.x, s * a.y}; }
Vec2d operator/(Vec2d a, double s) { return {a.x / s, a.y / s}; }
double Dot(Vec2d a, Vec2d b) { return a.x * b.x + a.y * b.y; }
double Det(Vec2d a, Vec2d b) { return a.x * b.y - a.y * b.x; }
double Norm2(Vec2d a) { return Dot(a, a); }
Vec2d Normalized(Vec2d a) { return a / std::sqrt(Norm2(a)); }
Vec2d LeftNormal(Vec2d a) { return {-a.y, a.x}; }

// The polygon as the robot sees it: vertices relative to its centre, edges' unit directions.
struct Edges {
  const ConvexPolygon& polygon;
  Vec2d position;
  Eigen::Index n;

  Eigen::Index Next(Eigen::Index v) const { return v + 1 == n ? 0 : v + 1; }
  Eigen::Index Previous(Eigen::Index v) const { return v == 0 ? n - 1 : v - 1; }
  Vec2d Relative(Eigen::Index v) const { return Vec2d{polygon.x[v], polygon.y[v]} - position; }
  // Of edge v -> v + 1.
  Vec2d Direction(Eigen::Index v) const {
    const Eigen::Index w = Next(v);
    return Normalized({polygon.x[w] - polygon.x[v], polygon.y[w] - polygon.y[v]});
  }
  // The squared distance from the robot's centre to edge v's segment.
  double Distance2(Eigen::Index v) const {
    const Vec2d a = Relative(v);
    const Vec2d edge = Relative(Next(v)) - a;
    const double s = std::fmax(0.0, std::fmin(1.0, Dot(-a, edge) / Norm2(edge)));
    return Norm2(a + s * edge);
  }
};

// The tangents from the robot's centre to the disc of radius `reach` about p (|p| > reach):
// the left one, with the disc on its right, and the right one, with the disc on its left.
Vec2d LeftTangent(Vec2d p, double reach) {
  const double d2 = Norm2(p);
  const double leg = std::sqrt(d2 - reach * reach);
  return Vec2d{p.x * leg - p.y * reach, p.x * reach + p.y * leg} / d2;
}
Vec2d RightTangent(Vec2d p, double reach) {
  const double d2 = Norm2(p);
  const double leg = std::sqrt(d2 - reach * reach);
  return Vec2d{p.x * leg + p.y * reach, -p.x * reach + p.y * leg} / d2;
}

// Whether one of lines [from, end) forbids, by at least `margin`, both points.
bool Covered(const std::vector<OrcaLine>& lines, std::size_t from, Vec2d a, Vec2d b,
             double margin) {
  for (std::size_t j = from; j < lines.size(); ++j) {
    const OrcaLine& line = lines[j];
    if (Det(a - line.point, line.direction) - margin >= -kCovered &&
        Det(b - line.point, line.direction) - margin >= -kCovered) {
      return true;
    }
  }
  return false;
}

// Edge `left` -> its next vertex: its line, if any, appended to `lines`.
void AppendEdgeLine(const Edges& edges, const ObstacleAgent& agent, double inv_horizon,
                    std::size_t covered_from, Eigen::Index edge, std::vector<OrcaLine>& lines) {
  const double reach = agent.reach;
  const double reach2 = reach * reach;
  Eigen::Index left = edge;
  Eigen::Index right = edges.Next(edge);
  const Vec2d p1 = edges.Relative(left);
  const Vec2d p2 = edges.Relative(right);
  if (Covered(lines, covered_from, inv_horizon * p1, inv_horizon * p2, inv_horizon * reach)) {
    return;
  }
  const Vec2d direction = edges.Direction(edge);
  const Vec2d segment = p2 - p1;
  // The robot's centre projects on the edge's line at p1 + s segment.
  const double s = Dot(-p1, segment) / Norm2(segment);
  const double d2_line = Norm2(-p1 - s * segment);
  const double d2_left = Norm2(p1);
  const double d2_right = Norm2(p2);

  // Already overlapping: forbid any approach, by a line through the zero velocity. At the right
  // end only when the next edge would not take the same vertex itself.
  if (s < 0.0 && d2_left <= reach2) {
    lines.push_back({{0.0, 0.0}, Normalized(LeftNormal(p1))});
    return;
  }
  if (s > 1.0 && d2_right <= reach2) {
    if (Det(p2, edges.Direction(right)) >= 0.0) {
      lines.push_back({{0.0, 0.0}, Normalized(LeftNormal(p2))});
    }
    return;
  }
  if (s >= 0.0 && s <= 1.0 && d2_line <= reach2) {
    lines.push_back({{0.0, 0.0}, -direction});
    return;
  }

  // The cone's legs. Seen obliquely, within reach of the edge's line beyond one end, that end
  // alone bounds the cone, and both legs are its tangents.
  Vec2d left_leg;
  Vec2d right_leg;
  if (s < 0.0 && d2_line <= reach2) {
    right = left;
    left_leg = LeftTangent(p1, reach);
    right_leg = RightTangent(p1, reach);
  } else if (s > 1.0 && d2_line <= reach2) {
    left = right;
    left_leg = LeftTangent(p2, reach);
    right_leg = RightTangent(p2, reach);
  } else {
    left_leg = LeftTangent(p1, reach);
    right_leg = RightTangent(p2, reach);
  }
  // A leg that would point into the neighbouring edge is that edge's direction instead: the
  // neighbour's own line bounds the cone there, so a velocity nearest such a "foreign" leg
  // gets no line from this edge.
  bool left_foreign = false;
  bool right_foreign = false;
  const Vec2d before_left = -edges.Direction(edges.Previous(left));
  if (Det(left_leg, before_left) >= 0.0) {
    left_leg = before_left;
    left_foreign = true;
  }
  const Vec2d after_right = edges.Direction(right);
  if (Det(right_leg, after_right) <= 0.0) {
    right_leg = after_right;
    right_foreign = true;
  }

  // The cut-off: the edge's ends at the horizon, scaled by 1 / time_horizon_obst.
  const Vec2d left_cutoff = inv_horizon * edges.Relative(left);
  const Vec2d right_cutoff = inv_horizon * edges.Relative(right);
  const Vec2d cutoff = right_cutoff - left_cutoff;
  const bool single_end = left == right;
  const Vec2d v = agent.velocity;
  const double t = single_end ? 0.5 : Dot(v - left_cutoff, cutoff) / Norm2(cutoff);
  const double t_left = Dot(v - left_cutoff, left_leg);
  const double t_right = Dot(v - right_cutoff, right_leg);
  const double cutoff_radius = reach * inv_horizon;

  // The velocity nearest an end's cut-off disc: the line tangent to that disc.
  auto onto_end = [&](Vec2d centre) {
    const Vec2d unit_w = Normalized(v - centre);
    lines.push_back({centre + cutoff_radius * unit_w, {unit_w.y, -unit_w.x}});
  };
  if ((t < 0.0 && t_left < 0.0) || (single_end && t_left < 0.0 && t_right < 0.0)) {
    onto_end(left_cutoff);
    return;
  }
  if (t > 1.0 && t_right < 0.0) {
    onto_end(right_cutoff);
    return;
  }
  // Otherwise nearest the cut-off segment or one of the legs, each moved out by the cut-off
  // radius: the line along it.
  const double d2_cutoff =
      (t < 0.0 || t > 1.0 || single_end) ? kInfinity : Norm2(v - (left_cutoff + t * cutoff));
  const double d2_left_leg =
      t_left < 0.0 ? kInfinity : Norm2(v - (left_cutoff + t_left * left_leg));
  const double d2_right_leg =
      t_right < 0.0 ? kInfinity : Norm2(v - (right_cutoff + t_right * right_leg));
  auto along = [&](Vec2d start, Vec2d line_direction) {
    lines.push_back({start + cutoff_radius * LeftNormal(line_direction), line_direction});
  };
  if (d2_cutoff <= d2_left_leg && d2_cutoff <= d2_right_leg) {
    along(left_cutoff, -edges.Direction(left));
  } else if (d2_left_leg <= d2_right_leg) {
    if (!left_foreign) along(left_cutoff, left_leg);
  } else {
    if (!right_foreign) along(right_cutoff, -right_leg);
  }
}

}  // namespace

std::size_t AppendPolygonObstacleLines(const ConvexPolygon& polygon, const ObstacleAgent& agent,
                                       double time_horizon_obst, double range,
                                       std::size_t covered_from, std::vector<OrcaLine>& lines) {
  const Edges edges{polygon, agent.position, polygon.x.size()};
  const std::size_t before = lines.size();
  if (edges.n < 2) return 0;

  // Inside or on the surface: out through the nearest edge (the least depth), as an overlap
  // with it.
  Eigen::Index shallowest = 0;
  double least_depth = kInfinity;
  for (Eigen::Index v = 0; v < edges.n; ++v) {
    const double depth = polygon.normal_x[v] * agent.position.x +
                         polygon.normal_y[v] * agent.position.y - polygon.offset[v];
    if (depth < least_depth) {
      least_depth = depth;
      shallowest = v;
    }
  }
  if (least_depth >= 0.0) {
    lines.push_back({{0.0, 0.0}, -edges.Direction(shallowest)});
    return 1;
  }

  // The edges within range that face the robot (its centre strictly outside their lines, as
  // RVO2's obstacle query requires: an edge seen from behind has no cone of its own), nearest
  // first: each pass takes the nearest after the previous one
  // in (distance, index) order, so that no buffer is needed for the order.
  const double inv_horizon = 1.0 / time_horizon_obst;
  const double range2 = range * range;
  double last_d2 = -1.0;
  Eigen::Index last = -1;
  for (;;) {
    Eigen::Index next = -1;
    double next_d2 = kInfinity;
    for (Eigen::Index e = 0; e < edges.n; ++e) {
      const double depth = polygon.normal_x[e] * agent.position.x +
                           polygon.normal_y[e] * agent.position.y - polygon.offset[e];
      if (!(depth < 0.0)) continue;
      const double d2 = edges.Distance2(e);
      if (!(d2 < range2)) continue;
      const bool after = d2 > last_d2 || (d2 == last_d2 && e > last);
      const bool better = d2 < next_d2 || (d2 == next_d2 && e < next);
      if (after && better) {
        next = e;
        next_d2 = d2;
      }
    }
    if (next < 0) break;
    AppendEdgeLine(edges, agent, inv_horizon, covered_from, next, lines);
    last = next;
    last_d2 = next_d2;
  }
  return lines.size() - before;
}

}  // namespace mrcov::kernels
