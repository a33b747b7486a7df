// Fidelity of a sphere clump to its polyhedron (docs/model.md §3.6) against closed forms, and the
// surface-reaching clump of the seven particles.
#include "model/clump_fidelity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>

#include "model/shape_generator.h"

namespace crush {
namespace {

// The polyhedron circumscribed about a sphere of radius r: its tangent planes at n directions.
ConvexPolyhedron circumscribed(double r, int n) {
  std::vector<Plane> planes;
  for (const Eigen::Vector3d &u : fibonacci_directions(n)) planes.push_back({u, r});
  return ConvexPolyhedron::from_planes(planes);
}

TEST(ClumpFidelity, CubeAndItsInscribedSphere) {
  const ConvexPolyhedron cube = ConvexPolyhedron::box({0, 0, 0}, {1, 1, 1});
  const std::vector<Sphere> ball = {{Eigen::Vector3d::Constant(0.5), 0.5}};
  FidelityOptions options;
  options.sphere_points = 20000;
  const ClumpFidelity f = clump_fidelity(cube, ball, options);
  EXPECT_NEAR(f.size, std::cbrt(6.0 / M_PI), 1e-12);
  EXPECT_NEAR(f.volume_covered, M_PI / 6.0, 0.005);
  // Corners √3/2 − 1/2 from the ball; the ball's points on the diagonals (1 − 1/√3)/2 from the faces.
  EXPECT_NEAR(f.polyhedron_to_clump, std::sqrt(3.0) / 2.0 - 0.5, 1e-9);
  EXPECT_NEAR(f.clump_to_polyhedron, 0.5 * (1.0 - 1.0 / std::sqrt(3.0)), 0.005);
  EXPECT_LE(f.clump_to_polyhedron, 0.5 * (1.0 - 1.0 / std::sqrt(3.0)) + 1e-12);
  EXPECT_NEAR(f.hausdorff, f.polyhedron_to_clump, 1e-15);
  // Mean over a face of √(1/4 + x² + y²) − 1/2: √3/6 + ln(2 + √3)/3 − π/36 − 1/2.
  EXPECT_NEAR(f.mean_distance, std::sqrt(3.0) / 6.0 + std::log(2.0 + std::sqrt(3.0)) / 3.0 - M_PI / 36.0 - 0.5,
              5e-4);
  // A wall along u meets the cube at (|u₁| + |u₂| + |u₃|)/2 from the centre, the ball at 1/2: the
  // mean of |uᵢ| over the sphere is 1/2, so contact starts 1/4 off on average, √3/2 − 1/2 at most;
  // the first-contact points (a corner, the ball's point along u) lie √(4 − 2|u|₁)/2 apart, whose
  // mean over the sphere is 0.49433 (the integral) and largest √2/2 (along an axis).
  EXPECT_EQ(f.orientations, 1000);
  EXPECT_NEAR(f.contact_distance_error_mean, 0.25, 0.01);
  EXPECT_LE(f.contact_distance_error_max, std::sqrt(3.0) / 2.0 - 0.5 + 1e-12);
  EXPECT_GT(f.contact_distance_error_max, 0.34);
  EXPECT_NEAR(f.contact_point_error_mean, 0.49433, 0.01);
  EXPECT_LE(f.contact_point_error_max, std::sqrt(0.5) + 1e-12);
  EXPECT_GT(f.contact_point_error_max, 0.68);
}

TEST(ClumpFidelity, SphereClumpOfASphereApproximantIsAlmostExact) {
  const double r = 0.01;
  const auto measured = [&](int planes) {
    const ConvexPolyhedron p = circumscribed(r, planes);
    const std::vector<Sphere> one = fill(p, 1);
    EXPECT_NEAR(one.at(0).radius, r, 1e-8);
    return clump_fidelity(p, one);
  };
  const ClumpFidelity coarse = measured(2000), fine = measured(8000);
  // Vertices of the tangent planes lie r(1/cos θ − 1) out, θ about half their spacing √(4π/n).
  EXPECT_GT(coarse.volume_covered, 0.995);
  EXPECT_LT(coarse.hausdorff, 2e-3 * r);
  EXPECT_LT(coarse.mean_distance, 1e-3 * r);
  EXPECT_LT(coarse.contact_distance_error_max, 2e-3 * r);
  EXPECT_LT(coarse.contact_point_error_max, 0.06 * r);  // a vertex against the ball's point
  // and all of it goes to 0 with the approximant's faces.
  EXPECT_LT(fine.hausdorff, 0.5 * coarse.hausdorff);
  EXPECT_LT(fine.contact_distance_error_mean, 0.5 * coarse.contact_distance_error_mean);
  EXPECT_LT(fine.contact_point_error_mean, 0.7 * coarse.contact_point_error_mean);
  EXPECT_LT(fine.mean_distance, 0.5 * coarse.mean_distance);
}

TEST(ClumpFidelity, AClumpReachingOutOfThePolyhedronIsMeasuredBothWays) {
  // A ball of radius 0.6 in the unit cube reaches 0.1 out of every face centre and stays
  // 1/2 − 0.6/√3 inside the faces along the diagonals, the farthest of its points from them.
  const ConvexPolyhedron cube = ConvexPolyhedron::box({0, 0, 0}, {1, 1, 1});
  FidelityOptions options;
  options.sphere_points = 4000;
  const ClumpFidelity f = clump_fidelity(cube, {{Eigen::Vector3d::Constant(0.5), 0.6}}, options);
  EXPECT_NEAR(f.clump_to_polyhedron, 0.5 - 0.6 / std::sqrt(3.0), 0.01);
  EXPECT_LE(f.clump_to_polyhedron, 0.5 - 0.6 / std::sqrt(3.0) + 1e-12);
  EXPECT_NEAR(f.polyhedron_to_clump, std::sqrt(3.0) / 2.0 - 0.6, 1e-9);
  EXPECT_GT(f.contact_distance_error_max, 0.09);  // along a face normal the ball touches first
  EXPECT_THROW(clump_fidelity(cube, {}), std::runtime_error);
}

// The seven particles (docs/model.md §4) at 40 spheres: the surface-reaching clump stays strictly
// inside and brings every surface point of particles 3–6 within the goal of 5 % of the size; the
// flat particle 1 and the sharp-edged 7 stay within 6.5 %, particle 2 within 5.5 % (no 40 inscribed
// spheres can bring particle 7 within 5 %: bench/clump_bound finds 41 surface points no sphere
// reaches two of). It stays well below the volume cover at the same count.
TEST(ClumpFidelity, SurfaceClumpOfTheSevenParticles) {
  FidelityOptions options;
  options.volume_points = 2000;
  options.surface_points = 4000;
  options.sphere_points = 100;
  options.orientations = 1000;
  const double allowed[] = {0.065, 0.055, 0.05, 0.05, 0.05, 0.05, 0.065};
  for (int k = 1; k <= 7; ++k) {
    const ConvexPolyhedron p = generate_shape(spec_particle(k)).polyhedron;
    const std::vector<Sphere> surface = fill_surface(p, 40);
    ASSERT_LE(surface.size(), 40u);
    ASSERT_GE(surface.size(), 36u);
    for (const Sphere &s : surface) EXPECT_GT(p.inscribed_radius(s.centre), s.radius) << "particle " << k;
    const ClumpFidelity f = clump_fidelity(p, surface, options);
    const ClumpFidelity cover = clump_fidelity(p, fill(p, 40), options);
    EXPECT_LE(f.polyhedron_to_clump, allowed[k - 1] * f.size) << "particle " << k;
    EXPECT_LE(f.polyhedron_to_clump, 0.8 * cover.polyhedron_to_clump) << "particle " << k;
    EXPECT_LE(f.contact_distance_error_max, 0.06 * f.size) << "particle " << k;
    EXPECT_LT(f.contact_distance_error_max, cover.contact_distance_error_max) << "particle " << k;
    EXPECT_GT(f.volume_covered, 0.8) << "particle " << k;
  }
}

// The goal of 5 % for the three particles that need more than 40 spheres, at the counts that reach
// it (docs/model.md §3.10).
TEST(ClumpFidelity, SurfaceClumpMeetsTheGoalForEveryParticleAtItsCount) {
  FidelityOptions options;
  options.volume_points = 500;
  options.surface_points = 4000;
  options.sphere_points = 50;
  options.orientations = 0;
  for (const auto &[k, n] : {std::pair{1, 52}, std::pair{2, 44}, std::pair{7, 60}}) {
    const ConvexPolyhedron p = generate_shape(spec_particle(k)).polyhedron;
    const ClumpFidelity f = clump_fidelity(p, fill_surface(p, n), options);
    EXPECT_LE(f.polyhedron_to_clump, 0.05 * f.size) << "particle " << k << " at " << n << " spheres";
  }
}

}  // namespace
}  // namespace crush
