#include "model/tester_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace crush {
namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;
const double pi = std::acos(-1.0);

double radians(double degrees) { return degrees * pi / 180.0; }

// Two triangles of the quad a b c d (counter-clockwise seen from outside).
void add_quad(TriangleMesh &mesh, const V3 &a, const V3 &b, const V3 &c, const V3 &d) {
  mesh.push_back({a, b, c});
  mesh.push_back({a, c, d});
}

// Closed ring solid between two counter-clockwise loops of the xy plane with matched points (point
// i of both at the same polar angle), extruded from z0 to z1.
TriangleMesh ring_extrusion(const std::vector<V2> &inner, const std::vector<V2> &outer, double z0,
                            double z1) {
  TriangleMesh mesh;
  const size_t n = inner.size();
  auto at = [](const V2 &p, double z) { return V3(p.x(), p.y(), z); };
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    add_quad(mesh, at(outer[i], z0), at(outer[j], z0), at(outer[j], z1), at(outer[i], z1));
    add_quad(mesh, at(inner[i], z0), at(inner[i], z1), at(inner[j], z1), at(inner[j], z0));
    add_quad(mesh, at(inner[i], z0), at(inner[j], z0), at(outer[j], z0), at(outer[i], z0));
    add_quad(mesh, at(inner[i], z1), at(outer[i], z1), at(outer[j], z1), at(inner[j], z1));
  }
  return mesh;
}

// Closed prism over a convex counter-clockwise polygon of the xy plane, from z0 to z1.
TriangleMesh prism(const std::vector<V2> &polygon, double z0, double z1) {
  TriangleMesh mesh;
  const size_t n = polygon.size();
  auto at = [](const V2 &p, double z) { return V3(p.x(), p.y(), z); };
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    add_quad(mesh, at(polygon[i], z0), at(polygon[j], z0), at(polygon[j], z1), at(polygon[i], z1));
  }
  for (size_t i = 1; i + 1 < n; ++i) {
    mesh.push_back({at(polygon[0], z0), at(polygon[i + 1], z0), at(polygon[i], z0)});
    mesh.push_back({at(polygon[0], z1), at(polygon[i], z1), at(polygon[i + 1], z1)});
  }
  return mesh;
}

// Closed solid of revolution about z of a closed profile (r, z), counter-clockwise in the (r, z)
// half-plane; profile edges on the axis are skipped, profile points on the axis become apexes.
// Edges away from the axis are split at radii growing by 1 + aspect * (2 pi / segments), so that the
// triangles are about `aspect` times as long as they are wide; aspect 0 (kOneRing) splits nothing.
// Every triangle of a mesh costs in every step (LIGGGHTS's wall loop, a move/mesh turn), so
// flat faces get long triangles; LIGGGHTS refuses slivers below ~0.3 deg (the lid in one ring).
constexpr double kOneRing = 0.0;
constexpr double kFlatAnnulus = 20.0;
TriangleMesh revolve(const std::vector<V2> &profile, int segments, double aspect = 2.0) {
  const double step = 2.0 * pi / segments;
  std::vector<V2> points;
  for (size_t k = 0; k < profile.size(); ++k) {
    const V2 &p = profile[k], &q = profile[(k + 1) % profile.size()];
    points.push_back(p);
    const double r_lo = std::min(p.x(), q.x()), r_hi = std::max(p.x(), q.x());
    if (r_lo <= 0.0 || aspect == kOneRing) continue;
    const int pieces = std::max(1, int(std::lround(std::log(r_hi / r_lo) / std::log(1.0 + aspect * step))));
    for (int i = 1; i < pieces; ++i) {
      const double r = p.x() * std::pow(q.x() / p.x(), double(i) / pieces);
      const double s = (r - p.x()) / (q.x() - p.x());
      points.push_back(p + s * (q - p));
    }
  }
  std::vector<double> c(segments), s(segments);
  for (int j = 0; j < segments; ++j) c[j] = std::cos(j * step), s[j] = std::sin(j * step);
  auto at = [&](const V2 &p, int j) { return V3(p.x() * c[j % segments], p.x() * s[j % segments], p.y()); };
  TriangleMesh mesh;
  for (size_t k = 0; k < points.size(); ++k) {
    const V2 &p = points[k], &q = points[(k + 1) % points.size()];
    if (p.x() == 0.0 && q.x() == 0.0) continue;
    for (int j = 0; j < segments; ++j) {
      if (p.x() == 0.0)
        mesh.push_back({at(p, j), at(q, j + 1), at(q, j)});
      else if (q.x() == 0.0)
        mesh.push_back({at(p, j), at(p, j + 1), at(q, j)});
      else
        add_quad(mesh, at(p, j), at(p, j + 1), at(q, j + 1), at(q, j));
    }
  }
  return mesh;
}

// Regular polygon, counter-clockwise, with the given inscribed radius and a flat side facing the
// direction `flat_angle`.
std::vector<V2> regular_polygon(int sides, double inscribed, double flat_angle) {
  const double circumradius = inscribed / std::cos(pi / sides);
  std::vector<V2> polygon;
  for (int j = 0; j < sides; ++j) {
    const double angle = flat_angle + (j + 0.5) * 2.0 * pi / sides;
    polygon.emplace_back(circumradius * std::cos(angle), circumradius * std::sin(angle));
  }
  return polygon;
}

// t - atan(t): polar angle swept by an involute point at parameter t.
double involute_sweep(double t) { return t - std::atan(t); }

void require(bool ok, const std::string &name, double value, const std::string &allowed) {
  if (ok) return;
  std::ostringstream message;
  message << "tester geometry: parameter " << name << " = " << value << " is not allowed: " << allowed;
  throw std::runtime_error(message.str());
}

}  // namespace

void validate(const TesterParameters &p) {
  for (const auto &[name, value] :
       std::vector<std::pair<std::string, double>>{{"rotor_diameter", p.rotor_diameter},
                                                   {"rotor_height", p.rotor_height},
                                                   {"inlet_diameter", p.inlet_diameter},
                                                   {"cone_height", p.cone_height},
                                                   {"pipe_diameter", p.pipe_diameter},
                                                   {"pipe_wall", p.pipe_wall},
                                                   {"disc_thickness", p.disc_thickness},
                                                   {"entry_clearance", p.entry_clearance},
                                                   {"anvil_diameter", p.anvil_diameter},
                                                   {"chamber_diameter", p.chamber_diameter},
                                                   {"slab_thickness", p.slab_thickness},
                                                   {"feed_inner_diameter", p.feed_inner_diameter},
                                                   {"feed_wall", p.feed_wall},
                                                   {"plate_size", p.plate_size},
                                                   {"plate_thickness", p.plate_thickness}})
    require(value > 0.0 && std::isfinite(value), name, value, "must be a positive length in metres");
  require(p.pipe_count >= 3, "pipe_count", p.pipe_count, "must be at least 3");
  require(p.pipe_sides >= 4 && p.pipe_sides % 4 == 0, "pipe_sides", p.pipe_sides,
          "must be a multiple of 4 (the bore needs a flat floor and flat side walls)");
  require(p.segments >= 8, "segments", p.segments, "must be at least 8");
  require(p.anvil_count >= 3, "anvil_count", p.anvil_count, "must be at least 3");
  require(p.face_segments >= 1, "face_segments", p.face_segments, "must be at least 1");
  require(p.spread_angle > 0.0 && p.spread_angle <= 360.0 / p.anvil_count + 1e-9, "spread_angle",
          p.spread_angle, "must be in (0, 360/anvil_count] degrees");
  require(p.back_angle > 0.0 && p.back_angle < p.spread_angle, "back_angle", p.back_angle,
          "must be in (0, spread_angle) degrees");
  require(p.base_radius >= 0.0, "base_radius", p.base_radius, "must be >= 0 (0: derived from the rotor)");
  const TesterLayout l = layout(p);
  require(l.top_plate_top_z - l.top_plate_bottom_z > 0.0, "rotor_height", p.rotor_height,
          "must exceed disc_thickness + pipe_diameter + 2 pipe_wall (room for the top plate)");
  require(p.inlet_diameter / 2 < l.entry_radius, "inlet_diameter", p.inlet_diameter,
          "must be below the diameter of the pipe entry circle 2 r0");
  require(p.cone_height < l.top_plate_bottom_z, "cone_height", p.cone_height,
          "must be below the top plate");
  require(l.entry_radius < l.rim_radius, "rotor_diameter", p.rotor_diameter,
          "must exceed the pipe entry circle 2 r0");
  require(l.base_radius < l.anvil_tip_radius, "anvil_diameter", p.anvil_diameter,
          "must exceed the involute base circle");
  require(l.anvil_tip_radius > l.rim_radius + p.pipe_diameter, "anvil_diameter", p.anvil_diameter,
          "must leave a gap of at least pipe_diameter around the rotor");
  require(l.anvil_root_radius < p.chamber_diameter / 2, "chamber_diameter", p.chamber_diameter,
          "must exceed the outer ends of the anvil faces");
  require(p.chamber_floor < l.disc_bottom_z, "chamber_floor", p.chamber_floor,
          "must be below the rotor disc");
  require(p.feed_bottom > l.top_plate_top_z, "feed_bottom", p.feed_bottom, "must be above the rotor");
  require(p.chamber_lid > p.feed_bottom && p.chamber_lid + p.slab_thickness < p.feed_top, "chamber_lid",
          p.chamber_lid, "must lie between feed_bottom and feed_top - slab_thickness");
  require(p.feed_inner_diameter < p.inlet_diameter, "feed_inner_diameter", p.feed_inner_diameter,
          "must be below inlet_diameter");
}

TesterLayout layout(const TesterParameters &p) {
  TesterLayout l;
  l.rim_radius = p.rotor_diameter / 2;
  l.bore_radius = p.pipe_diameter / 2;
  const double half_width = l.bore_radius + p.pipe_wall;
  // The mouths of neighbouring pipes meet on the faces of the hub polygon.
  l.entry_radius = half_width / std::tan(pi / p.pipe_count) + p.entry_clearance;
  l.pipe_axis_z = l.bore_radius;
  l.disc_top_z = -p.pipe_wall;
  l.disc_bottom_z = l.disc_top_z - p.disc_thickness;
  l.top_plate_bottom_z = l.pipe_axis_z + half_width;
  l.top_plate_top_z = l.disc_bottom_z + p.rotor_height;
  const double R = l.rim_radius, r0 = l.entry_radius;
  // Frictionless exit from a pipe starting at r0: v_r = w sqrt(R^2 - r0^2), v_t = w R; the lines of
  // flight all touch the circle of radius R v_t / |v|.
  l.base_radius = p.base_radius > 0.0 ? p.base_radius : R * R / std::sqrt(2 * R * R - r0 * r0);
  l.anvil_tip_radius = p.anvil_diameter / 2;
  l.anvil_root_radius = l.anvil_tip_radius;
  if (l.base_radius < l.anvil_tip_radius) {
    const double t_tip = std::sqrt(std::pow(l.anvil_tip_radius / l.base_radius, 2) - 1);
    const double target = involute_sweep(t_tip) + radians(p.spread_angle - p.back_angle);
    double t = t_tip + radians(p.spread_angle - p.back_angle);
    for (int i = 0; i < 100; ++i) {
      const double dt = (involute_sweep(t) - target) * (1 + t * t) / (t * t);
      t -= dt;
      if (std::abs(dt) < 1e-15 * t) break;
    }
    l.anvil_root_radius = l.base_radius * std::sqrt(1 + t * t);
  }
  return l;
}

std::vector<Eigen::Vector2d> anvil_outline(const TesterParameters &p) {
  const TesterLayout l = layout(p);
  const double rb = l.base_radius, pitch = 2 * pi / p.anvil_count;
  const double face = radians(p.spread_angle - p.back_angle), land = pitch - radians(p.spread_angle);
  const double t_tip = std::sqrt(std::pow(l.anvil_tip_radius / rb, 2) - 1);
  const double t_root = std::sqrt(std::pow(l.anvil_root_radius / rb, 2) - 1);
  std::vector<V2> outline;
  for (int k = 0; k < p.anvil_count; ++k) {
    // Involute unwinding clockwise: the point at parameter t lies r_b t ahead (counter-clockwise)
    // of its tangent point at polar angle u = phi - t, so a particle flying counter-clockwise along
    // that tangent meets the face perpendicularly. phi puts the root at polar angle k * pitch.
    const double phi = k * pitch + involute_sweep(t_root);
    for (int i = 0; i <= p.face_segments; ++i) {
      const double t = t_root + (t_tip - t_root) * i / p.face_segments;
      const double u = phi - t;
      outline.emplace_back(rb * (std::cos(u) - t * std::sin(u)), rb * (std::sin(u) + t * std::cos(u)));
    }
    if (land > 1e-9) {  // flat land at the tip radius when the teeth do not fill the pitch
      const double angle = k * pitch + face + land;
      outline.emplace_back(l.anvil_tip_radius * std::cos(angle), l.anvil_tip_radius * std::sin(angle));
    }
  }
  return outline;
}

std::vector<MeshPart> rotor_pipes(const TesterParameters &p) {
  validate(p);
  const TesterLayout l = layout(p);
  const double half_width = l.bore_radius + p.pipe_wall;
  std::vector<MeshPart> parts;
  const std::vector<V2> bore = regular_polygon(p.pipe_sides, l.bore_radius, 0.0);
  const std::vector<V2> outer = regular_polygon(p.pipe_sides, half_width, 0.0);
  const TriangleMesh local = ring_extrusion(bore, outer, l.entry_radius, l.rim_radius);
  for (int k = 0; k < p.pipe_count; ++k) {
    const double phi = 2 * pi * k / p.pipe_count;
    const V3 radial(std::cos(phi), std::sin(phi), 0), tangential(-std::sin(phi), std::cos(phi), 0);
    auto place = [&](const V3 &v) {  // local (tangential, up, radial) -> world: a rotation
      return V3(v.x() * tangential + (v.y() + l.pipe_axis_z) * V3::UnitZ() + v.z() * radial);
    };
    TriangleMesh pipe;
    for (const Triangle &t : local) pipe.push_back({place(t.a), place(t.b), place(t.c)});
    parts.push_back({"pipe" + std::to_string(k + 1), pipe});
  }
  parts.push_back({"hub_plate",
                   prism(regular_polygon(p.pipe_count, l.entry_radius, 0.0), l.disc_top_z, 0.0)});
  const double inlet = p.inlet_diameter / 2;
  for (int k = 0; k < p.pipe_count; ++k) {
    const double phi = 2 * pi * k / p.pipe_count, next = 2 * pi * (k + 1) / p.pipe_count;
    const double mid = 0.5 * (phi + next);
    const V2 apex(inlet * std::cos(mid), inlet * std::sin(mid));
    // The sides run from the apex to the side walls of the two bores at their mouths.
    const V2 b = l.entry_radius * V2(std::cos(phi), std::sin(phi)) +
                 l.bore_radius * V2(-std::sin(phi), std::cos(phi));
    const V2 c = l.entry_radius * V2(std::cos(next), std::sin(next)) -
                 l.bore_radius * V2(-std::sin(next), std::cos(next));
    parts.push_back({"divider" + std::to_string(k + 1), prism({apex, b, c}, 0.0, l.top_plate_bottom_z)});
  }
  return parts;
}

std::vector<MeshPart> rotor_body(const TesterParameters &p) {
  validate(p);
  const TesterLayout l = layout(p);
  const double R = l.rim_radius, inlet = p.inlet_diameter / 2;
  // The flat annuli of the top plate in one ring of triangles (see revolve).
  return {{"disc", revolve({{0, l.disc_bottom_z}, {R, l.disc_bottom_z}, {R, l.disc_top_z}, {0, l.disc_top_z}},
                           p.segments)},
          {"cone", revolve({{0, 0}, {inlet, 0}, {0, p.cone_height}}, p.segments)},
          {"top_plate", revolve({{inlet, l.top_plate_bottom_z}, {R, l.top_plate_bottom_z},
                                 {R, l.top_plate_top_z}, {inlet, l.top_plate_top_z}},
                                p.segments, kOneRing)}};
}

std::vector<MeshPart> chamber(const TesterParameters &p) {
  validate(p);
  const double Rc = p.chamber_diameter / 2, hole = p.feed_inner_diameter / 2 + p.feed_wall;
  const std::vector<V2> inner = anvil_outline(p);
  std::vector<V2> outer;
  for (const V2 &q : inner) outer.push_back(Rc * q.normalized());
  const double floor = p.chamber_floor, lid = p.chamber_lid, slab = p.slab_thickness;
  return {{"anvil_ring", ring_extrusion(inner, outer, floor, lid)},
          {"floor", revolve({{0, floor - slab}, {Rc, floor - slab}, {Rc, floor}, {0, floor}}, p.segments)},
          {"lid", revolve({{hole, lid}, {Rc, lid}, {Rc, lid + slab}, {hole, lid + slab}}, p.segments, kFlatAnnulus)}};
}

std::vector<MeshPart> feed_tube(const TesterParameters &p) {
  validate(p);
  const double ri = p.feed_inner_diameter / 2, ro = ri + p.feed_wall;
  return {{"feed_tube",
           revolve({{ri, p.feed_bottom}, {ro, p.feed_bottom}, {ro, p.feed_top}, {ri, p.feed_top}}, p.segments)}};
}

std::vector<MeshPart> impact_plate(const TesterParameters &p) {
  validate(p);
  const double h = p.plate_size / 2;
  return {{"impact_plate", prism({{-h, -h}, {h, -h}, {h, h}, {-h, h}}, -p.plate_thickness, 0.0)}};
}

TriangleMesh merge(const std::vector<MeshPart> &parts) {
  TriangleMesh mesh;
  for (const MeshPart &part : parts) mesh.insert(mesh.end(), part.mesh.begin(), part.mesh.end());
  return mesh;
}

bool is_closed(const TriangleMesh &mesh) {
  using Key = std::array<double, 6>;
  std::map<Key, int> directed;
  auto edge = [](const V3 &a, const V3 &b) { return Key{a.x(), a.y(), a.z(), b.x(), b.y(), b.z()}; };
  for (const Triangle &t : mesh)
    for (const auto &[a, b] : {std::pair{&t.a, &t.b}, std::pair{&t.b, &t.c}, std::pair{&t.c, &t.a}})
      ++directed[edge(*a, *b)];
  for (const auto &[key, count] : directed) {
    const Key reverse{key[3], key[4], key[5], key[0], key[1], key[2]};
    const auto it = directed.find(reverse);
    if (count != 1 || it == directed.end() || it->second != 1) return false;
  }
  return true;
}

double signed_volume(const TriangleMesh &mesh) {
  double volume = 0.0;
  for (const Triangle &t : mesh) volume += t.a.dot(t.b.cross(t.c)) / 6.0;
  return volume;
}

double smallest_angle(const TriangleMesh &mesh) {
  double smallest = pi;
  for (const Triangle &t : mesh) {
    const std::array<const V3 *, 3> v{&t.a, &t.b, &t.c};
    for (int i = 0; i < 3; ++i) {
      const V3 e1 = *v[(i + 1) % 3] - *v[i], e2 = *v[(i + 2) % 3] - *v[i];
      const double n1 = e1.norm(), n2 = e2.norm();
      const double angle = (n1 > 0 && n2 > 0) ? std::acos(std::clamp(e1.dot(e2) / (n1 * n2), -1.0, 1.0)) : 0.0;
      smallest = std::min(smallest, angle);
    }
  }
  return smallest;
}

}  // namespace crush
