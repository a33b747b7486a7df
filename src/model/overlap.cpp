#include "model/overlap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace crush {

namespace {

using Polygon = std::vector<Eigen::Vector3d>;

// Sutherland–Hodgman: the part of the polygon with normal·x <= offset.
Polygon clip(const Polygon &polygon, const Plane &plane) {
  Polygon out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector3d &p = polygon[i], &q = polygon[(i + 1) % polygon.size()];
    const double dp = plane.signed_distance(p), dq = plane.signed_distance(q);
    if (dp <= 0.0) out.push_back(p);
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) out.push_back(p + (dp / (dp - dq)) * (q - p));
  }
  return out;
}


// The polygon left after clipping has an extent beyond tolerance (not a point or a sliver).
bool substantial(const Polygon &polygon, double tolerance) {
  if (polygon.size() < 3) return false;
  double extent = 0.0;
  for (const auto &p : polygon)
    for (const auto &q : polygon) extent = std::max(extent, (p - q).norm());
  return extent > tolerance;
}

}  // namespace

// Closest distance from x to the triangle a, b, c (Ericson, Real-Time Collision Detection §5.1.5).
double distance_to_triangle(const Eigen::Vector3d &x, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                            const Eigen::Vector3d &c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = x - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (x - a).norm();
  const Eigen::Vector3d bp = x - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (x - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (x - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = x - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (x - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (x - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (x - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (x - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

bool triangle_overlaps(const ConvexPolyhedron &body, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                       const Eigen::Vector3d &c, double tolerance) {
  Polygon polygon = {a, b, c};
  for (Plane plane : body.planes()) {
    plane.offset -= tolerance;
    polygon = clip(polygon, plane);
    if (polygon.empty()) return false;
  }
  return substantial(polygon, tolerance);
}

double distance_outside(const ConvexPolyhedron &body, const Eigen::Vector3d &x) {
  if (body.contains(x)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (const Triangle &t : body.to_mesh()) best = std::min(best, distance_to_triangle(x, t.a, t.b, t.c));
  return best;
}

bool sphere_overlaps(const ConvexPolyhedron &body, const Eigen::Vector3d &centre, double radius, double tolerance) {
  double lower_bound = -std::numeric_limits<double>::infinity();  // the farthest face plane
  for (const Plane &plane : body.planes()) lower_bound = std::max(lower_bound, plane.signed_distance(centre));
  if (lower_bound >= radius - tolerance) return false;
  return distance_outside(body, centre) < radius - tolerance;
}

bool polyhedra_overlap(const ConvexPolyhedron &a, const ConvexPolyhedron &b, double tolerance) {
  for (const Triangle &t : a.to_mesh())
    if (triangle_overlaps(b, t.a, t.b, t.c, tolerance)) return true;
  for (const Triangle &t : b.to_mesh())
    if (triangle_overlaps(a, t.a, t.b, t.c, tolerance)) return true;
  return false;  // a body inside the other has its faces inside it, found above
}

}  // namespace crush
