#include "model/stl.h"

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

TriangleMesh read_stl(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read STL file " + path);
  TriangleMesh mesh;
  std::vector<Eigen::Vector3d> corners;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword) || keyword != "vertex") continue;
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
  return mesh;
}

}  // namespace crush
