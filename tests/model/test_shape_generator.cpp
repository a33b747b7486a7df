#include "model/shape_generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace crush {
namespace {

class SpecParticle : public testing::TestWithParam<int> {};

TEST_P(SpecParticle, ReproducesTheSpecTable) {
  const ShapeSpec spec = spec_particle(GetParam());
  const GeneratedShape shape = generate_shape(spec);
  const ConvexPolyhedron &p = shape.polyhedron;
  EXPECT_EQ(static_cast<int>(p.faces().size()), spec.faces);
  // Measured on the final solid, not taken from the generator's own bookkeeping.
  const Eigen::Vector3d e = p.extents();
  EXPECT_NEAR(e.z() / e.x() / spec.H, 1.0, 0.02) << "H";
  EXPECT_NEAR(e.y() / e.x() / spec.V, 1.0, 0.02) << "V";
  EXPECT_NEAR(p.volume() * spec.density / spec.mass, 1.0, 0.005) << "mass";
  EXPECT_LE(p.centroid().norm(), 1e-12);
  // A 20 mm-class particle: volume-equivalent diameter between 10 and 30 mm.
  EXPECT_GT(p.equivalent_diameter(), 0.010);
  EXPECT_LT(p.equivalent_diameter(), 0.030);
  // Every face is one of the C tangent planes, each used once.
  std::vector<int> used(static_cast<size_t>(spec.faces), 0);
  for (const Face &f : p.faces()) ++used[static_cast<size_t>(f.tag)];
  for (int n : used) EXPECT_EQ(n, 1);
}

INSTANTIATE_TEST_SUITE_P(Table, SpecParticle, testing::Range(1, 8));

TEST(ShapeGenerator, SpecRowsAndDeterminism) {
  const ShapeSpec s5 = spec_particle(5);
  EXPECT_DOUBLE_EQ(s5.H, 1.07);
  EXPECT_DOUBLE_EQ(s5.V, 0.92);
  EXPECT_EQ(s5.faces, 25);
  EXPECT_DOUBLE_EQ(s5.mass, 0.0090);
  EXPECT_EQ(spec_particle(7).faces, 10);
  const GeneratedShape a = generate_shape(spec_particle(7)), b = generate_shape(spec_particle(7));
  ASSERT_EQ(a.polyhedron.vertices().size(), b.polyhedron.vertices().size());
  for (size_t i = 0; i < a.polyhedron.vertices().size(); ++i)
    EXPECT_EQ(a.polyhedron.vertices()[i], b.polyhedron.vertices()[i]);
}

TEST(ShapeGenerator, MultisphereTemplateFileHasOneLinePerSphere) {
  const GeneratedShape shape = generate_shape(spec_particle(6));
  const std::vector<Sphere> spheres = fill(shape.polyhedron, 30);
  const std::string path = testing::TempDir() + "/crush_particle6.multisphere";
  write_multisphere(path, spheres, "particle 6\nmetres");
  std::ifstream in(path);
  std::string line;
  size_t count = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    double x, y, z, r;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf %lf %lf %lf", &x, &y, &z, &r), 4) << line;
    ASSERT_LT(count, spheres.size());
    EXPECT_NEAR(r, spheres[count].radius, 1e-12);
    EXPECT_GT(shape.polyhedron.inscribed_radius({x, y, z}), r - 1e-12);
    ++count;
  }
  EXPECT_EQ(count, spheres.size());
  std::remove(path.c_str());
}

TEST(ShapeGenerator, BadSpecNamesTheField) {
  ShapeSpec bad = spec_particle(1);
  bad.H = -0.5;
  try {
    generate_shape(bad);
    FAIL() << "no error for a negative H";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("H is -0.5"), std::string::npos) << e.what();
  }
  bad = spec_particle(1);
  bad.faces = 4;
  EXPECT_THROW(generate_shape(bad), std::runtime_error);
  EXPECT_THROW(spec_particle(8), std::runtime_error);
}

}  // namespace
}  // namespace crush
