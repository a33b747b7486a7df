#include "model/voronoi_split.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace crush {
namespace {

double uniform(std::mt19937_64 &rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Hull of random points on an ellipsoid with random semi-axes: a random convex parent (metres).
ConvexPolyhedron random_parent(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Eigen::Vector3d axes(uniform(rng, 0.01, 0.02), uniform(rng, 0.005, 0.015),
                             uniform(rng, 0.004, 0.01));
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 40; ++i) {
    Eigen::Vector3d u(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    points.push_back(Eigen::Vector3d(0.3, -0.1, 0.2) + axes.cwiseProduct(u.normalized()));
  }
  return ConvexPolyhedron::from_points(points);
}

// A broad fragment distribution: one large piece and a lognormal tail.
std::vector<double> fragment_volumes(double parent_volume, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> v(static_cast<size_t>(n));
  for (double &x : v) x = std::exp(uniform(rng, -2.5, 1.0));
  v[0] = 0.0;
  for (double x : v) v[0] += x;  // half of the parent
  const double factor = 0.5 * parent_volume / v[0];
  for (double &x : v) x *= factor;
  return v;
}

class SplitOfRandomParent : public testing::TestWithParam<int> {};

TEST_P(SplitOfRandomParent, CellsTileTheParentAndMatchRequestedVolumes) {
  const ConvexPolyhedron parent = random_parent(static_cast<std::uint64_t>(GetParam()));
  const int n = 10 + 10 * GetParam();
  const std::vector<double> requested = fragment_volumes(parent.volume(), n, 7u + GetParam());
  const Eigen::Vector3d impact = parent.vertices()[0];
  const SplitResult r = split_detailed(parent, requested, impact, 99u);
  ASSERT_EQ(r.cells.size(), requested.size());
  const double size = std::cbrt(parent.volume());

  double sum = 0.0, worst = 0.0;
  for (size_t i = 0; i < r.cells.size(); ++i) {
    const ConvexPolyhedron &cell = r.cells[i];
    sum += cell.volume();
    worst = std::max(worst, std::abs(cell.volume() / requested[i] - 1.0));
    for (const Eigen::Vector3d &v : cell.vertices()) {
      EXPECT_TRUE(parent.contains(v, 1e-10 * size)) << "cell " << i << " vertex outside parent";
      for (const Face &f : cell.faces())  // convex: every vertex behind every face plane
        EXPECT_LE(f.plane.signed_distance(v), 1e-10 * size) << "cell " << i << " not convex";
    }
  }
  EXPECT_NEAR(sum / parent.volume(), 1.0, 1e-10);
  EXPECT_LE(worst, 1e-6);
  EXPECT_LE(r.max_relative_volume_error, 1e-6);
  EXPECT_NEAR(worst, r.max_relative_volume_error, 1e-9);

  // Every sample point of the parent lies in exactly one cell (tiling without overlap).
  std::mt19937_64 rng(5);
  const Eigen::Vector3d lo = parent.centroid() - Eigen::Vector3d::Constant(0.03);
  int tested = 0;
  while (tested < 300) {
    const Eigen::Vector3d x(uniform(rng, lo.x(), lo.x() + 0.06), uniform(rng, lo.y(), lo.y() + 0.06),
                            uniform(rng, lo.z(), lo.z() + 0.06));
    if (!parent.contains(x)) continue;
    ++tested;
    int loose = 0, strict = 0;
    for (const ConvexPolyhedron &cell : r.cells) {
      loose += cell.contains(x, 1e-10 * size);
      strict += cell.contains(x, -1e-10 * size);
    }
    EXPECT_GE(loose, 1);
    EXPECT_LE(strict, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(Parents, SplitOfRandomParent, testing::Values(1, 2, 3, 4));

TEST(Split, SmallCellsSitNearTheImpactPoint) {
  const ConvexPolyhedron parent = ConvexPolyhedron::box({0, 0, 0}, {0.02, 0.02, 0.02});
  std::vector<double> requested;
  for (int i = 1; i <= 40; ++i) requested.push_back(i * i);  // sizes spread over a factor 12
  const Eigen::Vector3d impact(0.0, 0.01, 0.01);               // centre of the face x = 0
  const std::vector<ConvexPolyhedron> cells = split(parent, requested, impact, 3u);
  double near = 0.0, far = 0.0;
  for (int i = 0; i < 10; ++i) {
    near += (cells[static_cast<size_t>(i)].centroid() - impact).norm();
    far += (cells[static_cast<size_t>(39 - i)].centroid() - impact).norm();
  }
  EXPECT_LT(near, 0.6 * far) << "ten smallest cells at mean " << near / 10
                             << " m from the impact, ten largest at " << far / 10;
}

TEST(Split, DeterministicForASeedAndFaceTagsAreConsistent) {
  const ConvexPolyhedron parent = random_parent(11);
  const std::vector<double> requested = fragment_volumes(parent.volume(), 20, 1);
  const std::vector<ConvexPolyhedron> a = split(parent, requested, parent.centroid(), 42u);
  const std::vector<ConvexPolyhedron> b = split(parent, requested, parent.centroid(), 42u);
  const std::vector<ConvexPolyhedron> c = split(parent, requested, parent.centroid(), 43u);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].vertices().size(), b[i].vertices().size());
    for (size_t k = 0; k < a[i].vertices().size(); ++k)
      EXPECT_EQ(a[i].vertices()[k], b[i].vertices()[k]);
    differs |= (a[i].centroid() - c[i].centroid()).norm() > 1e-9;
  }
  EXPECT_TRUE(differs) << "another seed gave the same cells";

  // Parent-face pieces lie on the parent's face plane; shared faces name a cell that has the
  // same plane facing the other way.
  for (size_t i = 0; i < a.size(); ++i)
    for (const Face &f : a[i].faces()) {
      if (f.tag >= 0) {
        const Plane &p = parent.faces()[static_cast<size_t>(f.tag)].plane;
        for (int v : f.vertices) EXPECT_NEAR(p.signed_distance(a[i].vertices()[v]), 0.0, 1e-12);
      } else {
        const size_t j = static_cast<size_t>(-1 - f.tag);
        ASSERT_LT(j, a.size());
        bool found = false;
        for (const Face &g : a[j].faces())
          found |= g.tag == -1 - static_cast<int>(i) &&
                   (g.plane.normal + f.plane.normal).norm() < 1e-9 &&
                   std::abs(g.plane.offset + f.plane.offset) < 1e-12;
        EXPECT_TRUE(found) << "cell " << i << " face towards " << j << " has no partner";
      }
    }
}

TEST(Split, OneVolumeGivesTheParentAndBadVolumesAreNamed) {
  const ConvexPolyhedron parent = ConvexPolyhedron::box({0, 0, 0}, {1, 1, 1});
  const std::vector<ConvexPolyhedron> one = split(parent, {0.5}, {0, 0, 0}, 1u);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_DOUBLE_EQ(one[0].volume(), 1.0);
  try {
    split(parent, {0.5, -0.1, 0.6}, {0, 0, 0}, 1u);
    FAIL() << "no error for a negative volume";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("requested volume 1 is -0.1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(split(parent, {}, {0, 0, 0}, 1u), std::runtime_error);
}

}  // namespace
}  // namespace crush
