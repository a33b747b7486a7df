// The swept (rho, z) profile of a turning mesh (src/model/swept_profile.h): a sphere it calls clear
// of the mesh is clear of every rotated position of every triangle, and one near a triangle is not.
#include "model/swept_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using crush::SweptProfile;

namespace {

const SweptProfile::Point kAxis = {0.0, 0.0, 1.0};

// Smallest distance, over angles about the z axis and points of the triangle, of a point at
// (rho, z) from the turning triangle: in the meridian plane, sqrt((rho_p - rho)^2 + (z_p - z)^2),
// sampled on a fine barycentric grid (so never below the true distance by more than the grid's
// spacing).
double turning_distance(const SweptProfile::Point (&t)[3], double rho, double z) {
  double best = 1e300;
  const int n = 60;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; a + b <= n; ++b) {
      const double u = double(a) / n, v = double(b) / n, w = 1.0 - u - v;
      const double x = u * t[0][0] + v * t[1][0] + w * t[2][0], y = u * t[0][1] + v * t[1][1] + w * t[2][1];
      const double zz = u * t[0][2] + v * t[1][2] + w * t[2][2];
      best = std::min(best, std::hypot(std::hypot(x, y) - rho, zz - z));
    }
  return best;
}

}  // namespace

TEST(SweptProfile, TriangleAcrossTheAxisReachesIt) {
  // a hub plate under the axis: its box starts at rho = 0
  const auto box = SweptProfile::triangle_box({0.03, 0.03, 0.0}, {-0.03, 0.03, 0.0}, {-0.03, -0.03, 0.0}, kAxis);
  EXPECT_DOUBLE_EQ(box.rho_lo, 0.0);
  EXPECT_NEAR(box.rho_hi, 0.03 * std::sqrt(2.0), 1e-15);
  // a pipe wall off the axis: its box starts at its nearest edge
  const auto wall = SweptProfile::triangle_box({0.025, -0.01, 0.0}, {0.2, -0.01, 0.0}, {0.2, -0.01, 0.05}, kAxis);
  EXPECT_NEAR(wall.rho_lo, std::hypot(0.025, 0.01), 1e-15);
  EXPECT_DOUBLE_EQ(wall.z_hi, 0.05);
}

TEST(SweptProfile, ABodyNearTheAxisAboveTheHubIsClearOfThePipes) {
  const SweptProfile::Point a = {0.025, -0.01, 0.0}, b = {0.2, -0.01, 0.0}, c = {0.2, -0.01, 0.05};
  const SweptProfile profile({SweptProfile::triangle_box(a, b, c, kAxis)}, 5e-4);
  EXPECT_FALSE(profile.may_touch(0.01, 0.02, 0.005));  // 17 mm inside the pipe's inner edge
  EXPECT_TRUE(profile.may_touch(0.024, 0.02, 0.005));  // within 5 mm of it
  EXPECT_FALSE(profile.may_touch(0.1, 0.07, 0.005));   // 20 mm above it
  EXPECT_TRUE(profile.may_touch(0.1, 0.052, 0.005));
}

TEST(SweptProfile, ClearMeansClearAtEveryAngle) {
  // Random triangles and spheres: whenever the profile says a sphere cannot touch, no rotated
  // position of any triangle comes within its gap; and it says so for most far spheres.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> coordinate(-0.1, 0.1), gap_of(0.001, 0.01);
  SweptProfile::Point t[6][3];
  std::vector<SweptProfile::Box> boxes;
  for (auto &tri : t) {
    for (auto &p : tri) p = {coordinate(rng), coordinate(rng), 0.5 * coordinate(rng)};
    boxes.push_back(SweptProfile::triangle_box(tri[0], tri[1], tri[2], kAxis));
  }
  const SweptProfile profile(boxes, 1e-3);
  int clear = 0;
  for (int k = 0; k < 2000; ++k) {
    const double rho = 0.15 * std::abs(coordinate(rng)) / 0.1, z = coordinate(rng), gap = gap_of(rng);
    if (profile.may_touch(rho, z, gap)) continue;
    ++clear;
    for (const auto &tri : t) ASSERT_GE(turning_distance(tri, rho, z), gap) << "rho " << rho << " z " << z;
  }
  EXPECT_GT(clear, 200);
}
