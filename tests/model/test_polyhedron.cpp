#include "model/polyhedron.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>

namespace crush {
namespace {

// Relative-or-absolute closeness for the analytic checks.
void expect_close(double actual, double expected, double tol, const char *what) {
  EXPECT_LE(std::abs(actual - expected), tol * std::max(1.0, std::abs(expected)))
      << what << ": " << actual << " vs " << expected;
}

std::vector<Plane> tangent_planes_of_unit_sphere(int n) {
  std::vector<Plane> planes;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / n, r = std::sqrt(1.0 - z * z);
    planes.push_back({Eigen::Vector3d(r * std::cos(golden * k), r * std::sin(golden * k), z), 1.0});
  }
  return planes;
}

std::string error_of(const std::function<void()> &f) {
  try {
    f();
  } catch (const std::runtime_error &e) {
    return e.what();
  }
  return "";
}

TEST(Polyhedron, UnitCubeVolumeCentroidInertia) {
  const ConvexPolyhedron cube = ConvexPolyhedron::box({0, 0, 0}, {1, 1, 1});
  EXPECT_EQ(cube.faces().size(), 6u);
  EXPECT_EQ(cube.vertices().size(), 8u);
  expect_close(cube.volume(), 1.0, 1e-12, "volume");
  EXPECT_LE((cube.centroid() - Eigen::Vector3d::Constant(0.5)).norm(), 1e-12);
  const Eigen::Matrix3d inertia = cube.inertia(2.0);
  EXPECT_LE((inertia - Eigen::Matrix3d::Identity() * 2.0 / 6.0).norm(), 1e-12) << inertia;
  expect_close(cube.equivalent_diameter(), std::cbrt(6.0 / M_PI), 1e-12, "d_eq");
}

TEST(Polyhedron, ShiftedBoxInertiaAboutItsCentroid) {
  const ConvexPolyhedron box = ConvexPolyhedron::box({10, -3, 5}, {11, -1, 8});
  const double m = 2700.0 * 6.0;
  const MassProperties p = box.mass_properties(2700.0);
  expect_close(p.volume, 6.0, 1e-12, "volume");
  expect_close(p.mass, m, 1e-12, "mass");
  EXPECT_LE((p.centroid - Eigen::Vector3d(10.5, -2, 6.5)).norm(), 1e-12);
  const Eigen::Vector3d expected(m * (4 + 9) / 12.0, m * (1 + 9) / 12.0, m * (1 + 4) / 12.0);
  EXPECT_LE((p.inertia.diagonal() - expected).norm(), 1e-12 * m);
  EXPECT_LE((p.inertia - Eigen::Matrix3d(p.inertia.diagonal().asDiagonal())).norm(), 1e-12 * m);
  // Principal moments ascending: about z, y, x.
  EXPECT_LE((p.principal_moments - Eigen::Vector3d(expected.z(), expected.y(), expected.x())).norm(),
            1e-12 * m);
  EXPECT_LE((box.principal_dimensions() - Eigen::Vector3d(3, 2, 1)).norm(), 1e-12);
  EXPECT_LE((box.extents() - Eigen::Vector3d(1, 2, 3)).norm(), 1e-12);
}

TEST(Polyhedron, TetrahedronFromPointsMatchesAnalyticIntegrals) {
  const ConvexPolyhedron tet =
      ConvexPolyhedron::from_points({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  EXPECT_EQ(tet.faces().size(), 4u);
  expect_close(tet.volume(), 1.0 / 6.0, 1e-12, "volume");
  EXPECT_LE((tet.centroid() - Eigen::Vector3d::Constant(0.25)).norm(), 1e-12);
  // ∫x² dV = 1/60, ∫xy dV = 1/120 over the tetrahedron, shifted to its centroid.
  const double cxx = 1.0 / 60.0 - 1.0 / 96.0, cxy = 1.0 / 120.0 - 1.0 / 96.0;
  Eigen::Matrix3d expected = Eigen::Matrix3d::Constant(-cxy);
  expected.diagonal().setConstant(2.0 * cxx);
  EXPECT_LE((tet.inertia(1.0) - expected).norm(), 1e-12) << tet.inertia(1.0);
}

TEST(Polyhedron, HullIgnoresInteriorPointsAndRotationKeepsPrincipalValues) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1 ? 3 : 0, i & 2 ? 2 : 0, i & 4 ? 1 : 0);
  points.emplace_back(1.5, 1.0, 0.5);
  points.emplace_back(0.1, 1.9, 0.9);
  points.emplace_back(3.0, 1.0, 0.5);  // on a face
  const ConvexPolyhedron box = ConvexPolyhedron::from_points(points);
  EXPECT_EQ(box.faces().size(), 6u);
  expect_close(box.volume(), 6.0, 1e-12, "volume");

  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const ConvexPolyhedron turned = box.transformed(rotation, {0.3, -4, 2});
  expect_close(turned.volume(), 6.0, 1e-12, "rotated volume");
  const MassProperties a = box.mass_properties(1.0), b = turned.mass_properties(1.0);
  EXPECT_LE((a.principal_moments - b.principal_moments).norm(), 1e-12);
  EXPECT_LE((rotation * a.centroid + Eigen::Vector3d(0.3, -4, 2) - b.centroid).norm(), 1e-12);
  EXPECT_LE((turned.principal_dimensions() - Eigen::Vector3d(3, 2, 1)).norm(), 1e-12);
  EXPECT_TRUE(turned.contains(b.centroid));
  expect_close(turned.inscribed_radius(b.centroid), 0.5, 1e-12, "inscribed radius");
}

TEST(Polyhedron, RedundantPlaneMakesNoFaceAndTagsNameInputPlanes) {
  std::vector<Plane> planes;
  for (int axis = 0; axis < 3; ++axis) {
    planes.push_back({-Eigen::Vector3d::Unit(axis), 0.0});
    planes.push_back({2.0 * Eigen::Vector3d::Unit(axis), 2.0});  // normal not unit
  }
  planes.push_back({Eigen::Vector3d(1, 1, 1).normalized(), 10.0});
  const ConvexPolyhedron cube = ConvexPolyhedron::from_planes(planes);
  std::set<int> tags;
  for (const Face &f : cube.faces()) tags.insert(f.tag);
  EXPECT_EQ(tags, (std::set<int>{0, 1, 2, 3, 4, 5}));
  expect_close(cube.volume(), 1.0, 1e-12, "volume");
}

TEST(Polyhedron, MeshIsClosedAndOutwardOriented) {
  const ConvexPolyhedron solid = ConvexPolyhedron::from_planes(tangent_planes_of_unit_sphere(30));
  const TriangleMesh mesh = solid.to_mesh();
  double volume = 0.0;
  for (const Triangle &t : mesh) {
    volume += t.a.dot(t.b.cross(t.c)) / 6.0;
    EXPECT_GT(t.normal().dot((t.a + t.b + t.c) / 3.0 - solid.centroid()), 0.0);
  }
  expect_close(volume, solid.volume(), 1e-12, "mesh volume");
  EXPECT_EQ(solid.faces().size(), 30u);
  const std::string path = testing::TempDir() + "/crush_polyhedron.stl";
  write_stl(path, mesh, "solid30");
  EXPECT_EQ(read_stl(path).size(), mesh.size());
  std::remove(path.c_str());
}

TEST(Polyhedron, SieveSizeOfCubeBoxPlateAndNearSphere) {
  EXPECT_NEAR(ConvexPolyhedron::box({0, 0, 0}, {1, 1, 1}).sieve_size(), 1.0, 1e-6);
  // a >= b >= c with c > (√2 - 1)b: passes along a, b×c fits square b.
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1, -0.5).normalized())
                                .toRotationMatrix();
  EXPECT_NEAR(ConvexPolyhedron::box({0, 0, 0}, {1.5, 3, 2}).transformed(r, {1, 2, 3}).sieve_size(),
              2.0, 1e-6);
  // A thin plate passes diagonally: (b + c)/√2 < b.
  EXPECT_NEAR(ConvexPolyhedron::box({0, 0, 0}, {3, 2, 0.2}).sieve_size(), 2.2 / std::sqrt(2.0),
              1e-6);
  const ConvexPolyhedron ball = ConvexPolyhedron::from_planes(tangent_planes_of_unit_sphere(400));
  double circumradius = 0.0;
  for (const Eigen::Vector3d &v : ball.vertices()) circumradius = std::max(circumradius, v.norm());
  const double s = ball.sieve_size();
  EXPECT_GE(s, 2.0 - 1e-9);
  EXPECT_LE(s, 2.0 * circumradius);
}

TEST(Polyhedron, BadInputIsNamed) {
  std::vector<Plane> open_box;
  for (int axis = 0; axis < 3; ++axis) open_box.push_back({-Eigen::Vector3d::Unit(axis), 0.0});
  open_box.push_back({Eigen::Vector3d::UnitX(), 1.0});
  open_box.push_back({Eigen::Vector3d::UnitY(), 1.0});
  EXPECT_NE(error_of([&] { ConvexPolyhedron::from_planes(open_box); }).find("unbounded"),
            std::string::npos);
  std::vector<Plane> empty = open_box;
  empty.push_back({Eigen::Vector3d::UnitZ(), -1.0});
  EXPECT_NE(error_of([&] { ConvexPolyhedron::from_planes(empty); }).find("no common point"),
            std::string::npos);
  std::vector<Plane> zero = open_box;
  zero[2].normal.setZero();
  EXPECT_NE(error_of([&] { ConvexPolyhedron::from_planes(zero); }).find("plane 2"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              ConvexPolyhedron::from_points({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
            }).find("one plane"),
            std::string::npos);
  EXPECT_NE(error_of([] { ConvexPolyhedron::box({0, 0, 0}, {1, -1, 1}); }).find("corners"),
            std::string::npos);
}

}  // namespace
}  // namespace crush

namespace crush {
namespace {

TEST(Polyhedron, FromFacesReproducesThePolyhedronExactly) {
  const ConvexPolyhedron a = ConvexPolyhedron::from_points(
      {{0, 0, 0}, {1, 0.1, 0}, {0.2, 1, 0.1}, {0.1, 0.2, 1}, {0.7, 0.8, 0.9}, {0.5, -0.2, 0.4}});
  const ConvexPolyhedron b = ConvexPolyhedron::from_faces(a.vertices(), a.faces());
  EXPECT_EQ(a.volume(), b.volume());
  EXPECT_EQ(a.centroid(), b.centroid());
  EXPECT_EQ(a.inertia(1.0), b.inertia(1.0));
  ASSERT_EQ(a.faces().size(), b.faces().size());
  for (size_t i = 0; i < a.faces().size(); ++i) EXPECT_EQ(a.faces()[i].vertices, b.faces()[i].vertices);
}

}  // namespace
}  // namespace crush
