#include "engine/cli/report_avoidance.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "engine/cli/text_format.h"
#include "engine/io/files.h"
#include "engine/io/findings.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/io/reference_json.h"
#include "engine/statistics.h"

namespace mrcov::cli {
namespace {

// Fig. 2.33 as the report prints it: mean collisions, mean minimum separation (m), mean
// computation time (ms), per method and condition.
struct Published {
  const char* method;
  double collisions, separation, milliseconds;
};
constexpr Published kConditionA[] = {{"vo", 9.203, 0.581, 2.000},
                                     {"rvo", 3.140, 0.831, 2.100},
                                     {"hrvo", 0.053, 0.996, 2.400},
                                     {"orca", 0.038, 1.000, 0.460}};
constexpr Published kConditionB[] = {{"vo", 7.749, 0.624, 2.000},
                                     {"rvo", 9.380, 0.577, 2.100},
                                     {"hrvo", 2.878, 0.836, 2.600},
                                     {"orca", 6.881, 0.757, 0.463}};
constexpr int kAgents[] = {2, 3, 4, 5};
// Condition B's noise on the observed positions and velocities of the other agents.
constexpr double kConditionBNoise = 0.2;

// The mean and the half-width of its 95% Student t interval, as every table of the report gives
// its intervals.
std::string WithInterval(const engine::SampleSummary& s, int decimals) {
  if (s.n == 0) return "-";
  const double half =
      s.n > 1 ? engine::StudentTQuantile(0.95, s.n - 1) * s.sd / std::sqrt(static_cast<double>(s.n))
              : 0;
  return Fixed(s.mean, decimals) + " ± " + Fixed(half, decimals);
}

struct Cell {
  engine::SampleSummary contacts, gap;
  double decision_seconds = 0.0;
};

// One study's cells by (method, condition): condition 0 is A, 1 is B.
struct RingStudy {
  io::Reference reference;
  std::string commit;
  Cell cells[4][2];
};

RingStudy LoadRing(const std::string& file) {
  RingStudy ring;
  ring.reference = io::LoadReference(file);
  const nlohmann::json summary = io::ParseJson(io::ReadFile(file), file);
  const nlohmann::json& decision = summary.at("run_info").at("decision_seconds_per_robot_step");
  for (size_t m = 0; m < 4; ++m) {
    for (int condition = 0; condition < 2; ++condition) {
      const double noise = condition == 0 ? 0.0 : kConditionBNoise;
      const size_t point = io::PointAt(ring.reference, {{"avoidance.method", kConditionA[m].method},
                                                        {"sensing.robot_position_noise", noise},
                                                        {"sensing.robot_velocity_noise", noise}});
      const io::ReferenceCell* cell = ring.reference.Find(point, "modified");
      const io::ReferenceMetric* contacts =
          cell ? cell->Find("total_swept_robot_contacts") : nullptr;
      const io::ReferenceMetric* gap = cell ? cell->Find("robot_min_gap") : nullptr;
      if (!contacts || !gap) {
        throw io::InputError(file, "results", "the swept contacts and robot gaps of every cell",
                             "none");
      }
      Cell& c = ring.cells[m][condition];
      c.contacts = contacts->sample;
      c.gap = gap->sample;
      for (const nlohmann::json& d : decision) {
        if (d.at("point").get<size_t>() == point && d.at("mean").is_number()) {
          c.decision_seconds = d.at("mean").get<double>();
        }
      }
    }
  }
  return ring;
}

// The methods (indices into the published tables) in order of `value`, highest first, ties in
// the order they come in `order`.
template <typename Value>
std::vector<size_t> Ordering(Value value, std::vector<size_t> order = {0, 1, 2, 3}) {
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return value(a) > value(b); });
  return order;
}

// ", a = b tied" for each pair of neighbours of `order` with the same value: an ordering that
// holds only through the published order of a tie says so.
template <typename Value>
std::string Ties(const std::vector<size_t>& order, Value value) {
  std::string text;
  for (size_t k = 0; k + 1 < order.size(); ++k) {
    if (value(order[k]) == value(order[k + 1])) {
      text += std::string(", ") + kConditionA[order[k]].method + " and " +
              kConditionA[order[k + 1]].method + " tied";
    }
  }
  return text;
}

// The methods' names joined by " > ".
std::string Joined(const std::vector<size_t>& order) {
  std::string text;
  for (size_t k = 0; k < order.size(); ++k) {
    text += (k ? " > " : "") + std::string(kConditionA[order[k]].method);
  }
  return text;
}

}  // namespace

std::string AvoidanceSection(const std::string& folder) {
  std::vector<RingStudy> rings;
  for (int n : kAgents) {
    const std::string file = folder + "/avoidance/ring_to_ring_" + std::to_string(n) + ".json";
    if (!std::filesystem::exists(file)) return "";
    rings.push_back(LoadRing(file));
  }
  std::string md =
      "\n## Avoidance methods against the literature review (Fig. 2.33)\n\n"
      "`studies/avoidance_comparison.json`: Douthwaite, Zhao and Mihaylova's ring-to-ring case "
      "(N agents on a ring of radius 10 crossing to the opposite points of a ring of radius 15, "
      "starts and goals noisy by 0.1 per run; `studies/scenarios/ring_to_ring_N.json`), " +
      std::to_string(rings[0].reference.seed_count) + " seeds per cell, commit " +
      rings[0].reference.commit +
      ". Condition A: exact observations; condition B: Gaussian noise of 0.2 on every observed "
      "position and velocity of the other agents. mrcov's collisions are the steps in which two "
      "agents' discs overlap at some instant (swept contacts, summed over the agents, so one "
      "contact counts for both); its separation is the smallest surface gap between agents "
      "(negative: overlap); its decision time is the avoidance stage's wall time per "
      "agent-step on this machine. The published figures are the paper's, from its own "
      "scenarios, units and machine: only their orderings are comparable. Means ± the half-widths "
      "of "
      "their 95% Student t intervals.\n";
  const char* names[2] = {"A", "B"};
  for (int condition = 0; condition < 2; ++condition) {
    const Published* published = condition == 0 ? kConditionA : kConditionB;
    md += std::string("\n### Condition ") + names[condition] +
          "\n\n| method | published collisions | published separation (m) | published time (ms) "
          "|";
    for (int n : kAgents) md += " N = " + std::to_string(n) + ": contacts | gap | µs |";
    md += "\n|---|---:|---:|---:|";
    for (size_t k = 0; k < std::size(kAgents); ++k) md += "---:|---:|---:|";
    md += "\n";
    for (size_t m = 0; m < 4; ++m) {
      md += std::string("| ") + published[m].method + " | " + Fixed(published[m].collisions, 3) +
            " | " + Fixed(published[m].separation, 3) + " | " +
            Fixed(published[m].milliseconds, 3) + " |";
      for (const RingStudy& ring : rings) {
        const Cell& c = ring.cells[m][condition];
        md += " " + WithInterval(c.contacts, 2) + " | " + WithInterval(c.gap, 3) + " | " +
              Fixed(c.decision_seconds * 1e6, 2) + " |";
      }
      md += "\n";
    }
    const std::vector<size_t> collision_order =
        Ordering([&](size_t m) { return published[m].collisions; });
    const std::vector<size_t> separation_order =
        Ordering([&](size_t m) { return -published[m].separation; });
    const std::string published_collisions = Joined(collision_order);
    const std::string published_separation = Joined(separation_order);
    md +=
        "\nOrderings by mean, from the worst method to the best (most collisions first, "
        "smallest separation first):\n\n";
    md += "| | published | ";
    for (int n : kAgents) md += "N = " + std::to_string(n) + " | ";
    md += "\n|---|---|";
    for (size_t k = 0; k < std::size(kAgents); ++k) md += "---|";
    md += "\n| collisions | " + published_collisions + " |";
    for (const RingStudy& ring : rings) {
      auto mean = [&](size_t m) { return ring.cells[m][condition].contacts.mean; };
      const std::vector<size_t> order = Ordering(mean, collision_order);
      const std::string ours = Joined(order);
      md += " " + ours +
            (ours == published_collisions ? " (**holds**" + Ties(order, mean) + ")" : "") + " |";
    }
    md += "\n| separation | " + published_separation + " |";
    for (const RingStudy& ring : rings) {
      auto gap = [&](size_t m) { return -ring.cells[m][condition].gap.mean; };
      const std::vector<size_t> order = Ordering(gap, separation_order);
      const std::string ours = Joined(order);
      md += " " + ours +
            (ours == published_separation ? " (**holds**" + Ties(order, gap) + ")" : "") + " |";
    }
    md += "\n";
  }
  md +=
      "\nTies in the mean (for example no contact at all under two methods) keep the published "
      "table's order, so a tie never breaks an ordering. `studies/avoidance/coverage_methods.json` "
      "runs every method, and apf, on the report's coverage scenario; its reference is beside "
      "these, and docs/avoidance.md discusses both.\n";
  return md;
}

}  // namespace mrcov::cli
