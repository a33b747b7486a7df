// Where a mesh turning about an axis can be: its swept profile in the meridian half-plane (ρ, z),
// ρ the distance from the axis and z the position along it. A point at (ρ_p, z_p) comes, over all
// angles, as close to a point at (ρ_q, z_q) as √((ρ_p − ρ_q)² + (z_p − z_q)²), so a sphere whose
// (ρ, z) is farther than its radius plus a margin from every triangle's (ρ, z) image can touch the
// mesh at no angle: the mesh need not turn while every sphere is so.
//
// Each triangle's image lies in its box [ρ_min, ρ_max] × [z_min, z_max] (ρ_max at a node, as ρ is
// convex; ρ_min the distance of the triangle's projection onto the plane normal to the axis from
// the axis, 0 where the axis pierces it). The boxes are marked on a grid of cells, and a query
// asks, through a summed-area table, whether any marked cell lies in the square of half-width gap
// around the sphere's (ρ, z): never "no" where a box is within gap (conservative), in O(1).
#ifndef CRUSH_MODEL_SWEPT_PROFILE_H
#define CRUSH_MODEL_SWEPT_PROFILE_H

#include <array>
#include <vector>

namespace crush {

class SweptProfile {
 public:
  struct Box {
    double rho_lo, rho_hi, z_lo, z_hi;
  };
  using Point = std::array<double, 3>;

  // (ρ, z) box of a triangle; points relative to a point of the axis, axis a unit vector.
  static Box triangle_box(const Point &a, const Point &b, const Point &c, const Point &axis);

  // The profile of the boxes on cells of size `cell` (m, > 0).
  SweptProfile(const std::vector<Box> &boxes, double cell);

  // Whether a sphere centred at (rho, z) may come within gap of the mesh at some angle.
  bool may_touch(double rho, double z, double gap) const;

 private:
  long count(long i0, long j0, long i1, long j1) const;  // marked cells in [i0, i1] × [j0, j1]
  double cell_, rho0_ = 0.0, z0_ = 0.0;
  long ni_ = 0, nj_ = 0;
  std::vector<long> sum_;  // (ni_+1) × (nj_+1) summed-area table
};

}  // namespace crush

#endif
