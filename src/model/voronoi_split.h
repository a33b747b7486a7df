// Voronoi split of a convex parent into fragments of requested volumes (docs/model.md §3.6): a power
// (weighted Voronoi) diagram of seeds clustered near the impact point, clipped by the parent's
// faces, with weights solved by damped Newton so that each cell gets its requested volume, and a
// few Lloyd steps (seeds moved to their cells' centroids) so that the cells are compact.
#ifndef CRUSH_MODEL_VORONOI_SPLIT_H
#define CRUSH_MODEL_VORONOI_SPLIT_H

#include "model/polyhedron.h"

#include <cstdint>
#include <vector>

namespace crush {

struct SplitOptions {
  // Seeds are drawn uniformly in the parent, then pulled towards the impact point q:
  // x -> q + (x - q)·(|x - q|/R)^impact_concentration, R the parent's reach from q (0: uniform).
  double impact_concentration = 1.0;
  // Newton stops when every cell is within this relative error of its requested volume.
  double volume_tolerance = 1e-6;
  int max_newton_iterations = 40;
  // Lloyd steps: seeds moved to their cells' centroids, weights solved again.
  int relaxation_steps = 1;
};

struct SplitResult {
  // cells[i] has the volume requested in volumes[i]. Cell faces carry tags: tag k >= 0 is a piece
  // of the parent's face k (its outer surface), tag -1 - j a face shared with cells[j].
  std::vector<ConvexPolyhedron> cells;
  std::vector<Eigen::Vector3d> seeds;  // final seed of each cell
  double max_relative_volume_error = 0.0;  // max_i |V_i - requested_i| / requested_i
  int diagrams = 0;                         // power diagrams computed (cost measure)
};

// Cuts parent into cells tiling it exactly, one per entry of volumes (positive; only their
// proportions matter, they are rescaled to sum to the parent's volume). Smaller volumes are given
// to seeds nearer the impact point (in the parent's frame; a point outside is pulled onto the
// segment from the centroid). Deterministic for a seed. Throws std::runtime_error naming the
// offending volume or the failure.
SplitResult split_detailed(const ConvexPolyhedron &parent, const std::vector<double> &volumes,
                           const Eigen::Vector3d &impact, std::uint64_t seed,
                           const SplitOptions &options = {});

// The cells of split_detailed with default options.
std::vector<ConvexPolyhedron> split(const ConvexPolyhedron &parent,
                                    const std::vector<double> &volumes,
                                    const Eigen::Vector3d &impact, std::uint64_t seed);

}  // namespace crush

#endif
