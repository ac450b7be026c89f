#include "engine/io/trace_csv.h"

#include <cmath>
#include <string_view>
#include <vector>

#include "engine/io/files.h"
#include "engine/io/input_error.h"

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
  out += ",position_error,objective";
  // Unicycle runs: each robot's heading, the last columns.
  const bool headings = !t.heading.empty();
  for (size_t i = 1; headings && i <= n; ++i) out += ",heading_" + std::to_string(i);
  out += '\n';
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
    out += ',' + FormatDouble(t.position_error[row]) + ',' + FormatDouble(t.objective[row]);
    for (size_t i = 0; headings && i < n; ++i) out += ',' + FormatDouble(t.heading[row * n + i]);
    out += '\n';
  }
  return out;
}

}  // namespace mrcov::io

namespace mrcov::io {
namespace {

// The header TraceToCsv writes for n robots and m obstacles, as column names.
std::vector<std::string> HeaderColumns(size_t n, size_t m, bool headings) {
  std::vector<std::string> columns = {"k"};
  for (size_t i = 1; i <= n; ++i) {
    const std::string s = std::to_string(i);
    for (const char* name : {"x_", "y_", "goal_x_", "goal_y_", "collision_"}) {
      columns.push_back(name + s);
    }
  }
  for (size_t j = 1; j <= m; ++j) {
    const std::string s = std::to_string(j);
    for (const char* name :
         {"obstacle_x_", "obstacle_y_", "observed_x_", "observed_y_", "active_"}) {
      columns.push_back(name + s);
    }
  }
  columns.push_back("position_error");
  columns.push_back("objective");
  for (size_t i = 1; headings && i <= n; ++i) columns.push_back("heading_" + std::to_string(i));
  return columns;
}

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(line.substr(start));
      return fields;
    }
    fields.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

std::string Shown(std::string_view text) {
  size_t cut = std::min<size_t>(text.size(), 40);
  // Not inside a UTF-8 sequence.
  while (cut < text.size() && cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) {
    --cut;
  }
  return "\"" + std::string(text.substr(0, cut)) + (cut < text.size() ? "...\"" : "\"");
}

class RowReader {
 public:
  RowReader(const std::string& file, size_t line, const std::vector<std::string>& columns,
            const std::vector<std::string_view>& fields)
      : file_(file), line_(line), columns_(columns), fields_(fields) {}

  // A position, goal, error or heading: finite in every trace a run writes.
  double Finite() {
    const std::string_view text = fields_[next_];
    double value = 0.0;
    if (!ParseWhole(text, value) || !std::isfinite(value)) Fail("a finite number", Shown(text));
    ++next_;
    return value;
  }

  // The objective: finite, or nan where the run did not compute it; never infinite.
  double FiniteOrNaN() {
    const std::string_view text = fields_[next_];
    double value = 0.0;
    if (!ParseWhole(text, value) || std::isinf(value)) {
      Fail("a finite number or nan (not computed)", Shown(text));
    }
    ++next_;
    return value;
  }

  unsigned char Flag() {
    const std::string_view text = fields_[next_];
    if (text != "0" && text != "1") Fail("0 or 1", Shown(text));
    ++next_;
    return text == "1" ? 1 : 0;
  }

  int Integer() {
    const std::string_view text = fields_[next_];
    int value = 0;
    if (!ParseWhole(text, value)) Fail("an integer", Shown(text));
    ++next_;
    return value;
  }

  [[noreturn]] void Fail(const std::string& expected, const std::string& found) const {
    throw InputError(file_, "line " + std::to_string(line_) + ", column " + columns_[next_],
                     expected, found);
  }

 private:
  const std::string& file_;
  size_t line_;
  const std::vector<std::string>& columns_;
  const std::vector<std::string_view>& fields_;
  size_t next_ = 0;
};

}  // namespace

engine::Trace TraceFromCsv(const std::string& text, const std::string& file) {
  std::vector<std::string_view> lines;
  {
    std::string_view rest(text);
    while (!rest.empty()) {
      const size_t end = rest.find('\n');
      std::string_view line = rest.substr(0, end);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      lines.push_back(line);
      if (end == std::string_view::npos) break;
      rest.remove_prefix(end + 1);
    }
  }
  if (lines.empty() || lines[0].empty()) {
    throw InputError(file, "line 1", "the trace header (k,x_1,y_1,...)", "an empty file");
  }
  const std::vector<std::string_view> header = SplitFields(lines[0]);
  size_t n = 0;
  size_t m = 0;
  bool headings = false;
  for (const std::string_view name : header) {
    if (name.rfind("x_", 0) == 0) ++n;
    if (name.rfind("obstacle_x_", 0) == 0) ++m;
    if (name.rfind("heading_", 0) == 0) headings = true;
  }
  const std::vector<std::string> columns = HeaderColumns(n, m, headings);
  bool header_ok = header.size() == columns.size();
  for (size_t c = 0; header_ok && c < columns.size(); ++c) header_ok = header[c] == columns[c];
  if (!header_ok) {
    throw InputError(file, "line 1",
                     "the header that mrcov run --trace writes (for " + std::to_string(n) +
                         " robots and " + std::to_string(m) + " obstacles: " + columns.front() +
                         "," + columns[1] + ",...," + columns.back() + ")",
                     Shown(lines[0]));
  }
  engine::Trace t;
  t.n_robots = static_cast<Eigen::Index>(n);
  t.n_obstacles = static_cast<Eigen::Index>(m);
  for (size_t l = 1; l < lines.size(); ++l) {
    const size_t line_number = l + 1;
    if (lines[l].empty()) {
      // Only a final newline may leave an empty line.
      if (l + 1 == lines.size()) break;
      throw InputError(file, "line " + std::to_string(line_number), "a row of the trace",
                       "an empty line");
    }
    const std::vector<std::string_view> fields = SplitFields(lines[l]);
    if (fields.size() != columns.size()) {
      throw InputError(file, "line " + std::to_string(line_number),
                       std::to_string(columns.size()) + " comma-separated fields",
                       std::to_string(fields.size()));
    }
    RowReader row(file, line_number, columns, fields);
    const int k = row.Integer();
    if (k != static_cast<int>(t.iteration.size())) {
      throw InputError(file, "line " + std::to_string(line_number) + ", column k",
                       "iteration " + std::to_string(t.iteration.size()), std::to_string(k));
    }
    t.iteration.push_back(k);
    for (size_t i = 0; i < n; ++i) {
      t.robot_x.push_back(row.Finite());
      t.robot_y.push_back(row.Finite());
      t.goal_x.push_back(row.Finite());
      t.goal_y.push_back(row.Finite());
      t.in_collision.push_back(row.Flag());
    }
    for (size_t j = 0; j < m; ++j) {
      t.obstacle_x.push_back(row.Finite());
      t.obstacle_y.push_back(row.Finite());
      t.observed_x.push_back(row.Finite());
      t.observed_y.push_back(row.Finite());
      t.obstacle_active.push_back(row.Flag());
    }
    t.position_error.push_back(row.Finite());
    t.objective.push_back(row.FiniteOrNaN());
    for (size_t i = 0; headings && i < n; ++i) t.heading.push_back(row.Finite());
  }
  if (t.iteration.empty()) {
    throw InputError(file, "line 2", "at least one row after the header", "none");
  }
  return t;
}

}  // namespace mrcov::io
