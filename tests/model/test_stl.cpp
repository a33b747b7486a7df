#include "model/stl.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace crush {
namespace {

TEST(Stl, WriteThenReadReproducesTheTriangles) {
  const TriangleMesh mesh = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {0.5, 0.25, 1}, {1, 1, 2}}};
  const std::string path = testing::TempDir() + "/crush_stl_roundtrip.stl";
  write_stl(path, mesh, "roundtrip");
  const TriangleMesh back = read_stl(path);
  ASSERT_EQ(back.size(), mesh.size());
  for (size_t i = 0; i < mesh.size(); ++i) {
    EXPECT_TRUE(back[i].a.isApprox(mesh[i].a, 1e-12));
    EXPECT_TRUE(back[i].c.isApprox(mesh[i].c, 1e-12));
  }
  std::remove(path.c_str());
}

TEST(Stl, NormalFollowsCounterClockwiseOrder) {
  const Triangle t{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  EXPECT_TRUE(t.normal().isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_DOUBLE_EQ(t.area(), 2.0);
  EXPECT_EQ(Triangle({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}).normal(), Eigen::Vector3d::Zero());
}

TEST(Stl, MalformedVertexNamesFileAndLine) {
  const std::string path = testing::TempDir() + "/crush_stl_bad.stl";
  std::ofstream(path) << "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n";
  try {
    read_stl(path);
    FAIL() << "no error for a malformed vertex";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find(path + ":4"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace crush
