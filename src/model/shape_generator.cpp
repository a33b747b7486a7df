#include "model/shape_generator.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace crush {
namespace {

ConvexPolyhedron tangent_polyhedron(const Eigen::Vector3d &semi_axes, int faces) {
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  std::vector<Plane> planes;
  for (int k = 0; k < faces; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / faces, r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d u(r * std::cos(golden * k), r * std::sin(golden * k), z);
    const Eigen::Vector3d touch = semi_axes.cwiseProduct(u);
    const Eigen::Vector3d normal = u.cwiseQuotient(semi_axes).normalized();
    planes.push_back({normal, normal.dot(touch)});
  }
  return ConvexPolyhedron::from_planes(planes);
}

void require_positive(double value, const char *field) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::runtime_error(std::string("shape: ") + field + " is " + std::to_string(value) +
                             "; it must be positive and finite");
}

}  // namespace

ShapeSpec spec_particle(int particle) {
  static const ShapeSpec table[7] = {
      {0.5, 1.76, 25, 0.0088, 2700.0}, {0.5, 1.38, 25, 0.0069, 2700.0},
      {0.5, 1.00, 25, 0.0055, 2700.0}, {0.5, 0.50, 25, 0.0162, 2700.0},
      {1.07, 0.92, 25, 0.0090, 2700.0}, {1.07, 0.92, 15, 0.0077, 2700.0},
      {1.07, 0.92, 10, 0.0076, 2700.0}};
  if (particle < 1 || particle > 7)
    throw std::runtime_error("shape: particle " + std::to_string(particle) +
                             " is not in the table of the seven particles; allowed 1..7");
  return table[particle - 1];
}

GeneratedShape generate_shape(const ShapeSpec &spec) {
  require_positive(spec.H, "H");
  require_positive(spec.V, "V");
  require_positive(spec.mass, "mass");
  require_positive(spec.density, "density");
  if (spec.faces < 6)
    throw std::runtime_error("shape: faces is " + std::to_string(spec.faces) +
                             "; tangent planes of a Fibonacci sphere need at least 6");
  GeneratedShape out;
  out.spec = spec;
  out.semi_axes = Eigen::Vector3d(1.0, spec.V, spec.H);
  constexpr double tolerance = 1e-6;
  constexpr int max_iterations = 200;
  ConvexPolyhedron solid;
  for (out.iterations = 1;; ++out.iterations) {
    solid = tangent_polyhedron(out.semi_axes, spec.faces);
    const Eigen::Vector3d e = solid.extents();
    out.H = e.z() / e.x();
    out.V = e.y() / e.x();
    if (std::abs(out.H / spec.H - 1.0) < tolerance && std::abs(out.V / spec.V - 1.0) < tolerance)
      break;
    if (out.iterations == max_iterations)
      throw std::runtime_error("shape: H " + std::to_string(spec.H) + ", V " +
                               std::to_string(spec.V) + ", faces " + std::to_string(spec.faces) +
                               " did not converge (reached H " + std::to_string(out.H) + ", V " +
                               std::to_string(out.V) + ")");
    out.semi_axes.y() *= spec.V / out.V;
    out.semi_axes.z() *= spec.H / out.H;
  }
  if (static_cast<int>(solid.faces().size()) != spec.faces)
    throw std::runtime_error("shape: " + std::to_string(solid.faces().size()) + " faces built, " +
                             std::to_string(spec.faces) + " requested");
  const double factor = std::cbrt(spec.mass / spec.density / solid.volume());
  out.polyhedron = solid.transformed(Eigen::Matrix3d::Identity(), -solid.centroid()).scaled(factor);
  return out;
}

void write_multisphere(const std::string &path, const std::vector<Sphere> &spheres,
                       const std::string &comment) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write multisphere file " + tmp);
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
    out << std::setprecision(12);
    for (const Sphere &s : spheres)
      out << s.centre.x() << ' ' << s.centre.y() << ' ' << s.centre.z() << ' ' << s.radius << "\n";
    if (!out.flush()) throw std::runtime_error("cannot write multisphere file " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

}  // namespace crush
