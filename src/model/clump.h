// Clump filling (docs/model.md §3.6): N spheres inside a convex cell, none protruding, chosen to
// cover the cell's volume, and the quality of that cover. The clump is only the contact shape: a
// fragment's mass and inertia come from its cell (ConvexPolyhedron::mass_properties), never from
// the spheres.
#ifndef CRUSH_MODEL_CLUMP_H
#define CRUSH_MODEL_CLUMP_H

#include "model/polyhedron.h"

#include <functional>
#include <string>
#include <vector>

namespace crush {

struct Sphere {
  Eigen::Vector3d centre;
  double radius;
};

// Greedy maximum cover: the cell is represented by max(128, 16·n) quasi-random sample points
// (fixed by the cell's geometry alone); every other sample point moved onto the medial axis (two steps
// of steepest ascent of the inscribed radius), and the centroid, is a candidate centre carrying
// its largest inscribed sphere; each step takes the candidate whose sphere holds
// the most sample points not yet covered (ties: the larger sphere). Radii are shrunk by 1e-9 of
// the cell size so that every sphere lies strictly inside, hence spheres of sibling cells never
// overlap. Throws std::runtime_error for n_spheres < 1. Returns n_spheres spheres.
std::vector<Sphere> fill(const ConvexPolyhedron &cell, int n_spheres);

// The same cover with every sphere also limited by room(x), the largest radius allowed at centre
// x (e.g. to stay inside the clump of a parent body). Returns at most n_spheres spheres, none when
// no point of the cell has room; unlike fill(), it does not repeat spheres to reach n_spheres.
std::vector<Sphere> fill_within(const ConvexPolyhedron &cell, int n_spheres,
                                const std::function<double(const Eigen::Vector3d &)> &room);

// Surface-reaching cover (docs/model.md §3.6): spheres that bring every point of the cell's
// surface, its vertices and edges included, as close to the clump as n_spheres allow. A core of
// max(1, n/8) spheres of the greedy maximum cover (fill_within) keeps the clump solid inside; the
// rest is a greedy set cover of surface targets (the vertices, points along the edges at most
// size/(4√n) apart, and max(64, 16·n) points spread over the faces) by candidate spheres: centres
// along each target's inward bisector (the negative sum of its faces' normals) at depths size·2⁻ᵏ,
// k = 2..9, and on the medial axis, each with the largest radius the cell (and room(x)) allows.
// A target is covered when it lies within g of a sphere beyond the least any candidate reaches;
// g is the smallest, found by bisection, whose cover (picks that others make redundant dropped,
// pairs of picks that one candidate can stand for merged) needs no more spheres than are left.
// Then the spheres are moved, one at a time, to lower a soft maximum of the gaps over a dense set
// of surface points (NLopt's Nelder–Mead), and the sphere the others miss least relocated to the
// worst point, kept when the largest gap falls. Radii are those the cell (and room(x)) allow at
// the centre, shrunk like fill()'s, so every sphere lies strictly inside. Deterministic; returns at
// most n_spheres spheres (none when no point has room). Throws std::runtime_error for n_spheres < 1.
std::vector<Sphere> fill_surface(const ConvexPolyhedron &cell, int n_spheres,
                                 const std::function<double(const Eigen::Vector3d &)> &room = nullptr);

// How a clump is built (keywords `clump` of crush/feed, `fragment_clump` of fix breakage/tavares):
// `cover`, the greedy maximum cover of the volume (fill_within); `surface`, the surface-reaching
// cover (fill_surface).
enum class ClumpMethod { cover, surface };
// "cover" or "surface"; throws std::invalid_argument naming the keyword otherwise.
ClumpMethod parse_clump_method(const std::string &keyword, const std::string &text);
// The clump of the cell by that method, every sphere limited by room(x) when given.
std::vector<Sphere> fill_by(ClumpMethod method, const ConvexPolyhedron &cell, int n_spheres,
                            const std::function<double(const Eigen::Vector3d &)> &room);

struct ClumpQuality {
  double coverage = 0.0;             // fraction of the cell's volume inside the union of spheres
  double largest_surface_gap = 0.0;  // max over the cell's surface of the distance to the clump
};

// Coverage by `samples` quasi-random points in the cell; surface gap over the vertices and a
// triangular grid of `surface_subdivisions` per edge on every face triangle.
ClumpQuality clump_quality(const ConvexPolyhedron &cell, const std::vector<Sphere> &spheres,
                           int samples = 20000, int surface_subdivisions = 8);

// Points spread uniformly in the cell: the i-th uses the additive recurrence of the plastic
// number (a low-discrepancy sequence in 4-D) to pick a tetrahedron of the centroid fan by volume
// and a point inside it. Deterministic.
std::vector<Eigen::Vector3d> sample_points(const ConvexPolyhedron &cell, int count);

// n unit vectors spread evenly over the sphere (a Fibonacci lattice). Deterministic.
std::vector<Eigen::Vector3d> fibonacci_directions(int n);

// Points spread uniformly over the cell's surface, by the same sequence: a face triangle by area,
// a point inside it. Deterministic.
std::vector<Eigen::Vector3d> surface_sample_points(const ConvexPolyhedron &cell, int count);

}  // namespace crush

#endif
