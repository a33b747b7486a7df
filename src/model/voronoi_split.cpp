#include "model/voronoi_split.h"

#include <voro++.hh>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace crush {
namespace {

// voro++ face ids: seeds are 0..n-1, the parent's face k is parent_id(k), the initial box -1..-6.
int parent_id(size_t k) { return -10 - static_cast<int>(k); }

double uniform01(std::mt19937_64 &rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// The parent in working units: centred on its centroid, lengths divided by cbrt(volume).
struct Frame {
  Eigen::Vector3d origin;
  double scale;
  std::vector<Plane> planes;  // parent faces in working units
  Eigen::Vector3d lo, hi;     // bounding box in working units
};

// A power diagram clipped by the parent: cell i = {x : |x-p_i|² - w_i <= |x-p_j|² - w_j}.
// Cells are held through pointers and kept between calls (one pool per thread): a voro++ cell
// allocates its buffers on construction, which would otherwise dominate the cost.
struct Diagram {
  std::vector<std::unique_ptr<voro::voronoicell_neighbor>> cells;
  std::vector<double> volume;
  std::vector<Eigen::Vector3d> centroid;  // working units, absolute
};

class PowerDiagram {
 public:
  PowerDiagram(const Frame &frame, size_t n) : frame_(frame), order_(n) {}

  void set_seeds(const std::vector<Eigen::Vector3d> &seeds) {
    seeds_ = seeds;
    const size_t n = seeds.size();
    for (size_t i = 0; i < n; ++i) {
      std::vector<std::pair<double, int>> by_distance;
      by_distance.reserve(n - 1);
      for (size_t j = 0; j < n; ++j)
        if (j != i) by_distance.emplace_back((seeds[j] - seeds[i]).squaredNorm(), static_cast<int>(j));
      std::sort(by_distance.begin(), by_distance.end());
      order_[i].clear();
      for (const auto &[d2, j] : by_distance) order_[i].push_back(j);
    }
  }

  // False when a cell comes out empty.
  bool compute(const std::vector<double> &w, Diagram &out) const {
    const size_t n = seeds_.size();
    while (out.cells.size() < n) out.cells.push_back(std::make_unique<voro::voronoicell_neighbor>());
    out.volume.resize(n);
    out.centroid.resize(n);
    const double w_max = *std::max_element(w.begin(), w.end());
    for (size_t i = 0; i < n; ++i) {
      voro::voronoicell_neighbor &cell = *out.cells[i];
      const Eigen::Vector3d &p = seeds_[i];
      const Eigen::Vector3d l = frame_.lo - p, h = frame_.hi - p;
      cell.init(l.x(), h.x(), l.y(), h.y(), l.z(), h.z());
      for (int j : order_[i]) {
        const Eigen::Vector3d d = seeds_[static_cast<size_t>(j)] - p;
        const double dist2 = d.squaredNorm(), dist = std::sqrt(dist2);
        // The power plane lies at (|d|² + w_i - w_j)/(2|d|) from p, which grows with |d| for
        // the bound w_j <= w_max: once beyond the cell's reach, no further seed can cut.
        const double nearest = 0.5 * (dist2 + w[i] - w_max) / dist;
        if (nearest > 0.0 && nearest * nearest > 0.25 * cell.max_radius_squared()) break;
        if (!cell.nplane(d.x(), d.y(), d.z(), dist2 + w[i] - w[static_cast<size_t>(j)], j))
          return false;
      }
      const double reach2 = 0.25 * cell.max_radius_squared();
      for (size_t k = 0; k < frame_.planes.size(); ++k) {
        const Plane &f = frame_.planes[k];
        const double gap = f.offset - f.normal.dot(p);  // a plane beyond the cell's reach
        if (gap > 0.0 && gap * gap > reach2) continue;   // cannot cut it
        if (!cell.nplane(f.normal.x(), f.normal.y(), f.normal.z(),
                         2.0 * (f.offset - f.normal.dot(p)), parent_id(k)))
          return false;
      }
      out.volume[i] = cell.volume();
      double cx, cy, cz;
      cell.centroid(cx, cy, cz);
      out.centroid[i] = p + Eigen::Vector3d(cx, cy, cz);
    }
    return true;
  }

  // dV_i/dw_j: -A_ij/(2|p_i - p_j|) off the diagonal, minus the row sum on it (A_ij the area of
  // the face between cells i and j). Row and column n-1 are dropped: w_{n-1} stays fixed.
  Eigen::SparseMatrix<double> jacobian(Diagram &diagram) const {
    const size_t n = seeds_.size();
    std::vector<Eigen::Triplet<double>> entries;
    std::vector<double> areas;
    std::vector<int> ids;
    for (size_t i = 0; i + 1 < n; ++i) {
      diagram.cells[i]->face_areas(areas);
      diagram.cells[i]->neighbors(ids);
      double diagonal = 0.0;
      for (size_t f = 0; f < ids.size(); ++f) {
        if (ids[f] < 0) continue;
        const size_t j = static_cast<size_t>(ids[f]);
        const double a = areas[f] / (2.0 * (seeds_[j] - seeds_[i]).norm());
        diagonal += a;
        if (j + 1 < n) entries.emplace_back(static_cast<int>(i), static_cast<int>(j), -a);
      }
      entries.emplace_back(static_cast<int>(i), static_cast<int>(i), diagonal);
    }
    Eigen::SparseMatrix<double> h(static_cast<long>(n - 1), static_cast<long>(n - 1));
    h.setFromTriplets(entries.begin(), entries.end());
    return h;
  }

  const std::vector<Eigen::Vector3d> &seeds() const { return seeds_; }

 private:
  const Frame &frame_;
  std::vector<Eigen::Vector3d> seeds_;
  std::vector<std::vector<int>> order_;
};

double max_relative_error(const std::vector<double> &volume, const std::vector<double> &target) {
  double e = 0.0;
  for (size_t i = 0; i < volume.size(); ++i)
    e = std::max(e, std::abs(volume[i] - target[i]) / target[i]);
  return e;
}

double squared_misfit(const std::vector<double> &volume, const std::vector<double> &target) {
  double s = 0.0;
  for (size_t i = 0; i < volume.size(); ++i) s += (volume[i] - target[i]) * (volume[i] - target[i]);
  return s;
}

// Damped Newton on the weights (Kitagawa–Mérigot–Thibert): a step is accepted when no cell
// shrinks below half the smallest of the current and requested volumes and the misfit norm falls
// by the factor (1 - τ/2). Returns the final maximum relative error.
double solve_weights(const PowerDiagram &power, const std::vector<double> &target,
                     std::vector<double> &w, Diagram &diagram, Diagram &trial, double tolerance,
                     int max_iterations, int &diagrams) {
  const size_t n = target.size();
  const double smallest_target = *std::min_element(target.begin(), target.end());
  double error = max_relative_error(diagram.volume, target);
  std::vector<double> w_trial(n);
  for (int iteration = 0; iteration < max_iterations && error > tolerance; ++iteration) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(power.jacobian(diagram));
    Eigen::VectorXd rhs(static_cast<long>(n - 1));
    for (size_t i = 0; i + 1 < n; ++i) rhs[static_cast<long>(i)] = target[i] - diagram.volume[i];
    const Eigen::VectorXd step = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !step.allFinite()) break;
    const double misfit = std::sqrt(squared_misfit(diagram.volume, target));
    const double floor = 0.5 * std::min(smallest_target,
                                        *std::min_element(diagram.volume.begin(), diagram.volume.end()));
    bool accepted = false;
    for (double tau = 1.0; tau > 1e-3 && !accepted; tau *= 0.5) {
      for (size_t i = 0; i + 1 < n; ++i) w_trial[i] = w[i] + tau * step[static_cast<long>(i)];
      w_trial[n - 1] = w[n - 1];
      ++diagrams;
      if (!power.compute(w_trial, trial)) continue;
      if (*std::min_element(trial.volume.begin(), trial.volume.end()) < floor) continue;
      if (std::sqrt(squared_misfit(trial.volume, target)) > (1.0 - 0.5 * tau) * misfit) continue;
      accepted = true;
    }
    if (!accepted) break;
    w.swap(w_trial);
    std::swap(diagram, trial);
    error = max_relative_error(diagram.volume, target);
  }
  return error;
}

// The request is usable: volumes positive and finite, a parent with volume, a finite impact
// point, a concentration >= 0. Returns the sum of the volumes.
double checked_total(const ConvexPolyhedron &parent, const std::vector<double> &volumes,
                     const Eigen::Vector3d &impact, const SplitOptions &options) {
  if (volumes.empty())
    throw std::runtime_error("split: the list of requested fragment volumes is empty");
  if (!(parent.volume() > 0.0))
    throw std::runtime_error("split: the parent polyhedron has no volume");
  double total = 0.0;
  for (size_t i = 0; i < volumes.size(); ++i) {
    if (!(volumes[i] > 0.0) || !std::isfinite(volumes[i]))
      throw std::runtime_error("split: requested volume " + std::to_string(i) + " is " +
                               std::to_string(volumes[i]) + "; volumes must be positive and finite");
    total += volumes[i];
  }
  if (!impact.allFinite()) throw std::runtime_error("split: the impact point is not finite");
  if (!(options.impact_concentration >= 0.0))
    throw std::runtime_error("split: impact_concentration is " +
                             std::to_string(options.impact_concentration) + "; it must be >= 0");
  return total;
}

Frame working_frame(const ConvexPolyhedron &parent) {
  Frame frame;
  frame.origin = parent.centroid();
  frame.scale = std::cbrt(parent.volume());
  frame.lo = Eigen::Vector3d::Constant(1e300);
  frame.hi = -frame.lo;
  for (const Eigen::Vector3d &v : parent.vertices()) {
    const Eigen::Vector3d y = (v - frame.origin) / frame.scale;
    frame.lo = frame.lo.cwiseMin(y);
    frame.hi = frame.hi.cwiseMax(y);
  }
  frame.lo -= Eigen::Vector3d::Constant(0.01);
  frame.hi += Eigen::Vector3d::Constant(0.01);
  for (const Face &f : parent.faces())
    frame.planes.push_back(
        {f.plane.normal, (f.plane.offset - f.plane.normal.dot(frame.origin)) / frame.scale});
  return frame;
}

bool inside(const Frame &frame, const Eigen::Vector3d &y) {
  return std::all_of(frame.planes.begin(), frame.planes.end(),
                     [&](const Plane &p) { return p.signed_distance(y) < 0.0; });
}

// The impact point in working units, pulled inside along the ray from the centroid if needed.
Eigen::Vector3d impact_in_frame(const Frame &frame, const Eigen::Vector3d &impact) {
  Eigen::Vector3d q = (impact - frame.origin) / frame.scale;
  double reach_along = 1.0;
  for (const Plane &p : frame.planes) {
    const double rate = p.normal.dot(q);
    if (rate > 0.0) reach_along = std::min(reach_along, 0.999 * p.offset / rate);
  }
  return q * reach_along;
}

// Seeds: uniform in the parent, pulled towards the impact point q; the k-th nearest to q takes
// the k-th smallest volume.
std::vector<Eigen::Vector3d> impact_seeds(const ConvexPolyhedron &parent, const Frame &frame,
                                          const Eigen::Vector3d &q, const std::vector<double> &volumes,
                                          std::uint64_t seed, double concentration) {
  const size_t n = volumes.size();
  double reach = 0.0;
  for (const Eigen::Vector3d &v : parent.vertices())
    reach = std::max(reach, ((v - frame.origin) / frame.scale - q).norm());
  std::mt19937_64 rng(seed);
  std::vector<Eigen::Vector3d> candidates;
  while (candidates.size() < n) {
    Eigen::Vector3d y;
    for (int a = 0; a < 3; ++a) y[a] = frame.lo[a] + (frame.hi[a] - frame.lo[a]) * uniform01(rng);
    if (!inside(frame, y)) continue;
    const double r = (y - q).norm();
    candidates.push_back(q + (y - q) * std::pow(r / reach, concentration));
  }
  std::vector<size_t> by_distance(n), by_volume(n);
  std::iota(by_distance.begin(), by_distance.end(), 0);
  std::iota(by_volume.begin(), by_volume.end(), 0);
  std::stable_sort(by_distance.begin(), by_distance.end(), [&](size_t a, size_t b) {
    return (candidates[a] - q).squaredNorm() < (candidates[b] - q).squaredNorm();
  });
  std::stable_sort(by_volume.begin(), by_volume.end(),
                   [&](size_t a, size_t b) { return volumes[a] < volumes[b]; });
  std::vector<Eigen::Vector3d> seeds(n);
  for (size_t k = 0; k < n; ++k) seeds[by_volume[k]] = candidates[by_distance[k]];
  return seeds;
}

// Initial weights r_i² of spheres of the requested volumes (a radical diagram), scaled down
// until every cell exists; with zero weights (plain Voronoi) every cell holds its seed.
std::vector<double> initial_weights(const PowerDiagram &power, const std::vector<double> &target,
                                    Diagram &diagram, int &diagrams) {
  const size_t n = target.size();
  std::vector<double> w(n);
  for (double factor = 1.0;; factor *= 0.5) {
    for (size_t i = 0; i < n; ++i) w[i] = factor * std::pow(3.0 * target[i] / (4.0 * M_PI), 2.0 / 3.0);
    if (factor < 1e-3) std::fill(w.begin(), w.end(), 0.0);
    ++diagrams;
    if (power.compute(w, diagram)) return w;
    if (factor < 1e-3) throw std::runtime_error("split: cannot build the Voronoi cells (coincident seeds)");
  }
}

// Relaxation: solve the weights loosely, move each seed to its cell's centroid, repeat (keeping
// the previous seeds if a move empties a cell).
void relax_seeds(PowerDiagram &power, const std::vector<double> &target, std::vector<Eigen::Vector3d> &seeds,
                 std::vector<double> &w, Diagram &diagram, Diagram &trial, const SplitOptions &options,
                 int &diagrams) {
  const double loose = std::max(options.volume_tolerance, 1e-2);
  for (int step = 0; step < options.relaxation_steps; ++step) {
    solve_weights(power, target, w, diagram, trial, loose, options.max_newton_iterations, diagrams);
    std::vector<Eigen::Vector3d> moved = diagram.centroid;
    power.set_seeds(moved);
    ++diagrams;
    if (!power.compute(w, diagram)) {
      power.set_seeds(seeds);
      ++diagrams;
      power.compute(w, diagram);
      break;
    }
    seeds = moved;
  }
}

// Cell i of the diagram as a polyhedron in the parent's units; its faces keep the exact planes:
// the power plane of the neighbour (tag -1 - neighbour) or the parent's face (tag its index).
ConvexPolyhedron cell_polyhedron(const ConvexPolyhedron &parent, const Frame &frame, const Diagram &diagram,
                                 const std::vector<Eigen::Vector3d> &seeds, const std::vector<double> &w,
                                 size_t i) {
  const Eigen::Vector3d p = seeds[i];
  return ConvexPolyhedron::from_voro_cell(
      *diagram.cells[i], frame.origin + frame.scale * p, frame.scale, [&](int id, int &tag) {
        if (id >= 0) {
          const Eigen::Vector3d d = seeds[static_cast<size_t>(id)] - p;
          const double dist = d.norm();
          const Eigen::Vector3d normal = d / dist;
          const double local = (d.squaredNorm() + w[i] - w[static_cast<size_t>(id)]) / (2.0 * dist);
          tag = -1 - id;
          return Plane{normal, normal.dot(frame.origin) + frame.scale * (local + normal.dot(p))};
        }
        if (id > parent_id(0) || id < parent_id(parent.faces().size() - 1))
          throw std::runtime_error("split: a cell kept a face of its bounding box (internal error)");
        const size_t k = static_cast<size_t>(parent_id(0) - id);
        tag = static_cast<int>(k);
        return parent.faces()[k].plane;
      });
}

}  // namespace

SplitResult split_detailed(const ConvexPolyhedron &parent, const std::vector<double> &volumes,
                           const Eigen::Vector3d &impact, std::uint64_t seed,
                           const SplitOptions &options) {
  const double total = checked_total(parent, volumes, impact, options);
  SplitResult result;
  const size_t n = volumes.size();
  if (n == 1) {
    result.cells.push_back(parent);
    result.seeds.push_back(parent.centroid());
    return result;
  }

  const Frame frame = working_frame(parent);
  const Eigen::Vector3d q = impact_in_frame(frame, impact);
  std::vector<Eigen::Vector3d> seeds =
      impact_seeds(parent, frame, q, volumes, seed, options.impact_concentration);
  const double working_volume = parent.volume() / std::pow(frame.scale, 3);
  std::vector<double> target(n);
  for (size_t i = 0; i < n; ++i) target[i] = volumes[i] / total * working_volume;

  PowerDiagram power(frame, n);
  power.set_seeds(seeds);
  thread_local Diagram pool[2];
  Diagram &diagram = pool[0], &trial = pool[1];
  std::vector<double> w = initial_weights(power, target, diagram, result.diagrams);
  relax_seeds(power, target, seeds, w, diagram, trial, options, result.diagrams);
  result.max_relative_volume_error =
      solve_weights(power, target, w, diagram, trial, options.volume_tolerance,
                    options.max_newton_iterations, result.diagrams);

  result.cells.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    result.cells.push_back(cell_polyhedron(parent, frame, diagram, seeds, w, i));
    result.seeds.push_back(frame.origin + frame.scale * seeds[i]);
  }
  return result;
}

std::vector<ConvexPolyhedron> split(const ConvexPolyhedron &parent,
                                    const std::vector<double> &volumes,
                                    const Eigen::Vector3d &impact, std::uint64_t seed) {
  return split_detailed(parent, volumes, impact, seed).cells;
}

}  // namespace crush
