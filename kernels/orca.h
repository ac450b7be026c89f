#pragma once
// Optimal Reciprocal Collision Avoidance (van den Berg, Guy, Lin and Manocha 2011) against
// other agents: one half-plane of permitted velocities per neighbour, then the velocity nearest
// the preferred one that satisfies them all, or violates them least. The semantics are those of
// RVO2 2.0's Agent::computeNewVelocity (its agent lines, linearProgram1/2/3 and RVO_EPSILON),
// computed in double where RVO2 uses float: results agree to float rounding, not bit for bit.

#include <cstddef>
#include <span>
#include <vector>

namespace mrcov::kernels {

struct Vec2d {
  double x = 0.0;
  double y = 0.0;
};

// A half-plane of velocities bounded by the line through `point` along the unit `direction`.
// The permitted side is to the left of the direction (RVO2's convention): v is permitted when
// det(direction, point - v) <= 0, and that determinant is by how much v violates the line.
struct OrcaLine {
  Vec2d point;
  Vec2d direction;
};

// Agent A and one neighbour B, as A sees them when it builds its line against B.
struct AgentPair {
  Vec2d rel_position;            // p_B - p_A
  Vec2d velocity_a;              // A's current velocity
  Vec2d velocity_b;              // B's current velocity
  double combined_radius = 0.0;  // r_A + r_B
  // The part of the avoidance A takes, in (0, 1]: RVO2 always takes 0.5; 1 against a neighbour
  // that does not avoid back.
  double share = 0.5;
};

// The ORCA half-plane of A against B. With w_rel = v_A - v_B, u is the smallest change of w_rel
// that takes it to the boundary of the velocity obstacle truncated at `time_horizon` (the cone
// of the disc of radius r_A + r_B at p_B - p_A, cut off by the disc of radius
// (r_A + r_B) / time_horizon at (p_B - p_A) / time_horizon), projected on the cut-off circle or
// on the nearer leg as RVO2 decides; the line passes through v_A + share u, normal to u. Pairs
// already overlapping use the cut-off at `time_step` instead, so that they separate within one
// step. As in RVO2, an overlapping pair whose relative velocity is exactly
// (p_B - p_A) / time_step has no direction to push in, and its line is NaN.
OrcaLine AgentLine(const AgentPair& pair, double time_horizon, double time_step);

// Agent A's neighbours as structure-of-arrays, entry t one neighbour B: what AgentPair holds of
// B, each array indexed by t.
struct AgentNeighbours {
  const double* rel_x;  // p_B - p_A
  const double* rel_y;
  const double* velocity_x;  // B's current velocity
  const double* velocity_y;
  const double* combined_radius;
  const double* share;
};

// AgentLine of A (velocity `velocity_a`) against each neighbour in [begin, end) whose share is
// above 0, in order, appended to `lines`: the same lines bit for bit (but for the sign of a
// NaN that infinite or overflowing positions give, the compiler's operand order for a sum of
// two NaNs being its own). With AVX2 four neighbours
// take the lanes of one vector, each lane every operation of AgentLine's branch for it (both
// branches are computed and each lane keeps its own), so that no branch mispredicts on which of
// the cut-off circle and the legs is nearer; the last vector reads up to kAgentLinesPadding
// entries past `end`, which the arrays must hold (any values: their lanes are dropped).
// Allocates nothing when `lines` has the capacity.
inline constexpr std::ptrdiff_t kAgentLinesPadding = 3;
void AppendAgentLines(const AgentNeighbours& neighbours, std::ptrdiff_t begin, std::ptrdiff_t end,
                      Vec2d velocity_a, double time_horizon, double time_step,
                      std::vector<OrcaLine>& lines);

struct Program2Result {
  Vec2d velocity;
  int satisfied = 0;  // the lines satisfied before the first infeasible one (all: lines.size())
};

// RVO2's linearProgram2: incremental 2-D linear program over the disc of radius `max_speed`.
// With `direction_opt` false, the velocity nearest `optimum` satisfying every line; with it true,
// the velocity furthest along the unit vector `optimum`. Stops at the first line that, with the
// disc and the lines before it, leaves nothing feasible, and returns the velocity that satisfied
// the lines before it.
Program2Result LinearProgram2(std::span<const OrcaLine> lines, double max_speed, Vec2d optimum,
                              bool direction_opt);

// RVO2's linearProgram3: from `velocity` (satisfying lines [0, begin_line), as LinearProgram2
// leaves it), the velocity in the disc that minimises the largest violation of the lines
// [fixed_lines, n), subject to the first `fixed_lines` lines held exactly (RVO2's obstacle
// lines). `scratch` receives the projected lines of each 1-D subproblem: nothing is allocated
// when its capacity is at least lines.size().
Vec2d LinearProgram3(std::span<const OrcaLine> lines, int fixed_lines, int begin_line,
                     double max_speed, Vec2d velocity, std::vector<OrcaLine>& scratch);

// A's new velocity, as RVO2's computeNewVelocity chooses it from its lines: LinearProgram2
// towards `preferred`, and LinearProgram3 from where it stopped when the lines are infeasible.
// Allocates nothing when scratch.capacity() >= lines.size().
Vec2d SolveOrca(std::span<const OrcaLine> lines, int fixed_lines, double max_speed, Vec2d preferred,
                std::vector<OrcaLine>& scratch);

}  // namespace mrcov::kernels
