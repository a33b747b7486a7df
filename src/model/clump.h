// Clump filling (docs/model.md §3.6, §3.10): N spheres for a convex cell, chosen to cover its
// volume or to reach its surface (inside the cell, or for a fed particle reaching out of it), and
// the quality of that cover. The clump is only the contact shape: a body's mass and inertia come
// from its cell (ConvexPolyhedron::mass_properties), never from the spheres.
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

// Whether the spheres of a surface clump may reach out of the cell (docs/model.md §3.10):
// `inside`, every sphere strictly inside (a fragment, whose siblings lie across its inner faces and
// its parent's partners across its outer ones); `out`, spheres reach out as far as that brings the
// clump's surface closer to the cell's (a fed particle, placed where nothing touches it).
enum class Reach { inside, out };

// Surface-reaching cover (docs/model.md §3.10): spheres that bring every point of the cell's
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
// the centre, shrunk like fill()'s, so every sphere lies strictly inside. With Reach::out the
// result is then handed to reach_out(). Deterministic; returns at most n_spheres spheres (none when
// no point has room). Throws std::runtime_error for n_spheres < 1, std::invalid_argument for
// Reach::out with a room (a clump held inside something cannot reach out of its cell).
std::vector<Sphere> fill_surface(const ConvexPolyhedron &cell, int n_spheres,
                                 const std::function<double(const Eigen::Vector3d &)> &room = nullptr,
                                 Reach reach = Reach::inside);

// Lets the spheres of a clump reach out of the cell (docs/model.md §3.10): every centre and radius
// at once (NLopt's L-BFGS) lowers a soft maximum of s(x)² over dense points of the cell's surface,
// s(x) the (sharp) soft minimum over the spheres of |x − c| − r. A surface point outside the clump
// counts its gap, one inside it its depth, and a sphere reaches out of the cell exactly as far as
// the deepest surface point under it lies inside it (at a sphere's farthest point from a convex
// cell, the cell's outward normal points from the sphere's centre), so one measure bounds both
// the gaps and the reach. Centres are held size/50 inside the cell (a penalty). Eight rounds of
// at most 100 evaluations, each scaled by the largest |s| at its start; the points of a denser
// check within 20 % of its worst join before each. Keeps the clump with the smallest largest |min (|x − c| − r)| over the check.
void reach_out(const ConvexPolyhedron &cell, std::vector<Sphere> &spheres);

// How far the clump reaches beyond the cell's face planes: the largest n·c + r − d over its faces
// (n·x = d) and spheres, 0 when no sphere does. The cell with every face pushed out by it holds
// the clump.
double reach_beyond_faces(const ConvexPolyhedron &cell, const std::vector<Sphere> &spheres);
// The cell with every face plane pushed out by `by` (m).
ConvexPolyhedron grown(const ConvexPolyhedron &cell, double by);

// The cell's vertices, points at most size/per_size apart along its edges (size its
// volume-equivalent diameter) and `face_points` spread over its faces (surface_sample_points).
std::vector<Eigen::Vector3d> surface_points(const ConvexPolyhedron &cell, double per_size, int face_points);

// Appends to `points` those of `check` whose value lies within 20 % of `largest`, at most 256, the
// largest values first: how the surface clump's refinements (fill_surface's polish, reach_out)
// take in the worst points of their dense check.
void add_worst_points(const std::vector<Eigen::Vector3d> &check, const std::vector<double> &value, double largest,
                      std::vector<Eigen::Vector3d> &points);

// How a clump is built (keywords `clump` of crush/feed, `fragment_clump` of fix breakage/tavares):
// `cover`, the greedy maximum cover of the volume (fill_within); `surface`, the surface-reaching
// cover (fill_surface).
enum class ClumpMethod { cover, surface };
// "cover" or "surface"; throws std::invalid_argument naming the keyword otherwise.
ClumpMethod parse_clump_method(const std::string &keyword, const std::string &text);
// The clump of the cell by that method, every sphere limited by room(x) when given; `reach` is
// that of fill_surface (the cover's spheres are always inside).
std::vector<Sphere> fill_by(ClumpMethod method, const ConvexPolyhedron &cell, int n_spheres,
                            const std::function<double(const Eigen::Vector3d &)> &room,
                            Reach reach = Reach::inside);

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
