// The fewest inscribed spheres that can bring every surface point of a particle within g of a
// clump, from below (docs/model.md §3.10): a set of surface points (the vertices first, then points
// size/200 apart along the edges) no two of which one sphere inside the polyhedron can both come
// within g of. A clump meeting g needs a sphere per point of the set, so its size bounds the count
// from below. Two points x, y share a sphere when max over c of r(c) − max(|x − c|, |y − c|) ≥ −g,
// r(c) the inscribed radius at c: a concave function of c, maximised by NLopt's Nelder–Mead from
// three starts; pairs within 2 % of g of sharing count as shared, so the set is if anything too
// small. Run by hand: build/bench/clump_bound [FRACTION [PARTICLES]] (defaults: 0.05 and 1234567).
#include "model/clump.h"
#include "model/shape_generator.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace {

using Eigen::Vector3d;

// max over c of r(c) − max(|x − c|, |y − c|): how far beyond g the nearer sphere reaches.
double shared_reach(const crush::ConvexPolyhedron &p, const Vector3d &x, const Vector3d &y,
                    double size) {
  const auto reach = [&](const Vector3d &c) {
    return p.inscribed_radius(c) - std::max((x - c).norm(), (y - c).norm());
  };
  double best = -std::numeric_limits<double>::infinity();
  const Vector3d middle = 0.5 * (x + y);
  for (const double w : {0.0, 0.3, 0.6}) {
    nlopt::opt optimiser(nlopt::LN_NELDERMEAD, 3);
    optimiser.set_max_objective(
        [](const std::vector<double> &c, std::vector<double> &, void *data) {
          return (*static_cast<decltype(reach) *>(data))(Vector3d(c[0], c[1], c[2]));
        },
        const_cast<void *>(static_cast<const void *>(&reach)));
    optimiser.set_initial_step(0.05 * size);
    optimiser.set_xtol_abs(1e-6 * size);
    optimiser.set_maxeval(600);
    const Vector3d start = (1.0 - w) * middle + w * p.centroid();
    std::vector<double> c = {start.x(), start.y(), start.z()};
    double value = reach(start);
    try {
      optimiser.optimize(c, value);
    } catch (const std::exception &) {
      // roundoff stop: value holds the best found
    }
    best = std::max(best, value);
  }
  return best;
}

}  // namespace

int main(int argc, char **argv) {
  const double fraction = argc > 1 ? std::atof(argv[1]) : 0.05;
  const std::string particles = argc > 2 ? argv[2] : "1234567";
  std::printf(
      "clump_bound: inscribed spheres needed to bring every surface point within %.1f %% of the "
      "size\n",
      100.0 * fraction);
  for (const char k : particles) {
    const crush::ConvexPolyhedron p =
        crush::generate_shape(crush::spec_particle(k - '0')).polyhedron;
    const double size = p.equivalent_diameter(), g = fraction * size;
    std::vector<Vector3d> points(p.vertices().begin(), p.vertices().end());
    for (const crush::Face &f : p.faces())
      for (size_t i = 0; i < f.vertices.size(); ++i) {
        const int a = f.vertices[i], b = f.vertices[(i + 1) % f.vertices.size()];
        if (a > b) continue;
        const Vector3d &x = p.vertices()[static_cast<size_t>(a)],
                       &y = p.vertices()[static_cast<size_t>(b)];
        const int pieces = static_cast<int>(std::ceil(200.0 * (y - x).norm() / size));
        for (int j = 1; j < pieces; ++j)
          points.push_back(x + (y - x) * (static_cast<double>(j) / pieces));
      }
    const double r_max = 0.5 * p.extents().maxCoeff();  // above any inscribed radius
    std::vector<Vector3d> apart;
    for (const Vector3d &x : points) {
      bool alone = true;
      for (size_t j = 0; j < apart.size() && alone; ++j)
        alone = (x - apart[j]).norm() > 2.0 * (r_max + g) ||
                shared_reach(p, x, apart[j], size) < -1.02 * g;
      if (alone) apart.push_back(x);
    }
    std::printf("  particle %c: at least %zu spheres (%zu surface points tried)\n", k, apart.size(),
                points.size());
  }
  return 0;
}
