// One breakage event: conservation of mass, momentum and kinetic energy, tiling and clumps.
#include "model/breakage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/body_random.h"
#include "model/clump.h"

namespace crush::tavares {
namespace {

BreakingBody box_body(long long id, double breakage_energy) {
  BreakingBody b;
  b.id = id;
  b.shape = ConvexPolyhedron::box({-0.012, -0.009, -0.006}, {0.012, 0.009, 0.006});
  b.mass = 2700.0 * b.shape.volume();
  b.fracture_energy = 200.0;
  b.breakage_energy = breakage_energy;
  b.impact = {0.012, 0.0, 0.0};
  return b;
}

// A contact of the box's +x face with a partner beyond it (a wall), overlapping by `overlap`.
HeldContact face_contact(double overlap, double radius, double force) {
  HeldContact held;
  held.normal = {1.0, 0.0, 0.0};
  held.point = {0.012, 0.0, 0.0};
  held.overlap = overlap;
  held.loaded_overlap = overlap;
  held.radius = radius;
  held.force = force;
  return held;
}

// A contact held by the sphere of the body's clump that reaches farthest along n, its deepest
// point at the sphere's surface (the partner beyond it), with a force of 1e4 N.
HeldContact outermost_contact(const BreakingBody &body, const Eigen::Vector3d &n, double overlap,
                              double loaded_overlap) {
  const Sphere *outer = &body.clump.front();
  for (const Sphere &s : body.clump)
    if (s.centre.dot(n) + s.radius > outer->centre.dot(n) + outer->radius) outer = &s;
  HeldContact held;
  held.point = outer->centre + outer->radius * n;
  held.normal = n;
  held.overlap = overlap;
  held.loaded_overlap = loaded_overlap;
  held.radius = outer->radius;
  held.force = 1e4;
  return held;
}

// The largest value of measure(sphere) over the spheres of the outcome's fragments, each sphere
// in the parent frame; -1 when there are none.
template <typename Measure>
double largest_over_spheres(const BreakageOutcome &o, Measure measure) {
  double largest = -1.0;
  for (const FragmentBody &f : o.fragments)
    for (const Sphere &s : f.spheres) largest = std::max(largest, measure(Sphere{f.offset + f.axes * s.centre, s.radius}));
  return largest;
}

// Fragments + unresolved pieces + fines.
double outcome_mass(const BreakageOutcome &o) {
  double mass = o.fines.mass;
  for (const FragmentBody &f : o.fragments) mass += f.mass;
  for (const FragmentBody &f : o.unsimulated) mass += f.mass;
  return mass;
}

TEST(Breakage, ConservesMassMomentumAndDoesNotAddKineticEnergy) {
  Parameters p;
  p.min_size = 2e-3;
  FragmentOptions options;
  for (long long id = 1; id <= 20; ++id) {
    const BreakingBody body = box_body(id, 200.0 + 50.0 * id);
    const BreakageOutcome out = break_body(p, options, body, 7);
    ASSERT_GE(out.fragments.size(), 2u);
    double mass = out.fines.mass;
    ASSERT_TRUE(out.unsimulated.empty());  // no parent clump given: every cell is simulated
    const Eigen::Vector3d v(3.0, -1.0, 0.5), w(100.0, -40.0, 250.0);
    Eigen::Vector3d momentum = out.fines.mass * (v + w.cross(out.fines_offset));
    double kinetic = 0.5 * out.fines.mass * (v + w.cross(out.fines_offset)).squaredNorm();
    for (const FragmentBody &f : out.fragments) {
      mass += f.mass;
      const Eigen::Vector3d vf = v + w.cross(f.offset);
      momentum += f.mass * vf;
      const Eigen::Vector3d wf = f.axes.transpose() * w;  // in the fragment's principal frame
      kinetic += 0.5 * f.mass * vf.squaredNorm() + 0.5 * wf.dot(f.moments.cwiseProduct(wf));
      EXPECT_GE(f.size, p.min_size * 0.999);
      EXPECT_NEAR(f.axes.determinant(), 1.0, 1e-12);
      for (const Sphere &s : f.spheres) EXPECT_GE(f.shape.inscribed_radius(s.centre), s.radius);
    }
    EXPECT_NEAR(mass, body.mass, 1e-12 * body.mass);
    EXPECT_TRUE(momentum.isApprox(body.mass * v, 1e-9));
    const Eigen::Matrix3d inertia = body.shape.inertia(2700.0);
    const double parent_kinetic = 0.5 * body.mass * v.squaredNorm() + 0.5 * w.dot(inertia * w);
    EXPECT_LE(kinetic, parent_kinetic * (1.0 + 1e-12));
  }
}

TEST(Breakage, IsDeterministicForASeedAndDiffersBetweenSeeds) {
  const Parameters p;
  const BreakingBody body = box_body(3, 600.0);
  const BreakageOutcome a = break_body(p, {}, body, 11), b = break_body(p, {}, body, 11);
  const BreakageOutcome c = break_body(p, {}, body, 12);
  ASSERT_EQ(a.fragments.size(), b.fragments.size());
  for (size_t i = 0; i < a.fragments.size(); ++i)
    EXPECT_EQ(a.fragments[i].mass, b.fragments[i].mass);
  bool differs = a.fragments.size() != c.fragments.size();
  for (size_t i = 0; !differs && i < a.fragments.size(); ++i)
    differs = a.fragments[i].mass != c.fragments[i].mass;
  EXPECT_TRUE(differs);
}

// t10 = A [1 − exp(−b′ e_cb / E50b)] (docs/model.md §3.4) for the box body, computed here from
// §3.2 alone: size d = (6V/π)^(1/3), E50 = E∞[1 + (d0/d)^φ], Emax = 4 E50, P(E) = ½[1 + erf((ln E* −
// ln E*50)/√(2σ²))] with E* = E Emax/(Emax − E), E50b by bisection on P(E50b) = P(e_cb)/2 (E50 when
// e_cb ≥ Emax).
double independent_t10(double e_cb) {
  const double volume = 0.024 * 0.018 * 0.012, d = std::cbrt(6.0 * volume / M_PI);
  const double e50 = 150.0 * (1.0 + std::pow(0.79e-3 / d, 1.3)), emax = 4.0 * e50;
  const auto cdf = [&](double e) {
    if (e >= emax) return 1.0;
    const double star = e * emax / (emax - e), star50 = e50 * emax / (emax - e50);
    return 0.5 * (1.0 + std::erf((std::log(star) - std::log(star50)) / std::sqrt(2.0 * 0.09)));
  };
  double e50b = e50;
  if (e_cb < emax) {
    double lo = 1e-9, hi = e_cb;
    for (int k = 0; k < 200; ++k) ((cdf(0.5 * (lo + hi)) < 0.5 * cdf(e_cb)) ? lo : hi) = 0.5 * (lo + hi);
    e50b = 0.5 * (lo + hi);
  }
  return 63.4 * (1.0 - std::exp(-0.033 * e_cb / e50b));
}

// Mass % of the product (fragments by their size, every fines piece below min_size) finer than x.
double passing(const BreakageOutcome &out, double parent_mass, double x) {
  double finer = out.fines.mass;
  for (const auto &f : out.fragments) finer += f.size <= x ? f.mass : 0.0;
  for (const auto &f : out.unsimulated) finer += f.size <= x ? f.mass : 0.0;
  return 100.0 * finer / parent_mass;
}

TEST(Breakage, HigherEnergyGivesFinerProduct) {
  Parameters p;
  p.min_size = 1e-3;
  const BreakingBody low_body = box_body(5, 210.0), high_body = box_body(5, 2000.0);
  const BreakageOutcome low = break_body(p, {}, low_body, 1);
  const BreakageOutcome high = break_body(p, {}, high_body, 1);
  EXPECT_GT(high.t10, low.t10);
  double largest_low = 0.0, largest_high = 0.0;
  for (const auto &f : low.fragments) largest_low = std::max(largest_low, f.mass);
  for (const auto &f : high.fragments) largest_high = std::max(largest_high, f.mass);
  EXPECT_LT(largest_high, largest_low);
  // The values: t10 of the model (below Emax: E50b; above: E50), and the product passes t10 at a
  // tenth of the parent's size within the sampling (fragments near L/10 weigh ~0.1 % of the parent).
  EXPECT_NEAR(low.t10, independent_t10(210.0), 1e-9 * low.t10);
  EXPECT_NEAR(high.t10, independent_t10(2000.0), 1e-9 * high.t10);
  const double size = std::cbrt(6.0 * low_body.shape.volume() / M_PI);
  EXPECT_NEAR(passing(low, low_body.mass, size / 10.0), low.t10, 0.1);
  EXPECT_NEAR(passing(high, high_body.mass, size / 10.0), high.t10, 0.1);
}

TEST(Breakage, SmallFragmentsAreSingleSpheres) {
  Parameters p;
  p.min_size = 2e-3;
  FragmentOptions options;
  options.single_sphere_size = 5e-3;
  const BreakageOutcome out = break_body(p, options, box_body(9, 800.0), 3);
  for (const FragmentBody &f : out.fragments)
    EXPECT_EQ(f.spheres.size(), f.size < 5e-3 ? 1u : 8u);  // no parent clump: unconfined fill
}

TEST(Breakage, InscribedPolyhedronStaysInsideTheSphere) {
  const ConvexPolyhedron p = inscribed_polyhedron(0.01);
  for (const auto &v : p.vertices()) EXPECT_NEAR(v.norm(), 0.01, 1e-15);
  EXPECT_GT(p.volume(), 0.8 * 4.0 / 3.0 * M_PI * 1e-6);
}

// fragment_clump surface: the count follows the fragment's size (the parent's largest surface
// distance at every size), every sphere stays in its cell (so siblings never overlap) and clear of
// the parent's contact partner and of the walls near it, though the parent's clump (a fed
// particle's) reaches out of the parent, and mass and inertia are the cells' own.
TEST(Breakage, SurfaceClumpsKeepTheRoomAndTheCellsMassAndInertia) {
  FragmentOptions options;
  options.clump = ClumpMethod::surface;
  options.spheres = 40;
  EXPECT_EQ(fragment_sphere_count(options, 0.01, 0.02, 40), 10);   // 40 · (1/2)²
  EXPECT_EQ(fragment_sphere_count(options, 0.02, 0.02, 60), 40);   // at most `spheres`
  EXPECT_EQ(fragment_sphere_count(options, 0.002, 0.02, 40), 4);   // at least 4
  FragmentOptions cover;
  EXPECT_EQ(fragment_sphere_count(cover, 0.002, 0.02, 40), 8);     // cover: always `spheres`

  Parameters p;
  p.min_size = 2e-3;
  BreakingBody body = box_body(4, 900.0);
  body.clump = fill_surface(body.shape, 40, nullptr, Reach::out);
  ASSERT_GT(reach_beyond_faces(body.shape, body.clump), 0.0);
  const HeldContact held = face_contact(5e-5, 0.005, 1.0);
  body.contacts = {held};
  const Plane wall{{0.0, -1.0, 0.0}, -0.008};  // free side y <= 0.008: the body reaches 1 mm beyond
  body.walls = {wall};
  const BreakageOutcome out = break_body(p, options, body, 5);
  ASSERT_GE(out.fragments.size(), 2u);
  const double density = body.mass / body.shape.volume();
  const double size = volume_equivalent_size(body.shape.volume());
  for (const FragmentBody &f : out.fragments) {
    const size_t own = f.spheres.size() - static_cast<size_t>(f.held_contacts);
    EXPECT_LE(own, static_cast<size_t>(fragment_sphere_count(options, f.size, size, 40)));
    for (size_t k = 0; k < own; ++k) {
      const Sphere &s = f.spheres[k];
      EXPECT_GT(f.shape.inscribed_radius(s.centre), s.radius);
      const Eigen::Vector3d centre = f.offset + f.axes * s.centre;
      EXPECT_LE(centre.x() + s.radius, held.point.x() - held.overlap + 1e-12);
      EXPECT_LE(s.radius, wall.signed_distance(centre) + 1e-12);
    }
    const MassProperties cell = f.shape.mass_properties(density);
    EXPECT_NEAR(f.mass, cell.mass, 1e-12 * f.mass);
    EXPECT_LT(cell.centroid.norm(), 1e-9 * size);  // the body's centre is its cell's centroid
    EXPECT_TRUE(f.moments.isApprox(cell.principal_moments, 1e-9));
  }
  EXPECT_NEAR(outcome_mass(out), body.mass, 1e-12 * body.mass);
}

}  // namespace
}  // namespace crush::tavares

namespace crush::tavares {
namespace {

TEST(Breakage, FragmentSpheresStayInsideTheParentClumpWithClumpFill) {
  Parameters p;
  p.min_size = 2e-3;
  BreakingBody body = box_body(4, 900.0);
  body.clump = fill(body.shape, 12);
  FragmentOptions options;
  options.fill = FragmentOptions::Fill::clump;
  const BreakageOutcome out = break_body(p, options, body, 5);
  int confined_spheres = 0;
  for (const FragmentBody &f : out.fragments)
    for (const Sphere &s : f.spheres) {
      const Eigen::Vector3d centre = f.offset + f.axes * s.centre;  // parent frame
      double room = -1.0;
      for (const Sphere &c : body.clump) room = std::max(room, c.radius - (centre - c.centre).norm());
      if (room >= s.radius - 1e-12) ++confined_spheres;
    }
  int spheres = 0;
  for (const FragmentBody &f : out.fragments) spheres += static_cast<int>(f.spheres.size());
  EXPECT_EQ(confined_spheres, spheres);  // every simulated sphere lies inside the parent's clump
  EXPECT_FALSE(out.fragments.empty());
  double mass = out.fines.mass;
  for (const FragmentBody &f : out.fragments) mass += f.mass;
  for (const FragmentBody &f : out.unsimulated) mass += f.mass;
  EXPECT_NEAR(mass, body.mass, 1e-12 * body.mass);
}

// Cell fill: every resolved cell gets a clump that reaches close to its faces, and no sphere
// reaches into the partner of a held contact beyond the holder's.
TEST(Breakage, CellFillLeavesNoResolvedCellWithoutABodyAndKeepsClearOfThePartner) {
  Parameters p;
  p.min_size = 2e-3;
  BreakingBody body = box_body(4, 900.0);
  body.clump = fill(body.shape, 12);
  const HeldContact held = face_contact(5e-5, 0.005, 1.0);
  body.contacts = {held};
  const BreakageOutcome out = break_body(p, FragmentOptions{}, body, 5);
  // Resolved cells (above min_size) left without a body. With clump fill this body has some (cells
  // where the parent's clump leaves no room), so the case occurs here; cell fill has none.
  const auto resolved_without_body = [&](const BreakageOutcome &o) {
    int n = 0;
    for (const FragmentBody &f : o.unsimulated) n += f.size > p.min_size ? 1 : 0;
    return n;
  };
  FragmentOptions clump_fill;
  clump_fill.fill = FragmentOptions::Fill::clump;
  EXPECT_GE(resolved_without_body(break_body(p, clump_fill, body, 5)), 1);
  EXPECT_EQ(resolved_without_body(out), 0);
  double covered = 0.0, volume = 0.0;
  for (const FragmentBody &f : out.fragments) {
    for (size_t k = 0; k + f.held_contacts < f.spheres.size(); ++k) {
      const Eigen::Vector3d centre = f.offset + f.axes * f.spheres[k].centre;
      EXPECT_LE(centre.x() + f.spheres[k].radius, held.point.x() - held.overlap + 1e-12);
    }
    if (f.size < 4e-3) continue;
    covered += clump_quality(f.shape, f.spheres, 4000).coverage * f.shape.volume();
    volume += f.shape.volume();
  }
  EXPECT_GT(covered / volume, 0.5);
}


// A parent that is just above min_size splits or turns to fines without error; one at or below it
// is all fines. Both size measures: the polyhedron's volume-equivalent diameter (fed bodies and
// fragments) and a given size (a plain sphere's diameter, larger than its inscribed polyhedron's).
TEST(Breakage, ParentsNearMinSizeNeverFailAndKeepTheirMass) {
  Parameters p;
  p.min_size = 1.5e-3;
  FragmentOptions options;
  options.single_sphere_size = 4e-3;
  for (const double factor : {0.97, 0.999, 1.001, 1.03, 1.2}) {
    for (const bool sphere : {false, true}) {
      BreakingBody b;
      b.id = 5;
      const double size = factor * p.min_size;
      if (sphere) {
        b.shape = inscribed_polyhedron(size / 2.0);
        b.size = size;
        b.clump = {{Eigen::Vector3d::Zero(), size / 2.0}};
      } else {
        const double side = size * std::cbrt(M_PI / 6.0);  // a cube of d_eq = size
        b.shape = ConvexPolyhedron::box(Eigen::Vector3d::Constant(-side / 2), Eigen::Vector3d::Constant(side / 2));
      }
      b.mass = 2700.0 * b.shape.volume();
      b.fracture_energy = 300.0;
      b.breakage_energy = 900.0;
      BreakageOutcome out;
      ASSERT_NO_THROW(out = break_body(p, options, b, 3)) << "factor " << factor << " sphere " << sphere;
      double mass = out.fines.mass;
      for (const FragmentBody &f : out.fragments) {
        mass += f.mass;
        EXPECT_GT(f.size, p.min_size);
      }
      for (const FragmentBody &f : out.unsimulated) mass += f.mass;
      EXPECT_NEAR(mass, b.mass, 1e-12 * b.mass);
      const double l = sphere ? size : volume_equivalent_size(b.shape.volume());
      if (l <= p.min_size) {
        EXPECT_TRUE(out.fragments.empty());
        ASSERT_EQ(out.unsimulated.size(), 1u);
        EXPECT_DOUBLE_EQ(out.unsimulated[0].mass, b.mass);
      }
    }
  }
}

// The fragment whose cell holds the parent's contact goes on touching the partner with the same
// overlap: a sphere inside its cell whose deepest point is the parent's.
TEST(Breakage, FragmentHoldingTheContactKeepsItsDeepestPointAndOverlap) {
  Parameters p;
  p.min_size = 1e-3;
  int carried = 0;
  // Loading (the holder starts at the parent's overlap) and unloading (the force is that of a
  // fresh contact at 0.4 of the overlap: the holder starts there, storing no more than the parent).
  for (const double loaded : {1e-4, 4e-5})
  for (long long id = 1; id <= 10; ++id) {
    BreakingBody body = box_body(id, 400.0 + 30.0 * id);
    body.clump = fill_within(body.shape, 8, nullptr);
    const Eigen::Vector3d n(1.0, 0.0, 0.0);
    const HeldContact held = outermost_contact(body, n, 1e-4, loaded);
    body.contacts = {held};
    body.impact = held.point;
    const BreakageOutcome out = break_body(p, FragmentOptions{}, body, 7);
    ASSERT_EQ(out.carried_contacts + out.dropped_contacts, 1);
    if (out.dropped_contacts) continue;  // its point fell into fines: booked, not carried
    ++carried;
    int holders = 0;
    for (const FragmentBody &f : out.fragments) {
      if (!f.held_contacts) continue;
      ++holders;
      const Sphere &s = f.spheres.back();
      const Eigen::Vector3d centre = f.offset + f.axes * s.centre;  // parent frame
      // Its deepest point lies in the parent's contact disc, at the loaded overlap's depth.
      const Eigen::Vector3d deepest = centre + s.radius * n;
      EXPECT_NEAR((deepest - held.point).dot(n), loaded - held.overlap, 1e-12);
      EXPECT_LE((deepest - held.point).norm(),
                std::hypot(std::sqrt(2.0 * held.radius * held.overlap), held.overlap - loaded) * (1 + 1e-9));
      EXPECT_GE(s.radius, 2.0 * loaded);
      EXPECT_LE(s.radius, held.radius * (1.0 + 1e-12));
      EXPECT_GE(f.shape.inscribed_radius(s.centre), s.radius * (1.0 - 1e-9));
      // Against the partner's plane x = q.x − δ: the loaded overlap.
      EXPECT_NEAR(centre.x() + s.radius - (held.point.x() - held.overlap), loaded, 1e-12);
      // No sphere of a sibling overlaps it.
      for (const FragmentBody &g : out.fragments) {
        if (&g == &f) continue;
        for (const Sphere &t : g.spheres)
          EXPECT_GE((g.offset + g.axes * t.centre - centre).norm(), s.radius + t.radius - 1e-12);
      }
    }
    EXPECT_EQ(holders, 1);
  }
  EXPECT_GE(carried, 14);  // most contacts lie in a resolved fragment's cell
}

// A thin slab pressed into a wall across its whole face (a held contact deep into the cells near
// it): cells squeezed between their faces and the partner get tiny spheres. None of those is
// simulated: every simulated fragment's largest sphere is at least min_sphere_ratio of its size
// (a smaller sphere is pushed through a mesh by its own impact overlap); the mass stays exact.
TEST(Breakage, FragmentsWithTooSmallASphereAreUnresolvedPieces) {
  Parameters p;
  p.min_size = 1e-3;
  BreakingBody body = box_body(7, 1500.0);
  body.contacts = {face_contact(1.5e-3, 0.004, 10.0)};
  FragmentOptions none;
  none.min_sphere_ratio = 0.0;
  const auto smallest_ratio = [](const BreakageOutcome &o) {
    double lowest = 1.0;
    for (const FragmentBody &f : o.fragments) {
      double largest = 0.0;
      for (const Sphere &s : f.spheres) largest = std::max(largest, s.radius);
      lowest = std::min(lowest, largest / f.size);
    }
    return lowest;
  };
  const BreakageOutcome unguarded = break_body(p, none, body, 11);
  const double ratio = FragmentOptions{}.min_sphere_ratio;
  ASSERT_LT(smallest_ratio(unguarded), ratio);  // the case occurs without the rule
  const BreakageOutcome out = break_body(p, FragmentOptions{}, body, 11);
  EXPECT_GE(smallest_ratio(out), ratio);
  EXPECT_LT(out.fragments.size(), unguarded.fragments.size());
  EXPECT_NEAR(outcome_mass(out), body.mass, 1e-12 * body.mass);
}

// A wall the parent's spheres do not touch but its polyhedron reaches into (the plate below a
// fragment whose cell pokes past its clump): no fragment sphere reaches beyond the wall's plane,
// which a sphere placed there would cross (a mesh wall then pushes it through).
TEST(Breakage, FragmentSpheresStayClearOfNearbyWalls) {
  Parameters p;
  p.min_size = 1e-3;
  BreakingBody body = box_body(5, 1200.0);
  const Plane wall{{-1.0, 0.0, 0.0}, -0.010};  // free side x <= 0.010: the body reaches 2 mm beyond
  const BreakageOutcome free = break_body(p, FragmentOptions{}, body, 3);
  const auto deepest = [&](const BreakageOutcome &o) {
    return largest_over_spheres(o, [&](const Sphere &s) { return s.radius - wall.signed_distance(s.centre); });
  };
  ASSERT_GT(deepest(free), 1e-4);  // without the wall, spheres fill the part beyond it
  body.walls = {wall};
  const BreakageOutcome out = break_body(p, FragmentOptions{}, body, 3);
  EXPECT_LE(deepest(out), 1e-12);
  EXPECT_NEAR(outcome_mass(out), body.mass, 1e-12 * body.mass);
}

// A neighbouring body that overlaps the parent's polyhedron but not its clump (a sibling of an
// earlier split, turned since, sits in a corner the parent's spheres do not reach): no fragment
// sphere overlaps the neighbour's spheres, which a cell fill up to the faces would at once.
TEST(Breakage, FragmentSpheresStayClearOfNeighbourSpheres) {
  Parameters p;
  p.min_size = 1e-3;
  for (long long id = 1; id <= 10; ++id) {
    BreakingBody body = box_body(id, 600.0 + 40.0 * id);
    body.clump = fill_within(body.shape, 8, nullptr);
    // A neighbour sphere in each corner of the box, clear of the parent's own clump.
    std::vector<Sphere> neighbours;
    for (const double sx : {-1.0, 1.0})
      for (const double sy : {-1.0, 1.0})
        for (const double sz : {-1.0, 1.0}) {
          Sphere s{{sx * 0.012, sy * 0.009, sz * 0.006}, 0.003};
          for (const Sphere &c : body.clump)
            s.radius = std::min(s.radius, (s.centre - c.centre).norm() - c.radius);
          ASSERT_GT(s.radius, 1e-3);
          neighbours.push_back(s);
        }
    const auto worst_overlap = [&](const BreakageOutcome &o) {
      return largest_over_spheres(o, [&](const Sphere &s) {
        double worst = -1.0;
        for (const Sphere &n : neighbours) worst = std::max(worst, s.radius + n.radius - (s.centre - n.centre).norm());
        return worst;
      });
    };
    ASSERT_GT(worst_overlap(break_body(p, FragmentOptions{}, body, 5)), 1e-4);  // the case occurs
    body.neighbours = neighbours;
    const BreakageOutcome out = break_body(p, FragmentOptions{}, body, 5);
    EXPECT_LE(worst_overlap(out), 1e-12);
    EXPECT_NEAR(outcome_mass(out), body.mass, 1e-12 * body.mass);
  }
}

// The fragment that carries a contact on may overlap its partner (the neighbour sphere holding the
// contact's deepest point), no deeper than the parent did, and no other neighbour sphere; the
// other fragments overlap neither.
TEST(Breakage, HolderOverlapsOnlyItsPartner) {
  Parameters p;
  p.min_size = 1e-3;
  int carried = 0;
  for (long long id = 1; id <= 10; ++id) {
    BreakingBody body = box_body(id, 500.0 + 30.0 * id);
    body.clump = fill_within(body.shape, 8, nullptr);
    const Eigen::Vector3d n(1.0, 0.0, 0.0);
    const HeldContact held = outermost_contact(body, n, 1e-4, 1e-4);
    body.contacts = {held};
    body.impact = held.point;
    const double rp = 0.004;  // the partner: a sphere beyond the face, overlapping by the overlap
    const Sphere partner{held.point + (rp - held.overlap) * n, rp};
    // Another body touching the partner and reaching to just outside the parent's spheres.
    // (beside the contact, reaching into the face where the parent's spheres leave room).
    Sphere other{held.point + Eigen::Vector3d(0.0005, 0.0, 0.0), 0.0};
    for (const double lateral : {0.6, 0.8, 1.0, 1.2}) {
      Sphere s{held.point + Eigen::Vector3d(0.0005, lateral * held.radius, 0.0), 0.002};
      for (const Sphere &c : body.clump) s.radius = std::min(s.radius, (s.centre - c.centre).norm() - c.radius);
      if (s.radius > other.radius) other = s;
    }
    ASSERT_GT(other.radius, 6e-4);
    body.neighbours = {partner, other};
    const BreakageOutcome out = break_body(p, FragmentOptions{}, body, 9);
    if (out.dropped_contacts) continue;
    ++carried;
    for (const FragmentBody &f : out.fragments)
      for (size_t k = 0; k < f.spheres.size(); ++k) {
        const Sphere &s = f.spheres[k];
        const Eigen::Vector3d centre = f.offset + f.axes * s.centre;
        const bool holder = k + static_cast<size_t>(f.held_contacts) >= f.spheres.size();
        EXPECT_GE((centre - other.centre).norm(), s.radius + other.radius - 1e-12);
        const double into_partner = s.radius + partner.radius - (centre - partner.centre).norm();
        if (holder) {  // no deeper than the parent was (the plane of the contact)
          EXPECT_LE(into_partner, held.overlap * (1.0 + 1e-9));
        } else {
          EXPECT_LE(into_partner, 1e-12);
        }
      }
  }
  EXPECT_GE(carried, 5);
}

}  // namespace
}  // namespace crush::tavares
