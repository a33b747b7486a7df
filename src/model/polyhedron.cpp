#include "model/polyhedron.h"

#include <voro++.hh>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace crush {
namespace {

// voro++ labels the faces of its initial box with these ids.
bool is_voro_box_wall(int id) { return id < 0 && id >= -6; }

std::string describe(const Eigen::Vector3d &v) {
  std::ostringstream s;
  s << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
  return s.str();
}

// Normal of a planar polygon by Newell's method, length twice the area.
Eigen::Vector3d newell_normal(const std::vector<Eigen::Vector3d> &vertices,
                              const std::vector<int> &loop) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < loop.size(); ++i) {
    const Eigen::Vector3d &p = vertices[loop[i]];
    const Eigen::Vector3d &q = vertices[loop[(i + 1) % loop.size()]];
    n += p.cross(q);
  }
  return n;
}

// Cuts a voro++ cell (centred on origin, coordinates in units of scale) by every plane, labelling
// the face of plane k with id k. Returns false when a cut leaves nothing.
bool cut_cell(voro::voronoicell_neighbor &cell, const std::vector<Plane> &planes,
              const Eigen::Vector3d &origin, double scale) {
  for (size_t k = 0; k < planes.size(); ++k) {
    const Plane &p = planes[k];
    const double local_offset = (p.offset - p.normal.dot(origin)) / scale;
    if (!cell.nplane(p.normal.x(), p.normal.y(), p.normal.z(), 2.0 * local_offset,
                     static_cast<int>(k)))
      return false;
  }
  return true;
}

std::vector<Eigen::Vector3d> cell_vertices(voro::voronoicell_neighbor &cell,
                                           const Eigen::Vector3d &origin, double scale) {
  std::vector<double> xyz;
  cell.vertices(xyz);
  std::vector<Eigen::Vector3d> out(xyz.size() / 3);
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = origin + scale * Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  return out;
}

bool has_box_wall(voro::voronoicell_neighbor &cell) {
  std::vector<int> ids;
  cell.neighbors(ids);
  return std::any_of(ids.begin(), ids.end(), is_voro_box_wall);
}

}  // namespace

ConvexPolyhedron::ConvexPolyhedron(std::vector<Eigen::Vector3d> vertices, std::vector<Face> faces)
    : vertices_(std::move(vertices)), faces_(std::move(faces)) {
  orient_faces_and_integrate();
}

ConvexPolyhedron ConvexPolyhedron::from_faces(std::vector<Eigen::Vector3d> vertices,
                                              std::vector<Face> faces) {
  return ConvexPolyhedron(std::move(vertices), std::move(faces));
}

ConvexPolyhedron ConvexPolyhedron::from_voro_cell(
    voro::voronoicell_neighbor &cell, const Eigen::Vector3d &origin, double scale,
    const std::function<Plane(int id, int &tag)> &plane_of_id) {
  std::vector<Eigen::Vector3d> vertices = cell_vertices(cell, origin, scale);
  std::vector<int> loops, ids;
  cell.face_vertices(loops);
  cell.neighbors(ids);
  std::vector<Face> faces;
  faces.reserve(ids.size());
  size_t k = 0;
  for (int id : ids) {
    const int n = loops[k];
    Face face;
    face.vertices.assign(loops.begin() + static_cast<long>(k) + 1,
                         loops.begin() + static_cast<long>(k) + 1 + n);
    k += static_cast<size_t>(n) + 1;
    if (n < 3) continue;
    face.plane = plane_of_id(id, face.tag);
    faces.push_back(std::move(face));
  }
  return ConvexPolyhedron(std::move(vertices), std::move(faces));
}

// Volume, centroid and second moments by the divergence theorem: each face, fanned into
// triangles, closes a signed tetrahedron with a reference point o, whose integrals are exact:
// V_t = a·(b×c)/6, ∫r dV = V_t(a+b+c)/4, ∫r rᵀ dV = V_t/20 (aaᵀ + bbᵀ + ccᵀ + ssᵀ), s = a+b+c.
void ConvexPolyhedron::orient_faces_and_integrate() {
  for (Face &f : faces_)
    if (newell_normal(vertices_, f.vertices).dot(f.plane.normal) < 0.0)
      std::reverse(f.vertices.begin(), f.vertices.end());

  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d &v : vertices_) o += v;
  if (!vertices_.empty()) o /= static_cast<double>(vertices_.size());

  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const Face &f : faces_) {
    const Eigen::Vector3d a = vertices_[f.vertices[0]] - o;
    for (size_t i = 1; i + 1 < f.vertices.size(); ++i) {
      const Eigen::Vector3d b = vertices_[f.vertices[i]] - o;
      const Eigen::Vector3d c = vertices_[f.vertices[i + 1]] - o;
      const double v = a.dot(b.cross(c)) / 6.0;
      const Eigen::Vector3d s = a + b + c;
      volume += v;
      first += v / 4.0 * s;
      second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() +
                            s * s.transpose());
    }
  }
  volume_ = volume;
  const Eigen::Vector3d g = volume > 0.0 ? Eigen::Vector3d(first / volume) : Eigen::Vector3d::Zero();
  centroid_ = o + g;
  const Eigen::Matrix3d central = second - volume * g * g.transpose();
  unit_inertia_ = central.trace() * Eigen::Matrix3d::Identity() - central;
}

ConvexPolyhedron ConvexPolyhedron::from_planes(const std::vector<Plane> &input) {
  if (input.size() < 4)
    throw std::runtime_error("ConvexPolyhedron::from_planes: " + std::to_string(input.size()) +
                             " planes given; a bounded solid needs at least 4");
  std::vector<Plane> planes(input.size());
  double reach = 0.0;
  for (size_t k = 0; k < input.size(); ++k) {
    const double length = input[k].normal.norm();
    if (!std::isfinite(length) || length == 0.0 || !std::isfinite(input[k].offset))
      throw std::runtime_error("ConvexPolyhedron::from_planes: plane " + std::to_string(k) +
                               " has normal " + describe(input[k].normal) + " and offset " +
                               std::to_string(input[k].offset) +
                               "; the normal must be finite and non-zero, the offset finite");
    planes[k] = {input[k].normal / length, input[k].offset / length};
    reach = std::max(reach, std::abs(planes[k].offset));
  }
  if (reach == 0.0) reach = 1.0;

  // Pass 1 in a box far larger than the planes' reach: finds the solid or proves it unbounded.
  voro::voronoicell_neighbor cell;
  const double big = 1e3;
  cell.init(-big, big, -big, big, -big, big);
  if (!cut_cell(cell, planes, Eigen::Vector3d::Zero(), reach))
    throw std::runtime_error("ConvexPolyhedron::from_planes: the half-spaces have no common point");
  if (has_box_wall(cell))
    throw std::runtime_error("ConvexPolyhedron::from_planes: the half-spaces do not bound a solid "
                             "(the intersection is unbounded)");
  const std::vector<Eigen::Vector3d> rough = cell_vertices(cell, Eigen::Vector3d::Zero(), reach);
  Eigen::Vector3d lo = rough[0], hi = rough[0], centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d &v : rough) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
    centre += v;
  }
  centre /= static_cast<double>(rough.size());
  const double size = (hi - lo).maxCoeff();
  if (!(size > 1e-9 * reach))
    throw std::runtime_error("ConvexPolyhedron::from_planes: the half-spaces meet in a point or "
                             "a flat piece, not a solid");

  // Pass 2 centred on the solid, in units of its size, for full precision.
  const Eigen::Vector3d l = (lo - centre) / size - Eigen::Vector3d::Constant(0.05);
  const Eigen::Vector3d h = (hi - centre) / size + Eigen::Vector3d::Constant(0.05);
  cell.init(l.x(), h.x(), l.y(), h.y(), l.z(), h.z());
  if (!cut_cell(cell, planes, centre, size) || has_box_wall(cell))
    throw std::runtime_error("ConvexPolyhedron::from_planes: numerically degenerate half-spaces");
  ConvexPolyhedron result = from_voro_cell(cell, centre, size, [&](int id, int &tag) {
    tag = id;
    return planes[static_cast<size_t>(id)];
  });
  if (!(result.volume() > 0.0))
    throw std::runtime_error("ConvexPolyhedron::from_planes: the half-spaces enclose no volume");
  return result;
}

ConvexPolyhedron ConvexPolyhedron::from_points(const std::vector<Eigen::Vector3d> &points) {
  if (points.size() < 4)
    throw std::runtime_error("ConvexPolyhedron::from_points: " + std::to_string(points.size()) +
                             " points given; a solid needs at least 4 not in one plane");
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite())
      throw std::runtime_error("ConvexPolyhedron::from_points: point " + std::to_string(i) +
                               " is " + describe(points[i]) + "; coordinates must be finite");
    centre += points[i];
  }
  centre /= static_cast<double>(points.size());
  double reach = 0.0;
  for (const Eigen::Vector3d &p : points) reach = std::max(reach, (p - centre).norm());
  if (reach == 0.0)
    throw std::runtime_error("ConvexPolyhedron::from_points: all points coincide");

  // Polar dual about the centre (an interior point): y·(p - c)/reach <= 1 for every point.
  voro::voronoicell_neighbor polar;
  const double big = 1e4;
  polar.init(-big, big, -big, big, -big, big);
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d d = (points[i] - centre) / reach;
    if (d.norm() < 1e-12) continue;
    if (!polar.nplane(d.x(), d.y(), d.z(), 2.0, static_cast<int>(i)))
      throw std::runtime_error("ConvexPolyhedron::from_points: numerically degenerate points");
  }
  if (has_box_wall(polar))
    throw std::runtime_error("ConvexPolyhedron::from_points: the points lie in one plane (or "
                             "nearly), so their hull is not a solid");
  // Each polar vertex is a hull facet; refit its plane exactly through three of the input points
  // on it (the widest triangle), so that the hull's vertices are the input points to rounding.
  std::vector<Plane> planes;
  std::vector<const Eigen::Vector3d *> on_plane;
  for (const Eigen::Vector3d &v : cell_vertices(polar, Eigen::Vector3d::Zero(), 1.0)) {
    const double r = v.norm();
    Plane plane{v / r, v.dot(centre) / r + reach / r};
    on_plane.clear();
    for (const Eigen::Vector3d &p : points)
      if (std::abs(plane.signed_distance(p)) <= 1e-8 * reach) on_plane.push_back(&p);
    if (on_plane.size() >= 3) {
      const Eigen::Vector3d &a = *on_plane[0];
      const Eigen::Vector3d *b = on_plane[1], *c = on_plane[2];
      for (const Eigen::Vector3d *p : on_plane)
        if ((*p - a).squaredNorm() > (*b - a).squaredNorm()) b = p;
      for (const Eigen::Vector3d *p : on_plane)
        if ((*b - a).cross(*p - a).squaredNorm() > (*b - a).cross(*c - a).squaredNorm()) c = p;
      Eigen::Vector3d n = (*b - a).cross(*c - a);
      if (n.norm() > 1e-12 * reach * reach) {
        n.normalize();
        if (n.dot(plane.normal) < 0.0) n = -n;
        plane = {n, n.dot(a)};
      }
    }
    planes.push_back(plane);
  }
  return from_planes(planes);
}

ConvexPolyhedron ConvexPolyhedron::box(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi) {
  if (!((hi - lo).minCoeff() > 0.0))
    throw std::runtime_error("ConvexPolyhedron::box: corners " + describe(lo) + " and " +
                             describe(hi) + "; every upper coordinate must exceed the lower");
  std::vector<Plane> planes;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
    planes.push_back({-e, -lo[axis]});
    planes.push_back({e, hi[axis]});
  }
  return from_planes(planes);
}

std::vector<Plane> ConvexPolyhedron::planes() const {
  std::vector<Plane> out;
  out.reserve(faces_.size());
  for (const Face &f : faces_) out.push_back(f.plane);
  return out;
}

MassProperties ConvexPolyhedron::mass_properties(double density) const {
  MassProperties m;
  m.volume = volume_;
  m.mass = density * volume_;
  m.centroid = centroid_;
  m.inertia = inertia(density);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m.inertia);
  m.principal_moments = eigen.eigenvalues();
  m.principal_axes = eigen.eigenvectors();
  if (m.principal_axes.determinant() < 0.0) m.principal_axes.col(2) *= -1.0;
  return m;
}

double ConvexPolyhedron::width(const Eigen::Vector3d &direction) const {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Eigen::Vector3d &v : vertices_) {
    const double t = direction.dot(v);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  return hi - lo;
}

Eigen::Vector3d ConvexPolyhedron::principal_dimensions() const {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(unit_inertia_);
  Eigen::Vector3d d;
  for (int k = 0; k < 3; ++k) d[k] = width(eigen.eigenvectors().col(k));
  std::sort(d.data(), d.data() + 3, std::greater<double>());
  return d;
}

double ConvexPolyhedron::reach() const {
  double farthest = 0.0;
  for (const Eigen::Vector3d &v : vertices_) farthest = std::max(farthest, v.norm());
  return farthest;
}

Eigen::Vector3d ConvexPolyhedron::extents() const {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d &v : vertices_) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return hi - lo;
}

double ConvexPolyhedron::equivalent_diameter() const { return std::cbrt(6.0 * volume_ / M_PI); }

double ConvexPolyhedron::sieve_size() const {
  // Square side needed by the frame whose first two columns span the aperture.
  const auto side = [this](const Eigen::Matrix3d &frame) {
    return std::max(width(frame.col(0)), width(frame.col(1)));
  };
  constexpr int directions = 128, rotations = 18, starts = 4;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  std::vector<std::pair<double, Eigen::Matrix3d>> best;
  for (int k = 0; k < directions; ++k) {
    const double z = 1.0 - (k + 0.5) / directions, r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d u(r * std::cos(golden * k), r * std::sin(golden * k), z);
    const Eigen::Vector3d helper = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX()
                                                         : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d e1 = u.cross(helper).normalized(), e2 = u.cross(e1);
    for (int j = 0; j < rotations; ++j) {
      const double t = 0.5 * M_PI * j / rotations;
      Eigen::Matrix3d frame;
      frame.col(0) = std::cos(t) * e1 + std::sin(t) * e2;
      frame.col(1) = -std::sin(t) * e1 + std::cos(t) * e2;
      frame.col(2) = u;
      best.emplace_back(side(frame), frame);
    }
  }
  std::partial_sort(best.begin(), best.begin() + starts, best.end(),
                    [](const auto &a, const auto &b) { return a.first < b.first; });

  // Compass search over small rotations about the frame's axes and their diagonals.
  std::vector<Eigen::Vector3d> axes;
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int c = -1; c <= 1; ++c) {
        const Eigen::Vector3d v(a, b, c);
        if (v.squaredNorm() > 0.0 && v.squaredNorm() < 3.0) axes.push_back(v.normalized());
      }
  double result = std::numeric_limits<double>::infinity();
  for (int s = 0; s < starts; ++s) {
    auto [value, frame] = best[static_cast<size_t>(s)];
    for (double step = 0.1; step > 1e-7;) {
      bool improved = false;
      for (const Eigen::Vector3d &axis : axes) {
        const Eigen::Matrix3d trial = frame * Eigen::AngleAxisd(step, axis).toRotationMatrix();
        const double v = side(trial);
        if (v < value) {
          value = v;
          frame = trial;
          improved = true;
        }
      }
      if (!improved) step *= 0.5;
    }
    result = std::min(result, value);
  }
  return result;
}

double ConvexPolyhedron::inscribed_radius(const Eigen::Vector3d &x) const {
  double r = std::numeric_limits<double>::infinity();
  for (const Face &f : faces_) r = std::min(r, -f.plane.signed_distance(x));
  return r;
}

bool ConvexPolyhedron::contains(const Eigen::Vector3d &x, double tolerance) const {
  for (const Face &f : faces_)
    if (f.plane.signed_distance(x) > tolerance) return false;
  return true;
}

ConvexPolyhedron ConvexPolyhedron::transformed(const Eigen::Matrix3d &rotation,
                                               const Eigen::Vector3d &translation) const {
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(vertices_.size());
  for (const Eigen::Vector3d &v : vertices_) vertices.push_back(rotation * v + translation);
  std::vector<Face> faces = faces_;
  for (Face &f : faces) {
    f.plane.normal = rotation * f.plane.normal;
    f.plane.offset += f.plane.normal.dot(translation);
  }
  return ConvexPolyhedron(std::move(vertices), std::move(faces));
}

ConvexPolyhedron ConvexPolyhedron::scaled(double factor) const {
  if (!(factor > 0.0) || !std::isfinite(factor))
    throw std::runtime_error("ConvexPolyhedron::scaled: factor " + std::to_string(factor) +
                             "; it must be positive and finite");
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(vertices_.size());
  for (const Eigen::Vector3d &v : vertices_) vertices.push_back(factor * v);
  std::vector<Face> faces = faces_;
  for (Face &f : faces) f.plane.offset *= factor;
  return ConvexPolyhedron(std::move(vertices), std::move(faces));
}

TriangleMesh ConvexPolyhedron::to_mesh() const {
  TriangleMesh mesh;
  for (const Face &f : faces_)
    for (size_t i = 1; i + 1 < f.vertices.size(); ++i)
      mesh.push_back({vertices_[f.vertices[0]], vertices_[f.vertices[i]],
                      vertices_[f.vertices[i + 1]]});
  return mesh;
}

}  // namespace crush
