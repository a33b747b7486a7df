#include "model/clump.h"

#include <functional>

#include <algorithm>
#include <array>
#include <bitset>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace crush {
namespace {

// Fractional part of 0.5 + i·α_k, α_k = φ⁻ᵏ with φ the root of x⁵ = x + 1 (R4 sequence).
std::array<double, 4> low_discrepancy(int i) {
  constexpr double phi = 1.1673039782614187;
  std::array<double, 4> u{};
  double alpha = 1.0;
  for (double &x : u) {
    alpha /= phi;
    x = 0.5 + alpha * i;
    x -= std::floor(x);
  }
  return u;
}

// A point of the tetrahedron (a, b, c, d) from three uniforms: folding the unit cube onto the
// corner simplex s + t + u <= 1 keeps the distribution uniform.
Eigen::Vector3d point_in_tetrahedron(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                     const Eigen::Vector3d &c, const Eigen::Vector3d &d, double s,
                                     double t, double u) {
  if (s + t > 1.0) {
    s = 1.0 - s;
    t = 1.0 - t;
  }
  if (t + u > 1.0) {
    const double old_u = u;
    u = 1.0 - s - t;
    t = 1.0 - old_u;
  } else if (s + t + u > 1.0) {
    const double old_u = u;
    u = s + t + u - 1.0;
    s = 1.0 - t - old_u;
  }
  return a + s * (b - a) + t * (c - a) + u * (d - a);
}

// Moves x onto the medial axis of the cell in two steps of steepest ascent of the inscribed
// radius r(x) = min_k (h_k - n_k·x): away from the nearest face until a second face is as near,
// then along the bisector of both until a third one is. The ball there is locally maximal.
Eigen::Vector3d towards_medial_axis(const ConvexPolyhedron &cell, Eigen::Vector3d x) {
  const std::vector<Face> &faces = cell.faces();
  std::vector<double> r(faces.size());
  const auto distances = [&] {
    size_t nearest = 0;
    for (size_t k = 0; k < faces.size(); ++k) {
      r[k] = -faces[k].plane.signed_distance(x);
      if (r[k] < r[nearest]) nearest = k;
    }
    return nearest;
  };
  // Largest step along d before another face's distance meets the active ones' (rate `rise`).
  const auto step_until_tie = [&](const Eigen::Vector3d &d, double rise, double r0, size_t &tie) {
    double t = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < faces.size(); ++k) {
      const double approach = rise + faces[k].plane.normal.dot(d);
      if (approach > 1e-12 && (r[k] - r0) / approach < t) {
        t = (r[k] - r0) / approach;
        tie = k;
      }
    }
    return std::isfinite(t) ? std::max(t, 0.0) : 0.0;
  };
  const size_t a = distances();
  size_t b = a;
  const Eigen::Vector3d away = -faces[a].plane.normal;
  x += step_until_tie(away, 1.0, r[a], b) * away;
  if (b == a) return x;
  distances();
  const Eigen::Vector3d sum = faces[a].plane.normal + faces[b].plane.normal;
  if (sum.norm() < 1e-9) return x;  // parallel faces: already midway
  const Eigen::Vector3d along = -sum.normalized();
  size_t c = b;
  const double r0 = std::min(r[a], r[b]);
  x += step_until_tie(along, -faces[a].plane.normal.dot(along), r0, c) * along;
  return x;
}

}  // namespace

std::vector<Eigen::Vector3d> sample_points(const ConvexPolyhedron &cell, int count) {
  struct Tet {
    Eigen::Vector3d b, c, d;
  };
  const Eigen::Vector3d &g = cell.centroid();
  std::vector<Tet> tets;
  std::vector<double> cumulative;
  double total = 0.0;
  for (const Face &f : cell.faces()) {
    const Eigen::Vector3d &b = cell.vertices()[f.vertices[0]];
    for (size_t i = 1; i + 1 < f.vertices.size(); ++i) {
      const Eigen::Vector3d &c = cell.vertices()[f.vertices[i]];
      const Eigen::Vector3d &d = cell.vertices()[f.vertices[i + 1]];
      total += std::abs((b - g).dot((c - g).cross(d - g)));
      tets.push_back({b, c, d});
      cumulative.push_back(total);
    }
  }
  std::vector<Eigen::Vector3d> points;
  if (tets.empty()) return points;
  points.reserve(static_cast<size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) {
    const std::array<double, 4> u = low_discrepancy(i);
    const size_t k = std::min<size_t>(
        static_cast<size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), u[3] * total) -
                            cumulative.begin()),
        tets.size() - 1);
    points.push_back(point_in_tetrahedron(g, tets[k].b, tets[k].c, tets[k].d, u[0], u[1], u[2]));
  }
  return points;
}

std::vector<Sphere> fill(const ConvexPolyhedron &cell, int n_spheres) {
  std::vector<Sphere> spheres = fill_within(cell, n_spheres, nullptr);
  while (static_cast<int>(spheres.size()) < n_spheres) spheres.push_back(spheres.back());
  return spheres;
}

std::vector<Sphere> fill_within(const ConvexPolyhedron &cell, int n_spheres,
                                const std::function<double(const Eigen::Vector3d &)> &room) {
  if (n_spheres < 1)
    throw std::runtime_error("fill: n_spheres is " + std::to_string(n_spheres) +
                             "; a clump needs at least 1 sphere");
  const double margin = 1e-9 * std::cbrt(std::abs(cell.volume()));
  const int words = std::max(2, (16 * n_spheres + 63) / 64);
  const std::vector<Eigen::Vector3d> samples = sample_points(cell, 64 * words);

  struct Candidate {
    Eigen::Vector3d centre;
    double radius;
    size_t holds;  // first word of its bits in `bits`; bit s: sample s lies in the sphere
    bool used;
  };
  std::vector<Candidate> candidates;
  std::vector<std::uint64_t> bits;
  const size_t candidate_count = samples.size() / 2 + 1;  // every other sample, and the centroid
  candidates.reserve(candidate_count);
  bits.reserve(candidate_count * static_cast<size_t>(words));
  const auto add = [&](const Eigen::Vector3d &x) {
    const double r = (room ? std::min(cell.inscribed_radius(x), room(x)) : cell.inscribed_radius(x)) - margin;
    if (!(r > 0.0)) return;
    candidates.push_back({x, r, bits.size(), false});
    bits.resize(bits.size() + static_cast<size_t>(words), 0);
    std::uint64_t *holds = &bits[candidates.back().holds];
    const double r2 = r * r;
    for (size_t s = 0; s < samples.size(); ++s)
      if ((samples[s] - x).squaredNorm() <= r2) holds[s / 64] |= std::uint64_t{1} << (s % 64);
  };
  add(cell.centroid());
  for (size_t s = 0; s < samples.size(); s += 2) add(towards_medial_axis(cell, samples[s]));
  if (candidates.empty() && room) return {};
  if (candidates.empty())
    throw std::runtime_error("fill: the cell has no interior (volume " +
                             std::to_string(cell.volume()) + ")");

  std::vector<std::uint64_t> covered(static_cast<size_t>(words), 0);
  std::vector<Sphere> spheres;
  while (static_cast<int>(spheres.size()) < n_spheres) {
    Candidate *best = nullptr;
    int best_gain = -1;
    double best_score = -1.0;
    for (Candidate &c : candidates) {
      if (c.used) continue;
      int gain = 0;
      for (int w = 0; w < words; ++w)
        gain += static_cast<int>(std::bitset<64>(bits[c.holds + static_cast<size_t>(w)] &
                                                 ~covered[static_cast<size_t>(w)]).count());
      // With nothing left to gain, spread the remaining spheres: farthest from those placed.
      double score = c.radius;
      if (gain == 0) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Sphere &s : spheres) nearest = std::min(nearest, (s.centre - c.centre).norm());
        score = nearest + c.radius;
      }
      if (gain > best_gain || (gain == best_gain && score > best_score)) {
        best = &c;
        best_gain = gain;
        best_score = score;
      }
    }
    if (best == nullptr) break;  // fewer interior candidates than spheres requested
    best->used = true;
    for (int w = 0; w < words; ++w)
      covered[static_cast<size_t>(w)] |= bits[best->holds + static_cast<size_t>(w)];
    spheres.push_back({best->centre, best->radius});
  }
  return spheres;
}

ClumpQuality clump_quality(const ConvexPolyhedron &cell, const std::vector<Sphere> &spheres,
                           int samples, int surface_subdivisions) {
  ClumpQuality q;
  if (spheres.empty()) throw std::runtime_error("clump_quality: the clump has no spheres");
  const auto inside_clump = [&](const Eigen::Vector3d &x) {
    for (const Sphere &s : spheres)
      if ((x - s.centre).squaredNorm() <= s.radius * s.radius) return true;
    return false;
  };
  const auto gap = [&](const Eigen::Vector3d &x) {
    double d = std::numeric_limits<double>::infinity();
    for (const Sphere &s : spheres) d = std::min(d, (x - s.centre).norm() - s.radius);
    return std::max(d, 0.0);
  };
  int inside = 0;
  const std::vector<Eigen::Vector3d> points = sample_points(cell, samples);
  for (const Eigen::Vector3d &x : points) inside += inside_clump(x);
  q.coverage = points.empty() ? 0.0 : static_cast<double>(inside) / static_cast<double>(points.size());

  const int m = std::max(surface_subdivisions, 1);
  for (const Face &f : cell.faces()) {
    const Eigen::Vector3d &a = cell.vertices()[f.vertices[0]];
    for (size_t k = 1; k + 1 < f.vertices.size(); ++k) {
      const Eigen::Vector3d &b = cell.vertices()[f.vertices[k]];
      const Eigen::Vector3d &c = cell.vertices()[f.vertices[k + 1]];
      for (int i = 0; i <= m; ++i)
        for (int j = 0; i + j <= m; ++j)
          q.largest_surface_gap = std::max(
              q.largest_surface_gap, gap(a + (b - a) * (double(i) / m) + (c - a) * (double(j) / m)));
    }
  }
  return q;
}

}  // namespace crush
