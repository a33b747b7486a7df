// Triangle meshes and the STL file format, shared by the shape and mesh generators and crush/feed:
// written as ASCII STL, read in ASCII or binary STL (what CAD tools write) through VTK.
#ifndef CRUSH_MODEL_STL_H
#define CRUSH_MODEL_STL_H

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace crush {

// One triangle; the vertex order a, b, c is counter-clockwise seen from outside, so the normal
// (b - a) x (c - a) points outwards.
struct Triangle {
  Eigen::Vector3d a, b, c;
  Eigen::Vector3d normal() const;  // unit outward normal; zero for a degenerate triangle
  double area() const;
};

using TriangleMesh = std::vector<Triangle>;

// Writes an ASCII STL file (coordinates as given, metres by the project's convention). Writes to a
// temporary file and renames it, so a reader never sees a partial file. Throws std::runtime_error
// naming the path when it cannot write.
void write_stl(const std::string &path, const TriangleMesh &mesh, const std::string &solid_name);

// Reads a binary STL file (VTK's vtkSTLReader; 32-bit floats, as the format stores them) or an ASCII
// one (at double precision), triangles in file order with their own corners; throws
// std::runtime_error naming the path (and line, for ASCII) when it cannot be read or is malformed.
TriangleMesh read_stl(const std::string &path);

}  // namespace crush

#endif
