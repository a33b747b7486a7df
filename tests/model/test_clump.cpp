#include "model/clump.h"
#include "model/voronoi_split.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace crush {
namespace {

void expect_inside(const ConvexPolyhedron &cell, const std::vector<Sphere> &spheres) {
  for (const Sphere &s : spheres) {
    EXPECT_GT(s.radius, 0.0);
    EXPECT_GT(cell.inscribed_radius(s.centre), s.radius) << "sphere protrudes from its cell";
  }
}

// 30 points on an ellipsoid of semi-axes 20, 12 and 8 mm (fixed seed): a parent to split.
std::vector<Eigen::Vector3d> ellipsoid_points() {
  std::mt19937_64 rng(17);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 30; ++i) {
    Eigen::Vector3d u;
    for (int a = 0; a < 3; ++a) u[a] = static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5;
    points.push_back(Eigen::Vector3d(0.02, 0.012, 0.008).cwiseProduct(u.normalized()));
  }
  return points;
}

// No sphere of one clump overlaps a sphere of another.
void expect_apart(const std::vector<std::vector<Sphere>> &clumps) {
  for (size_t i = 0; i < clumps.size(); ++i)
    for (size_t j = i + 1; j < clumps.size(); ++j)
      for (const Sphere &a : clumps[i])
        for (const Sphere &b : clumps[j])
          EXPECT_GT((a.centre - b.centre).norm(), a.radius + b.radius)
              << "fragments " << i << " and " << j << " overlap";
}

TEST(Clump, OneSphereInACubeIsTheInscribedSphere) {
  const ConvexPolyhedron cube = ConvexPolyhedron::box({0, 0, 0}, {1, 1, 1});
  const std::vector<Sphere> one = fill(cube, 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].radius, 0.5, 1e-8);
  EXPECT_LE((one[0].centre - Eigen::Vector3d::Constant(0.5)).norm(), 1e-12);
  expect_inside(cube, one);
  // The inscribed ball fills π/6 of the cube; the corners are √3/2 - 1/2 away from it.
  const ClumpQuality q = clump_quality(cube, one);
  EXPECT_NEAR(q.coverage, M_PI / 6.0, 0.005);
  EXPECT_NEAR(q.largest_surface_gap, std::sqrt(3.0) / 2.0 - 0.5, 1e-6);
}

TEST(Clump, SamplePointsAreUniformInTheCell) {
  const ConvexPolyhedron box = ConvexPolyhedron::box({0, 0, 0}, {4, 1, 1});
  const std::vector<Eigen::Vector3d> points = sample_points(box, 4000);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int left_quarter = 0;
  for (const Eigen::Vector3d &p : points) {
    EXPECT_TRUE(box.contains(p, 1e-12));
    mean += p;
    left_quarter += p.x() < 1.0;
  }
  mean /= static_cast<double>(points.size());
  EXPECT_LE((mean - box.centroid()).norm(), 0.01);
  EXPECT_NEAR(left_quarter / 4000.0, 0.25, 0.01);
}

TEST(Clump, MoreSpheresCoverMoreOfAnElongatedBox) {
  const ConvexPolyhedron rod = ConvexPolyhedron::box({0, 0, 0}, {4, 1, 1});
  const std::vector<Sphere> one = fill(rod, 1), four = fill(rod, 4), twenty = fill(rod, 20);
  EXPECT_EQ(four.size(), 4u);
  EXPECT_EQ(twenty.size(), 20u);
  expect_inside(rod, four);
  expect_inside(rod, twenty);
  const ClumpQuality q1 = clump_quality(rod, one), q4 = clump_quality(rod, four),
                     q20 = clump_quality(rod, twenty);
  // One ball of radius 1/2 covers π/24 of the rod; four side by side would cover π/6.
  EXPECT_NEAR(q1.coverage, M_PI / 24.0, 0.01);
  EXPECT_GT(q4.coverage, 0.45);
  EXPECT_GT(q20.coverage, q4.coverage);
  EXPECT_LT(q4.largest_surface_gap, q1.largest_surface_gap);
  EXPECT_LE(q20.largest_surface_gap, q4.largest_surface_gap + 1e-12);
}

TEST(Clump, SiblingFragmentsNeverOverlap) {
  const std::vector<Eigen::Vector3d> points = ellipsoid_points();
  const ConvexPolyhedron parent = ConvexPolyhedron::from_points(points);
  std::vector<double> volumes;
  for (int i = 1; i <= 30; ++i) volumes.push_back(std::sqrt(double(i)));
  const std::vector<ConvexPolyhedron> cells = split(parent, volumes, points[0], 5u);
  std::vector<std::vector<Sphere>> clumps;
  double coverage = 0.0;
  for (const ConvexPolyhedron &cell : cells) {
    clumps.push_back(fill(cell, 8));
    ASSERT_EQ(clumps.back().size(), 8u);
    expect_inside(cell, clumps.back());
    coverage += clump_quality(cell, clumps.back(), 2000).coverage;
  }
  EXPECT_GT(coverage / cells.size(), 0.4) << "mean coverage of 8-sphere clumps";
  expect_apart(clumps);
}

// The surface-reaching clumps of a Voronoi split stay strictly inside their cells, so siblings
// never overlap, and they reach their cells' surfaces closer than the volume cover does.
TEST(Clump, SurfaceClumpsOfSiblingFragmentsNeverOverlap) {
  const std::vector<Eigen::Vector3d> points = ellipsoid_points();
  const ConvexPolyhedron parent = ConvexPolyhedron::from_points(points);
  std::vector<double> volumes;
  for (int i = 1; i <= 12; ++i) volumes.push_back(std::sqrt(double(i)));
  const std::vector<ConvexPolyhedron> cells = split(parent, volumes, points[0], 5u);
  std::vector<std::vector<Sphere>> clumps;
  double gap_surface = 0.0, gap_cover = 0.0;
  for (const ConvexPolyhedron &cell : cells) {
    clumps.push_back(fill_surface(cell, 12));
    ASSERT_GE(clumps.back().size(), 10u);
    ASSERT_LE(clumps.back().size(), 12u);
    expect_inside(cell, clumps.back());
    gap_surface += clump_quality(cell, clumps.back(), 100).largest_surface_gap / cell.equivalent_diameter();
    gap_cover += clump_quality(cell, fill(cell, 12), 100).largest_surface_gap / cell.equivalent_diameter();
  }
  EXPECT_LT(gap_surface, 0.8 * gap_cover) << "mean largest gap of the surface clumps against the cover";
  expect_apart(clumps);
}

// A ball of radius 0.6 in the unit cube reaches 0.1 beyond every face; a smaller one reaches
// nowhere. The cube with its faces pushed out by 0.1 is the cube of side 1.2 about it.
TEST(Clump, ReachBeyondTheFacesAndTheGrownCell) {
  const ConvexPolyhedron cube = ConvexPolyhedron::box({0, 0, 0}, {1, 1, 1});
  EXPECT_NEAR(reach_beyond_faces(cube, {{Eigen::Vector3d::Constant(0.5), 0.6}}), 0.1, 1e-12);
  EXPECT_EQ(reach_beyond_faces(cube, {{Eigen::Vector3d::Constant(0.5), 0.4}}), 0.0);
  EXPECT_NEAR(reach_beyond_faces(cube, {{Eigen::Vector3d(0.9, 0.5, 0.5), 0.3}, {Eigen::Vector3d::Constant(0.5), 0.1}}),
              0.2, 1e-12);
  const ConvexPolyhedron big = grown(cube, 0.1);
  EXPECT_NEAR(big.volume(), 1.2 * 1.2 * 1.2, 1e-12);
  EXPECT_TRUE(big.centroid().isApprox(Eigen::Vector3d::Constant(0.5), 1e-12));
  EXPECT_NEAR(big.inscribed_radius(Eigen::Vector3d::Constant(0.5)), 0.6, 1e-12);
}

TEST(Clump, SurfaceClumpKeepsToItsRoomAndNamesABadCount) {
  const ConvexPolyhedron cube = ConvexPolyhedron::box({0, 0, 0}, {1, 1, 1});
  // Room: nothing beyond the plane x = 0.7 (a partner there).
  const auto room = [](const Eigen::Vector3d &x) { return 0.7 - x.x(); };
  const std::vector<Sphere> spheres = fill_surface(cube, 16, room);
  ASSERT_FALSE(spheres.empty());
  for (const Sphere &s : spheres) EXPECT_LE(s.centre.x() + s.radius, 0.7);
  expect_inside(cube, spheres);
  const std::vector<Sphere> again = fill_surface(cube, 16, room);
  ASSERT_EQ(again.size(), spheres.size());
  for (size_t i = 0; i < spheres.size(); ++i) EXPECT_EQ(again[i].centre, spheres[i].centre);
  EXPECT_THROW(fill_surface(cube, 0), std::runtime_error);
  EXPECT_EQ(parse_clump_method("clump", "surface"), ClumpMethod::surface);
  try {
    parse_clump_method("fragment_clump", "medial");
    FAIL() << "no error for an unknown method";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("keyword fragment_clump: 'medial'"), std::string::npos) << e.what();
  }
}

TEST(Clump, DeterministicAndBadCountNamed) {
  const ConvexPolyhedron tet = ConvexPolyhedron::from_points({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  const std::vector<Sphere> a = fill(tet, 6), b = fill(tet, 6);
  ASSERT_EQ(a.size(), 6u);  // else the loop below could compare nothing, or run past b
  ASSERT_EQ(b.size(), a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].centre, b[i].centre);
    EXPECT_EQ(a[i].radius, b[i].radius);
  }
  try {
    fill(tet, 0);
    FAIL() << "no error for zero spheres";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("n_spheres is 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace crush
