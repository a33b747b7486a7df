// How far a sphere clump is from the convex polyhedron it stands for (docs/model.md §3.6): the
// volume it covers, the distances between the two surfaces, and where and when a flat wall first
// touches each of them. The contact shape of a body is its clump; these say how much of the
// polyhedron's geometry its contacts keep.
#ifndef CRUSH_MODEL_CLUMP_FIDELITY_H
#define CRUSH_MODEL_CLUMP_FIDELITY_H

#include "model/clump.h"
#include "model/polyhedron.h"

#include <cstdint>
#include <vector>

namespace crush {

struct FidelityOptions {
  int volume_points = 20000;   // quasi-random points in the polyhedron for the covered volume
  int surface_points = 20000;  // quasi-random points on its surface, besides vertices and edges
  int sphere_points = 400;     // points per sphere on the clump's surface
  int ray_directions = 400;    // rays from a polyhedron surface point inside the clump
  int orientations = 1000;     // wall directions, uniform on the sphere
  std::uint64_t seed = 1;      // of the wall directions
};

struct ClumpFidelity {
  double size = 0.0;            // the polyhedron's volume-equivalent diameter, m
  double volume_covered = 0.0;  // fraction of the polyhedron's volume inside the clump
  // Largest distance from a point of the polyhedron's surface (vertices, edges, faces) to the
  // clump's surface; from a point of the clump's outer surface to the polyhedron's; their maximum
  // is the Hausdorff distance of the two surfaces (m).
  double polyhedron_to_clump = 0.0, clump_to_polyhedron = 0.0, hausdorff = 0.0;
  // The two parts of clump_to_polyhedron: how far the clump's outer surface reaches out of the
  // polyhedron, and how deep inside it the outer surface dips between spheres (m).
  double clump_reach = 0.0, clump_dip = 0.0;
  double mean_distance = 0.0;  // mean over the polyhedron's surface (by area) of the first, m
  // A flat wall approached along each direction u: contact begins when it reaches the support
  // h(u) = max over the solid of u·x, at the support point. Errors of the clump against the
  // polyhedron: |h_P(u) − h_C(u)| (the distance at which contact begins) and |p_P(u) − p_C(u)|
  // (the first-contact point), mean and largest over the directions (m).
  int orientations = 0;
  double contact_distance_error_mean = 0.0, contact_distance_error_max = 0.0;
  double contact_point_error_mean = 0.0, contact_point_error_max = 0.0;
};

// The clump's outer surface is the part of its spheres' surfaces inside no other sphere from
// which a straight ray (one of 48 directions leaving the sphere) escapes the clump: a hollow the
// clump encloses is not surface. A surface point of the polyhedron outside every sphere is exactly
// min(|x − c| − r) from the clump; one inside it (a clump reaching out of the polyhedron) is
// as far from the clump's surface as the shortest of `ray_directions` rays from it runs inside
// the clump. Deterministic. Throws std::runtime_error for an empty clump.
ClumpFidelity clump_fidelity(const ConvexPolyhedron &polyhedron, const std::vector<Sphere> &spheres,
                             const FidelityOptions &options = {});

}  // namespace crush

#endif
