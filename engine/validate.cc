#include "engine/validate.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "engine/static_obstacles.h"
#include "kernels/polygon.h"

namespace mrcov::engine {
namespace {

// Shortest text that reads back as the same double: "-0.1", not "-0.10000000000000001".
std::string Format(double value) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string Format(const Vec2& v) {
  std::string text = "[";
  text += Format(v[0]);
  text += ", ";
  text += Format(v[1]);
  text += "]";
  return text;
}

std::string Goals(size_t count) {
  return std::to_string(count) + (count == 1 ? " goal" : " goals");
}

std::string Index(const std::string& path, size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// Checks run in the order of the scenario's fields; the first failure is reported.
class Checker {
 public:
  std::optional<Problem> problem;

  void Finite(const std::string& path, double v) {
    if (!problem && !std::isfinite(v)) problem = Problem{path, "a finite number", Format(v)};
  }
  void Positive(const std::string& path, double v) {
    Finite(path, v);
    if (!problem && !(v > 0)) problem = Problem{path, "a number > 0", Format(v)};
  }
  void NonNegative(const std::string& path, double v) {
    Finite(path, v);
    if (!problem && !(v >= 0)) problem = Problem{path, "a number >= 0", Format(v)};
  }
  void Between(const std::string& path, double v, double lo, double hi, const char* expected) {
    Finite(path, v);
    if (!problem && !(v >= lo && v <= hi)) problem = Problem{path, expected, Format(v)};
  }
  void AtLeast(const std::string& path, long long v, long long lo) {
    if (!problem && v < lo) {
      problem = Problem{path, "an integer >= " + std::to_string(lo), std::to_string(v)};
    }
  }
  void FinitePoint(const std::string& path, const Vec2& v) {
    Finite(Index(path, 0), v[0]);
    Finite(Index(path, 1), v[1]);
  }
  // A finite number of magnitude at most kMaxScale: a coordinate, length, speed or noise.
  void Scale(const std::string& path, double v) {
    Finite(path, v);
    if (!problem && !(std::abs(v) <= kMaxScale)) {
      problem = Problem{path, "a number of magnitude at most " + Format(kMaxScale), Format(v)};
    }
  }
  // A speed whose step, speed * dt (times `steps` for a drift over the whole run), is at most
  // kMaxScale.
  void Step(const std::string& path, double speed, double dt, double steps = 1.0) {
    if (!problem && !(std::abs(speed) * dt * steps <= kMaxScale)) {
      problem =
          Problem{path,
                  steps == 1.0 ? "a speed whose step, it times dt, is at most " + Format(kMaxScale)
                               : "a drift whose displacement over the run, it times dt "
                                 "times iterations, is at most " +
                                     Format(kMaxScale),
                  Format(speed) + " with dt " + Format(dt)};
    }
  }
  void StepPoint(const std::string& path, const Vec2& v, double dt, double steps = 1.0) {
    Step(Index(path, 0), v[0], dt, steps);
    Step(Index(path, 1), v[1], dt, steps);
  }
  void ScalePoint(const std::string& path, const Vec2& v) {
    Scale(Index(path, 0), v[0]);
    Scale(Index(path, 1), v[1]);
  }
  void PositiveScale(const std::string& path, double v) {
    Positive(path, v);
    Scale(path, v);
  }
  void NonNegativeScale(const std::string& path, double v) {
    NonNegative(path, v);
    Scale(path, v);
  }
  void Inside(const std::string& path, const Vec2& v, const kernels::ConvexPolygon& bound) {
    FinitePoint(path, v);
    if (!problem && !kernels::Contains(bound, v[0], v[1])) {
      problem = Problem{path, "a point inside the bound", Format(v)};
    }
  }
};

// Range (infinite: unlimited), field of view, velocity noise and the Kalman filter's parameters.
void CheckSensingLimits(Checker& c, const SensingDef& d) {
  if (!c.problem && !(d.range > 0)) {
    c.problem = Problem{"sensing.range", "a number > 0 or \"unlimited\"", Format(d.range)};
  }
  c.Finite("sensing.field_of_view", d.field_of_view);
  if (!c.problem && !(d.field_of_view > 0 && d.field_of_view <= 360)) {
    c.problem = Problem{"sensing.field_of_view", "degrees in (0, 360]", Format(d.field_of_view)};
  }
  c.NonNegativeScale("sensing.velocity_noise", d.velocity_noise);
  c.NonNegativeScale("sensing.kalman_process_noise", d.kalman_process_noise);
  c.PositiveScale("sensing.kalman_measurement_floor", d.kalman_measurement_floor);
}

// The grid's cell centres inside the bound, one by one in GridSamples's order, without storing
// them: `visit(x, y)` returns false to stop.
template <typename Visit>
void ForEachGridCentre(const kernels::ConvexPolygon& bound, int cells_x, int cells_y, Visit visit) {
  const double x0 = bound.x.minCoeff();
  const double y0 = bound.y.minCoeff();
  const double cell_w = (bound.x.maxCoeff() - x0) / cells_x;
  const double cell_h = (bound.y.maxCoeff() - y0) / cells_y;
  for (int row = 0; row < cells_y; ++row) {
    const double qy = y0 + (row + 0.5) * cell_h;
    for (int col = 0; col < cells_x; ++col) {
      const double qx = x0 + (col + 0.5) * cell_w;
      if (kernels::Contains(bound, qx, qy) && !visit(qx, qy)) return;
    }
  }
}

// eq. 3.9 at one point (kernels::EvaluateDensity, one sample at a time).
double DensityAt(const std::vector<DensityComponent>& density, double x, double y) {
  double sum = 0.0;
  for (const DensityComponent& d : density) {
    const double dx = (x - d.mean[0]) / d.sigma[0];
    const double dy = (y - d.mean[1]) / d.sigma[1];
    const double q = 1.0 - d.rho * d.rho;
    sum += d.weight / (2.0 * std::numbers::pi * d.sigma[0] * d.sigma[1] * std::sqrt(q)) *
           std::exp(-(dx * dx - 2.0 * d.rho * dx * dy + dy * dy) / (2.0 * q));
  }
  return sum;
}

// Whether the bound is a rectangle with sides along the axes: wrap's torus is one.
bool IsAxisAlignedRectangle(const std::vector<Vec2>& bound) {
  if (bound.size() != 4) return false;
  for (size_t v = 0; v < 4; ++v) {
    const Vec2& a = bound[v];
    const Vec2& b = bound[(v + 1) % 4];
    if (a[0] != b[0] && a[1] != b[1]) return false;
  }
  return true;
}

const char* kAtBoundNames[] = {"stop", "bounce", "wrap", "leave"};

// An obstacle's motion model and its parameters (docs/model.md, section 9).
void CheckObstacleMotion(Checker& c, const std::string& p, const ObstacleDef& o, const Scenario& s,
                         const kernels::ConvexPolygon& bound) {
  c.NonNegativeScale(p + ".random_walk.step_std", o.random_walk.step_std);
  c.PositiveScale(p + ".random_walk.speed_max", o.random_walk.speed_max);
  c.Step(p + ".random_walk.speed_max", o.random_walk.speed_max, s.dt);
  c.NonNegative(p + ".unicycle.turn_rate_max", o.unicycle.turn_rate_max);
  if (c.problem) return;
  const char* at_bound = kAtBoundNames[static_cast<size_t>(o.at_bound)];
  if (o.motion == ObstacleMotion::kBounce && o.at_bound != ObstacleAtBound::kStop &&
      o.at_bound != ObstacleAtBound::kBounce) {
    c.problem = Problem{p + ".at_bound",
                        "\"stop\" or \"bounce\" with motion \"bounce\" (it always reflects)",
                        std::string("\"") + at_bound + "\""};
    return;
  }
  if (o.at_bound == ObstacleAtBound::kWrap && !IsAxisAlignedRectangle(s.bound)) {
    c.problem = Problem{
        p + ".at_bound", "\"wrap\" only in a bound that is a rectangle with sides along the axes",
        "a bound of " + std::to_string(s.bound.size()) + " vertices that is not one"};
    return;
  }
  const std::vector<Vec2>& w = o.waypoints;
  if (o.motion != ObstacleMotion::kWaypoints) {
    if (!w.empty()) {
      c.problem = Problem{p + ".waypoints", "no waypoints unless motion is \"waypoints\"",
                          std::to_string(w.size()) + " waypoints"};
    }
    return;
  }
  if (w.size() < 2) {
    c.problem = Problem{p + ".waypoints", "at least 2 waypoints with motion \"waypoints\"",
                        std::to_string(w.size()) + " waypoints"};
    return;
  }
  for (size_t i = 0; i < w.size(); ++i) {
    c.Inside(Index(p + ".waypoints", i), w[i], bound);
    if (!c.problem && w[i] == w[(i + 1) % w.size()]) {
      c.problem = Problem{Index(p + ".waypoints", i),
                          "a point other than the next one of the closed path", Format(w[i])};
    }
  }
}

// robots.kinematics.
std::optional<Problem> CheckKinematics(Checker& c, const Scenario& s) {
  const KinematicsDef& k = s.robots.kinematics;
  c.Positive("robots.kinematics.turn_rate_max", k.turn_rate_max);
  c.Positive("robots.kinematics.acceleration_max", k.acceleration_max);
  if (!c.problem && !k.headings.empty() && k.headings.size() != s.robots.starts.size()) {
    return Problem{"robots.kinematics.headings",
                   "none, or one per robot (" + std::to_string(s.robots.starts.size()) + ")",
                   std::to_string(k.headings.size())};
  }
  for (size_t i = 0; i < k.headings.size(); ++i) {
    c.Between(Index("robots.kinematics.headings", i), k.headings[i], -std::numbers::pi,
              std::numbers::pi, "an angle in [-pi, pi] (radians)");
  }
  return c.problem;
}

// static_obstacles: each shape well formed; then no robot starting inside one (nor, with
// robots.keep_body_inside, a body starting outside the bound or over one), and no navigation
// goal inside one, which could never be reached.
std::optional<Problem> ValidateStaticObstacles(const Scenario& s,
                                               const kernels::ConvexPolygon& bound) {
  Checker c;
  for (size_t i = 0; i < s.static_obstacles.size(); ++i) {
    const std::string p = Index("static_obstacles", i);
    const StaticObstacleDef& o = s.static_obstacles[i];
    if (o.shape == StaticShape::kDisc) {
      c.ScalePoint(p + ".centre", o.centre);
      c.PositiveScale(p + ".radius", o.radius);
      if (!c.problem && !o.vertices.empty()) {
        return Problem{p + ".vertices", "no vertices for a disc",
                       std::to_string(o.vertices.size()) + " vertices"};
      }
      continue;
    }
    if (!c.problem && o.vertices.size() < 3) {
      return Problem{p + ".vertices", "at least 3 vertices",
                     std::to_string(o.vertices.size()) + " vertices"};
    }
    Eigen::ArrayXd x(static_cast<Eigen::Index>(o.vertices.size()));
    Eigen::ArrayXd y(x.size());
    for (size_t v = 0; v < o.vertices.size(); ++v) {
      c.ScalePoint(Index(p + ".vertices", v), o.vertices[v]);
      x[static_cast<Eigen::Index>(v)] = o.vertices[v][0];
      y[static_cast<Eigen::Index>(v)] = o.vertices[v][1];
    }
    if (c.problem) return c.problem;
    if (!kernels::IsStrictlyConvex(x, y)) {
      return Problem{p + ".vertices",
                     "the vertices of a convex polygon with non-zero area, in order",
                     "a non-convex or degenerate polygon"};
    }
  }
  if (c.problem) return c.problem;
  const StaticObstacles obstacles = CompileStaticObstacles(s.static_obstacles);
  const bool body = s.robots.keep_body_inside;
  const double radius = s.robots.radius;
  if (body && ShrunkBound(bound, radius).x.size() == 0) {
    return Problem{"robots.radius",
                   "with robots.keep_body_inside, a radius that leaves every edge of the bound "
                   "shrunk by it",
                   Format(radius)};
  }
  // The first obstacle the point is inside (a body: overlaps), or -1.
  auto first_over = [&](const Vec2& q, double reach) -> long long {
    for (size_t i = 0; i < s.static_obstacles.size(); ++i) {
      const StaticObstacles one = CompileStaticObstacles({s.static_obstacles[i]});
      const bool over =
          reach > 0.0 ? SurfaceGap(one, q[0], q[1], reach) < 0.0 : InsideAny(one, q[0], q[1]);
      if (over) return static_cast<long long>(i);
    }
    return -1;
  };
  for (size_t i = 0; i < s.robots.starts.size(); ++i) {
    const Vec2& q = s.robots.starts[i];
    const std::string p = Index("robots.starts", i);
    if (body && DepthInside(bound, q[0], q[1]) < radius) {
      return Problem{p,
                     "with robots.keep_body_inside, a start at least robots.radius inside "
                     "the bound",
                     Format(q)};
    }
    if (obstacles.empty()) continue;
    if (const long long o = first_over(q, body ? radius : 0.0); o >= 0) {
      return Problem{p,
                     body ? "a start whose body is clear of every static obstacle"
                          : "a start outside every static obstacle",
                     Format(q) + ", inside " + Index("static_obstacles", static_cast<size_t>(o))};
    }
  }
  for (size_t i = 0; i < s.task.goals.size() && !obstacles.empty(); ++i) {
    const Vec2& q = s.task.goals[i];
    if (const long long o = first_over(q, 0.0); o >= 0) {
      return Problem{Index("task.goals", i), "a goal outside every static obstacle",
                     Format(q) + ", inside " + Index("static_obstacles", static_cast<size_t>(o))};
    }
  }
  return std::nullopt;
}

}  // namespace

double DensityWeight(const Scenario& scenario) {
  double sum = 0.0;
  for (const DensityComponent& d : scenario.density) sum += d.weight;
  return sum;
}

std::optional<Problem> Validate(const Scenario& s) {
  Checker c;
  if (s.bound.size() < 3) {
    return Problem{"bound", "at least 3 vertices", std::to_string(s.bound.size()) + " vertices"};
  }
  Eigen::ArrayXd bx(s.bound.size());
  Eigen::ArrayXd by(s.bound.size());
  for (size_t v = 0; v < s.bound.size(); ++v) {
    c.ScalePoint(Index("bound", v), s.bound[v]);
    bx[static_cast<Eigen::Index>(v)] = s.bound[v][0];
    by[static_cast<Eigen::Index>(v)] = s.bound[v][1];
  }
  if (c.problem) return c.problem;
  if (!kernels::IsStrictlyConvex(bx, by)) {
    return Problem{"bound", "the vertices of a convex polygon with non-zero area, in order",
                   "a non-convex or degenerate polygon"};
  }
  const kernels::ConvexPolygon bound = kernels::MakeConvexPolygon(bx, by);

  // Below 1e-9 the preferred velocity gain (C - x) / dt overflows for ordinary bounds; above
  // 1e9 the obstacles' nominal positions v t do.
  c.Between("dt", s.dt, kMinDt, kMaxDt, "a number in [1e-9, 1e9]");
  c.AtLeast("iterations", s.iterations, 1);

  if (s.density.empty()) return Problem{"density", "at least one component", "none"};
  for (size_t i = 0; i < s.density.size(); ++i) {
    const std::string p = Index("density", i);
    const DensityComponent& d = s.density[i];
    c.Positive(p + ".weight", d.weight);
    c.ScalePoint(p + ".mean", d.mean);
    c.Positive(p + ".sigma[0]", d.sigma[0]);
    c.Positive(p + ".sigma[1]", d.sigma[1]);
    c.Finite(p + ".rho", d.rho);
    if (!c.problem && !(std::abs(d.rho) < 1.0)) {
      return Problem{p + ".rho", "a correlation with |rho| < 1", Format(d.rho)};
    }
    c.ScalePoint(p + ".mean_velocity", d.mean_velocity);
    c.StepPoint(p + ".mean_velocity", d.mean_velocity, s.dt, static_cast<double>(s.iterations));
  }
  if (c.problem) return c.problem;
  // The density's mass, its moments and H are sums of phi(q) A / S times 1, q and |q - x|^2:
  // finite when every component's peak times A (1 + extent + diameter^2) is.
  {
    const double extent = std::max({bound.x.abs().maxCoeff(), bound.y.abs().maxCoeff(), 1.0});
    const double diameter2 =
        (bound.x.maxCoeff() - bound.x.minCoeff()) * (bound.x.maxCoeff() - bound.x.minCoeff()) +
        (bound.y.maxCoeff() - bound.y.minCoeff()) * (bound.y.maxCoeff() - bound.y.minCoeff());
    const double area = std::abs(kernels::SignedArea(bound.x, bound.y));
    double total = 0.0;
    for (size_t i = 0; i < s.density.size(); ++i) {
      const DensityComponent& d = s.density[i];
      const double peak = d.weight / (2.0 * std::numbers::pi * d.sigma[0] * d.sigma[1] *
                                      std::sqrt(1.0 - d.rho * d.rho));
      total += peak * area * (1.0 + extent + diameter2);
      if (!std::isfinite(total)) {
        const std::string p = Index("density", i);
        const bool weight = d.sigma[0] * d.sigma[1] >= 1.0;
        return Problem{
            weight ? p + ".weight" : p + ".sigma",
            "a component whose peak density weight / (2 pi sigma_x sigma_y sqrt(1 - rho^2)) "
            "times the bound's area and squared diameter stays finite",
            weight ? Format(d.weight) : Format(d.sigma)};
      }
    }
  }

  c.AtLeast("samples.grid_cells[0]", s.samples.grid_cells[0], 1);
  c.AtLeast("samples.grid_cells[1]", s.samples.grid_cells[1], 1);
  c.AtLeast("samples.uniform_count", s.samples.uniform_count, 1);
  if (c.problem) return c.problem;
  if (s.samples.kind == SampleKind::kGrid) {
    // From the fields alone: the centres are visited, never stored.
    const int cells_x = s.samples.grid_cells[0];
    const int cells_y = s.samples.grid_cells[1];
    bool any = false;
    ForEachGridCentre(bound, cells_x, cells_y, [&](double, double) { return !(any = true); });
    if (!any) {
      return Problem{"samples.grid_cells", "a grid with at least one cell centre inside the bound",
                     "none inside"};
    }
    // The density's mass over the samples, where that is cheap (larger grids: checked when
    // the model is compiled).
    if (static_cast<double>(cells_x) * cells_y <= kMassCheckCells) {
      double sum = 0.0;
      double count = 0.0;
      ForEachGridCentre(bound, cells_x, cells_y, [&](double x, double y) {
        sum += DensityAt(s.density, x, y);
        count += 1.0;
        return true;
      });
      const double mass = sum * std::abs(kernels::SignedArea(bound.x, bound.y)) / count;
      if (!(mass >= kMinMassFraction * DensityWeight(s)) || !std::isfinite(mass)) {
        return Problem{"density",
                       "a density with mass in the bound (its sum over the grid samples at "
                       "least 1e-200 of its weights)",
                       "a sum of " + Format(mass)};
      }
    }
  }
  if (!c.problem && s.samples.partition == PartitionRoute::kGridRows) {
    if (s.samples.kind != SampleKind::kGrid) {
      return Problem{"samples.partition", "\"grid_rows\" only with samples.kind \"grid\"",
                     "samples.kind \"uniform\""};
    }
    for (size_t i = 0; i < s.density.size(); ++i) {
      if (s.density[i].mean_velocity != Vec2{0.0, 0.0}) {
        return Problem{"samples.partition",
                       "\"grid_rows\" only with a static density (its prefix sums are built once)",
                       "a drifting " + Index("density", i)};
      }
    }
  }

  c.PositiveScale("robots.radius", s.robots.radius);
  c.PositiveScale("robots.speed_max", s.robots.speed_max);
  c.Step("robots.speed_max", s.robots.speed_max, s.dt);
  c.Positive("robots.gain", s.robots.gain);
  // u* = gain (C - x) / dt before its clip to speed_max, C and x in the bound, and the patrol's
  // radial correction gain (r_patrol - d) / dt.
  if (!c.problem) {
    const double diameter = std::hypot(bound.x.maxCoeff() - bound.x.minCoeff(),
                                       bound.y.maxCoeff() - bound.y.minCoeff());
    const double reach = std::max(diameter, s.patrol.radius);  // a NaN radius: refused below
    if (!(s.robots.gain * reach / s.dt <= kMaxScale)) {
      return Problem{
          "robots.gain",
          "a gain whose preferred velocity before the clip, gain * (the bound's "
          "diameter or patrol.radius, the larger) / dt, is at most " +
              Format(kMaxScale),
          Format(s.robots.gain) + " with dt " + Format(s.dt) + " and a length of " + Format(reach)};
    }
  }
  if (!c.problem && s.robots.starts.empty()) {
    return Problem{"robots.starts", "at least one robot", "none"};
  }
  for (size_t i = 0; i < s.robots.starts.size(); ++i) {
    c.Inside(Index("robots.starts", i), s.robots.starts[i], bound);
  }
  c.Between("robots.responsibility", s.robots.responsibility, 0.0, 1.0, "a share in [0, 1]");
  const std::vector<double>& shares = s.robots.responsibilities;
  if (!c.problem && !shares.empty() && shares.size() != s.robots.starts.size()) {
    return Problem{"robots.responsibilities",
                   "none, or one per robot (" + std::to_string(s.robots.starts.size()) + ")",
                   std::to_string(shares.size())};
  }
  for (size_t i = 0; i < shares.size(); ++i) {
    c.Between(Index("robots.responsibilities", i), shares[i], 0.0, 1.0, "a share in [0, 1]");
  }
  if (std::optional<Problem> problem = CheckKinematics(c, s)) return problem;

  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    const std::string p = Index("obstacles", i);
    const ObstacleDef& o = s.obstacles[i];
    c.PositiveScale(p + ".radius", o.radius);
    c.Inside(p + ".start", o.start, bound);
    c.ScalePoint(p + ".velocity", o.velocity);
    c.StepPoint(p + ".velocity", o.velocity, s.dt);
    c.NonNegative(p + ".aggressiveness", o.aggressiveness);
    c.NonNegativeScale(p + ".noise_per_aggressiveness", o.noise_per_aggressiveness);
    if (!c.problem && !(o.aggressiveness * o.noise_per_aggressiveness <= kMaxScale)) {
      return Problem{p + ".aggressiveness",
                     "an aggressiveness whose noise, it times noise_per_aggressiveness, is at "
                     "most " +
                         Format(kMaxScale),
                     Format(o.aggressiveness) + " with noise_per_aggressiveness " +
                         Format(o.noise_per_aggressiveness)};
    }
    c.Between(p + ".responsibility", o.responsibility, 0.0, 1.0, "a share in [0, 1]");
    CheckObstacleMotion(c, p, o, s, bound);
  }

  c.NonNegativeScale("sensing.position_noise", s.sensing.position_noise);
  c.AtLeast("sensing.window", s.sensing.window, 2);
  c.NonNegativeScale("sensing.robot_position_noise", s.sensing.robot_position_noise);
  c.NonNegativeScale("sensing.robot_velocity_noise", s.sensing.robot_velocity_noise);
  CheckSensingLimits(c, s.sensing);

  c.PositiveScale("patrol.radius", s.patrol.radius);
  c.PositiveScale("patrol.speed", s.patrol.speed);
  c.Between("patrol.settle_fraction", s.patrol.settle_fraction, 0.0, 1.0, "a fraction in [0, 1]");

  c.PositiveScale("avoidance.safety_margin", s.avoidance.safety_margin);
  c.NonNegativeScale("avoidance.clearance", s.avoidance.clearance);
  c.PositiveScale("avoidance.horizon", s.avoidance.horizon);
  c.PositiveScale("avoidance.robot_horizon", s.avoidance.robot_horizon);
  c.AtLeast("avoidance.speeds", s.avoidance.speeds, 1);
  c.AtLeast("avoidance.headings", s.avoidance.headings, 1);
  c.PositiveScale("avoidance.orca.neighbor_dist", s.avoidance.orca.neighbor_dist);
  c.AtLeast("avoidance.orca.max_neighbors", s.avoidance.orca.max_neighbors, 1);
  c.AtLeast("avoidance.max_neighbors", s.avoidance.max_neighbors, 0);  // 0: all
  c.PositiveScale("avoidance.orca.time_horizon", s.avoidance.orca.time_horizon);
  c.PositiveScale("avoidance.orca.time_horizon_obst", s.avoidance.orca.time_horizon_obst);
  c.PositiveScale("avoidance.apf.influence", s.avoidance.apf.influence);
  c.NonNegative("avoidance.apf.gain", s.avoidance.apf.gain);

  c.PositiveScale("coverage.epsilon", s.coverage.epsilon);

  const TaskDef& task = s.task;
  if (!c.problem && task.kind == TaskKind::kNavigation &&
      task.goals.size() != s.robots.starts.size()) {
    return Problem{"task.goals",
                   "one goal per robot (" + std::to_string(s.robots.starts.size()) + ")",
                   Goals(task.goals.size())};
  }
  if (!c.problem && task.kind == TaskKind::kCoverage && !task.goals.empty()) {
    return Problem{"task.goals", "no goals with task.kind \"coverage\" (its goals are centroids)",
                   Goals(task.goals.size())};
  }
  for (size_t i = 0; i < task.goals.size(); ++i) {
    c.Inside(Index("task.goals", i), task.goals[i], bound);
  }
  c.PositiveScale("task.preferred_speed", task.preferred_speed);
  c.NonNegativeScale("task.goal_tolerance", task.goal_tolerance);
  c.NonNegativeScale("task.start_noise", task.start_noise);
  c.NonNegativeScale("task.goal_noise", task.goal_noise);
  if (!c.problem && task.kind == TaskKind::kCoverage && task.goal_noise > 0.0) {
    return Problem{"task.goal_noise", "0 with task.kind \"coverage\" (its goals are centroids)",
                   Format(task.goal_noise)};
  }
  c.NonNegativeScale("task.preferred_jitter", task.preferred_jitter);
  if (c.problem) return c.problem;
  return ValidateStaticObstacles(s, bound);
}

}  // namespace mrcov::engine
