#include "model/stl.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <utility>
#include <vector>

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
// A binary STL of the mesh (32-bit floats, as the format stores them).
void write_binary_stl(const std::string &binary, const TriangleMesh &mesh) {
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

TEST(Stl, BinaryFileReadsTheSameTrianglesAsAscii) {
  const TriangleMesh mesh = {{{0, 0, 0}, {0.02, 0, 0}, {0, 0.01, 0}}, {{0, 0, 0}, {0, 0.01, 0}, {0, 0, 0.005}},
                             {{0.02, 0, 0}, {0, 0.01, 0}, {0, 0, 0.005}}, {{0, 0, 0}, {0, 0, 0.005}, {0.02, 0, 0}}};
  const std::string binary = testing::TempDir() + "/crush_stl_binary.stl";
  write_binary_stl(binary, mesh);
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

// The shapes of docs/model.md §4 are closed, outward, convex solids; their face count C is the same
// read from the 12-digit ASCII file and from a 32-bit binary copy.
TEST(Stl, ShapeFaceCountIsTheSameForAsciiAndBinary) {
  const std::string file = __FILE__;
  const std::string root = file.substr(0, file.rfind("/tests/model/"));
  for (const auto &[shape, faces] : std::vector<std::pair<int, int>>{{1, 25}, {5, 25}, {6, 15}, {7, 10}}) {
    const TriangleMesh ascii = read_stl(root + "/input/shapes/particle" + std::to_string(shape) + ".stl");
    const std::string binary = testing::TempDir() + "/crush_stl_shape.stl";
    write_binary_stl(binary, ascii);
    const MeshSolid a = inspect_mesh(ascii), b = inspect_mesh(read_stl(binary));
    EXPECT_EQ(a.faces, faces) << shape;
    EXPECT_EQ(b.faces, faces) << shape;
    EXPECT_EQ(a.open_edges + a.misoriented_edges + b.open_edges + b.misoriented_edges, 0) << shape;
    EXPECT_GT(a.volume, 0.0);
    EXPECT_NEAR(b.volume, a.volume, 1e-5 * a.volume);
    std::remove(binary.c_str());
  }
}

// A surface with a hole, one with a triangle turned inside out, and a cut-short ASCII file.
TEST(Stl, OpenFlippedAndCutShortMeshesAreNamed) {
  const Eigen::Vector3d o(0, 0, 0), x(0.02, 0, 0), y(0, 0.02, 0), z(0, 0, 0.02);
  const TriangleMesh closed = {{o, y, x}, {o, x, z}, {o, z, y}, {x, y, z}};
  EXPECT_EQ(inspect_mesh(closed).open_edges, 0);
  EXPECT_EQ(inspect_mesh(closed).misoriented_edges, 0);
  EXPECT_NEAR(inspect_mesh(closed).volume, 0.02 * 0.02 * 0.02 / 6.0, 1e-15);
  EXPECT_EQ(inspect_mesh(TriangleMesh(closed.begin(), closed.end() - 1)).open_edges, 3);
  TriangleMesh flipped = closed;
  std::swap(flipped[3].b, flipped[3].c);
  EXPECT_EQ(inspect_mesh(flipped).misoriented_edges, 3);
  const std::string path = testing::TempDir() + "/crush_stl_cut.stl";
  write_stl(path, closed, "cut");
  std::string text;
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(path) << text.substr(0, text.rfind("endsolid"));
  try {
    read_stl(path);
    FAIL() << "a cut-short file was read";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("is cut short: no 'endsolid' after its last facet"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace crush
