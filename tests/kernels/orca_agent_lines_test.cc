// The agent lines of a robot's neighbours in one call (AppendAgentLines): bit for bit
// AgentLine's, in order, for neighbours of a share above 0, in every branch of AgentLine
// (overlapping, cut-off circle, left and right leg), at any offset and count (the vector
// groups and the scalar tail), with degenerate pairs (w = 0 gives NaN lines) among them.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <vector>

#include "engine/rng.h"
#include "kernels/orca.h"

namespace mrcov::kernels {
namespace {

struct Neighbours {
  std::vector<double> rel_x, rel_y, velocity_x, velocity_y, radius, share;
  AgentNeighbours View() const {
    return {rel_x.data(),      rel_y.data(),  velocity_x.data(),
            velocity_y.data(), radius.data(), share.data()};
  }
};

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(AppendAgentLines, EqualsAgentLineBitForBit) {
  constexpr double kHorizon = 5.0;
  constexpr double kStep = 0.1;
  engine::Rng rng(11, engine::Stream::kSamples);
  const Vec2d velocity_a{0.25, -0.125};  // exact, so that w = 0 exactly below
  // Counts of the branches AgentLine takes: overlapping, circle, left leg, right leg.
  std::array<int, 4> branches{};
  int nan_lines = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Neighbours n;
    const int count = trial % 13;
    for (int t = 0; t < count + 2 + kAgentLinesPadding; ++t) {  // the offset, the padding
      const int kind = static_cast<int>(rng.Uniform() * 6.0);
      double radius = 0.5 + 2.0 * rng.Uniform();
      const double angle = 6.283185307179586 * rng.Uniform();
      // Overlapping, near, far, on the boundary (|rel| = r), and at rest with w = 0.
      const double distance = kind == 0   ? radius * rng.Uniform()
                              : kind == 1 ? radius * (1.0 + 0.5 * rng.Uniform())
                              : kind == 2 ? radius * (2.0 + 20.0 * rng.Uniform())
                                          : radius;
      double rx = distance * std::cos(angle);
      double ry = distance * std::sin(angle);
      if (kind == 3) ry = std::sqrt(radius * radius - rx * rx);
      double vx = 2.0 * rng.Uniform() - 1.0;
      double vy = 2.0 * rng.Uniform() - 1.0;
      if (kind == 4) {  // w_rel = rel / step exactly: the overlapping pair's degenerate case
        radius = 2.0;
        rx = 1.0;
        ry = 0.0;
        vx = velocity_a.x - 10.0;
        vy = velocity_a.y;
      }
      n.rel_x.push_back(rx);
      n.rel_y.push_back(ry);
      n.velocity_x.push_back(vx);
      n.velocity_y.push_back(vy);
      n.radius.push_back(radius);
      n.share.push_back(kind == 5 ? 0.0 : (rng.Uniform() < 0.5 ? 0.5 : 1.0));
    }
    const std::ptrdiff_t begin = trial % 3;
    const std::ptrdiff_t end = begin + count;
    std::vector<OrcaLine> lines;
    lines.reserve(static_cast<size_t>(count));
    AppendAgentLines(n.View(), begin, end, velocity_a, kHorizon, kStep, lines);
    std::vector<OrcaLine> expected;
    for (std::ptrdiff_t t = begin; t < end; ++t) {
      const auto s = static_cast<size_t>(t);
      if (!(n.share[s] > 0.0)) continue;
      AgentPair pair;
      pair.rel_position = {n.rel_x[s], n.rel_y[s]};
      pair.velocity_a = velocity_a;
      pair.velocity_b = {n.velocity_x[s], n.velocity_y[s]};
      pair.combined_radius = n.radius[s];
      pair.share = n.share[s];
      expected.push_back(AgentLine(pair, kHorizon, kStep));
      // Which branch AgentLine takes, by its own tests.
      const double dist_sq =
          pair.rel_position.x * pair.rel_position.x + pair.rel_position.y * pair.rel_position.y;
      const double radius_sq = pair.combined_radius * pair.combined_radius;
      const double wx = velocity_a.x - n.velocity_x[s] - pair.rel_position.x / kHorizon;
      const double wy = velocity_a.y - n.velocity_y[s] - pair.rel_position.y / kHorizon;
      const double w_dot_rel = wx * pair.rel_position.x + wy * pair.rel_position.y;
      if (!(dist_sq > radius_sq)) {
        ++branches[0];
      } else if (w_dot_rel < 0.0 && w_dot_rel * w_dot_rel > radius_sq * (wx * wx + wy * wy)) {
        ++branches[1];
      } else {
        ++branches[pair.rel_position.x * wy - pair.rel_position.y * wx > 0.0 ? 2 : 3];
      }
    }
    ASSERT_EQ(lines.size(), expected.size()) << "trial " << trial;
    for (const OrcaLine& line : expected) nan_lines += std::isnan(line.direction.x) ? 1 : 0;
    for (size_t l = 0; l < lines.size(); ++l) {
      EXPECT_TRUE(SameBits(lines[l].point.x, expected[l].point.x)) << trial << " line " << l;
      EXPECT_TRUE(SameBits(lines[l].point.y, expected[l].point.y)) << trial << " line " << l;
      EXPECT_TRUE(SameBits(lines[l].direction.x, expected[l].direction.x))
          << trial << " line " << l;
      EXPECT_TRUE(SameBits(lines[l].direction.y, expected[l].direction.y))
          << trial << " line " << l;
    }
  }
  for (int b = 0; b < 4; ++b) EXPECT_GT(branches[static_cast<size_t>(b)], 50) << "branch " << b;
  EXPECT_GT(nan_lines, 20);
}

}  // namespace
}  // namespace mrcov::kernels
