// Fidelity of a sphere clump to its polyhedron (docs/model.md §3.10) against closed forms, and the
// surface-reaching clump of the seven particles.
#include "model/clump_fidelity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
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

// The fed particle's clump (Reach::out) meets the goal at 40 spheres for all seven particles
// (docs/model.md §3.10): every point of the polyhedron's surface within 5 % of the size of the
// clump's surface and the clump reaching out of the polyhedron by at most 5 %, where 40 inscribed
// spheres cannot bring particle 7 within 5 % (bench/clump_bound). A flat wall finds it within 5 %
// as well, nearer than the inscribed clump of the same count; it fills the polyhedron closer. Both
// in the generator's frame and in the principal frame a fed particle's clump is built in (the
// refinement's sample points, and so its local optimum, depend on the frame).
TEST(ClumpFidelity, ReachingSurfaceClumpMeetsTheGoalAtFortySpheres) {
  FidelityOptions options;
  options.volume_points = 2000;
  options.surface_points = 4000;
  options.sphere_points = 100;
  options.orientations = 1000;
  for (int particle = 1; particle <= 14; ++particle) {
    const int k = (particle + 1) / 2;
    const ConvexPolyhedron generated = generate_shape(spec_particle(k)).polyhedron;
    const MassProperties mp = generated.mass_properties(2700.0);
    Eigen::Matrix3d axes = mp.principal_axes;
    if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
    const ConvexPolyhedron p =
        particle % 2 ? generated : generated.transformed(axes.transpose(), -axes.transpose() * mp.centroid);
    const std::string where = "particle " + std::to_string(k) + (particle % 2 ? "" : ", principal frame");
    const std::vector<Sphere> inside = fill_surface(p, 40);
    const std::vector<Sphere> out = fill_surface(p, 40, nullptr, Reach::out);
    ASSERT_EQ(out.size(), inside.size());
    const ClumpFidelity f = clump_fidelity(p, out, options), before = clump_fidelity(p, inside, options);
    EXPECT_LE(f.polyhedron_to_clump, 0.05 * f.size) << where;
    EXPECT_LE(f.clump_reach, 0.05 * f.size) << where;
    EXPECT_GT(f.clump_reach, 0.0) << where;  // it does reach out
    EXPECT_LE(f.contact_distance_error_max, 0.05 * f.size) << where;
    EXPECT_LT(f.contact_distance_error_max, before.contact_distance_error_max) << where;
    EXPECT_GT(f.volume_covered, 0.95) << where;
    EXPECT_EQ(before.clump_reach, 0.0) << where;
    // The faces pushed out by reach_beyond_faces hold the clump: a bound from below of its reach
    // (a point beyond a face is at least that far from the polyhedron), near the sampled one (100
    // points a sphere: within 0.5 % of the size).
    const double bound = reach_beyond_faces(p, out);
    EXPECT_LE(bound, 0.05 * f.size) << where;
    EXPECT_NEAR(bound, f.clump_reach, 0.005 * f.size) << where;
  }
  EXPECT_THROW(fill_surface(generate_shape(spec_particle(5)).polyhedron, 40,
                            [](const Eigen::Vector3d &) { return 1.0; }, Reach::out),
               std::invalid_argument);
}

// Hard shapes for the reaching refinement (a plate 20:1, a needle 20:1:1, a tetrahedron, a sliver
// tetrahedron 0.5 mm thick, at 1, 5 and 12 spheres): finite spheres of positive radius, no more
// than asked, and never farther from the surface than the clump held inside (it starts there and
// keeps the best), within the sampling of the measure.
TEST(ClumpFidelity, ReachingClumpStaysFiniteAndNoFartherOnHardShapes) {
  FidelityOptions options;
  options.volume_points = 500;
  options.surface_points = 1000;
  options.sphere_points = 50;
  options.orientations = 0;
  const std::vector<std::pair<const char *, ConvexPolyhedron>> shapes = {
      {"plate", ConvexPolyhedron::box({0, 0, 0}, {0.02, 0.02, 0.001})},
      {"needle", ConvexPolyhedron::box({0, 0, 0}, {0.02, 0.001, 0.001})},
      {"tetrahedron", ConvexPolyhedron::from_points({{0, 0, 0}, {0.02, 0, 0}, {0, 0.02, 0}, {0, 0, 0.02}})},
      {"sliver", ConvexPolyhedron::from_points({{0, 0, 0}, {0.02, 0, 0}, {0.01, 0.017, 0}, {0.01, 0.006, 0.0005}})}};
  for (const auto &[name, p] : shapes)
    for (const int n : {1, 5, 12}) {
      const std::vector<Sphere> out = fill_surface(p, n, nullptr, Reach::out);
      ASSERT_FALSE(out.empty()) << name << " at " << n;
      EXPECT_LE(out.size(), static_cast<size_t>(n)) << name;
      for (const Sphere &s : out) {
        EXPECT_TRUE(s.centre.allFinite()) << name << " at " << n;
        EXPECT_GT(s.radius, 0.0) << name << " at " << n;
        EXPECT_TRUE(std::isfinite(s.radius)) << name << " at " << n;
      }
      const ClumpFidelity f = clump_fidelity(p, out, options);
      const ClumpFidelity inside = clump_fidelity(p, fill_surface(p, n), options);
      EXPECT_LE(f.polyhedron_to_clump, inside.polyhedron_to_clump + 0.01 * f.size) << name << " at " << n;
    }
}

// A surface point inside the clump is as far from its surface as the nearest point where the union
// of the spheres ends, which can be farther than its depth in any one sphere. Two unit balls at
// x = ±0.6 meet in a circle of radius 0.8 about the origin; a small cube there (side 0.02) lies
// 0.4 deep in each ball but 0.8 from the union's surface. A ball of radius 0.8 in the unit cube
// holds its face centres 0.3 deep, leaves its corners √3/2 − 0.8 out and dips 1/2 − 0.8/√3 under
// them.
TEST(ClumpFidelity, APointInsideTheClumpIsMeasuredToTheUnionsSurface) {
  FidelityOptions options;
  options.volume_points = 1000;
  options.surface_points = 2000;
  options.orientations = 0;
  const ConvexPolyhedron small = ConvexPolyhedron::box(Eigen::Vector3d::Constant(-0.01), Eigen::Vector3d::Constant(0.01));
  const ClumpFidelity two =
      clump_fidelity(small, {{Eigen::Vector3d(-0.6, 0, 0), 1.0}, {Eigen::Vector3d(0.6, 0, 0), 1.0}}, options);
  EXPECT_NEAR(two.polyhedron_to_clump, 0.8, 0.02);
  EXPECT_GT(two.polyhedron_to_clump, 0.4 + 0.1);
  const ConvexPolyhedron cube = ConvexPolyhedron::box({0, 0, 0}, {1, 1, 1});
  options.sphere_points = 4000;
  const ClumpFidelity one = clump_fidelity(cube, {{Eigen::Vector3d::Constant(0.5), 0.8}}, options);
  EXPECT_NEAR(one.polyhedron_to_clump, 0.3, 0.003);
  EXPECT_GE(one.polyhedron_to_clump, 0.3 - 1e-12);
  EXPECT_NEAR(one.clump_reach, 0.3, 0.003);  // along the face normals
  EXPECT_NEAR(one.clump_dip, 0.5 - 0.8 / std::sqrt(3.0), 0.01);  // sampled: first order in the spacing
  EXPECT_LE(one.clump_dip, 0.5 - 0.8 / std::sqrt(3.0) + 1e-12);
}

}  // namespace
}  // namespace crush
