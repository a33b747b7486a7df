// Overlap tests of a convex polyhedron with the partners a body may meet at insertion: a triangle
// of a mesh wall, a sphere, another convex polyhedron. A contact that only touches (within
// `tolerance`, m) is no overlap.
#ifndef CRUSH_MODEL_OVERLAP_H
#define CRUSH_MODEL_OVERLAP_H

#include "model/polyhedron.h"

#include <Eigen/Core>

namespace crush {

// The triangle a, b, c reaches deeper than tolerance into the polyhedron (clipped by its faces'
// half-spaces shrunk by tolerance, something of it is left).
bool triangle_overlaps(const ConvexPolyhedron &body, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                       const Eigen::Vector3d &c, double tolerance = 1e-9);

// Distance from x to the nearest point of the triangle a, b, c.
double distance_to_triangle(const Eigen::Vector3d &x, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                            const Eigen::Vector3d &c);

// Distance from x to the polyhedron's surface when x is outside, 0 inside.
double distance_outside(const ConvexPolyhedron &body, const Eigen::Vector3d &x);

// The sphere overlaps the polyhedron by more than tolerance.
bool sphere_overlaps(const ConvexPolyhedron &body, const Eigen::Vector3d &centre, double radius,
                     double tolerance = 1e-9);

// The two polyhedra share more than a contact (a face of one cuts into the other, or one holds the
// other).
bool polyhedra_overlap(const ConvexPolyhedron &a, const ConvexPolyhedron &b, double tolerance = 1e-9);

}  // namespace crush

#endif
