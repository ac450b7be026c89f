// Velocity Obstacle kernels (eqs. 3.19-3.21, Appendix D): closest approach on hand-made
// cases, candidate scoring, and the choice rule as a randomised property.

#include "kernels/velocity_obstacle.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "engine/rng.h"

namespace mrcov::kernels {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void ExpectApproach(ClosestApproach a, double time, double distance) {
  EXPECT_NEAR(a.time, time, 1e-12);
  EXPECT_NEAR(a.distance, distance, 1e-12);
}

TEST(ClosestApproachOf, HeadOn) {
  // B 10 ahead closing at 2 per time unit: they meet at t = 5.
  ExpectApproach(ClosestApproachOf(10, 0, -2, 0, 10), 5, 0);
  // Offset by 1 sideways: the closest approach is the offset.
  ExpectApproach(ClosestApproachOf(10, 1, -2, 0, 10), 5, 1);
}

TEST(ClosestApproachOf, Oblique) {
  // p + t w = (2 - t, -t): |.|^2 = 2 t^2 - 4 t + 4, smallest at t = 1, distance sqrt(2).
  ExpectApproach(ClosestApproachOf(2, 0, -1, -1, 10), 1, std::sqrt(2.0));
}

TEST(ClosestApproachOf, ParallelPaths) {
  // B 3 to the side and 4 ahead, moving parallel to A's path: abreast at t = 4, 3 apart.
  ExpectApproach(ClosestApproachOf(4, 3, -1, 0, 10), 4, 3);
  // Side by side already, moving along: closest now.
  ExpectApproach(ClosestApproachOf(0, 3, 1, 0, 10), 0, 3);
}

TEST(ClosestApproachOf, RecedingIsClosestNow) {
  ExpectApproach(ClosestApproachOf(3, 4, 1, 1, 10), 0, 5);
  ExpectApproach(ClosestApproachOf(-3, 0, -0.5, 0, 10), 0, 3);
}

TEST(ClosestApproachOf, BeyondTheHorizonIsClampedToIt) {
  // They would meet at t = 50; within t_lim = 10 the gap only shrinks to 80.
  ExpectApproach(ClosestApproachOf(100, 0, -2, 0, 10), 10, 80);
  ExpectApproach(ClosestApproachOf(100, 0, -2, 0, 2.5), 2.5, 95);
}

TEST(ClosestApproachOf, ZeroRelativeVelocityKeepsTheDistance) {
  ExpectApproach(ClosestApproachOf(3, -4, 0, 0, 10), 0, 5);
  ExpectApproach(ClosestApproachOf(0, 0, 0, 0, 10), 0, 0);
}

// Against a dense scan of [0, t_lim]: the closed form is never above the scanned minimum, and
// below it by at most |w| * step / 2 (the distance is |w|-Lipschitz in t).
TEST(ClosestApproachOf, MatchesDenseScanOnRandomCases) {
  engine::Rng rng(5, engine::Stream::kSamples);
  constexpr int kSteps = 4000;
  for (int trial = 0; trial < 500; ++trial) {
    const double px = -8 + 16 * rng.Uniform(), py = -8 + 16 * rng.Uniform();
    const double wx = -3 + 6 * rng.Uniform(), wy = -3 + 6 * rng.Uniform();
    const double t_lim = 0.5 + 10 * rng.Uniform();
    const ClosestApproach a = ClosestApproachOf(px, py, wx, wy, t_lim);
    ASSERT_GE(a.time, 0.0);
    ASSERT_LE(a.time, t_lim);
    EXPECT_NEAR(a.distance, std::hypot(px + a.time * wx, py + a.time * wy), 1e-12);
    double scanned = kInf;
    for (int k = 0; k <= kSteps; ++k) {
      const double t = t_lim * k / kSteps;
      scanned = std::min(scanned, std::hypot(px + t * wx, py + t * wy));
    }
    const double step = t_lim / kSteps;
    EXPECT_LE(a.distance, scanned + 1e-12);
    EXPECT_GE(a.distance, scanned - std::hypot(wx, wy) * step / 2 - 1e-12);
  }
}

struct Threats {
  Eigen::ArrayXd rx, ry, vx, vy, radius;
  explicit Threats(Eigen::Index n) : rx(n), ry(n), vx(n), vy(n), radius(n) {}
  ThreatsRef Ref() const { return {rx, ry, vx, vy, radius}; }
};

struct Scores {
  Eigen::Array<bool, Eigen::Dynamic, 1> free;
  Eigen::ArrayXd gap, first_contact;
  explicit Scores(Eigen::Index n) : free(n), gap(n), first_contact(n) {}
  CandidateScoresRef Ref() { return {free, gap, first_contact}; }
};

struct Candidates {
  Eigen::ArrayXd x, y;
};

Candidates List(std::initializer_list<std::pair<double, double>> velocities) {
  Candidates c{Eigen::ArrayXd(static_cast<Eigen::Index>(velocities.size())),
               Eigen::ArrayXd(static_cast<Eigen::Index>(velocities.size()))};
  Eigen::Index i = 0;
  for (const auto& [vx, vy] : velocities) {
    c.x[i] = vx;
    c.y[i] = vy;
    ++i;
  }
  return c;
}

Scores Score(const Candidates& c, const Threats& t, double t_lim) {
  Scores s(c.x.size());
  ScoreCandidates(c.x, c.y, t.Ref(), t_lim, s.Ref());
  return s;
}

Threats One(double px, double py, double vx, double vy, double radius) {
  Threats t(1);
  t.rx[0] = px;
  t.ry[0] = py;
  t.vx[0] = vx;
  t.vy[0] = vy;
  t.radius[0] = radius;
  return t;
}

TEST(ScoreCandidates, StaticThreatAhead) {
  const Candidates c = List({{1, 0}, {0, 1}, {0, 0}, {-1, 0}});
  const Scores s = Score(c, One(5, 0, 0, 0, 1), 10);
  // Straight at it: contact when 5 - t = 1.
  EXPECT_FALSE(s.free[0]);
  EXPECT_NEAR(s.first_contact[0], 4, 1e-12);
  EXPECT_NEAR(s.gap[0], -1, 1e-12);
  // Sideways, standing still, backing away: closest now, 5 apart.
  for (int k = 1; k < 4; ++k) {
    EXPECT_TRUE(s.free[k]) << "candidate " << k;
    EXPECT_NEAR(s.gap[k], 4, 1e-12) << "candidate " << k;
    EXPECT_EQ(s.first_contact[k], kInf) << "candidate " << k;
  }
}

TEST(ScoreCandidates, MovingThreatHitsAStandingRobot) {
  const Scores s = Score(List({{0, 0}, {0, 1.5}}), One(5, 0, -1, 0, 1), 10);
  EXPECT_FALSE(s.free[0]);
  EXPECT_NEAR(s.first_contact[0], 4, 1e-12);
  // Stepping aside at 1.5: p + t w = (5 - t, -1.5 t) stays >= 5 * 1.5 / hypot(1, 1.5) = 4.16.
  EXPECT_TRUE(s.free[1]);
  EXPECT_NEAR(s.gap[1], 5 * 1.5 / std::hypot(1.0, 1.5) - 1, 1e-12);
}

TEST(ScoreCandidates, GrazingAtExactlyTheRadiusIsFree) {
  const Scores s = Score(List({{1, 0}}), One(5, 1, 0, 0, 1), 10);
  EXPECT_TRUE(s.free[0]);
  EXPECT_EQ(s.gap[0], 0.0);
}

TEST(ScoreCandidates, ContactBeyondTheHorizonIsFree) {
  // Contact would come at t = 19 > t_lim = 10.
  const Scores s = Score(List({{1, 0}}), One(20, 0, 0, 0, 1), 10);
  EXPECT_TRUE(s.free[0]);
  EXPECT_NEAR(s.gap[0], 9, 1e-12);
  // With a longer horizon it is not.
  const Scores longer = Score(List({{1, 0}}), One(20, 0, 0, 0, 1), 30);
  EXPECT_FALSE(longer.free[0]);
  EXPECT_NEAR(longer.first_contact[0], 19, 1e-12);
}

// Already within the radius: free only when separating (p.w > 0), and a non-free candidate
// is in contact from t = 0.
TEST(ScoreCandidates, OverlappingPairIsFreeOnlyWhenSeparating) {
  const Candidates c = List({{-1, 0}, {1, 0}, {0, 0}, {-0.5, 0.5}, {0.5, 0.5}});
  const Scores s = Score(c, One(0.5, 0, 0, 0, 1), 10);
  EXPECT_TRUE(s.free[0]);   // straight away
  EXPECT_FALSE(s.free[1]);  // straight in
  EXPECT_FALSE(s.free[2]);  // standing still does not separate
  EXPECT_TRUE(s.free[3]);   // away and sideways
  EXPECT_FALSE(s.free[4]);  // in and sideways
  for (int k : {1, 2, 4}) EXPECT_EQ(s.first_contact[k], 0.0) << "candidate " << k;
  // A separating candidate is free even though its gap is negative now.
  EXPECT_LT(s.gap[0], 0.0);
}

TEST(ScoreCandidates, ThreatsCombine) {
  Threats t(2);
  t.rx << 5, 0;
  t.ry << 0, 6;
  t.vx << 0, 0;
  t.vy << 0, 0;
  t.radius << 1, 2;
  const Candidates c = List({{1, 0}, {0, 1}, {1, 1}, {-1, -1}});
  const Scores s = Score(c, t, 10);
  // Towards the first threat (contact at 4), towards the second (at 4), between them, away.
  EXPECT_FALSE(s.free[0]);
  EXPECT_FALSE(s.free[1]);
  EXPECT_NEAR(s.first_contact[0], 4, 1e-12);
  EXPECT_NEAR(s.first_contact[1], 4, 1e-12);
  EXPECT_NEAR(s.gap[1], -2, 1e-12);
  // (1, 1) passes the first threat at 5 / sqrt(2) = 3.54 and the second at 6 / sqrt(2) = 4.24:
  // the gap is the smaller margin, 3.54 - 1 against 4.24 - 2.
  EXPECT_TRUE(s.free[2]);
  EXPECT_NEAR(s.gap[2], 6 / std::sqrt(2.0) - 2, 1e-12);
  EXPECT_TRUE(s.free[3]);
  EXPECT_NEAR(s.gap[3], 4, 1e-12);
}

TEST(ScoreCandidates, NoThreatsLeavesEverythingFree) {
  const Candidates c = List({{1, 0}, {0, 0}});
  const Scores s = Score(c, Threats(0), 10);
  EXPECT_TRUE(s.free.all());
  EXPECT_EQ(s.gap[0], kInf);
  EXPECT_EQ(s.first_contact[1], kInf);
}

TEST(ChooseCandidate, NearestFreeToPreferredTiesToLowestIndex) {
  const Candidates c = List({{1, 0}, {0, 1}, {-1, 0}, {0.6, 0.6}});
  Scores s(4);
  s.free << true, true, true, false;
  s.gap.setZero();
  s.first_contact.setConstant(kInf);
  // (0.6, 0.6) would be nearest to (0.5, 0.5) but is not free; 0 and 1 are equally near.
  EXPECT_EQ(ChooseCandidate(c.x, c.y, 0.5, 0.5, s.Ref()), 0);
  s.free[0] = false;
  EXPECT_EQ(ChooseCandidate(c.x, c.y, 0.5, 0.5, s.Ref()), 1);
  s.free[3] = true;
  EXPECT_EQ(ChooseCandidate(c.x, c.y, 0.5, 0.5, s.Ref()), 3);
}

TEST(ChooseCandidate, NoneFreeTakesLatestContactThenLargestGap) {
  const Candidates c = List({{1, 0}, {0, 1}, {-1, 0}, {0, -1}});
  Scores s(4);
  s.free.setConstant(false);
  s.first_contact << 1, 3, 3, 2;
  s.gap << -1, -0.5, -0.2, 0;
  EXPECT_EQ(ChooseCandidate(c.x, c.y, 1, 0, s.Ref()), 2);
  s.first_contact.setConstant(0);
  EXPECT_EQ(ChooseCandidate(c.x, c.y, 1, 0, s.Ref()), 3);
}

// [u*, 0, the polar set of 8 speeds x 32 headings in (0, v_max]], as the engine builds them.
Candidates EngineCandidates(double ux, double uy, double speed_max) {
  Candidates c{Eigen::ArrayXd::Zero(2 + 8 * 32), Eigen::ArrayXd::Zero(2 + 8 * 32)};
  c.x[0] = ux;
  c.y[0] = uy;
  Eigen::Index k = 2;
  for (int speed = 1; speed <= 8; ++speed) {
    for (int heading = 0; heading < 32; ++heading) {
      const double angle = 2 * std::numbers::pi * heading / 32;
      c.x[k] = speed_max * speed / 8 * std::cos(angle);
      c.y[k] = speed_max * speed / 8 * std::sin(angle);
      ++k;
    }
  }
  return c;
}

// Randomised threat sets (1 to 6 threats within 4 of the robot, speeds up to 1.5, combined
// radii 1.75 or 2.25 as with the reference robots, obstacle and clearance). Properties:
// - free is the documented rule, threat by threat;
// - the VO picks u* (candidate 0) whenever it is free;
// - it never picks a non-free candidate when some candidate is free, and picks the free one
//   nearest to u*;
// - with none free, it picks the latest first contact, then the largest gap.
// One to six threats around the robot at random, moving at up to speed_max, of the reference's
// obstacle or robot radius.
Threats RandomThreats(engine::Rng& rng, double speed_max) {
  Threats t(1 + static_cast<Eigen::Index>(rng.Uniform() * 6));
  for (Eigen::Index b = 0; b < t.rx.size(); ++b) {
    t.rx[b] = -4 + 8 * rng.Uniform();
    t.ry[b] = -4 + 8 * rng.Uniform();
    t.vx[b] = speed_max * (2 * rng.Uniform() - 1);
    t.vy[b] = speed_max * (2 * rng.Uniform() - 1);
    t.radius[b] = rng.Uniform() < 0.5 ? 1.75 : 2.25;
  }
  return t;
}

TEST(ChooseCandidate, RandomisedThreatSetsHonourTheFreeFlag) {
  constexpr double kSpeedMax = 1.5;
  constexpr double kHorizon = 10;
  engine::Rng rng(42, engine::Stream::kSamples);
  int u_star_free = 0, other_free = 0, none_free = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    double ux, uy;
    do {
      ux = kSpeedMax * (2 * rng.Uniform() - 1);
      uy = kSpeedMax * (2 * rng.Uniform() - 1);
    } while (std::hypot(ux, uy) > kSpeedMax);
    const Candidates c = EngineCandidates(ux, uy, kSpeedMax);
    const Threats t = RandomThreats(rng, kSpeedMax);
    Scores s = Score(c, t, kHorizon);
    for (Eigen::Index k = 0; k < c.x.size(); ++k) {
      bool expected = true;
      for (Eigen::Index b = 0; b < t.rx.size(); ++b) {
        const double wx = t.vx[b] - c.x[k], wy = t.vy[b] - c.y[k];
        const bool overlapping = std::hypot(t.rx[b], t.ry[b]) < t.radius[b];
        expected = expected &&
                   (overlapping ? t.rx[b] * wx + t.ry[b] * wy > 0
                                : ClosestApproachOf(t.rx[b], t.ry[b], wx, wy, kHorizon).distance >=
                                      t.radius[b]);
      }
      ASSERT_EQ(s.free[k], expected) << "trial " << trial << ", candidate " << k;
    }
    const Eigen::Index chosen = ChooseCandidate(c.x, c.y, ux, uy, s.Ref());
    ASSERT_GE(chosen, 0);
    ASSERT_LT(chosen, c.x.size());
    auto d2 = [&](Eigen::Index k) { return std::pow(c.x[k] - ux, 2) + std::pow(c.y[k] - uy, 2); };
    if (s.free[0]) {
      ++u_star_free;
      EXPECT_EQ(chosen, 0) << "trial " << trial;
    } else if (s.free.any()) {
      ++other_free;
      EXPECT_TRUE(s.free[chosen]) << "trial " << trial;
      for (Eigen::Index k = 0; k < c.x.size(); ++k) {
        if (s.free[k]) {
          EXPECT_LE(d2(chosen), d2(k)) << "trial " << trial << ", candidate " << k;
        }
      }
    } else {
      ++none_free;
      for (Eigen::Index k = 0; k < c.x.size(); ++k) {
        const bool better =
            s.first_contact[k] > s.first_contact[chosen] ||
            (s.first_contact[k] == s.first_contact[chosen] && s.gap[k] > s.gap[chosen]);
        EXPECT_FALSE(better) << "trial " << trial << ": candidate " << k << " beats " << chosen;
      }
    }
  }
  // Every branch of the rule was exercised, so the properties above are not vacuous.
  EXPECT_GT(u_star_free, 100);
  EXPECT_GT(other_free, 100);
  EXPECT_GT(none_free, 100);
}

// First contact of a single non-overlapping threat: the earliest time the distance equals the
// radius, no later than the closest approach.
TEST(ScoreCandidates, FirstContactIsWhereTheDistanceReachesTheRadius) {
  engine::Rng rng(8, engine::Stream::kSamples);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Threats t = One(-5 + 10 * rng.Uniform(), -5 + 10 * rng.Uniform(),
                          -1.5 + 3 * rng.Uniform(), -1.5 + 3 * rng.Uniform(), 1.75);
    if (std::hypot(t.rx[0], t.ry[0]) <= t.radius[0]) continue;
    const Candidates c = List({{-1.5 + 3 * rng.Uniform(), -1.5 + 3 * rng.Uniform()}});
    const Scores s = Score(c, t, 10);
    if (s.free[0]) continue;
    ++checked;
    const double wx = t.vx[0] - c.x[0], wy = t.vy[0] - c.y[0];
    const double tc = s.first_contact[0];
    EXPECT_GE(tc, 0.0);
    EXPECT_LE(tc, ClosestApproachOf(t.rx[0], t.ry[0], wx, wy, 10).time + 1e-12);
    EXPECT_NEAR(std::hypot(t.rx[0] + tc * wx, t.ry[0] + tc * wy), t.radius[0], 1e-9);
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace mrcov::kernels

namespace mrcov::kernels {
namespace {

// A group scored alone gets, bit for bit, the scores it gets among all candidates: every group
// at an offset that is a multiple of kCandidateGroup, against random threats (the engine's
// candidate set of 258, whose blocks of 64 and scalar tail the groups must match).
TEST(ScoreCandidateGroup, EqualsTheGroupsScoresAmongAllCandidates) {
  constexpr double kSpeedMax = 1.5;
  engine::Rng rng(7, engine::Stream::kSamples);
  for (int trial = 0; trial < 500; ++trial) {
    const Candidates c =
        EngineCandidates(kSpeedMax * rng.Uniform(), -kSpeedMax * rng.Uniform(), kSpeedMax);
    const Threats t = RandomThreats(rng, kSpeedMax);
    const double horizon = rng.Uniform() < 0.5 ? 10.0 : 2.0;
    Scores all = Score(c, t, horizon);
    const Eigen::Index n = c.x.size();
    for (Eigen::Index first = 0; first + kCandidateGroup <= n; first += kCandidateGroup) {
      Scores group(kCandidateGroup);
      ScoreCandidateGroup(c.x.segment(first, kCandidateGroup), c.y.segment(first, kCandidateGroup),
                          t.Ref(), horizon, group.Ref());
      for (Eigen::Index k = 0; k < kCandidateGroup; ++k) {
        ASSERT_EQ(group.free[k], all.free[first + k]) << "trial " << trial << " c " << first + k;
        ASSERT_EQ(std::bit_cast<uint64_t>(group.gap[k]),
                  std::bit_cast<uint64_t>(all.gap[first + k]))
            << "trial " << trial << " c " << first + k;
        ASSERT_EQ(std::bit_cast<uint64_t>(group.first_contact[k]),
                  std::bit_cast<uint64_t>(all.first_contact[first + k]))
            << "trial " << trial << " c " << first + k;
      }
    }
    // The last (n mod kCandidateGroup) candidates, scored alone, are the scalar tail.
    const Eigen::Index tail = n % kCandidateGroup;
    Scores rest = Score({c.x.tail(tail), c.y.tail(tail)}, t, horizon);
    for (Eigen::Index k = 0; k < tail; ++k) {
      ASSERT_EQ(std::bit_cast<uint64_t>(rest.gap[k]),
                std::bit_cast<uint64_t>(all.gap[n - tail + k]));
      ASSERT_EQ(rest.free[k], all.free[n - tail + k]);
    }
  }
}

}  // namespace
}  // namespace mrcov::kernels
