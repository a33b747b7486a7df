// Overlap tests of src/model/overlap.h on a unit cube: triangles, spheres and polyhedra inside,
// touching, apart and across an edge.
#include "model/overlap.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using crush::ConvexPolyhedron;
using Eigen::Vector3d;

const ConvexPolyhedron kCube = ConvexPolyhedron::box(Vector3d(0, 0, 0), Vector3d(1, 1, 1));

TEST(Overlap, TriangleCuttingAFace) {
  EXPECT_TRUE(crush::triangle_overlaps(kCube, {-1, -1, 0.5}, {2, -1, 0.5}, {0.5, 2, 0.5}));
}

TEST(Overlap, TriangleTouchingAFaceIsNoOverlap) {
  EXPECT_FALSE(crush::triangle_overlaps(kCube, {-1, -1, 1.0}, {2, -1, 1.0}, {0.5, 2, 1.0}));
  EXPECT_FALSE(crush::triangle_overlaps(kCube, {-1, -1, 1.01}, {2, -1, 1.01}, {0.5, 2, 1.01}));
}

TEST(Overlap, TriangleInsideTheBody) {
  EXPECT_TRUE(crush::triangle_overlaps(kCube, {0.2, 0.2, 0.5}, {0.4, 0.2, 0.5}, {0.3, 0.4, 0.5}));
}

TEST(Overlap, TriangleWhosePlaneCutsTheBodyButNotItself) {
  EXPECT_FALSE(crush::triangle_overlaps(kCube, {2, 2, 0.5}, {3, 2, 0.5}, {2, 3, 0.5}));
}

TEST(Overlap, DistanceOutsideToFaceEdgeAndCorner) {
  EXPECT_DOUBLE_EQ(crush::distance_outside(kCube, {0.5, 0.5, 0.5}), 0.0);
  EXPECT_NEAR(crush::distance_outside(kCube, {0.5, 0.5, 1.5}), 0.5, 1e-12);
  EXPECT_NEAR(crush::distance_outside(kCube, {1.5, 0.5, 1.5}), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(crush::distance_outside(kCube, {2, 2, 2}), std::sqrt(3.0), 1e-12);
}

TEST(Overlap, SphereNearAnEdgeOnlyWhenCloserThanItsRadius) {
  // Both face planes are 0.3 away, the edge 0.3·√2 ≈ 0.424: a plane test alone would say overlap.
  EXPECT_FALSE(crush::sphere_overlaps(kCube, {1.3, 0.5, 1.3}, 0.4));
  EXPECT_TRUE(crush::sphere_overlaps(kCube, {1.3, 0.5, 1.3}, 0.45));
  EXPECT_TRUE(crush::sphere_overlaps(kCube, {0.5, 0.5, 0.5}, 0.01));
  EXPECT_FALSE(crush::sphere_overlaps(kCube, {0.5, 0.5, 1.5}, 0.5));  // touching
}

TEST(Overlap, Polyhedra) {
  const auto shifted = [](double dx) { return ConvexPolyhedron::box(Vector3d(dx, 0.2, 0.2), Vector3d(dx + 1, 0.8, 0.8)); };
  EXPECT_TRUE(crush::polyhedra_overlap(kCube, shifted(0.5)));
  EXPECT_FALSE(crush::polyhedra_overlap(kCube, shifted(1.0)));  // face to face
  EXPECT_FALSE(crush::polyhedra_overlap(kCube, shifted(1.5)));
  const ConvexPolyhedron inner = ConvexPolyhedron::box(Vector3d(0.4, 0.4, 0.4), Vector3d(0.6, 0.6, 0.6));
  EXPECT_TRUE(crush::polyhedra_overlap(kCube, inner));
  EXPECT_TRUE(crush::polyhedra_overlap(inner, kCube));
}

}  // namespace
