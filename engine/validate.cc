#include "engine/validate.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "kernels/polygon.h"
#include "kernels/samples.h"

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
  void Inside(const std::string& path, const Vec2& v, const kernels::ConvexPolygon& bound) {
    FinitePoint(path, v);
    if (!problem && !kernels::Contains(bound, v[0], v[1])) {
      problem = Problem{path, "a point inside the bound", Format(v)};
    }
  }
};

}  // namespace

std::optional<Problem> Validate(const Scenario& s) {
  Checker c;
  if (s.bound.size() < 3) {
    return Problem{"bound", "at least 3 vertices", std::to_string(s.bound.size()) + " vertices"};
  }
  Eigen::ArrayXd bx(s.bound.size());
  Eigen::ArrayXd by(s.bound.size());
  for (size_t v = 0; v < s.bound.size(); ++v) {
    c.FinitePoint(Index("bound", v), s.bound[v]);
    bx[static_cast<Eigen::Index>(v)] = s.bound[v][0];
    by[static_cast<Eigen::Index>(v)] = s.bound[v][1];
  }
  if (c.problem) return c.problem;
  if (!kernels::IsStrictlyConvex(bx, by)) {
    return Problem{"bound", "the vertices of a convex polygon with non-zero area, in order",
                   "a non-convex or degenerate polygon"};
  }
  const kernels::ConvexPolygon bound = kernels::MakeConvexPolygon(bx, by);

  c.Positive("dt", s.dt);
  c.AtLeast("iterations", s.iterations, 1);

  if (s.density.empty()) return Problem{"density", "at least one component", "none"};
  for (size_t i = 0; i < s.density.size(); ++i) {
    const std::string p = Index("density", i);
    const DensityComponent& d = s.density[i];
    c.Positive(p + ".weight", d.weight);
    c.FinitePoint(p + ".mean", d.mean);
    c.Positive(p + ".sigma[0]", d.sigma[0]);
    c.Positive(p + ".sigma[1]", d.sigma[1]);
    c.Finite(p + ".rho", d.rho);
    if (!c.problem && !(std::abs(d.rho) < 1.0)) {
      return Problem{p + ".rho", "a correlation with |rho| < 1", Format(d.rho)};
    }
    c.FinitePoint(p + ".mean_velocity", d.mean_velocity);
  }

  c.AtLeast("samples.grid_cells[0]", s.samples.grid_cells[0], 1);
  c.AtLeast("samples.grid_cells[1]", s.samples.grid_cells[1], 1);
  c.AtLeast("samples.uniform_count", s.samples.uniform_count, 1);
  if (!c.problem && s.samples.kind == SampleKind::kGrid &&
      kernels::GridSamples(bound, s.samples.grid_cells[0], s.samples.grid_cells[1]).x.size() == 0) {
    return Problem{"samples.grid_cells", "a grid with at least one cell centre inside the bound",
                   "none inside"};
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

  c.Positive("robots.radius", s.robots.radius);
  c.Positive("robots.speed_max", s.robots.speed_max);
  c.Positive("robots.gain", s.robots.gain);
  if (!c.problem && s.robots.starts.empty()) {
    return Problem{"robots.starts", "at least one robot", "none"};
  }
  for (size_t i = 0; i < s.robots.starts.size(); ++i) {
    c.Inside(Index("robots.starts", i), s.robots.starts[i], bound);
  }

  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    const std::string p = Index("obstacles", i);
    const ObstacleDef& o = s.obstacles[i];
    c.Positive(p + ".radius", o.radius);
    c.Inside(p + ".start", o.start, bound);
    c.FinitePoint(p + ".velocity", o.velocity);
    c.NonNegative(p + ".aggressiveness", o.aggressiveness);
    c.NonNegative(p + ".noise_per_aggressiveness", o.noise_per_aggressiveness);
  }

  c.NonNegative("sensing.position_noise", s.sensing.position_noise);
  c.AtLeast("sensing.window", s.sensing.window, 2);

  c.Positive("patrol.radius", s.patrol.radius);
  c.Positive("patrol.speed", s.patrol.speed);
  c.Between("patrol.settle_fraction", s.patrol.settle_fraction, 0.0, 1.0, "a fraction in [0, 1]");

  c.Positive("avoidance.safety_margin", s.avoidance.safety_margin);
  c.NonNegative("avoidance.clearance", s.avoidance.clearance);
  c.Positive("avoidance.horizon", s.avoidance.horizon);
  c.Positive("avoidance.robot_horizon", s.avoidance.robot_horizon);
  c.AtLeast("avoidance.speeds", s.avoidance.speeds, 1);
  c.AtLeast("avoidance.headings", s.avoidance.headings, 1);

  c.Positive("coverage.epsilon", s.coverage.epsilon);
  return c.problem;
}

}  // namespace mrcov::engine
