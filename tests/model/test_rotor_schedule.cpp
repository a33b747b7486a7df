// Tests of crush::RotorSchedule: the mesh of a rotor turned in jumps is never farther from the true
// rotation than the rule allows, turns by exactly the true angle over a window, and catches up after
// a hold.
#include "model/rotor_schedule.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crush {
namespace {

constexpr double kReach = 0.2;      // m, the rim of the rotary tester
constexpr double kOmega = 104.72;   // rad/s, 1000 rpm
constexpr double kDt = 1.5e-7;      // s

TEST(RotorSchedule, EveryStepFollowsTheTrueAngle) {
  RotorSchedule s(kReach);
  s.jump_every(1);
  double turned = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double turn = s.advance(kOmega, kDt, false);
    EXPECT_EQ(turn, kOmega * kDt);  // as move/mesh turns it
    turned += turn;
  }
  EXPECT_NEAR(s.true_angle(), 1000 * kOmega * kDt, 1e-14);
  EXPECT_NEAR(turned, s.true_angle(), 1e-14);
  EXPECT_LT(s.lag(), 1e-15);
}

TEST(RotorSchedule, EveryKIsCentredOnTheTrueAngle) {
  for (int k : {2, 5, 10, 33}) {
    RotorSchedule s(kReach);
    s.jump_every(k);
    int jumps = 0;
    double worst = 0.0, turned = 0.0, mean_error = 0.0;
    const int n = 100 * k;
    for (int i = 0; i < n; ++i) {
      const double turn = s.advance(kOmega, kDt, false);
      if (turn != 0.0) ++jumps;
      turned += turn;
      worst = std::max(worst, s.lag());
      mean_error += (s.mesh_angle() - s.true_angle()) / n;
    }
    const double bound = 0.5 * (k - 1) * kOmega * kDt * kReach;
    EXPECT_EQ(jumps, 100) << "K = " << k;
    EXPECT_NEAR(worst, bound, 1e-12 * kReach) << "K = " << k;
    EXPECT_NEAR(mean_error, 0.0, 1e-12) << "K = " << k;  // centred: no systematic lag
    EXPECT_NEAR(turned, s.mesh_angle(), 1e-13);
    // At the middle of the last window the mesh is exactly where the true rotation is.
    EXPECT_NEAR(s.mesh_angle(), (n - k + 1 + 0.5 * (k - 1)) * kOmega * kDt, 1e-12);
  }
}

TEST(RotorSchedule, LagRuleKeepsTheErrorBelowTheAllowedLag) {
  const double allowed = 0.05 * 1e-3;  // 5 % of a 1 mm radius
  RotorSchedule s(kReach);
  s.allowed_lag(allowed);
  int jumps = 0;
  double worst = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    if (s.advance(kOmega, kDt, false) != 0.0) ++jumps;
    worst = std::max(worst, s.lag());
  }
  const double rim_step = kOmega * kReach * kDt;
  EXPECT_LE(worst, allowed * (1 + 1e-9));
  EXPECT_GT(worst, allowed - rim_step);
  const double expected = n * rim_step / (2 * allowed);  // a jump per 2D of rim travel
  EXPECT_NEAR(jumps, expected, 0.02 * expected + 2);
}

TEST(RotorSchedule, LagRuleUnderASpeedRampAndReversal) {
  const double allowed = 2e-5;
  RotorSchedule s(kReach);
  s.allowed_lag(allowed);
  double worst = 0.0, t = 0.0;
  for (int i = 0; i < 400000; ++i) {
    t += kDt;
    const double omega = kOmega * std::sin(2 * M_PI * t / 0.03);  // up, down, backwards
    s.advance(omega, kDt, false);
    worst = std::max(worst, s.lag());
  }
  EXPECT_LE(worst, allowed * (1 + 1e-9));
  EXPECT_NEAR(s.true_angle(), kOmega * 0.03 / (2 * M_PI) * (1 - std::cos(2 * M_PI * t / 0.03)), 1e-6);
}

TEST(RotorSchedule, LagBelowOneStepTurnsEveryStep) {
  RotorSchedule s(kReach);
  s.allowed_lag(0.1 * kOmega * kReach * kDt);
  for (int i = 0; i < 100; ++i) EXPECT_NEAR(s.advance(kOmega, kDt, false), kOmega * kDt, 1e-15);
  EXPECT_LT(s.lag(), 1e-15);
}

TEST(RotorSchedule, StandingRotorNeverJumps) {
  RotorSchedule s(kReach);
  s.allowed_lag(1e-5);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(s.advance(0.0, kDt, false), 0.0);
  EXPECT_EQ(s.mesh_angle(), 0.0);
}

TEST(RotorSchedule, HoldThenCatchUpByTheAccumulatedAngle) {
  for (int every : {0, 1, 7}) {
    RotorSchedule s(kReach);
    if (every) s.jump_every(every);
    else s.allowed_lag(1e-5);
    for (int i = 0; i < 10; ++i) s.advance(kOmega, kDt, false);
    const double before = s.mesh_angle();
    for (int i = 0; i < 5000; ++i) EXPECT_EQ(s.advance(kOmega, kDt, true), 0.0);
    EXPECT_EQ(s.mesh_angle(), before);
    const double turn = s.advance(kOmega, kDt, false);
    EXPECT_GT(turn, 4999 * kOmega * kDt);
    const double bound = every ? 0.5 * (every - 1) * kOmega * kDt * kReach : 1e-5;
    EXPECT_LE(s.lag(), bound + 1e-15) << "every " << every;
  }
}

TEST(RotorSchedule, BadInputIsRefused) {
  EXPECT_THROW(RotorSchedule(0.0), std::runtime_error);
  RotorSchedule s(kReach);
  EXPECT_THROW(s.jump_every(0), std::runtime_error);
  EXPECT_THROW(s.allowed_lag(-1.0), std::runtime_error);
  try {
    s.jump_every(-3);
    FAIL();
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("every -3"), std::string::npos);
  }
}

}  // namespace
}  // namespace crush
