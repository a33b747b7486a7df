#include "model/stl.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <utility>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace crush {

Eigen::Vector3d Triangle::normal() const {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double length = n.norm();
  return length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

double Triangle::area() const { return 0.5 * (b - a).cross(c - a).norm(); }

void write_stl(const std::string &path, const TriangleMesh &mesh, const std::string &solid_name) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write STL file " + tmp);
    out << std::setprecision(12) << "solid " << solid_name << "\n";
    for (const Triangle &t : mesh) {
      const Eigen::Vector3d n = t.normal();
      out << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n    outer loop\n";
      for (const Eigen::Vector3d *v : {&t.a, &t.b, &t.c})
        out << "      vertex " << v->x() << ' ' << v->y() << ' ' << v->z() << "\n";
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid " << solid_name << "\n";
    if (!out.flush()) throw std::runtime_error("cannot write STL file " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

namespace {

// ASCII STL at double precision, with file:line in its errors.
TriangleMesh read_ascii_stl(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read STL file " + path);
  TriangleMesh mesh;
  std::vector<Eigen::Vector3d> corners;
  std::string line;
  int line_number = 0;
  bool ended = false;
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword)) continue;
    if (keyword == "endsolid") ended = true;
    if (keyword != "vertex") continue;
    ended = false;
    Eigen::Vector3d v;
    if (!(words >> v.x() >> v.y() >> v.z()))
      throw std::runtime_error(path + ":" + std::to_string(line_number) +
                               ": expected three coordinates after 'vertex'");
    corners.push_back(v);
    if (corners.size() == 3) {
      mesh.push_back({corners[0], corners[1], corners[2]});
      corners.clear();
    }
  }
  if (!corners.empty())
    throw std::runtime_error(path + ": the number of vertices is not a multiple of three");
  if (!mesh.empty() && !ended)
    throw std::runtime_error("STL file " + path + " is cut short: no 'endsolid' after its last facet (line " +
                             std::to_string(line_number) + ")");
  return mesh;
}

// Binary STL through VTK's vtkSTLReader, with point merging off so every triangle keeps its own
// corners in file order; VTK's error messages are caught and thrown with the path.
TriangleMesh read_binary_stl(const std::string &path) {
  std::string vtk_error;
  vtkNew<vtkCallbackCommand> on_error;
  on_error->SetClientData(&vtk_error);
  on_error->SetCallback([](vtkObject *, unsigned long, void *client, void *message) {
    auto *text = static_cast<std::string *>(client);
    if (text->empty() && message) *text = static_cast<const char *>(message);
  });
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(path.c_str());
  reader->MergingOff();
  reader->AddObserver(vtkCommand::ErrorEvent, on_error);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, on_error);
  reader->Update();
  vtkPolyData *data = reader->GetOutput();
  if (!vtk_error.empty() || reader->GetErrorCode() != 0) {
    std::string reason = vtk_error;
    if (const std::size_t at = reason.find(": "); at != std::string::npos) reason = reason.substr(at + 2);
    while (!reason.empty() && std::isspace(static_cast<unsigned char>(reason.back()))) reason.pop_back();
    throw std::runtime_error("STL file " + path + " is not valid binary STL" +
                             (reason.empty() ? std::string() : ": " + reason));
  }
  TriangleMesh mesh;
  vtkCellArray *polys = data->GetPolys();
  vtkNew<vtkIdList> corners;
  for (polys->InitTraversal(); polys->GetNextCell(corners);) {
    if (corners->GetNumberOfIds() != 3)
      throw std::runtime_error("STL file " + path + ": a facet with " + std::to_string(corners->GetNumberOfIds()) +
                               " corners; STL facets are triangles");
    Eigen::Vector3d v[3];
    for (int k = 0; k < 3; ++k) data->GetPoint(corners->GetId(k), v[k].data());
    mesh.push_back({v[0], v[1], v[2]});
  }
  return mesh;
}

}  // namespace

// A binary STL is exactly 84 + 50·N bytes, N the triangle count at byte 80 (its 80-byte header may
// begin with "solid" like an ASCII file). VTK reads both formats, but keeps points as 32-bit floats:
// ASCII files, such as the 12-digit shapes and meshes of this project, are read at double precision.
TriangleMesh read_stl(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read STL file " + path);
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  std::uint32_t count = 0;
  if (size >= 84) {
    in.seekg(80);
    in.read(reinterpret_cast<char *>(&count), 4);
  }
  char start[5] = {};
  in.seekg(0);
  in.read(start, 5);
  const bool says_solid = std::string(start, 5) == "solid";
  if (size >= 84 && count > 0 && size < 84 + 50ull * count && !says_solid)
    throw std::runtime_error("STL file " + path + " is cut short: binary STL of " + std::to_string(count) +
                             " triangles needs " + std::to_string(84 + 50ull * count) + " bytes, it has " +
                             std::to_string(size));
  TriangleMesh mesh = size >= 84 && size == 84 + 50ull * count ? read_binary_stl(path) : read_ascii_stl(path);
  if (mesh.empty()) throw std::runtime_error("STL file " + path + " has no triangles (neither ASCII nor binary STL)");
  return mesh;
}

}  // namespace crush

namespace crush {

MeshSolid inspect_mesh(const TriangleMesh &mesh) {
  MeshSolid solid;
  double reach = 0.0;
  for (const Triangle &t : mesh)
    for (const Eigen::Vector3d *v : {&t.a, &t.b, &t.c}) reach = std::max(reach, v->cwiseAbs().maxCoeff());
  const double grid = reach > 0.0 ? 1e-9 * reach : 1.0;
  // Vertices shared by triangles: equal to within 1e-9 of the mesh's extent.
  std::map<std::array<long long, 3>, int> index;
  const auto id = [&](const Eigen::Vector3d &v) {
    const std::array<long long, 3> key = {std::llround(v.x() / grid), std::llround(v.y() / grid), std::llround(v.z() / grid)};
    return index.emplace(key, static_cast<int>(index.size())).first->second;
  };
  std::map<std::pair<int, int>, int> directed;
  for (const Triangle &t : mesh) {
    const int k[3] = {id(t.a), id(t.b), id(t.c)};
    if (k[0] == k[1] || k[1] == k[2] || k[0] == k[2]) continue;  // degenerate: no surface
    for (int e = 0; e < 3; ++e) ++directed[{k[e], k[(e + 1) % 3]}];
    solid.volume += t.a.dot(t.b.cross(t.c)) / 6.0;
  }
  for (const auto &[edge, uses] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    const int opposite = back == directed.end() ? 0 : back->second;
    if (uses + opposite != 2) ++solid.open_edges;
    else if (uses == 2) ++solid.misoriented_edges;
  }
  // Faces: triangles on one plane are one face, whatever the precision the file stored (32-bit
  // floats in binary STL): planes come from the largest triangles first, and a triangle whose
  // corners lie within 1e-6 of the extent from a plane facing its way belongs to it.
  std::vector<const Triangle *> by_area;
  for (const Triangle &t : mesh)
    if (!t.normal().isZero()) by_area.push_back(&t);
  std::stable_sort(by_area.begin(), by_area.end(), [](const Triangle *a, const Triangle *b) { return a->area() > b->area(); });
  std::vector<std::pair<Eigen::Vector3d, double>> planes;
  const double near = 1e-6 * std::max(reach, 1e-300);
  for (const Triangle *t : by_area) {
    const Eigen::Vector3d n = t->normal();
    bool known = false;
    for (const auto &[m, d] : planes)
      if (n.dot(m) > 0.99 && std::abs(m.dot(t->a) - d) < near && std::abs(m.dot(t->b) - d) < near &&
          std::abs(m.dot(t->c) - d) < near)
        known = true;
    if (!known) planes.emplace_back(n, n.dot(t->a));
  }
  solid.faces = static_cast<int>(planes.size());
  return solid;
}

}  // namespace crush
