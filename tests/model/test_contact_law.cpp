// The contact laws of docs/model.md §2 against their analytic consequences, integrated as a 1-D
// collision.
#include "model/contact_law.h"

#include <gtest/gtest.h>

#include <cmath>

namespace crush::contact {
namespace {

struct Collision {
  double restitution, contact_time, peak_force, residual_overlap, peak_overlap;
};

// A mass m hits a fixed obstacle at speed v0; velocity Verlet with step dt.
Collision collide(const NormalLaw &law, double m, double v0, double dt) {
  double s = 0.0, v = v0, force = 0.0, s_prev = 0.0, t = 0.0;
  Collision c{};
  bool touched = false;
  for (int step = 0; step < 10000000; ++step) {
    v -= 0.5 * dt * force / m;
    s += v * dt;
    t += dt;
    if (s > 0.0) {
      touched = true;
      force = hysteretic_normal_force(law, s, s - s_prev, force);
      s_prev = s;
      c.peak_force = std::max(c.peak_force, force);
      c.peak_overlap = std::max(c.peak_overlap, s);
      if (force == 0.0 && v < 0.0 && c.residual_overlap == 0.0) c.residual_overlap = s;
    } else {
      force = 0.0;
      s_prev = 0.0;
      if (touched && v < 0.0) break;
    }
    v -= 0.5 * dt * force / m;
    if (touched && force > 0.0) c.contact_time = t;
  }
  c.restitution = -v / v0;
  return c;
}

class HystereticCollision : public testing::TestWithParam<double> {};

TEST_P(HystereticCollision, MatchesAnalyticRestitutionTimeForceAndResidualOverlap) {
  const double e = GetParam(), m = 0.0076, v0 = 20.0, k = 3.0e8;
  const NormalLaw law = NormalLaw::from_restitution(k, e, 0.0);
  const double t_expected = 0.5 * M_PI * std::sqrt(m / k) * (1.0 + e);
  const Collision c = collide(law, m, v0, t_expected / 20000.0);
  EXPECT_NEAR(c.restitution, e, 1e-3 * e);
  EXPECT_NEAR(c.contact_time, t_expected, 2e-3 * t_expected);
  EXPECT_NEAR(c.peak_force, v0 * std::sqrt(m * k), 1e-3 * v0 * std::sqrt(m * k));
  if (e < 1.0) {
    const double residual = c.peak_overlap * (1.0 - e * e);
    EXPECT_NEAR(c.residual_overlap, residual, 2e-3 * c.peak_overlap);
  }
}

INSTANTIATE_TEST_SUITE_P(Restitution, HystereticCollision,
                         testing::Values(0.1, 0.2, 0.5, 0.9, 1.0));

TEST(HystereticNormalForce, UnloadsOnTheStiffBranchAndReloadsToTheLoadingLine) {
  const NormalLaw law = NormalLaw::from_restitution(1.0, 0.5, 0.0);  // K_nu = 4
  EXPECT_DOUBLE_EQ(hysteretic_normal_force(law, 1.0, 1.0, 0.0), 1.0);     // first touch: K_nl s
  EXPECT_DOUBLE_EQ(hysteretic_normal_force(law, 0.9, -0.1, 1.0), 0.6);    // F_prev + K_nu Δs
  EXPECT_DOUBLE_EQ(hysteretic_normal_force(law, 0.95, 0.05, 0.6), 0.8);   // reload, stiff line
  EXPECT_DOUBLE_EQ(hysteretic_normal_force(law, 1.2, 0.25, 0.8), 1.2);    // back on K_nl s
  EXPECT_DOUBLE_EQ(hysteretic_normal_force(law, 0.5, -0.4, 1.0), 0.0);    // never negative
  const NormalLaw residual = NormalLaw::from_restitution(1.0, 0.5, 0.1);
  EXPECT_DOUBLE_EQ(hysteretic_normal_force(residual, 0.5, -0.4, 1.0), 0.05);  // λ K_nl s
}

TEST(Stiffness, SeriesRuleAndBodySize) {
  EXPECT_DOUBLE_EQ(series_stiffness(2.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(body_stiffness(1.54e10, 0.02, 0.5), 0.5 * 1.54e10 * 0.02);
  const double d = 0.02, rho = 2700.0;
  EXPECT_NEAR(body_size(rho * M_PI * d * d * d / 6.0, rho), d, 1e-15);
}

TEST(Stiffness, BodySizeOfAPlainSphereIsItsDiameterAndOfAClumpItsVolumeEquivalentDiameter) {
  const double d = 0.02, rho = 2700.0, sphere_mass = rho * M_PI * d * d * d / 6.0;
  EXPECT_EQ(body_size(sphere_mass, rho, d / 2), d);  // the sphere is the whole body
  // A clump of three such spheres: L = d·3^(1/3), whatever the radius of the sphere in contact.
  EXPECT_NEAR(body_size(3 * sphere_mass, rho, d / 2), d * std::cbrt(3.0), 1e-15);
  EXPECT_NEAR(body_size(3 * sphere_mass, rho, d / 4), d * std::cbrt(3.0), 1e-15);
}

TEST(Tangential, SticksBelowStaticLimitThenSlidesAtDynamicLimit) {
  const double n[3] = {0, 0, 1}, v[3] = {-1.0, 0, 0};
  const Friction friction{0.5, 0.2};
  TangentialState state{{0, 0, 0}, false};
  tangential_step(state, n, v, 100.0, 1e-3, 1.0, friction);  // trial 0.1 < 0.5
  EXPECT_DOUBLE_EQ(state.force[0], 0.1);
  EXPECT_FALSE(state.sliding);
  for (int i = 0; i < 4; ++i) tangential_step(state, n, v, 100.0, 1e-3, 1.0, friction);
  EXPECT_NEAR(state.force[0], 0.5, 1e-12);  // exactly at μ_s F_n: still sticks
  EXPECT_FALSE(state.sliding);
  tangential_step(state, n, v, 100.0, 1e-3, 1.0, friction);  // 0.6 > 0.5: slides
  EXPECT_TRUE(state.sliding);
  EXPECT_DOUBLE_EQ(state.force[0], 0.2);
  const double back[3] = {0.5, 0, 0};  // reversing: trial 0.15 < μ_d F_n sticks again
  tangential_step(state, n, back, 100.0, 1e-3, 1.0, friction);
  EXPECT_FALSE(state.sliding);
  EXPECT_DOUBLE_EQ(state.force[0], 0.15);
}

// A contact that slid and came to rest sticks again: its force sat at the dynamic cap μ_d·F_n,
// F_n then shrank a little, and a later load between μ_d·F_n and μ_s·F_n is held (static
// friction), not capped at μ_d·F_n as if the contact were still sliding.
TEST(Tangential, ContactAtRestAfterSlidingSticksAndHoldsUpToStaticLimit) {
  const double n[3] = {0, 0, 1}, slip[3] = {-1.0, 0, 0}, rest[3] = {0, 0, 0}, load[3] = {-1.0, 0, 0};
  const Friction friction{0.5, 0.2};
  TangentialState state{{0, 0, 0}, false};
  for (int i = 0; i < 6; ++i) tangential_step(state, n, slip, 100.0, 1e-3, 1.0, friction);
  ASSERT_TRUE(state.sliding);
  EXPECT_DOUBLE_EQ(state.force[0], 0.2);
  tangential_step(state, n, rest, 100.0, 1e-3, 0.99, friction);  // at rest, F_n shrinks by 1 %
  EXPECT_FALSE(state.sliding);
  EXPECT_DOUBLE_EQ(state.force[0], 0.2);  // 0.2 ≤ μ_s·0.99: held
  for (int i = 0; i < 2; ++i) tangential_step(state, n, load, 100.0, 1e-3, 0.99, friction);
  EXPECT_FALSE(state.sliding);
  EXPECT_NEAR(state.force[0], 0.4, 1e-12);  // above μ_d·F_n = 0.198, below μ_s·F_n = 0.495
  // Slip that goes on keeps the contact sliding at the dynamic limit.
  for (int i = 0; i < 2; ++i) tangential_step(state, n, slip, 100.0, 1e-3, 0.99, friction);
  EXPECT_TRUE(state.sliding);
  tangential_step(state, n, slip, 100.0, 1e-3, 0.99, friction);
  EXPECT_TRUE(state.sliding);
  EXPECT_DOUBLE_EQ(state.force[0], 0.2 * 0.99);
}

TEST(Tangential, SpringRotatesWithTheContactPlaneKeepingItsMagnitude) {
  const double n[3] = {0, std::sin(0.1), std::cos(0.1)}, v[3] = {0, 0, 0};
  TangentialState state{{0, 0.3, 0}, false};
  tangential_step(state, n, v, 1.0, 1.0, 10.0, {0.5, 0.5});
  const double dot = state.force[1] * n[1] + state.force[2] * n[2];
  EXPECT_NEAR(dot, 0.0, 1e-15);
  EXPECT_NEAR(std::hypot(state.force[1], state.force[2]), 0.3, 1e-15);
}

TEST(Energy, ShareFollowsTheBodySpring) {
  EXPECT_DOUBLE_EQ(contact_energy_share(3.0, 4.0, 5.0), 2.5);
  EXPECT_DOUBLE_EQ(critical_time(4.0, 1.0), 4.0);
}

}  // namespace
}  // namespace crush::contact
