// One breakage event (docs/model.md §3.4–3.7), end to end and without LIGGGHTS: t10 from the breakage
// energy, fragment masses from the progeny curve, Voronoi cells of the parent's polyhedron with
// those masses (smaller cells near the contact that broke it), a sphere clump per cell, and the
// fines. Every fragment is described in its own principal frame, placed in the parent's frame.
#ifndef CRUSH_MODEL_BREAKAGE_H
#define CRUSH_MODEL_BREAKAGE_H

#include <cstdint>
#include <string>
#include <vector>

#include "model/clump.h"
#include "model/polyhedron.h"
#include "model/progeny.h"
#include "model/tavares_parameters.h"

namespace crush::tavares {

// Geometry choices of fragment bodies (keywords of fix breakage/tavares).
struct FragmentOptions {
  int spheres = 8;                    // spheres per clump
  double single_sphere_size = 0.0;    // fragments with d_eq below this are one sphere (m)
  double impact_concentration = 1.0;  // how strongly small cells gather at the impact point
  int fines_cells = 4;                // cells that carry the fines' volume (removed, not simulated)
  // Where fragment spheres may go: `cell` fills each cell up to its faces, no deeper into the
  // parent's contact partners than the parent's overlap; `clump` keeps them inside the parent's
  // own clump as well (cells without room there become unresolved pieces).
  enum class Fill { cell, clump };
  Fill fill = Fill::cell;
  // How the clump is built (fragment_clump). With `surface` a fragment of size d gets
  // clamp(⌈N·(d/L)²⌉, 4, spheres) spheres, N the parent's clump count and L its size
  // (fragment_sphere_count): the same largest surface distance as the parent's (docs/model.md §3.6).
  ClumpMethod clump = ClumpMethod::cover;
  // A fragment is simulated only if its largest sphere has a radius of at least this fraction of
  // its size; smaller ones are unresolved pieces. An impact at speed v overlaps a body of size L
  // by about v·√(ρπ/(6·S·E))·L (limestone: 0.05 L at 52 m/s with softening S = 0.1, at 166 m/s
  // with S = 1), and a sphere smaller than its overlap has its centre pushed through the
  // partner's surface (a mesh wall then lets it through). Free Voronoi cells fill to 0.075 and
  // more; the thin ones squeezed against a partner of the parent's contact can get far less.
  double min_sphere_ratio = 0.05;
};

// "cell" or "clump"; throws std::invalid_argument naming the keyword otherwise.
FragmentOptions::Fill parse_fragment_fill(const std::string &text);

// Spheres of a fragment's clump of size d, broken from a parent of size parent_size whose clump
// has parent_spheres spheres (see FragmentOptions::clump).
int fragment_sphere_count(const FragmentOptions &options, double d, double parent_size, int parent_spheres);

// A contact the breaking body holds: where the sphere that carries it reaches deepest into the
// partner (a wall or another body), in the body frame.
struct HeldContact {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // deepest point q of the sphere
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit, from the body toward the partner
  double overlap = 0.0;  // m
  // The overlap at which a fresh contact, on the loading branch, carries the contact's force now:
  // the overlap while loading, less while unloading (m). The fragment that carries the contact on
  // starts there, so it stores no more than the parent's contact did.
  double loaded_overlap = 0.0;
  double radius = 0.0;   // of the sphere that carries it, m
  double force = 0.0;    // normal force, N
  bool wall = false;     // the partner is a wall (else another body)
};

// A parent body at the moment it breaks. The shape is in the body frame: centroid at the origin.
struct BreakingBody {
  long long id = 0;
  int generation = 0;
  ConvexPolyhedron shape;
  double mass = 0.0;             // kg; the density is mass / shape volume
  double fracture_energy = 0.0;  // E_{n-1}, J/kg
  double breakage_energy = 0.0;  // e_c,b, J/kg
  Eigen::Vector3d impact = Eigen::Vector3d::Zero();  // contact point in the body frame
  // The body's own clump (body frame). Fragment spheres stay inside it where they can, so that
  // the replacement creates no overlap with neighbours that the body did not already have.
  std::vector<Sphere> clump;
  // Its contacts now. The fragment whose cell holds a contact's deepest point goes on touching the
  // same partner with the same overlap (docs/model.md §3.6): its clump gets a sphere inside its cell
  // with that deepest point.
  std::vector<HeldContact> contacts;
  // Walls near the body (the planes of the mesh triangles within its reach), whether its spheres
  // touch them or not: its polyhedron may reach into a wall where its clump does not, and no
  // fragment sphere may be placed beyond one. signed_distance ≥ 0 on the body's side.
  std::vector<Plane> walls;
  // The spheres of every other body within its reach (body frame), each grown by the distance it
  // may close on the body before the fragments exist (docs/model.md §3.6): no fragment sphere may
  // overlap one, except that a contact's holder goes on overlapping the partner it inherits (the
  // spheres that hold the contact's deepest point). The parent's polyhedron may reach into a
  // neighbour where its clump does not; its fragments do not.
  std::vector<Sphere> neighbours;
  double size = 0.0;  // L, m; 0: the volume-equivalent diameter of the shape
};

struct FragmentBody {
  ConvexPolyhedron shape;   // in its principal frame, centroid at the origin
  Eigen::Matrix3d axes;     // principal axes (columns) in the parent frame, right-handed
  Eigen::Vector3d offset;   // centroid in the parent frame
  double mass = 0.0;        // kg (cell volume × parent density)
  double density = 0.0;     // kg/m³, the parent's
  Eigen::Vector3d moments;  // principal moments of inertia, kg·m²
  double size = 0.0;        // volume-equivalent diameter, m
  std::vector<Sphere> spheres;  // the clump, in the principal frame, inside the cell
  int held_contacts = 0;        // the last ones of `spheres` carry on contacts of the parent
};

struct BreakageOutcome {
  double t10 = 0.0;  // %
  std::vector<FragmentBody> fragments;
  FinesRecord fines;
  // Centroid of the fines' cells in the parent frame: the fines leave with the parent's rigid-body
  // velocity there, which conserves the linear momentum of the replaced set exactly.
  Eigen::Vector3d fines_offset = Eigen::Vector3d::Zero();
  // Cells that leave as unresolved pieces of their own size (mass, size and offset only): cells
  // with no room inside the parent's clump (they lie where the clump does not reach, at the
  // surface: simulating them would create overlaps the parent did not have), cells that came out
  // no larger than min_size, and the whole body when it is itself no larger than min_size.
  std::vector<FragmentBody> unsimulated;
  // The parent's contacts that a fragment carries on, and those it could not (their deepest point
  // lies in fines or in a cell without room for a sphere that reaches it).
  int carried_contacts = 0, dropped_contacts = 0;
};

// Breaks the body. Deterministic for (seed, id, generation). Masses of fragments and fines add up
// to the parent mass; the cells tile the parent. Throws std::invalid_argument / runtime_error with
// the reason when the inputs are not usable.
BreakageOutcome break_body(const Parameters &parameters, const FragmentOptions &options,
                           const BreakingBody &body, std::uint64_t seed);

// The volume-equivalent diameter of a polyhedron of this volume, (6V/π)^(1/3).
double volume_equivalent_size(double volume);

// A polyhedron inscribed in a sphere of this radius (vertices on a Fibonacci lattice of n points),
// the shape given to plain spheres when they break.
ConvexPolyhedron inscribed_polyhedron(double radius, int n = 48);

}  // namespace crush::tavares

#endif
