#include "model/breakage.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "model/body_random.h"
#include "model/strength.h"
#include "model/voronoi_split.h"

namespace crush::tavares {

double volume_equivalent_size(double volume) { return std::cbrt(6.0 * volume / M_PI); }

ConvexPolyhedron inscribed_polyhedron(double radius, int n) {
  std::vector<Eigen::Vector3d> points;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double r = std::sqrt(1.0 - z * z);
    points.emplace_back(radius * r * std::cos(golden * i), radius * r * std::sin(golden * i),
                        radius * z);
  }
  return ConvexPolyhedron::from_points(points);
}

namespace {

// Largest radius of a sphere centred at x (parent frame) inside one of the parent's spheres.
double room_in_clump(const std::vector<Sphere> &clump, const Eigen::Vector3d &x) {
  double room = -std::numeric_limits<double>::infinity();
  for (const Sphere &s : clump) room = std::max(room, s.radius - (x - s.centre).norm());
  return room;
}

// The cell described in its own principal frame, and where that frame sits in the parent's. Its
// clump stays inside the parent's clump when the cell reaches into it (confined = false if not).
FragmentBody describe_cell(const ConvexPolyhedron &cell, double density,
                           const FragmentOptions &options, const std::vector<Sphere> &clump,
                           bool &confined) {
  const MassProperties mp = cell.mass_properties(density);
  Eigen::Matrix3d axes = mp.principal_axes;
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  FragmentBody f;
  f.axes = axes;
  f.offset = mp.centroid;
  f.shape = cell.transformed(axes.transpose(), -axes.transpose() * mp.centroid);
  f.mass = mp.mass;
  f.density = density;
  f.moments = mp.principal_moments;
  f.size = volume_equivalent_size(mp.volume);
  const int n = f.size < options.single_sphere_size ? 1 : options.spheres;
  confined = true;
  if (!clump.empty()) {
    const auto room = [&](const Eigen::Vector3d &x) {
      return room_in_clump(clump, mp.centroid + axes * x);
    };
    f.spheres = fill_within(f.shape, n, room);
  }
  if (f.spheres.empty()) {
    confined = clump.empty();
    f.spheres = fill(f.shape, n);
  }
  return f;
}

}  // namespace

BreakageOutcome break_body(const Parameters &parameters, const FragmentOptions &options,
                           const BreakingBody &body, std::uint64_t seed) {
  if (!(body.mass > 0.0) || !(body.shape.volume() > 0.0))
    throw std::invalid_argument("breakage: body " + std::to_string(body.id) +
                                " has no mass or volume");
  if (options.spheres < 1 || options.fines_cells < 1)
    throw std::invalid_argument("breakage: spheres and fines cells must be >= 1");
  const double density = body.mass / body.shape.volume();
  const double size = volume_equivalent_size(body.shape.volume());

  BreakageOutcome out;
  const StrengthDistribution strength(parameters, size);
  out.t10 = breakage_t10(parameters, strength, body.breakage_energy, body.fracture_energy);
  const ProgenyCurve curve(parameters, out.t10);
  BodyRng sizes(seed, body.id, body.generation, RandomStream::fragments);
  const FragmentSample sample =
      sample_fragments(body.mass, size, density, curve, parameters.min_size, sizes);
  out.fines = sample.fines;

  // Cell volumes: one per fragment, then the fines mass spread over a few cells of their own.
  std::vector<double> volumes;
  for (const Fragment &f : sample.fragments) volumes.push_back(f.mass / density);
  const int fines_cells = sample.fines.mass > 0.0 ? options.fines_cells : 0;
  for (int k = 0; k < fines_cells; ++k) volumes.push_back(sample.fines.mass / density / fines_cells);
  if (volumes.size() == 1) {  // nothing to cut: the body survives as one fragment
    bool confined = true;
    out.fragments.push_back(describe_cell(body.shape, density, options, body.clump, confined));
    return out;
  }

  SplitOptions split_options;
  split_options.impact_concentration = options.impact_concentration;
  const SplitResult split = split_detailed(body.shape, volumes, body.impact,
                                           body_key(seed, body.id, body.generation,
                                                    RandomStream::geometry),
                                           split_options);
  out.max_cell_volume_error = split.max_relative_volume_error;
  const size_t resolved = sample.fragments.size();
  for (size_t i = 0; i < resolved; ++i) {
    bool confined = true;
    FragmentBody f = describe_cell(split.cells[i], density, options, body.clump, confined);
    (confined ? out.fragments : out.unsimulated).push_back(std::move(f));
  }

  // Cells carry their exact volumes; the sample's masses only shaped them. Masses follow the cells,
  // and the fines take the rest, so that the total is the parent mass to rounding.
  double resolved_mass = 0.0;
  for (const FragmentBody &f : out.fragments) resolved_mass += f.mass;
  for (const FragmentBody &f : out.unsimulated) resolved_mass += f.mass;
  out.fines.mass = std::max(0.0, body.mass - resolved_mass);
  double fines_volume = 0.0;
  for (size_t i = resolved; i < split.cells.size(); ++i) {
    fines_volume += split.cells[i].volume();
    out.fines_offset += split.cells[i].volume() * split.cells[i].centroid();
  }
  if (fines_volume > 0.0) out.fines_offset /= fines_volume;
  return out;
}

}  // namespace crush::tavares
