// Velocity Verlet's full-step kinetic energy offset (src/model/verlet_offset.h, docs/model.md §8.1):
// for a harmonic contact, ½mv² + ½Kx² − offset is velocity Verlet's conserved (shadow) energy, so it
// stays constant to round-off through a whole contact while ½mv² + ½Kx² does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/verlet_offset.h"

namespace {

struct Swing {
  double largest_plain = 0.0;      // largest |E − E0| / E0 of ½mv² + ½Kx²
  double largest_corrected = 0.0;  // the same with the offset taken off
};

// A mass m meeting a spring K at speed v0 at a full step (x = 0; x > 0: in contact), integrated with
// velocity Verlet as LIGGGHTS does it, for the steps it stays in contact.
Swing hit_spring(double m, double k, double v0, double dt) {
  double x = 0.0, v = v0;
  const auto force = [&](double at) { return at > 0.0 ? -k * at : 0.0; };
  double f = force(x);
  const auto energy = [&](bool corrected) {
    const double pe = x > 0.0 ? 0.5 * k * x * x : 0.0;
    const double fv[3] = {f, 0.0, 0.0};
    return 0.5 * m * v * v + pe - (corrected ? crush::contact::verlet_offset_translation(dt, fv, m) : 0.0);
  };
  const double e0 = energy(false);
  Swing s;
  for (int step = 0; step < 100000; ++step) {
    v += 0.5 * dt * f / m;
    x += dt * v;
    f = force(x);
    v += 0.5 * dt * f / m;
    if (x <= 0.0) break;  // it has left the spring
    s.largest_plain = std::max(s.largest_plain, std::abs(energy(false) - e0) / e0);
    s.largest_corrected = std::max(s.largest_corrected, std::abs(energy(true) - e0) / e0);
  }
  return s;
}

TEST(VerletOffset, TranslationIsDtSquaredForceSquaredOverEightMass) {
  const double force[3] = {3.0, -4.0, 12.0};  // |F| = 13
  EXPECT_DOUBLE_EQ(crush::contact::verlet_offset_translation(1e-3, force, 2.0), 1e-6 * 169.0 / 16.0);
  EXPECT_EQ(crush::contact::verlet_offset_translation(1e-3, force, 0.0), 0.0);
}

TEST(VerletOffset, RotationSumsThePrincipalAxesWithInertia) {
  const double torque[3] = {1.0, 2.0, 3.0}, inertia[3] = {0.5, 2.0, 0.0};
  EXPECT_DOUBLE_EQ(crush::contact::verlet_offset_rotation(0.1, torque, inertia), 0.01 / 8.0 * (2.0 + 2.0));
}

// With dt = t_c/20 the full-step energy swings by up to (ω dt)²/4 ≈ 6e-3 during the contact; less the
// offset, it is constant to round-off.
TEST(VerletOffset, HarmonicContactConservesTheShadowEnergy) {
  const double m = 0.0076, k = 2.0e6, v0 = 5.0;
  const double contact_time = M_PI * std::sqrt(m / k);
  const Swing s = hit_spring(m, k, v0, contact_time / 20.0);
  EXPECT_GT(s.largest_plain, 3e-3);
  EXPECT_LT(s.largest_corrected, 1e-12);
}

// The offset's share falls with dt² (second order).
TEST(VerletOffset, PlainSwingFallsWithTheSquareOfTheStep) {
  const double m = 0.0076, k = 2.0e6, v0 = 5.0;
  const double contact_time = M_PI * std::sqrt(m / k);
  const double coarse = hit_spring(m, k, v0, contact_time / 20.0).largest_plain;
  const double fine = hit_spring(m, k, v0, contact_time / 40.0).largest_plain;
  EXPECT_NEAR(coarse / fine, 4.0, 0.6);
}

}  // namespace
