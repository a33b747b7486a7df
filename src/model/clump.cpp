#include "model/clump.h"

#include <nlopt.hpp>

#include <algorithm>
#include <functional>
#include <map>
#include <queue>
#include <utility>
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

// The fan triangles of every face (its first vertex with each pair of the following ones) and the
// running sum of a weight over them, to pick one in proportion to its weight.
struct FaceFan {
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  std::vector<double> cumulative;
  // The triangle whose share of the total holds the fraction u.
  size_t pick(double u) const {
    const auto at = std::upper_bound(cumulative.begin(), cumulative.end(), u * cumulative.back());
    return std::min<size_t>(static_cast<size_t>(at - cumulative.begin()), triangles.size() - 1);
  }
};

template <class Weight>
FaceFan face_fan(const ConvexPolyhedron &cell, const Weight &weight) {
  FaceFan fan;
  double total = 0.0;
  for (const Face &f : cell.faces()) {
    const Eigen::Vector3d &a = cell.vertices()[static_cast<size_t>(f.vertices[0])];
    for (size_t i = 1; i + 1 < f.vertices.size(); ++i) {
      const Eigen::Vector3d &b = cell.vertices()[static_cast<size_t>(f.vertices[i])];
      const Eigen::Vector3d &c = cell.vertices()[static_cast<size_t>(f.vertices[i + 1])];
      total += weight(a, b, c);
      fan.triangles.push_back({a, b, c});
      fan.cumulative.push_back(total);
    }
  }
  return fan;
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

// Lowers the count of a set cover by two-for-one exchanges: two picks whose exclusive elements
// (those no other pick covers) one candidate covers all of are replaced by it, until no pair is
// or the count is down to `goal`. holds: a bit set of `words` words per candidate; must: the
// elements to cover.
void merge_pairs(std::vector<size_t> &chosen, const std::vector<std::uint64_t> &holds,
                 const std::vector<std::uint64_t> &must, size_t words, size_t candidates, size_t goal) {
  const auto bit = [](const std::uint64_t *set, size_t e) { return (set[e / 64] >> (e % 64)) & 1u; };
  std::vector<int> count(64 * words, 0);
  const auto tally = [&](size_t c, int by) {
    for (size_t w = 0; w < words; ++w)
      for (std::uint64_t m = holds[c * words + w] & must[w]; m != 0; m &= m - 1)
        count[64 * w + static_cast<size_t>(__builtin_ctzll(m))] += by;
  };
  for (const size_t c : chosen) tally(c, 1);
  std::vector<std::uint64_t> exclusive(words);
  bool merged = true;
  while (merged && chosen.size() > goal) {
    merged = false;
    for (size_t i = 0; i < chosen.size() && !merged; ++i)
      for (size_t j = i + 1; j < chosen.size() && !merged; ++j) {
        const std::uint64_t *a = &holds[chosen[i] * words], *b = &holds[chosen[j] * words];
        for (size_t w = 0; w < words; ++w) {
          exclusive[w] = 0;
          for (std::uint64_t m = (a[w] | b[w]) & must[w]; m != 0; m &= m - 1) {
            const size_t e = 64 * w + static_cast<size_t>(__builtin_ctzll(m));
            if (count[e] == static_cast<int>(bit(a, e) + bit(b, e))) exclusive[w] |= m & (~m + 1);
          }
        }
        for (size_t c = 0; c < candidates && !merged; ++c) {
          bool holds_all = true;
          for (size_t w = 0; w < words && holds_all; ++w) holds_all = (exclusive[w] & ~holds[c * words + w]) == 0;
          if (!holds_all) continue;
          tally(chosen[i], -1);
          tally(chosen[j], -1);
          tally(c, 1);
          chosen[i] = c;
          chosen.erase(chosen.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
      }
  }
}

// Moves the spheres one at a time over two sweeps to bring the surface points closer to the
// clump: sphere i's centre c, within size/20 of where it is along each axis, minimises the soft
// maximum Σ_t exp(β·(min(g_t, |x_t − c| − r(c))/G − 1)), β = 30, over the points, g_t the gap of
// point t to the other spheres, G the largest gap at the sweep's start and r(c) the radius
// allowed at c (radius_at; a centre without room is refused). Only the points the move can
// change enter the sum (|Δ(|x − c| − r)| ≤ 2|Δc|). NLopt's Nelder–Mead, at most 150 evaluations
// a sphere. Keeps the spheres of the sweep with the smallest largest gap over the points.
void reach_further(std::vector<Sphere> &spheres, const std::vector<Eigen::Vector3d> &points,
                   const std::function<double(const Eigen::Vector3d &)> &radius_at, double size) {
  constexpr double beta = 30.0;
  const double reach = 0.05 * size;  // how far a centre may move along each axis in one step
  const size_t n = points.size();
  std::vector<double> gap(spheres.size() * n);  // row i: |x_t − c_i| − r_i
  const auto fill_row = [&](size_t i) {
    for (size_t t = 0; t < n; ++t) gap[i * n + t] = (points[t] - spheres[i].centre).norm() - spheres[i].radius;
  };
  const auto largest = [&] {
    double worst = 0.0;
    for (size_t t = 0; t < n; ++t) {
      double g = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < spheres.size(); ++i) g = std::min(g, gap[i * n + t]);
      worst = std::max(worst, g);
    }
    return worst;
  };
  for (size_t i = 0; i < spheres.size(); ++i) fill_row(i);
  double best_largest = largest();
  std::vector<Sphere> best = spheres;
  std::vector<size_t> near;
  std::vector<double> others;
  for (int sweep = 0; sweep < 2; ++sweep) {
    const double scale = largest();
    if (!(scale > 0.0)) break;  // every point reached
    for (size_t i = 0; i < spheres.size(); ++i) {
      near.clear();
      others.clear();
      for (size_t t = 0; t < n; ++t) {
        double g = std::numeric_limits<double>::infinity();
        for (size_t j = 0; j < spheres.size(); ++j)
          if (j != i) g = std::min(g, gap[j * n + t]);
        if (gap[i * n + t] - 2.0 * std::sqrt(3.0) * reach < g) {
          near.push_back(t);
          others.push_back(g);
        }
      }
      const auto soft_max = [&](const Eigen::Vector3d &c) {
        const double r = radius_at(c);
        if (!(r > 0.0)) return std::numeric_limits<double>::max();
        double sum = 0.0;
        for (size_t k = 0; k < near.size(); ++k)
          sum += std::exp(beta * (std::min(others[k], (points[near[k]] - c).norm() - r) / scale - 1.0));
        return sum;
      };
      const Eigen::Vector3d &c0 = spheres[i].centre;
      nlopt::opt optimiser(nlopt::LN_NELDERMEAD, 3);
      optimiser.set_min_objective(
          [](const std::vector<double> &x, std::vector<double> &, void *data) {
            return (*static_cast<decltype(soft_max) *>(data))(Eigen::Vector3d(x[0], x[1], x[2]));
          },
          const_cast<void *>(static_cast<const void *>(&soft_max)));
      optimiser.set_lower_bounds({c0.x() - reach, c0.y() - reach, c0.z() - reach});
      optimiser.set_upper_bounds({c0.x() + reach, c0.y() + reach, c0.z() + reach});
      optimiser.set_initial_step(0.01 * size);
      optimiser.set_xtol_abs(1e-4 * size);
      optimiser.set_maxeval(150);
      std::vector<double> x = {c0.x(), c0.y(), c0.z()};
      const double before = soft_max(c0);
      double after = before;
      try {
        optimiser.optimize(x, after);
      } catch (const std::exception &) {
        continue;  // NLopt's roundoff stop: keep the sphere where it is
      }
      const Eigen::Vector3d c(x[0], x[1], x[2]);
      if (after < before && radius_at(c) > 0.0) {
        spheres[i] = {c, radius_at(c)};
        fill_row(i);
      }
    }
    if (const double now = largest(); now < best_largest) {
      best_largest = now;
      best = spheres;
    }
  }
  spheres = best;
}

// The surface clump's spheres moved to lower its largest gap (fill_surface): reach_further over the
// vertices, points at most size/64 apart along the edges and max(256, 32·n) over the faces, in
// three rounds; after each, points of a denser check (size/256 along the edges, 500·n over the
// faces, 4000 to 20000) within 20 % of its largest gap join the set. Then four relocations: the
// sphere whose loss the others make up best goes to the candidate within 0.6·G of the check's
// worst point (G its largest gap) that brings the most points beyond 0.7·G within 0.6·G, the
// clump is refined again and kept when G falls. The best clump by the check is the result.
void polish(const ConvexPolyhedron &cell, int n_spheres, const std::vector<Sphere> &candidates,
            const std::function<double(const Eigen::Vector3d &)> &radius_at, std::vector<Sphere> &spheres) {
  const double size = cell.equivalent_diameter();
  std::vector<Eigen::Vector3d> points = surface_points(cell, 64, std::max(256, 32 * n_spheres));
  const std::vector<Eigen::Vector3d> check = surface_points(cell, 256, std::clamp(500 * n_spheres, 4000, 20000));
  const auto largest_gap = [&](const std::vector<Sphere> &clump, std::vector<double> &gaps) {
    gaps.assign(check.size(), std::numeric_limits<double>::infinity());
    for (size_t t = 0; t < check.size(); ++t)
      for (const Sphere &s : clump) gaps[t] = std::min(gaps[t], (check[t] - s.centre).norm() - s.radius);
    return *std::max_element(gaps.begin(), gaps.end());
  };
  const auto add_worst = [&](const std::vector<double> &gaps, double gap) { add_worst_points(check, gaps, gap, points); };
  std::vector<double> gaps;
  double best_gap = largest_gap(spheres, gaps);
  std::vector<Sphere> best = spheres;
  for (int round = 0; round < 3; ++round) {
    reach_further(spheres, points, radius_at, size);
    const double gap = largest_gap(spheres, gaps);
    if (gap < best_gap) {
      best_gap = gap;
      best = spheres;
    }
    add_worst(gaps, gap);
  }
  spheres = best;
  // Relocations.
  for (int attempt = 0; attempt < 4 && spheres.size() > 1; ++attempt) {
    const double gap = largest_gap(spheres, gaps);
    std::vector<double> first(check.size(), std::numeric_limits<double>::infinity()), second = first;
    std::vector<size_t> owner(check.size(), 0);
    for (size_t t = 0; t < check.size(); ++t)
      for (size_t i = 0; i < spheres.size(); ++i) {
        const double g = (check[t] - spheres[i].centre).norm() - spheres[i].radius;
        if (g < first[t]) {
          second[t] = first[t];
          first[t] = g;
          owner[t] = i;
        } else if (g < second[t]) {
          second[t] = g;
        }
      }
    std::vector<double> loss(spheres.size(), 0.0);
    for (size_t t = 0; t < check.size(); ++t)
      for (size_t i = 0; i < spheres.size(); ++i) loss[i] = std::max(loss[i], owner[t] == i ? second[t] : first[t]);
    const size_t dropped = static_cast<size_t>(std::min_element(loss.begin(), loss.end()) - loss.begin());
    const size_t worst = static_cast<size_t>(std::max_element(gaps.begin(), gaps.end()) - gaps.begin());
    std::vector<size_t> near_largest;
    for (size_t t = 0; t < check.size(); ++t)
      if (gaps[t] > 0.7 * gap) near_largest.push_back(t);
    const Sphere *pick = nullptr;
    size_t pick_holds = 0;
    for (const Sphere &c : candidates) {
      if ((check[worst] - c.centre).norm() - c.radius > 0.6 * gap) continue;
      size_t holds_near = 0;
      for (const size_t t : near_largest) holds_near += (check[t] - c.centre).norm() - c.radius <= 0.6 * gap;
      if (pick == nullptr || holds_near > pick_holds || (holds_near == pick_holds && c.radius > pick->radius)) {
        pick = &c;
        pick_holds = holds_near;
      }
    }
    if (pick == nullptr) break;
    std::vector<Sphere> trial = spheres;
    trial[dropped] = *pick;
    reach_further(trial, points, radius_at, size);
    const double trial_gap = largest_gap(trial, gaps);
    add_worst(gaps, trial_gap);
    if (trial_gap < gap) spheres = trial;
  }
}

}  // namespace

std::vector<Eigen::Vector3d> sample_points(const ConvexPolyhedron &cell, int count) {
  const Eigen::Vector3d &g = cell.centroid();
  const FaceFan fan = face_fan(cell, [&g](const Eigen::Vector3d &b, const Eigen::Vector3d &c, const Eigen::Vector3d &d) {
    return std::abs((b - g).dot((c - g).cross(d - g)));
  });
  std::vector<Eigen::Vector3d> points;
  if (fan.triangles.empty()) return points;
  points.reserve(static_cast<size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) {
    const std::array<double, 4> u = low_discrepancy(i);
    const std::array<Eigen::Vector3d, 3> &t = fan.triangles[fan.pick(u[3])];
    points.push_back(point_in_tetrahedron(g, t[0], t[1], t[2], u[0], u[1], u[2]));
  }
  return points;
}

std::vector<Eigen::Vector3d> fibonacci_directions(int n) {
  std::vector<Eigen::Vector3d> u;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    u.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return u;
}

std::vector<Eigen::Vector3d> surface_sample_points(const ConvexPolyhedron &cell, int count) {
  const FaceFan fan = face_fan(cell, [](const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c) {
    return (b - a).cross(c - a).norm();
  });
  std::vector<Eigen::Vector3d> points;
  if (fan.triangles.empty()) return points;
  points.reserve(static_cast<size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) {
    const std::array<double, 4> u = low_discrepancy(i);
    const std::array<Eigen::Vector3d, 3> &t = fan.triangles[fan.pick(u[2])];
    double a = u[0], b = u[1];
    if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;  // fold the unit square onto the triangle
    points.push_back(t[0] + a * (t[1] - t[0]) + b * (t[2] - t[0]));
  }
  return points;
}

std::vector<Eigen::Vector3d> surface_points(const ConvexPolyhedron &cell, double per_size, int face_points) {
  const std::vector<Eigen::Vector3d> &vertices = cell.vertices();
  std::vector<Eigen::Vector3d> points(vertices.begin(), vertices.end());
  const double size = cell.equivalent_diameter();
  for (const Face &f : cell.faces())
    for (size_t i = 0; i < f.vertices.size(); ++i) {
      const int a = f.vertices[i], b = f.vertices[(i + 1) % f.vertices.size()];
      if (a > b) continue;  // each edge once: its other face walks it from b to a
      const Eigen::Vector3d &x = vertices[static_cast<size_t>(a)], &y = vertices[static_cast<size_t>(b)];
      const int pieces = std::max(1, static_cast<int>(std::ceil(per_size * (y - x).norm() / size)));
      for (int k = 1; k < pieces; ++k) points.push_back(x + (y - x) * (static_cast<double>(k) / pieces));
    }
  for (const Eigen::Vector3d &x : surface_sample_points(cell, face_points)) points.push_back(x);
  return points;
}

void add_worst_points(const std::vector<Eigen::Vector3d> &check, const std::vector<double> &value, double largest,
                      std::vector<Eigen::Vector3d> &points) {
  std::vector<size_t> far;
  for (size_t t = 0; t < check.size(); ++t)
    if (value[t] > 0.8 * largest) far.push_back(t);
  const size_t keep = std::min<size_t>(far.size(), 256);
  std::nth_element(far.begin(), far.begin() + static_cast<std::ptrdiff_t>(keep), far.end(),
                   [&](size_t a, size_t b) { return value[a] > value[b]; });
  for (size_t k = 0; k < keep; ++k) points.push_back(check[far[k]]);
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

std::vector<Sphere> fill_surface(const ConvexPolyhedron &cell, int n_spheres,
                                 const std::function<double(const Eigen::Vector3d &)> &room, Reach reach_of_spheres) {
  if (n_spheres < 1)
    throw std::runtime_error("fill_surface: n_spheres is " + std::to_string(n_spheres) +
                             "; a clump needs at least 1 sphere");
  if (reach_of_spheres == Reach::out && room)
    throw std::invalid_argument("fill_surface: a clump held within a room cannot reach out of its cell");
  const double size = cell.equivalent_diameter();
  const double margin = 1e-9 * std::cbrt(std::abs(cell.volume()));
  const auto radius_at = [&](const Eigen::Vector3d &x) {
    return (room ? std::min(cell.inscribed_radius(x), room(x)) : cell.inscribed_radius(x)) - margin;
  };
  std::vector<Sphere> spheres = fill_within(cell, std::max(1, n_spheres / 8), room);
  if (spheres.empty()) return spheres;
  const int budget = n_spheres - static_cast<int>(spheres.size());
  if (budget == 0) {
    if (reach_of_spheres == Reach::out) reach_out(cell, spheres);
    return spheres;
  }

  // Targets: vertices, edge points and face points, each with the direction into the cell.
  struct Target {
    Eigen::Vector3d x, inward;
  };
  std::vector<Target> targets;
  const std::vector<Eigen::Vector3d> &vertices = cell.vertices();
  std::vector<Eigen::Vector3d> vertex_normal(vertices.size(), Eigen::Vector3d::Zero());
  std::map<std::pair<int, int>, Eigen::Vector3d> edge_normal;
  for (const Face &f : cell.faces())
    for (size_t i = 0; i < f.vertices.size(); ++i) {
      const int a = f.vertices[i], b = f.vertices[(i + 1) % f.vertices.size()];
      vertex_normal[static_cast<size_t>(a)] += f.plane.normal;
      auto [it, fresh] = edge_normal.try_emplace({std::min(a, b), std::max(a, b)}, f.plane.normal);
      if (!fresh) it->second += f.plane.normal;
    }
  for (size_t v = 0; v < vertices.size(); ++v)
    targets.push_back({vertices[v], -vertex_normal[v].normalized()});
  const double spacing = size / (4.0 * std::sqrt(static_cast<double>(n_spheres)));
  for (const auto &[edge, normal] : edge_normal) {
    const Eigen::Vector3d &a = vertices[static_cast<size_t>(edge.first)];
    const Eigen::Vector3d &b = vertices[static_cast<size_t>(edge.second)];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int k = 1; k < pieces; ++k)
      targets.push_back({a + (b - a) * (static_cast<double>(k) / pieces), -normal.normalized()});
  }
  for (const Eigen::Vector3d &x : surface_sample_points(cell, std::max(64, 16 * n_spheres))) {
    const Face *nearest = &cell.faces().front();
    for (const Face &f : cell.faces())
      if (std::abs(f.plane.signed_distance(x)) < std::abs(nearest->plane.signed_distance(x))) nearest = &f;
    targets.push_back({x, -nearest->plane.normal});
  }

  // Candidates: along each target's inward direction, and on the medial axis.
  std::vector<Sphere> candidates;
  const auto add = [&](const Eigen::Vector3d &x) {
    const double r = radius_at(x);
    if (r > 0.0) candidates.push_back({x, r});
  };
  for (const Target &t : targets)
    for (int k = 2; k <= 9; ++k) add(t.x + std::ldexp(size, -k) * t.inward);
  for (const Eigen::Vector3d &x : sample_points(cell, std::max(128, 8 * n_spheres)))
    add(towards_medial_axis(cell, x));

  // gap(c, t): how far target t lies outside candidate c; reach(t): the least over candidates and
  // the core, what a target can at best come within.
  const size_t n_targets = targets.size();
  const auto gap_to = [&](const Sphere &s, const Target &t) {
    return static_cast<float>((t.x - s.centre).norm() - s.radius);
  };
  std::vector<float> gap(candidates.size() * n_targets);
  std::vector<float> reach(n_targets, std::numeric_limits<float>::infinity());
  std::vector<float> core_gap(n_targets, std::numeric_limits<float>::infinity());
  for (size_t t = 0; t < n_targets; ++t) {
    for (const Sphere &s : spheres) core_gap[t] = std::min(core_gap[t], gap_to(s, targets[t]));
    reach[t] = core_gap[t];
    for (size_t c = 0; c < candidates.size(); ++c) {
      gap[c * n_targets + t] = gap_to(candidates[c], targets[t]);
      reach[t] = std::min(reach[t], gap[c * n_targets + t]);
    }
  }

  // The greedy cover of every target to within g of its reach: the chosen candidates, or none
  // when it needs more than the budget.
  const size_t words = (n_targets + 63) / 64;
  std::vector<std::uint64_t> holds(candidates.size() * words);
  const auto cover = [&](float g, std::vector<size_t> &chosen) {
    chosen.clear();
    std::fill(holds.begin(), holds.end(), 0);
    std::vector<std::uint64_t> open(words, 0);
    size_t left = 0;
    for (size_t t = 0; t < n_targets; ++t)
      if (core_gap[t] > reach[t] + g) open[t / 64] |= std::uint64_t{1} << (t % 64), ++left;
    for (size_t c = 0; c < candidates.size(); ++c)
      for (size_t t = 0; t < n_targets; ++t)
        if (gap[c * n_targets + t] <= reach[t] + g) holds[c * words + t / 64] |= std::uint64_t{1} << (t % 64);
    const std::vector<std::uint64_t> must = open;
    const auto gain_of = [&](size_t c) {
      size_t gain = 0;
      for (size_t w = 0; w < words; ++w) gain += static_cast<size_t>(__builtin_popcountll(holds[c * words + w] & open[w]));
      return gain;
    };
    // Lazy greedy: the most new targets (ties: the larger sphere, then the first); a gain only
    // shrinks as targets get covered, so a stale gain bounds the true one from above.
    struct Key {
      size_t gain;
      double radius;
      size_t index;
      bool operator<(const Key &o) const {
        if (gain != o.gain) return gain < o.gain;
        if (radius != o.radius) return radius < o.radius;
        return index > o.index;
      }
    };
    std::priority_queue<Key> queue;
    for (size_t c = 0; c < candidates.size(); ++c)
      if (const size_t gain = gain_of(c); gain > 0) queue.push({gain, candidates[c].radius, c});
    while (left > 0) {
      if (static_cast<int>(chosen.size()) == 2 * budget || queue.empty()) return false;
      Key top = queue.top();
      queue.pop();
      top.gain = gain_of(top.index);
      if (top.gain == 0) continue;
      if (!queue.empty() && top < queue.top()) {
        queue.push(top);
        continue;
      }
      for (size_t w = 0; w < words; ++w) open[w] &= ~holds[top.index * words + w];
      left -= top.gain;
      chosen.push_back(top.index);
    }
    // Drop picks whose targets the others cover too, the earliest (most general) kept longest.
    for (size_t k = chosen.size(); k-- > 0 && static_cast<int>(chosen.size()) > 0;) {
      std::vector<std::uint64_t> others(words, 0);
      for (size_t j = 0; j < chosen.size(); ++j)
        if (j != k)
          for (size_t w = 0; w < words; ++w) others[w] |= holds[chosen[j] * words + w];
      bool redundant = true;
      for (size_t w = 0; w < words && redundant; ++w) redundant = (must[w] & ~others[w]) == 0;
      if (redundant) chosen.erase(chosen.begin() + static_cast<std::ptrdiff_t>(k));
    }
    merge_pairs(chosen, holds, must, words, candidates.size(), static_cast<size_t>(budget));
    return static_cast<int>(chosen.size()) <= budget;
  };
  float high = 0.0f;
  for (size_t t = 0; t < n_targets; ++t) high = std::max(high, core_gap[t] - reach[t]);
  std::vector<size_t> chosen, best_chosen;
  float low = 0.0f;
  if (cover(low, chosen)) {
    best_chosen = chosen;
  } else {
    for (int iteration = 0; iteration < 24 && high - low > 1e-4f * static_cast<float>(size); ++iteration) {
      const float mid = 0.5f * (low + high);
      if (cover(mid, chosen)) {
        high = mid;
        best_chosen = chosen;
      } else {
        low = mid;
      }
    }
  }
  for (const size_t c : best_chosen) spheres.push_back(candidates[c]);

  polish(cell, n_spheres, candidates, radius_at, spheres);
  if (reach_of_spheres == Reach::out) reach_out(cell, spheres);
  return spheres;
}

ClumpMethod parse_clump_method(const std::string &keyword, const std::string &text) {
  if (text == "cover") return ClumpMethod::cover;
  if (text == "surface") return ClumpMethod::surface;
  throw std::invalid_argument("keyword " + keyword + ": '" + text + "' is not allowed; allowed are cover, surface");
}

std::vector<Sphere> fill_by(ClumpMethod method, const ConvexPolyhedron &cell, int n_spheres,
                            const std::function<double(const Eigen::Vector3d &)> &room, Reach reach) {
  return method == ClumpMethod::surface ? fill_surface(cell, n_spheres, room, reach)
                                        : fill_within(cell, n_spheres, room);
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
