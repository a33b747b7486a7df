// Clump filling (docs/model.md §3.6): N spheres inside a convex cell, none protruding, chosen to
// cover the cell's volume, and the quality of that cover. The clump is only the contact shape: a
// fragment's mass and inertia come from its cell (ConvexPolyhedron::mass_properties), never from
// the spheres.
#ifndef CRUSH_MODEL_CLUMP_H
#define CRUSH_MODEL_CLUMP_H

#include "model/polyhedron.h"

#include <functional>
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

}  // namespace crush

#endif
