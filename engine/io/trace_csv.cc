#include "engine/io/trace_csv.h"

#include "engine/io/files.h"

namespace mrcov::io {

std::string TraceToCsv(const engine::Trace& t) {
  const auto n = static_cast<size_t>(t.n_robots);
  const auto m = static_cast<size_t>(t.n_obstacles);
  std::string out = "k";
  for (size_t i = 1; i <= n; ++i) {
    const std::string s = std::to_string(i);
    out += ",x_" + s + ",y_" + s + ",goal_x_" + s + ",goal_y_" + s + ",collision_" + s;
  }
  for (size_t j = 1; j <= m; ++j) {
    const std::string s = std::to_string(j);
    out += ",obstacle_x_" + s + ",obstacle_y_" + s + ",observed_x_" + s + ",observed_y_" + s +
           ",active_" + s;
  }
  out += ",position_error,objective\n";
  for (size_t row = 0; row < t.iteration.size(); ++row) {
    out += std::to_string(t.iteration[row]);
    for (size_t i = 0; i < n; ++i) {
      const size_t e = row * n + i;
      out += ',' + FormatDouble(t.robot_x[e]) + ',' + FormatDouble(t.robot_y[e]) + ',' +
             FormatDouble(t.goal_x[e]) + ',' + FormatDouble(t.goal_y[e]) + ',' +
             (t.in_collision[e] ? '1' : '0');
    }
    for (size_t j = 0; j < m; ++j) {
      const size_t e = row * m + j;
      out += ',' + FormatDouble(t.obstacle_x[e]) + ',' + FormatDouble(t.obstacle_y[e]) + ',' +
             FormatDouble(t.observed_x[e]) + ',' + FormatDouble(t.observed_y[e]) + ',' +
             (t.obstacle_active[e] ? '1' : '0');
    }
    out += ',' + FormatDouble(t.position_error[row]) + ',' + FormatDouble(t.objective[row]) + '\n';
  }
  return out;
}

}  // namespace mrcov::io
