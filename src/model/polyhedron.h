// Convex polyhedra: construction from half-spaces or points, exact mass properties (volume,
// centroid, inertia by the divergence theorem), principal axes and dimensions, the two particle
// sizes of docs/model.md §7.1 (volume-equivalent diameter, sieve size) and triangle-mesh export.
#ifndef CRUSH_MODEL_POLYHEDRON_H
#define CRUSH_MODEL_POLYHEDRON_H

#include "model/stl.h"

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace voro {
class voronoicell_neighbor;
}

namespace crush {

// The half-space normal·x <= offset; normal is a unit vector pointing out of the solid.
struct Plane {
  Eigen::Vector3d normal;
  double offset;
  double signed_distance(const Eigen::Vector3d &x) const { return normal.dot(x) - offset; }
};

// One face: vertex indices counter-clockwise seen from outside, its plane, and a tag saying
// where it came from (from_planes: index of the input plane; see voronoi_split.h for cells).
struct Face {
  std::vector<int> vertices;
  Plane plane;
  int tag = -1;
};

// Mass properties of a homogeneous body. inertia is about the centroid in the polyhedron's frame;
// principal_axes holds unit eigenvectors as columns, principal_moments ascending.
struct MassProperties {
  double volume = 0.0;
  double mass = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();
};

class ConvexPolyhedron {
 public:
  ConvexPolyhedron() = default;

  // Intersection of half-spaces. Throws std::runtime_error when the intersection is empty,
  // unbounded or flat, or a normal is zero or not finite. A plane that does not touch the
  // solid (redundant) produces no face; each remaining face is tagged with its plane's index.
  static ConvexPolyhedron from_planes(const std::vector<Plane> &planes);

  // Convex hull of points (at least four, not all in one plane), through the polar dual: the
  // hull's faces are the vertices of the intersection of the half-spaces y·(p - c) <= 1 around
  // the centre c of the points.
  static ConvexPolyhedron from_points(const std::vector<Eigen::Vector3d> &points);

  // A polyhedron given by its vertices and faces exactly as another one's vertices() and faces()
  // (e.g. read back from a restart file): the same vertex order, faces and mass properties.
  static ConvexPolyhedron from_faces(std::vector<Eigen::Vector3d> vertices, std::vector<Face> faces);
  // Axis-aligned box [lo, hi].
  static ConvexPolyhedron box(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi);

  // A voro++ cell whose vertices are relative to origin in units of scale (x = origin +
  // scale·v); plane_of_id(id, tag) returns the plane of the face voro++ labels id and sets its tag.
  static ConvexPolyhedron from_voro_cell(voro::voronoicell_neighbor &cell,
                                         const Eigen::Vector3d &origin, double scale,
                                         const std::function<Plane(int id, int &tag)> &plane_of_id);

  const std::vector<Eigen::Vector3d> &vertices() const { return vertices_; }
  const std::vector<Face> &faces() const { return faces_; }
  std::vector<Plane> planes() const;

  double volume() const { return volume_; }
  const Eigen::Vector3d &centroid() const { return centroid_; }
  // Inertia tensor about the centroid of the body at this density (kg·m² for SI input).
  Eigen::Matrix3d inertia(double density) const { return density * unit_inertia_; }
  MassProperties mass_properties(double density) const;

  // Extents along the principal axes of inertia, sorted a >= b >= c.
  Eigen::Vector3d principal_dimensions() const;
  // Extents of the axis-aligned bounding box along x, y, z.
  Eigen::Vector3d extents() const;
  // Distance of the farthest vertex from the origin of its frame (for a body frame, from the centre
  // of mass: how far the solid reaches from it).
  double reach() const;
  // Width of the solid measured along a unit direction (max - min of the vertex projections).
  double width(const Eigen::Vector3d &direction) const;
  // Diameter of the sphere of the same volume, (6V/π)^(1/3).
  double equivalent_diameter() const;
  // Side of the smallest square aperture the solid passes through, sliding along some direction
  // u: min over orthonormal frames (d1, d2, u) of max(width(d1), width(d2)). The minimum is
  // searched on a grid of 128 passage directions × 18 square rotations, then refined from the
  // four best frames by a compass search over small rotations down to 1e-7 rad. A box a>=b>=c
  // gives min(b, (b + c)/√2) (a thin plate passes diagonally), a sphere its diameter.
  double sieve_size() const;

  // Largest radius of a sphere centred at x that stays inside (negative outside).
  double inscribed_radius(const Eigen::Vector3d &x) const;
  bool contains(const Eigen::Vector3d &x, double tolerance = 0.0) const;

  // x -> rotation·x + translation (rotation orthonormal, determinant +1).
  ConvexPolyhedron transformed(const Eigen::Matrix3d &rotation,
                               const Eigen::Vector3d &translation) const;
  // x -> factor·x (factor > 0).
  ConvexPolyhedron scaled(double factor) const;

  // Fan triangulation of each face, outward-oriented.
  TriangleMesh to_mesh() const;

 private:
  ConvexPolyhedron(std::vector<Eigen::Vector3d> vertices, std::vector<Face> faces);
  void orient_faces_and_integrate();

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Face> faces_;
  double volume_ = 0.0;
  Eigen::Vector3d centroid_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d unit_inertia_ = Eigen::Matrix3d::Zero();
};

}  // namespace crush

#endif
