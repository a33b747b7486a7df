// reach_out (clump.h): the spheres of a clump let out of their cell to bring its surface closer.
#include "model/clump.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace crush {
namespace {

// Signed distance of x to the cell, by its planes: positive outside (a lower bound of the true
// distance there), minus the inscribed radius inside. Sets `face` to the plane that gives it.
double plane_distance(const ConvexPolyhedron &cell, const Eigen::Vector3d &x, size_t &face) {
  double h = -std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < cell.faces().size(); ++k)
    if (const double d = cell.faces()[k].plane.signed_distance(x); d > h) {
      h = d;
      face = k;
    }
  return h;
}

// The soft maximum of reach_out and its gradient over the variables (c, r) of every sphere.
class ReachObjective {
 public:
  ReachObjective(const ConvexPolyhedron &cell, const std::vector<Eigen::Vector3d> &points, double size)
      : cell_(cell), points_(points), size_(size) {}

  void set_scale(double largest) { scale_ = largest; }

  double operator()(const std::vector<double> &x, std::vector<double> &gradient) const {
    const size_t n = x.size() / 4;
    const bool want = !gradient.empty();
    if (want) std::fill(gradient.begin(), gradient.end(), 0.0);
    const double gamma = 1.0 / (kSharpness * size_);
    std::vector<double> d(n), w(n);
    std::vector<Eigen::Vector3d> unit(n);
    double total = 0.0;
    for (const Eigen::Vector3d &p : points_) {
      // s = −log Σ exp(−γ d_i)/γ, taken about the smallest d for its range.
      double low = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d from = p - Eigen::Vector3d(x[4 * i], x[4 * i + 1], x[4 * i + 2]);
        const double length = std::max(from.norm(), 1e-12 * size_);
        unit[i] = from / length;
        d[i] = length - x[4 * i + 3];
        low = std::min(low, d[i]);
      }
      double sum = 0.0;
      for (size_t i = 0; i < n; ++i) sum += w[i] = std::exp(-gamma * (d[i] - low));
      const double s = low - std::log(sum) / gamma;
      const double term = std::exp(kBeta * (s * s / (scale_ * scale_) - 1.0));
      total += term;
      if (!want) continue;
      const double ds = term * kBeta * 2.0 * s / (scale_ * scale_);
      for (size_t i = 0; i < n; ++i) {
        const double weight = ds * w[i] / sum;  // ∂s/∂d_i = w_i/Σw
        if (weight == 0.0) continue;
        for (int k = 0; k < 3; ++k) gradient[4 * i + k] -= weight * unit[i][k];
        gradient[4 * i + 3] -= weight;
      }
    }
    // Centres held kInside·size inside the cell.
    for (size_t i = 0; i < n; ++i) {
      size_t face = 0;
      const double out = plane_distance(cell_, Eigen::Vector3d(x[4 * i], x[4 * i + 1], x[4 * i + 2]), face) +
                         kInside * size_;
      if (out <= 0.0) continue;
      total += kPenalty * out * out / (scale_ * scale_);
      if (want)
        for (int k = 0; k < 3; ++k)
          gradient[4 * i + k] += kPenalty * 2.0 * out / (scale_ * scale_) * cell_.faces()[face].plane.normal[k];
    }
    return total;
  }

 private:
  static constexpr double kBeta = 30.0;        // of the soft maximum, over s²/G²
  static constexpr double kSharpness = 1e-3;   // the soft minimum's width, of the size
  static constexpr double kInside = 0.02;      // how deep inside a centre is held, of the size
  static constexpr double kPenalty = 1e4;      // of a centre beyond that
  const ConvexPolyhedron &cell_;
  const std::vector<Eigen::Vector3d> &points_;
  double size_;
  double scale_ = 1.0;
};

// The largest |min over spheres of (|x − c| − r)| over the points, and each point's value.
double largest_distance(const std::vector<Sphere> &spheres, const std::vector<Eigen::Vector3d> &points,
                        std::vector<double> &distance) {
  distance.assign(points.size(), std::numeric_limits<double>::infinity());
  double largest = 0.0;
  for (size_t t = 0; t < points.size(); ++t) {
    for (const Sphere &s : spheres) distance[t] = std::min(distance[t], (points[t] - s.centre).norm() - s.radius);
    distance[t] = std::abs(distance[t]);
    largest = std::max(largest, distance[t]);
  }
  return largest;
}

}  // namespace

void reach_out(const ConvexPolyhedron &cell, std::vector<Sphere> &spheres) {
  if (spheres.empty()) return;
  const double size = cell.equivalent_diameter();
  const int n = static_cast<int>(spheres.size());
  std::vector<Eigen::Vector3d> points = surface_points(cell, 64, std::max(256, 32 * n));
  const std::vector<Eigen::Vector3d> check = surface_points(cell, 256, std::clamp(500 * n, 4000, 20000));
  std::vector<double> distance;
  double best_largest = largest_distance(spheres, check, distance);
  std::vector<Sphere> best = spheres;
  std::vector<double> x;
  for (const Sphere &s : spheres) x.insert(x.end(), {s.centre.x(), s.centre.y(), s.centre.z(), s.radius});
  std::vector<double> lower(x.size(), -HUGE_VAL), upper(x.size(), HUGE_VAL);
  for (size_t i = 0; i < spheres.size(); ++i) lower[4 * i + 3] = 1e-4 * size;

  for (int round = 0; round < 8; ++round) {
    const double largest = largest_distance(spheres, check, distance);
    add_worst_points(check, distance, largest, points);

    ReachObjective objective(cell, points, size);
    objective.set_scale(std::max(largest, 1e-6 * size));
    // The optimiser works in units of the size.
    struct Scaled {
      const ReachObjective &objective;
      double size;
      std::vector<double> metres;
    } scaled{objective, size, {}};
    nlopt::opt optimiser(nlopt::LD_MMA, static_cast<unsigned>(x.size()));
    optimiser.set_min_objective(
        [](const std::vector<double> &v, std::vector<double> &g, void *data) {
          auto &s = *static_cast<Scaled *>(data);
          s.metres.resize(v.size());
          for (size_t k = 0; k < v.size(); ++k) s.metres[k] = v[k] * s.size;
          const double f = s.objective(s.metres, g);
          for (double &gk : g) gk *= s.size;
          return f;
        },
        &scaled);
    for (double &v : x) v /= size;
    std::vector<double> low(lower), high(upper);
    for (double &v : low) v /= size;
    for (double &v : high) v /= size;
    optimiser.set_lower_bounds(low);
    optimiser.set_upper_bounds(high);
    optimiser.set_ftol_rel(1e-10);
    optimiser.set_xtol_abs(1e-7);
    optimiser.set_maxeval(100);
    double value = 0.0;
    try {
      optimiser.optimize(x, value);
    } catch (const std::exception &) {
      // NLopt's roundoff stop: x holds the last point it took
    }
    for (double &v : x) v *= size;
    for (size_t i = 0; i < spheres.size(); ++i)
      spheres[i] = {Eigen::Vector3d(x[4 * i], x[4 * i + 1], x[4 * i + 2]), x[4 * i + 3]};
    if (const double now = largest_distance(spheres, check, distance); now < best_largest) {
      best_largest = now;
      best = spheres;
    }
  }
  spheres = best;
}

double reach_beyond_faces(const ConvexPolyhedron &cell, const std::vector<Sphere> &spheres) {
  double reach = 0.0;
  for (const Face &f : cell.faces())
    for (const Sphere &s : spheres) reach = std::max(reach, f.plane.signed_distance(s.centre) + s.radius);
  return reach;
}

ConvexPolyhedron grown(const ConvexPolyhedron &cell, double by) {
  std::vector<Plane> planes = cell.planes();
  for (Plane &p : planes) p.offset += by;
  return ConvexPolyhedron::from_planes(planes);
}

}  // namespace crush
