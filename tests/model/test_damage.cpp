#include "model/damage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace crush::tavares {
namespace {

// The damage equation inverted explicitly: the ratio e_c/E that produces damage D,
// ratio(D) = D^(5/(2γ)) (2γ − 5D + 5) / (2γ). Increasing in D on [0, 1].
double ratio_for_damage(double d, double gamma) {
  return std::pow(d, 5.0 / (2.0 * gamma)) * (2.0 * gamma - 5.0 * d + 5.0) / (2.0 * gamma);
}

// Independent solver for the tests: plain bisection of ratio_for_damage(D) = ratio.
double bisect_damage(double ratio, double gamma) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (ratio_for_damage(mid, gamma) < ratio ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(Damage, ResidualOfTheImplicitEquationIsBelow1e12) {
  for (double gamma : {2.0, 5.0, 7.0}) {
    for (double ratio :
         {1e-6, 1e-4, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 0.999, 1 - 1e-6, 1 - 1e-9}) {
      const double d = solve_damage(ratio, gamma);
      EXPECT_GT(d, 0.0);
      EXPECT_LT(d, 1.0);
      EXPECT_LE(std::abs(d - damage_rhs(d, ratio, gamma)), 1e-12)
          << "gamma " << gamma << " ratio " << ratio << " D* " << d;
    }
  }
}

TEST(Damage, AgreesWithTheExplicitInverse) {
  for (double gamma : {2.0, 5.0, 7.0})
    for (double d : {1e-6, 0.01, 0.2, 0.5, 0.8, 0.95})
      EXPECT_NEAR(solve_damage(ratio_for_damage(d, gamma), gamma), d, 1e-12 * (1 + d / (1 - d)))
          << "gamma " << gamma;
}

TEST(Damage, SmallRatioFollowsTheLeadingOrder) {
  // D* → [2γ r / (2γ + 5)]^(2γ/5) as r → 0; at γ = 5, D* ≈ (2r/3)².
  const double r = 1e-6;
  EXPECT_NEAR(solve_damage(r, 5.0), std::pow(2.0 * r / 3.0, 2.0),
              1e-6 * std::pow(2.0 * r / 3.0, 2.0));
  EXPECT_EQ(solve_damage(0.0, 5.0), 0.0);
}

TEST(Damage, IncreasesWithTheRatio) {
  for (double gamma : {2.0, 5.0, 7.0}) {
    double previous = 0.0;
    for (double ratio = 0.001; ratio < 1.0; ratio += 0.001) {
      const double d = solve_damage(ratio, gamma);
      EXPECT_GT(d, previous) << "gamma " << gamma << " ratio " << ratio;
      previous = d;
    }
  }
}

TEST(Damage, RepeatedSubCriticalLoadsWeakenMonotonically) {
  const double gamma = 5.0, e_c = 60.0;
  double e = 150.0, e_independent = 150.0;
  for (int n = 1; n <= 40 && e_c < e; ++n) {
    const double next = next_fracture_energy(e, e_c, gamma, 0.1);
    EXPECT_LT(next, e) << "cycle " << n;
    e = next;
    e_independent *= 1.0 - bisect_damage(e_c / e_independent, gamma);
    EXPECT_NEAR(e, e_independent, 1e-12 * e_independent) << "cycle " << n;
  }
  // Weakening accelerates: the ratio grows each cycle, so eventually the same load breaks it.
  EXPECT_LE(e, e_c * 1.7);
}

TEST(Damage, LoadsBelowEminDoNothing) {
  EXPECT_EQ(next_fracture_energy(150.0, 0.05, 5.0, 0.1), 150.0);
  EXPECT_EQ(next_fracture_energy(150.0, 0.0, 5.0, 0.1), 150.0);
  EXPECT_LT(next_fracture_energy(150.0, 0.1, 5.0, 0.1), 150.0);
}

TEST(Damage, RatioOfOneIsBreakageNotDamage) {
  EXPECT_THROW(solve_damage(1.0, 5.0), std::invalid_argument);
  EXPECT_THROW(solve_damage(-0.1, 5.0), std::invalid_argument);
  EXPECT_THROW(solve_damage(std::nan(""), 5.0), std::invalid_argument);
  EXPECT_THROW(solve_damage(0.5, 0.0), std::invalid_argument);
  try {
    next_fracture_energy(100.0, 120.0, 5.0);
    FAIL() << "breakage accepted as damage";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("breakage"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace crush::tavares
