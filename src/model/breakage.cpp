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

FragmentOptions::Fill parse_fragment_fill(const std::string &text) {
  if (text == "cell") return FragmentOptions::Fill::cell;
  if (text == "clump") return FragmentOptions::Fill::clump;
  throw std::invalid_argument("keyword fragment_fill: '" + text + "' is not allowed; allowed are cell, clump");
}

int fragment_sphere_count(const FragmentOptions &options, double d, double parent_size, int parent_spheres) {
  if (options.clump == ClumpMethod::cover || !(parent_size > 0.0) || parent_spheres < 1) return options.spheres;
  const double by_area = std::ceil(parent_spheres * (d / parent_size) * (d / parent_size) - 1e-9);
  return static_cast<int>(std::clamp(by_area, std::min(4.0, double(options.spheres)), double(options.spheres)));
}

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

// Largest radius of a sphere centred at x (parent frame) that stays clear of the partner of every
// held contact: the partner is the half-space beyond the plane through q − δ·n normal to n, so the
// sphere may touch it but not overlap it (only the contact's holder keeps the overlap); clear of
// every wall near the parent and of every neighbouring body's spheres.
double room_before_partners(const BreakingBody &parent, const Eigen::Vector3d &x) {
  double room = std::numeric_limits<double>::infinity();
  for (const HeldContact &c : parent.contacts) room = std::min(room, c.normal.dot(c.point - x) - c.overlap);
  for (const Plane &wall : parent.walls) room = std::min(room, wall.signed_distance(x));
  for (const Sphere &s : parent.neighbours) room = std::min(room, (x - s.centre).norm() - s.radius);
  return room;
}

// The cell described in its own principal frame, and where that frame sits in the parent's, with
// its clump (see FragmentOptions::fill); no spheres when the clump found no room.
FragmentBody describe_cell(const ConvexPolyhedron &cell, double density,
                           const FragmentOptions &options, const BreakingBody &parent) {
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
  const double parent_size = parent.size > 0.0 ? parent.size : volume_equivalent_size(parent.shape.volume());
  const int n = f.size < options.single_sphere_size
                    ? 1
                    : fragment_sphere_count(options, f.size, parent_size, static_cast<int>(parent.clump.size()));
  const auto in_parent = [&](const Eigen::Vector3d &x) -> Eigen::Vector3d {
    return mp.centroid + axes * x;
  };
  if (options.fill == FragmentOptions::Fill::clump && !parent.clump.empty()) {
    f.spheres = fill_by(options.clump, f.shape, n, [&](const Eigen::Vector3d &x) {
      return std::min(room_in_clump(parent.clump, in_parent(x)), room_before_partners(parent, in_parent(x)));
    });
  } else if (!parent.contacts.empty() || !parent.walls.empty() || !parent.neighbours.empty()) {
    f.spheres = fill_by(options.clump, f.shape, n, [&](const Eigen::Vector3d &x) {
      return room_before_partners(parent, in_parent(x));
    });
  } else {
    f.spheres = options.clump == ClumpMethod::surface ? fill_surface(f.shape, n) : fill(f.shape, n);
  }
  return f;
}

// Radius of the largest sphere inside `shape` whose deepest point along n is q (centre q − r·n),
// at most rmax; negative when q lies outside the shape. The sphere is inside the half-space
// m·x ≤ b when r·(1 − m·n) ≤ b − m·q.
double reaching_radius(const ConvexPolyhedron &shape, const Eigen::Vector3d &q,
                       const Eigen::Vector3d &n, double rmax) {
  double r = rmax;
  const double tolerance = 1e-9 * shape.extents().maxCoeff();
  for (const Face &face : shape.faces()) {
    const Plane &plane = face.plane;
    const double gap = -plane.signed_distance(q);
    if (gap < -tolerance) return -1.0;
    const double slope = 1.0 - plane.normal.dot(n);
    if (slope > 1e-12) r = std::min(r, gap / slope);
  }
  return r;
}

// Largest radius r ≤ rmax of the sphere whose deepest point along n is q (centre q − r·n) that
// stays clear of the neighbour sphere s: |q − r·n − c|² ≥ (r + ρ)² gives
// r ≤ (|p|² − ρ²) / (2(p·n + ρ)) with p = q − c, when p·n + ρ > 0 (otherwise it never reaches s).
double radius_clear_of(const Sphere &s, const Eigen::Vector3d &q, const Eigen::Vector3d &n, double rmax) {
  const Eigen::Vector3d p = q - s.centre;
  const double approach = p.dot(n) + s.radius;
  if (approach <= 0.0) return rmax;
  return std::min(rmax, (p.squaredNorm() - s.radius * s.radius) / (2.0 * approach));
}

// The overlap a contact's holder starts with: the loaded overlap, at which its fresh contact
// carries the parent's force (never more than the overlap itself).
double holder_overlap(const HeldContact &c) { return std::clamp(c.loaded_overlap, 0.0, c.overlap); }

// Candidate deepest points of a contact: the centre and three rings of its contact disc, the
// circle of radius √(2 r δ) where the carrying sphere cuts the partner's surface, all at the
// holder's depth below that surface (the partner's surface lies at q − δ·n).
std::vector<Eigen::Vector3d> contact_disc(const HeldContact &c) {
  const double a = std::sqrt(2.0 * c.radius * c.overlap);
  const Eigen::Vector3d u = c.normal.unitOrthogonal(), v = c.normal.cross(u);
  const Eigen::Vector3d centre = c.point - (c.overlap - holder_overlap(c)) * c.normal;
  std::vector<Eigen::Vector3d> points = {centre};
  for (const double ring : {a / 3.0, 2.0 * a / 3.0, a})
    for (int k = 0; k < 12; ++k) {
      const double t = 2.0 * M_PI * k / 12.0;
      points.push_back(centre + ring * (std::cos(t) * u + std::sin(t) * v));
    }
  return points;
}

// Each contact goes on with one cell: the one that fits the largest sphere whose deepest point
// lies in the contact disc at the holder's overlap (at most the carrying sphere's radius, at
// least twice that overlap so that its centre stays clear of the partner's surface). One holder
// per contact, starting at the loaded overlap: its fresh contact carries at most the parent's
// force with a smaller stiffness (K grows with the size), so it stores no more than the parent's
// contact did. The holder stays clear of every neighbour sphere but the partner's (those that
// hold the contact's deepest point). Contacts without a holder are dropped.
void carry_contacts(const BreakingBody &parent, std::vector<FragmentBody> &cells, BreakageOutcome &out) {
  for (const HeldContact &c : parent.contacts) {
    std::vector<const Sphere *> others;
    const double inside = 1e-9 * c.radius;
    for (const Sphere &s : parent.neighbours)
      if ((c.point - s.centre).norm() > s.radius + inside) others.push_back(&s);
    FragmentBody *holder = nullptr;
    Sphere best{Eigen::Vector3d::Zero(), 2.0 * holder_overlap(c)};
    for (const Eigen::Vector3d &p : contact_disc(c)) {
      double clear = c.radius;
      for (const Sphere *s : others) clear = radius_clear_of(*s, p, c.normal, clear);
      for (FragmentBody &f : cells) {
        const Eigen::Vector3d q = f.axes.transpose() * (p - f.offset);
        const Eigen::Vector3d n = f.axes.transpose() * c.normal;
        const double r = reaching_radius(f.shape, q, n, clear);
        if (r >= best.radius && r > 0.0) {
          holder = &f;
          best = {q - r * n, r};
        }
      }
    }
    if (holder) {
      holder->spheres.push_back(best);
      ++holder->held_contacts;
    }
    ++(holder ? out.carried_contacts : out.dropped_contacts);
  }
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
  const double size = body.size > 0.0 ? body.size : volume_equivalent_size(body.shape.volume());

  BreakageOutcome out;
  const StrengthDistribution strength(parameters, size);
  out.t10 = breakage_t10(parameters, strength, body.breakage_energy, body.fracture_energy);
  if (size <= parameters.min_size) {  // too small to split into bodies: all of it is fines
    FragmentBody whole;
    whole.shape = body.shape;
    whole.axes = Eigen::Matrix3d::Identity();
    whole.offset = Eigen::Vector3d::Zero();
    whole.mass = body.mass;
    whole.density = density;
    whole.size = size;
    out.unsimulated.push_back(std::move(whole));
    out.dropped_contacts = static_cast<int>(body.contacts.size());
    return out;
  }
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
  std::vector<FragmentBody> cells;  // the resolved ones
  std::vector<ConvexPolyhedron> fines_cells_of_split;
  if (volumes.size() == 1) {  // nothing to cut: the body survives as one fragment
    cells.push_back(describe_cell(body.shape, density, options, body));
  } else {
    SplitOptions split_options;
    split_options.impact_concentration = options.impact_concentration;
    const SplitResult split = split_detailed(
        body.shape, volumes, body.impact,
        body_key(seed, body.id, body.generation, RandomStream::geometry), split_options);
    const size_t resolved = sample.fragments.size();
    for (size_t i = 0; i < resolved; ++i)
      cells.push_back(describe_cell(split.cells[i], density, options, body));
    fines_cells_of_split.assign(split.cells.begin() + resolved, split.cells.end());
  }
  carry_contacts(body, cells, out);
  // A cell is simulated when it is larger than min_size (cells carry exact volumes, not the
  // sampled ones: the size that decides is the breakage model's own) and has a sphere of at least
  // min_sphere_ratio of its size.
  for (FragmentBody &f : cells) {
    double largest = 0.0;
    for (const Sphere &s : f.spheres) largest = std::max(largest, s.radius);
    const bool simulated = largest > 0.0 && largest >= options.min_sphere_ratio * f.size &&
                           f.size > parameters.min_size;
    if (!simulated) {
      out.carried_contacts -= f.held_contacts;
      out.dropped_contacts += f.held_contacts;
    }
    (simulated ? out.fragments : out.unsimulated).push_back(std::move(f));
  }

  // Cells carry their exact volumes; the sample's masses only shaped them. Masses follow the cells,
  // and the fines take the rest, so that the total is the parent mass to rounding.
  double resolved_mass = 0.0;
  for (const FragmentBody &f : out.fragments) resolved_mass += f.mass;
  for (const FragmentBody &f : out.unsimulated) resolved_mass += f.mass;
  out.fines.mass = std::max(0.0, body.mass - resolved_mass);
  double fines_volume = 0.0;
  for (const ConvexPolyhedron &cell : fines_cells_of_split) {
    fines_volume += cell.volume();
    out.fines_offset += cell.volume() * cell.centroid();
  }
  if (fines_volume > 0.0) out.fines_offset /= fines_volume;
  return out;
}

}  // namespace crush::tavares
