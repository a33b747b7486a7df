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

// A triangle mesh as the surface of a solid (vertices within 1e-9 of the mesh's extent are one):
// closed when every edge belongs to exactly two triangles, consistently oriented when those two run
// along it in opposite directions; its volume (divergence theorem: > 0 facing outwards, < 0 inside
// out) and its faces (triangles on one plane counted once, so 32-bit binary and 12-digit ASCII
// copies of a shape give the same count).
struct MeshSolid {
  int open_edges = 0;          // edges not shared by exactly two triangles (of a hole: each once)
  int misoriented_edges = 0;   // edges whose two triangles run along them the same way
  double volume = 0.0;         // m^3
  int faces = 0;
};
MeshSolid inspect_mesh(const TriangleMesh &mesh);

}  // namespace crush

#endif
