#include "engine/io/scenario_json.h"

#include <cmath>
#include <limits>

#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/validate.h"

namespace mrcov::io {
namespace {

using engine::AvoidanceMethod;
using engine::PartitionRoute;
using engine::SampleKind;
using engine::VelocityEstimator;
using nlohmann::json;

const std::vector<std::string> kSampleKinds = {"grid", "uniform"};
const std::vector<std::string> kPartitionRoutes = {"auto", "brute_force", "grid_rows",
                                                   "robot_index"};
const std::vector<std::string> kEstimators = {"finite_difference", "least_squares", "kalman"};
const std::vector<std::string> kObstacleObservations = {"shared", "per_robot"};
// JSON has no infinity: an unlimited sensing range is written as this string.
const char* const kUnlimited = "unlimited";
// In AvoidanceMethod's order.
const std::vector<std::string> kAvoidanceMethods = {"none", "vo", "rvo", "hrvo", "orca", "apf"};
// Earlier files name the report's method in full; read as "vo", written as "vo".
const std::vector<std::string> kAvoidanceMethodsRead = {
    "none", "vo", "rvo", "hrvo", "orca", "apf", "velocity_obstacle"};
// In OrcaPolygonLines's order.
const std::vector<std::string> kOrcaPolygonLines = {"supporting", "rvo2"};
const std::vector<std::string> kTaskKinds = {"coverage", "navigation"};
// In ObstacleMotion's and ObstacleAtBound's orders.
const std::vector<std::string> kObstacleMotions = {"line_jitter", "random_walk", "unicycle",
                                                   "bounce",      "pursuer",     "waypoints"};
const std::vector<std::string> kObstacleAtBounds = {"stop", "bounce", "wrap", "leave"};
// In KinematicsModel's order.
const std::vector<std::string> kKinematicsModels = {"holonomic", "unicycle"};
const std::vector<std::string> kStaticShapes = {"disc", "polygon"};  // in StaticShape's order

engine::DensityComponent ReadComponent(JsonReader r) {
  engine::DensityComponent d;
  r.Read("weight", d.weight);
  r.Read("mean", d.mean);
  r.Read("sigma", d.sigma);
  r.Read("rho", d.rho);
  r.Read("mean_velocity", d.mean_velocity);
  r.Finish();
  return d;
}

// The motion model's fields of one obstacle (ReadObstacle finishes the object).
void ReadObstacleMotion(JsonReader& r, engine::ObstacleDef& o) {
  if (const int m = r.ReadChoice("motion", kObstacleMotions); m >= 0) {
    o.motion = static_cast<engine::ObstacleMotion>(m);
  }
  if (const int b = r.ReadChoice("at_bound", kObstacleAtBounds); b >= 0) {
    o.at_bound = static_cast<engine::ObstacleAtBound>(b);
  }
  {
    JsonReader walk = r.Object("random_walk");
    walk.Read("step_std", o.random_walk.step_std);
    walk.Read("speed_max", o.random_walk.speed_max);
    walk.Finish();
  }
  {
    JsonReader unicycle = r.Object("unicycle");
    unicycle.Read("turn_rate_max", o.unicycle.turn_rate_max);
    unicycle.Finish();
  }
  r.Read("waypoints", o.waypoints);
}

json ObstacleMotionToJson(const engine::ObstacleDef& o) {
  return {{"motion", kObstacleMotions[static_cast<size_t>(o.motion)]},
          {"at_bound", kObstacleAtBounds[static_cast<size_t>(o.at_bound)]},
          {"random_walk",
           {{"step_std", o.random_walk.step_std}, {"speed_max", o.random_walk.speed_max}}},
          {"unicycle", {{"turn_rate_max", o.unicycle.turn_rate_max}}},
          {"waypoints", o.waypoints}};
}

// sensing.range: a number, or "unlimited" for infinity.
void ReadRange(JsonReader& sensing, double& range) {
  if (!sensing.Has("range")) return;
  const json& value = sensing.Raw("range");
  if (value.is_string() && value.get<std::string>() == kUnlimited) {
    range = std::numeric_limits<double>::infinity();
  } else if (value.is_number()) {
    range = value.get<double>();
  } else {
    sensing.Fail("range", "a number or \"unlimited\"", value);
  }
}

// avoidance.max_neighbors: an integer >= 1, or "all" (0) for every robot in range.
const char* const kAllNeighbors = "all";
void ReadMaxNeighbors(JsonReader& avoidance, int& max_neighbors) {
  if (!avoidance.Has("max_neighbors")) return;
  const json& value = avoidance.Raw("max_neighbors");
  if (value.is_string() && value.get<std::string>() == kAllNeighbors) {
    max_neighbors = 0;
    return;
  }
  if (value.is_number_integer() && value.get<int64_t>() >= 1 &&
      value.get<int64_t>() <= std::numeric_limits<int>::max()) {
    max_neighbors = value.get<int>();
    return;
  }
  avoidance.Fail("max_neighbors", "an integer >= 1 or \"all\"", value);
}

// The sensing fields beyond the report's: range, field of view, per-robot observation, the
// velocity noise and the Kalman filter's parameters.
void ReadSensingLimits(JsonReader& sensing, engine::SensingDef& d) {
  ReadRange(sensing, d.range);
  sensing.Read("field_of_view", d.field_of_view);
  if (const int o = sensing.ReadChoice("obstacle_observation", kObstacleObservations); o >= 0) {
    d.obstacle_observation = static_cast<engine::ObstacleObservation>(o);
  }
  sensing.Read("velocity_noise", d.velocity_noise);
  sensing.Read("kalman_process_noise", d.kalman_process_noise);
  sensing.Read("kalman_measurement_floor", d.kalman_measurement_floor);
}

void WriteSensingLimits(const engine::SensingDef& d, json& sensing) {
  sensing["range"] = std::isinf(d.range) ? json(kUnlimited) : json(d.range);
  sensing["field_of_view"] = d.field_of_view;
  sensing["obstacle_observation"] =
      kObstacleObservations[static_cast<size_t>(d.obstacle_observation)];
  sensing["velocity_noise"] = d.velocity_noise;
  sensing["kalman_process_noise"] = d.kalman_process_noise;
  sensing["kalman_measurement_floor"] = d.kalman_measurement_floor;
}

engine::ObstacleDef ReadObstacle(JsonReader r) {
  engine::ObstacleDef o;
  r.Read("radius", o.radius);
  r.Read("start", o.start);
  r.Read("velocity", o.velocity);
  r.Read("aggressiveness", o.aggressiveness);
  r.Read("noise_per_aggressiveness", o.noise_per_aggressiveness);
  r.Read("collides_after_exit", o.collides_after_exit);
  r.Read("responsibility", o.responsibility);
  ReadObstacleMotion(r, o);
  r.Finish();
  return o;
}

engine::KinematicsDef ReadKinematics(JsonReader r) {
  engine::KinematicsDef k;
  if (const int model = r.ReadChoice("model", kKinematicsModels); model >= 0) {
    k.model = static_cast<engine::KinematicsModel>(model);
  }
  r.Read("turn_rate_max", k.turn_rate_max);
  r.Read("acceleration_max", k.acceleration_max);
  r.Read("headings", k.headings);
  r.Finish();
  return k;
}

json KinematicsToJson(const engine::KinematicsDef& k) {
  return {{"model", kKinematicsModels[static_cast<size_t>(k.model)]},
          {"turn_rate_max", k.turn_rate_max},
          {"acceleration_max", k.acceleration_max},
          {"headings", k.headings}};
}

// A disc reads its centre and radius, a polygon its vertices; the other shape's keys are
// unknown keys.
engine::StaticObstacleDef ReadStaticObstacle(JsonReader r) {
  engine::StaticObstacleDef o;
  if (const int shape = r.ReadChoice("shape", kStaticShapes); shape >= 0) {
    o.shape = static_cast<engine::StaticShape>(shape);
  }
  if (o.shape == engine::StaticShape::kDisc) {
    r.Read("centre", o.centre);
    r.Read("radius", o.radius);
  } else {
    r.Read("vertices", o.vertices);
  }
  r.Finish();
  return o;
}

json StaticObstacleToJson(const engine::StaticObstacleDef& o) {
  if (o.shape == engine::StaticShape::kDisc) {
    return {{"shape", "disc"}, {"centre", o.centre}, {"radius", o.radius}};
  }
  return {{"shape", "polygon"}, {"vertices", o.vertices}};
}

}  // namespace

engine::Scenario ScenarioFromJson(const json& node, const std::string& file,
                                  const std::string& path) {
  engine::Scenario s;
  JsonReader r(node, file, path);
  r.Read("bound", s.bound);
  r.Read("dt", s.dt);
  r.Read("iterations", s.iterations);
  if (r.Has("density")) {
    s.density.clear();
    for (JsonReader& c : r.Objects("density")) s.density.push_back(ReadComponent(c));
  }
  {
    JsonReader samples = r.Object("samples");
    if (const int kind = samples.ReadChoice("kind", kSampleKinds); kind >= 0) {
      s.samples.kind = static_cast<SampleKind>(kind);
    }
    samples.Read("grid_cells", s.samples.grid_cells);
    samples.Read("uniform_count", s.samples.uniform_count);
    if (const int route = samples.ReadChoice("partition", kPartitionRoutes); route >= 0) {
      s.samples.partition = static_cast<PartitionRoute>(route);
    }
    samples.Finish();
  }
  {
    JsonReader robots = r.Object("robots");
    robots.Read("radius", s.robots.radius);
    robots.Read("speed_max", s.robots.speed_max);
    robots.Read("gain", s.robots.gain);
    robots.Read("starts", s.robots.starts);
    robots.Read("responsibility", s.robots.responsibility);
    robots.Read("responsibilities", s.robots.responsibilities);
    s.robots.kinematics = ReadKinematics(robots.Object("kinematics"));
    robots.Read("keep_body_inside", s.robots.keep_body_inside);
    robots.Finish();
  }
  if (r.Has("obstacles")) {
    s.obstacles.clear();
    for (JsonReader& o : r.Objects("obstacles")) s.obstacles.push_back(ReadObstacle(o));
  }
  {
    JsonReader sensing = r.Object("sensing");
    sensing.Read("position_noise", s.sensing.position_noise);
    if (const int e = sensing.ReadChoice("velocity_estimator", kEstimators); e >= 0) {
      s.sensing.velocity_estimator = static_cast<VelocityEstimator>(e);
    }
    sensing.Read("window", s.sensing.window);
    sensing.Read("robot_position_noise", s.sensing.robot_position_noise);
    sensing.Read("robot_velocity_noise", s.sensing.robot_velocity_noise);
    ReadSensingLimits(sensing, s.sensing);
    sensing.Finish();
  }
  {
    JsonReader patrol = r.Object("patrol");
    patrol.Read("enabled", s.patrol.enabled);
    patrol.Read("radius", s.patrol.radius);
    patrol.Read("speed", s.patrol.speed);
    patrol.Read("settle_fraction", s.patrol.settle_fraction);
    patrol.Read("requires_sight", s.patrol.requires_sight);
    patrol.Finish();
  }
  {
    JsonReader a = r.Object("avoidance");
    if (const int m = a.ReadChoice("method", kAvoidanceMethodsRead); m >= 0) {
      s.avoidance.method =
          static_cast<AvoidanceMethod>(m < static_cast<int>(kAvoidanceMethods.size()) ? m : 1);
    }
    a.Read("safety_margin", s.avoidance.safety_margin);
    a.Read("clearance", s.avoidance.clearance);
    a.Read("horizon", s.avoidance.horizon);
    a.Read("robot_horizon", s.avoidance.robot_horizon);
    a.Read("speeds", s.avoidance.speeds);
    a.Read("headings", s.avoidance.headings);
    a.Read("robots_are_threats", s.avoidance.robots_are_threats);
    ReadMaxNeighbors(a, s.avoidance.max_neighbors);
    {
      JsonReader orca = a.Object("orca");
      orca.Read("neighbor_dist", s.avoidance.orca.neighbor_dist);
      orca.Read("max_neighbors", s.avoidance.orca.max_neighbors);
      orca.Read("time_horizon", s.avoidance.orca.time_horizon);
      orca.Read("time_horizon_obst", s.avoidance.orca.time_horizon_obst);
      if (const int l = orca.ReadChoice("polygon_lines", kOrcaPolygonLines); l >= 0) {
        s.avoidance.orca.polygon_lines = static_cast<engine::OrcaPolygonLines>(l);
      }
      orca.Finish();
    }
    {
      JsonReader apf = a.Object("apf");
      apf.Read("influence", s.avoidance.apf.influence);
      apf.Read("gain", s.avoidance.apf.gain);
      apf.Finish();
    }
    a.Finish();
  }
  {
    JsonReader coverage = r.Object("coverage");
    coverage.Read("epsilon", s.coverage.epsilon);
    coverage.Finish();
  }
  {
    JsonReader task = r.Object("task");
    if (const int kind = task.ReadChoice("kind", kTaskKinds); kind >= 0) {
      s.task.kind = static_cast<engine::TaskKind>(kind);
    }
    task.Read("goals", s.task.goals);
    task.Read("preferred_speed", s.task.preferred_speed);
    task.Read("goal_tolerance", s.task.goal_tolerance);
    task.Read("start_noise", s.task.start_noise);
    task.Read("goal_noise", s.task.goal_noise);
    task.Read("preferred_jitter", s.task.preferred_jitter);
    task.Finish();
  }
  for (JsonReader& o : r.Objects("static_obstacles")) {
    s.static_obstacles.push_back(ReadStaticObstacle(o));
  }
  r.Finish();
  if (std::optional<engine::Problem> problem = engine::Validate(s)) {
    const std::string full = path.empty() ? problem->path : path + "." + problem->path;
    throw InputError(file, full, problem->expected, problem->found);
  }
  return s;
}

json ScenarioToJson(const engine::Scenario& s) {
  json j;
  j["bound"] = s.bound;
  j["dt"] = s.dt;
  j["iterations"] = s.iterations;
  j["density"] = json::array();
  for (const engine::DensityComponent& d : s.density) {
    j["density"].push_back({{"weight", d.weight},
                            {"mean", d.mean},
                            {"sigma", d.sigma},
                            {"rho", d.rho},
                            {"mean_velocity", d.mean_velocity}});
  }
  j["samples"] = {{"kind", kSampleKinds[static_cast<size_t>(s.samples.kind)]},
                  {"grid_cells", s.samples.grid_cells},
                  {"uniform_count", s.samples.uniform_count},
                  {"partition", kPartitionRoutes[static_cast<size_t>(s.samples.partition)]}};
  j["robots"] = {{"radius", s.robots.radius},
                 {"speed_max", s.robots.speed_max},
                 {"gain", s.robots.gain},
                 {"starts", s.robots.starts},
                 {"responsibility", s.robots.responsibility},
                 {"responsibilities", s.robots.responsibilities},
                 {"kinematics", KinematicsToJson(s.robots.kinematics)},
                 {"keep_body_inside", s.robots.keep_body_inside}};
  j["obstacles"] = json::array();
  for (const engine::ObstacleDef& o : s.obstacles) {
    j["obstacles"].push_back({{"radius", o.radius},
                              {"start", o.start},
                              {"velocity", o.velocity},
                              {"aggressiveness", o.aggressiveness},
                              {"noise_per_aggressiveness", o.noise_per_aggressiveness},
                              {"collides_after_exit", o.collides_after_exit},
                              {"responsibility", o.responsibility}});
    j["obstacles"].back().update(ObstacleMotionToJson(o));
  }
  j["sensing"] = {
      {"position_noise", s.sensing.position_noise},
      {"velocity_estimator", kEstimators[static_cast<size_t>(s.sensing.velocity_estimator)]},
      {"window", s.sensing.window},
      {"robot_position_noise", s.sensing.robot_position_noise},
      {"robot_velocity_noise", s.sensing.robot_velocity_noise}};
  WriteSensingLimits(s.sensing, j["sensing"]);
  j["patrol"] = {{"enabled", s.patrol.enabled},
                 {"radius", s.patrol.radius},
                 {"speed", s.patrol.speed},
                 {"settle_fraction", s.patrol.settle_fraction}};
  j["patrol"]["requires_sight"] = s.patrol.requires_sight;
  j["avoidance"] = {
      {"method", kAvoidanceMethods[static_cast<size_t>(s.avoidance.method)]},
      {"safety_margin", s.avoidance.safety_margin},
      {"clearance", s.avoidance.clearance},
      {"horizon", s.avoidance.horizon},
      {"robot_horizon", s.avoidance.robot_horizon},
      {"speeds", s.avoidance.speeds},
      {"headings", s.avoidance.headings},
      {"robots_are_threats", s.avoidance.robots_are_threats},
      {"orca",
       {{"neighbor_dist", s.avoidance.orca.neighbor_dist},
        {"max_neighbors", s.avoidance.orca.max_neighbors},
        {"time_horizon", s.avoidance.orca.time_horizon},
        {"time_horizon_obst", s.avoidance.orca.time_horizon_obst},
        {"polygon_lines", kOrcaPolygonLines[static_cast<size_t>(s.avoidance.orca.polygon_lines)]}}},
      {"apf", {{"influence", s.avoidance.apf.influence}, {"gain", s.avoidance.apf.gain}}}};
  if (s.avoidance.max_neighbors > 0) {
    j["avoidance"]["max_neighbors"] = s.avoidance.max_neighbors;
  } else {
    j["avoidance"]["max_neighbors"] = kAllNeighbors;
  }
  j["coverage"] = {{"epsilon", s.coverage.epsilon}};
  j["task"] = {{"kind", kTaskKinds[static_cast<size_t>(s.task.kind)]},
               {"goals", s.task.goals},
               {"preferred_speed", s.task.preferred_speed},
               {"goal_tolerance", s.task.goal_tolerance},
               {"start_noise", s.task.start_noise},
               {"goal_noise", s.task.goal_noise},
               {"preferred_jitter", s.task.preferred_jitter}};
  j["static_obstacles"] = json::array();
  for (const engine::StaticObstacleDef& o : s.static_obstacles) {
    j["static_obstacles"].push_back(StaticObstacleToJson(o));
  }
  return j;
}

engine::Scenario LoadScenario(const std::string& file) {
  return ScenarioFromJson(ParseJson(ReadFile(file), file), file);
}

}  // namespace mrcov::io
