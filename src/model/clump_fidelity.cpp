#include "model/clump_fidelity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "model/overlap.h"

namespace crush {
namespace {

// The ray from x along d meets the sphere s (at a positive distance).
bool ray_hits(const Eigen::Vector3d &x, const Eigen::Vector3d &d, const Sphere &s) {
  const Eigen::Vector3d w = s.centre - x;
  const double along = w.dot(d);
  if (along <= 0.0) return false;  // x is outside s here: s lies behind
  return w.squaredNorm() - along * along < s.radius * s.radius;
}

// Points of the clump's outer surface (see clump_fidelity).
std::vector<Eigen::Vector3d> outer_surface(const std::vector<Sphere> &spheres, int per_sphere) {
  const std::vector<Eigen::Vector3d> normals = fibonacci_directions(per_sphere);
  const std::vector<Eigen::Vector3d> rays = fibonacci_directions(48);
  std::vector<Eigen::Vector3d> points;
  for (size_t i = 0; i < spheres.size(); ++i) {
    const Sphere &s = spheres[i];
    for (const Eigen::Vector3d &n : normals) {
      const Eigen::Vector3d y = s.centre + s.radius * n;
      bool buried = false;
      for (size_t j = 0; j < spheres.size() && !buried; ++j)
        buried = j != i && (y - spheres[j].centre).norm() < spheres[j].radius * (1.0 - 1e-12);
      if (buried) continue;
      bool escapes = false;
      for (const Eigen::Vector3d &d : rays) {
        if (d.dot(n) <= 0.0) continue;
        bool blocked = false;
        for (size_t j = 0; j < spheres.size() && !blocked; ++j) blocked = j != i && ray_hits(y, d, spheres[j]);
        if (!blocked) {
          escapes = true;
          break;
        }
      }
      if (escapes) points.push_back(y);
    }
  }
  return points;
}

// Distance from x, inside the clump, to the clump's surface: the least over the directions of how
// far a ray from x runs before it first leaves the union of the spheres (the spans it crosses
// chained from 0). A direction δ off the nearest surface point's overestimates by about δ²/2 of it.
double depth_in_clump(const Eigen::Vector3d &x, const std::vector<Sphere> &spheres,
                      const std::vector<Eigen::Vector3d> &directions) {
  double least = std::numeric_limits<double>::infinity();
  std::vector<std::pair<double, double>> spans;
  for (const Eigen::Vector3d &d : directions) {
    spans.clear();
    for (const Sphere &s : spheres) {
      const Eigen::Vector3d w = x - s.centre;
      const double b = w.dot(d), c = w.squaredNorm() - s.radius * s.radius;
      const double disc = b * b - c;
      if (disc <= 0.0) continue;
      const double root = std::sqrt(disc);
      if (-b + root > 0.0) spans.emplace_back(-b - root, -b + root);
    }
    std::sort(spans.begin(), spans.end());
    double reach = 0.0;
    for (const auto &[in, out] : spans) {
      if (in > reach) break;
      reach = std::max(reach, out);
      if (reach >= least) break;  // this direction cannot beat the best one
    }
    least = std::min(least, reach);
  }
  return least;
}

// Support of the clump along u: the largest u·x over its spheres, and the point where it is reached.
double clump_support(const std::vector<Sphere> &spheres, const Eigen::Vector3d &u, Eigen::Vector3d &point) {
  double h = -std::numeric_limits<double>::infinity();
  for (const Sphere &s : spheres)
    if (u.dot(s.centre) + s.radius > h) {
      h = u.dot(s.centre) + s.radius;
      point = s.centre + s.radius * u;
    }
  return h;
}

double polyhedron_support(const ConvexPolyhedron &p, const Eigen::Vector3d &u, Eigen::Vector3d &point) {
  double h = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d &v : p.vertices())
    if (u.dot(v) > h) {
      h = u.dot(v);
      point = v;
    }
  return h;
}

}  // namespace

ClumpFidelity clump_fidelity(const ConvexPolyhedron &polyhedron, const std::vector<Sphere> &spheres,
                             const FidelityOptions &options) {
  if (spheres.empty()) throw std::runtime_error("clump_fidelity: the clump has no spheres");
  ClumpFidelity f;
  f.size = polyhedron.equivalent_diameter();
  const ClumpQuality quality = clump_quality(polyhedron, spheres, options.volume_points);
  f.volume_covered = quality.coverage;

  const std::vector<Eigen::Vector3d> outer = outer_surface(spheres, options.sphere_points);
  const std::vector<Eigen::Vector3d> rays = fibonacci_directions(options.ray_directions);
  // Distance of a point of the polyhedron's surface to the clump's surface.
  const auto to_clump = [&](const Eigen::Vector3d &x) {
    double d = std::numeric_limits<double>::infinity();
    for (const Sphere &s : spheres) d = std::min(d, (x - s.centre).norm() - s.radius);
    return d >= 0.0 ? d : depth_in_clump(x, spheres, rays);
  };
  // The largest gap of clump_quality's grid (vertices and face grids, points outside the clump)
  // and of the edges and the quasi-random surface points, which also give the mean.
  f.polyhedron_to_clump = quality.largest_surface_gap;
  for (const Eigen::Vector3d &v : polyhedron.vertices()) f.polyhedron_to_clump = std::max(f.polyhedron_to_clump, to_clump(v));
  for (const Face &face : polyhedron.faces())
    for (size_t i = 0; i < face.vertices.size(); ++i) {
      const Eigen::Vector3d &a = polyhedron.vertices()[static_cast<size_t>(face.vertices[i])];
      const Eigen::Vector3d &b =
          polyhedron.vertices()[static_cast<size_t>(face.vertices[(i + 1) % face.vertices.size()])];
      for (int k = 1; k < 32; ++k) f.polyhedron_to_clump = std::max(f.polyhedron_to_clump, to_clump(a + (b - a) * (k / 32.0)));
    }
  const std::vector<Eigen::Vector3d> surface = surface_sample_points(polyhedron, options.surface_points);
  double sum = 0.0;
  for (const Eigen::Vector3d &x : surface) {
    const double d = to_clump(x);
    sum += d;
    f.polyhedron_to_clump = std::max(f.polyhedron_to_clump, d);
  }
  f.mean_distance = surface.empty() ? 0.0 : sum / static_cast<double>(surface.size());
  for (const Eigen::Vector3d &y : outer) {
    const double inside = polyhedron.inscribed_radius(y);
    if (inside >= 0.0)
      f.clump_dip = std::max(f.clump_dip, inside);
    else
      f.clump_reach = std::max(f.clump_reach, distance_outside(polyhedron, y));
  }
  f.clump_to_polyhedron = std::max(f.clump_dip, f.clump_reach);
  f.hausdorff = std::max(f.polyhedron_to_clump, f.clump_to_polyhedron);

  // Wall directions uniform on the sphere: z and the azimuth from 53-bit uniforms.
  std::mt19937_64 rng(options.seed);
  const auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  f.orientations = options.orientations;
  for (int k = 0; k < options.orientations; ++k) {
    const double z = 2.0 * uniform() - 1.0, phi = 2.0 * M_PI * uniform();
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const Eigen::Vector3d u(r * std::cos(phi), r * std::sin(phi), z);
    Eigen::Vector3d p_poly = Eigen::Vector3d::Zero(), p_clump = Eigen::Vector3d::Zero();
    const double distance = std::abs(polyhedron_support(polyhedron, u, p_poly) - clump_support(spheres, u, p_clump));
    const double point = (p_poly - p_clump).norm();
    f.contact_distance_error_mean += distance;
    f.contact_distance_error_max = std::max(f.contact_distance_error_max, distance);
    f.contact_point_error_mean += point;
    f.contact_point_error_max = std::max(f.contact_point_error_max, point);
  }
  if (options.orientations > 0) {
    f.contact_distance_error_mean /= options.orientations;
    f.contact_point_error_mean /= options.orientations;
  }
  return f;
}

}  // namespace crush
