#include "model/stl.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdint>
#include <fstream>
#include <iterator>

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

TEST(Stl, MalformedVertexNamesFileAndLineAndMissingFileIsNamed) {
  const std::string path = testing::TempDir() + "/crush_stl_bad.stl";
  std::ofstream(path) << "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n";
  try {
    read_stl(path);
    FAIL() << "no error for a malformed vertex";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find(path + ":4"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(read_stl(testing::TempDir() + "/nowhere.stl"), std::runtime_error);
}

// A binary STL (80-byte header, triangle count, 50 bytes per triangle), as CAD tools write it,
// reads back the same triangles as the ASCII file of the same mesh.
TEST(Stl, BinaryFileReadsTheSameTrianglesAsAscii) {
  const TriangleMesh mesh = {{{0, 0, 0}, {0.02, 0, 0}, {0, 0.01, 0}}, {{0, 0, 0}, {0, 0.01, 0}, {0, 0, 0.005}},
                             {{0.02, 0, 0}, {0, 0.01, 0}, {0, 0, 0.005}}, {{0, 0, 0}, {0, 0, 0.005}, {0.02, 0, 0}}};
  const std::string binary = testing::TempDir() + "/crush_stl_binary.stl";
  {
    std::ofstream out(binary, std::ios::binary);
    const std::string header = std::string("binary STL written by test_stl") + std::string(50, ' ');
    out.write(header.data(), 80);
    const auto count = static_cast<std::uint32_t>(mesh.size());
    out.write(reinterpret_cast<const char *>(&count), 4);
    for (const Triangle &t : mesh) {
      const Eigen::Vector3d n = t.normal();
      for (const Eigen::Vector3d *v : {&n, &t.a, &t.b, &t.c})
        for (int k = 0; k < 3; ++k) {
          const float x = static_cast<float>((*v)[k]);
          out.write(reinterpret_cast<const char *>(&x), 4);
        }
      const std::uint16_t attributes = 0;
      out.write(reinterpret_cast<const char *>(&attributes), 2);
    }
  }
  const TriangleMesh back = read_stl(binary);
  ASSERT_EQ(back.size(), mesh.size());
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    EXPECT_TRUE(back[i].a.isApprox(mesh[i].a, 1e-6)) << i;
    EXPECT_TRUE(back[i].b.isApprox(mesh[i].b, 1e-6)) << i;
    EXPECT_TRUE(back[i].c.isApprox(mesh[i].c, 1e-6)) << i;
  }
  // a truncated binary file (one byte short) is not taken for binary and fails as ASCII STL
  const std::string bytes = [&] {
    std::ifstream in(binary, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  std::ofstream(binary, std::ios::binary) << bytes.substr(0, bytes.size() - 1);
  EXPECT_THROW(read_stl(binary), std::runtime_error);
  std::remove(binary.c_str());
}

}  // namespace
}  // namespace crush
