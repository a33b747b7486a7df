// The swept (ρ, z) profile of a mesh turning about an axis (swept_profile.h).
#include "model/swept_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace crush {
namespace {

using Point = SweptProfile::Point;

Point minus(const Point &a, const Point &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Point &a, const Point &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Point cross(const Point &a, const Point &b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Distance of the origin from the segment pq.
double origin_to_segment(const Point &p, const Point &q) {
  const Point d = minus(q, p);
  const double length2 = dot(d, d);
  const double t = length2 > 0.0 ? std::clamp(-dot(p, d) / length2, 0.0, 1.0) : 0.0;
  const Point x = {p[0] + t * d[0], p[1] + t * d[1], p[2] + t * d[2]};
  return std::sqrt(dot(x, x));
}

}  // namespace

SweptProfile::Box SweptProfile::triangle_box(const Point &a, const Point &b, const Point &c, const Point &axis) {
  Box box{std::numeric_limits<double>::infinity(), 0.0, std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()};
  Point q[3];  // the nodes projected onto the plane normal to the axis
  const Point *nodes[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    const double z = dot(*nodes[k], axis);
    q[k] = {(*nodes[k])[0] - z * axis[0], (*nodes[k])[1] - z * axis[1], (*nodes[k])[2] - z * axis[2]};
    box.rho_hi = std::max(box.rho_hi, std::sqrt(dot(q[k], q[k])));
    box.z_lo = std::min(box.z_lo, z);
    box.z_hi = std::max(box.z_hi, z);
  }
  for (int k = 0; k < 3; ++k) box.rho_lo = std::min(box.rho_lo, origin_to_segment(q[k], q[(k + 1) % 3]));
  // The axis pierces the projected triangle when the origin is on the inner side of every edge.
  const Point normal = cross(minus(q[1], q[0]), minus(q[2], q[0]));
  if (dot(normal, normal) > 0.0) {
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k) {
      const Point edge = minus(q[(k + 1) % 3], q[k]), to_origin = {-q[k][0], -q[k][1], -q[k][2]};
      inside = dot(cross(edge, to_origin), normal) >= 0.0;
    }
    if (inside) box.rho_lo = 0.0;
  }
  return box;
}

SweptProfile::SweptProfile(const std::vector<Box> &boxes, double cell) : cell_(cell) {
  if (!(cell > 0.0)) throw std::invalid_argument("SweptProfile: cell " + std::to_string(cell) + " is not > 0");
  if (boxes.empty()) return;
  double rho_hi = 0.0, z_hi = -std::numeric_limits<double>::infinity();
  z0_ = std::numeric_limits<double>::infinity();
  for (const Box &b : boxes) {
    rho_hi = std::max(rho_hi, b.rho_hi);
    z0_ = std::min(z0_, b.z_lo);
    z_hi = std::max(z_hi, b.z_hi);
  }
  ni_ = static_cast<long>(std::floor((rho_hi - rho0_) / cell_)) + 1;
  nj_ = static_cast<long>(std::floor((z_hi - z0_) / cell_)) + 1;
  std::vector<char> marked(static_cast<std::size_t>(ni_ * nj_), 0);
  for (const Box &b : boxes) {
    const long i0 = static_cast<long>(std::floor((b.rho_lo - rho0_) / cell_));
    const long i1 = std::min(ni_ - 1, static_cast<long>(std::floor((b.rho_hi - rho0_) / cell_)));
    const long j0 = static_cast<long>(std::floor((b.z_lo - z0_) / cell_));
    const long j1 = std::min(nj_ - 1, static_cast<long>(std::floor((b.z_hi - z0_) / cell_)));
    for (long i = std::max(0L, i0); i <= i1; ++i)
      for (long j = std::max(0L, j0); j <= j1; ++j) marked[static_cast<std::size_t>(i * nj_ + j)] = 1;
  }
  sum_.assign(static_cast<std::size_t>((ni_ + 1) * (nj_ + 1)), 0);
  auto at = [&](long i, long j) -> long & { return sum_[static_cast<std::size_t>(i * (nj_ + 1) + j)]; };
  for (long i = 0; i < ni_; ++i)
    for (long j = 0; j < nj_; ++j)
      at(i + 1, j + 1) = marked[static_cast<std::size_t>(i * nj_ + j)] + at(i, j + 1) + at(i + 1, j) - at(i, j);
}

long SweptProfile::count(long i0, long j0, long i1, long j1) const {
  auto at = [&](long i, long j) { return sum_[static_cast<std::size_t>(i * (nj_ + 1) + j)]; };
  return at(i1 + 1, j1 + 1) - at(i0, j1 + 1) - at(i1 + 1, j0) + at(i0, j0);
}

bool SweptProfile::may_touch(double rho, double z, double gap) const {
  if (ni_ == 0) return false;
  const long i0 = std::max(0L, static_cast<long>(std::floor((rho - gap - rho0_) / cell_)));
  const long i1 = std::min(ni_ - 1, static_cast<long>(std::floor((rho + gap - rho0_) / cell_)));
  const long j0 = std::max(0L, static_cast<long>(std::floor((z - gap - z0_) / cell_)));
  const long j1 = std::min(nj_ - 1, static_cast<long>(std::floor((z + gap - z0_) / cell_)));
  if (i0 > i1 || j0 > j1) return false;
  return count(i0, j0, i1, j1) > 0;
}

}  // namespace crush
