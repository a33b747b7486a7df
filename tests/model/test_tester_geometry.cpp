#include "model/tester_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace crush {
namespace {

const double pi = std::acos(-1.0);

std::vector<MeshPart> all_parts(const TesterParameters &p) {
  std::vector<MeshPart> parts;
  for (const auto &make : {rotor_pipes, rotor_body, chamber, feed_tube, impact_plate})
    for (const MeshPart &part : make(p)) parts.push_back(part);
  return parts;
}

const MeshPart &part_named(const std::vector<MeshPart> &parts, const std::string &name) {
  for (const MeshPart &part : parts)
    if (part.name == name) return part;
  throw std::runtime_error("no part " + name);
}

double polygon_area(int sides, double inscribed) { return sides * inscribed * inscribed * std::tan(pi / sides); }

// Area of a regular polygon inscribed in a circle of radius r.
double inscribed_polygon_area(int sides, double r) { return 0.5 * sides * r * r * std::sin(2 * pi / sides); }

TEST(TesterGeometry, EveryPartIsClosedOrientedOutwardAndWellShaped) {
  for (const MeshPart &part : all_parts(TesterParameters{})) {
    SCOPED_TRACE(part.name);
    EXPECT_TRUE(is_closed(part.mesh));
    EXPECT_GT(signed_volume(part.mesh), 0.0);
    // No degenerate triangles: no sliver below half a degree (long thin walls reach 0.67 deg) and no
    // vanishing area.
    EXPECT_GT(smallest_angle(part.mesh), 0.5 * pi / 180.0);
    for (const Triangle &t : part.mesh) ASSERT_GT(t.area(), 1e-7);
  }
}

TEST(TesterGeometry, ClosednessCheckRejectsAHoleAndAFlippedTriangle) {
  TriangleMesh box = impact_plate(TesterParameters{})[0].mesh;
  ASSERT_TRUE(is_closed(box));
  TriangleMesh flipped = box;
  std::swap(flipped[3].b, flipped[3].c);
  EXPECT_FALSE(is_closed(flipped));
  box.pop_back();
  EXPECT_FALSE(is_closed(box));
}

TEST(TesterGeometry, VolumesEqualThePolygonFormulas) {
  const TesterParameters p;
  const TesterLayout l = layout(p);
  const auto parts = all_parts(p);
  const double R = l.rim_radius, n = p.segments;
  EXPECT_NEAR(signed_volume(part_named(parts, "disc").mesh), inscribed_polygon_area(n, R) * p.disc_thickness,
              1e-12);
  EXPECT_NEAR(signed_volume(part_named(parts, "cone").mesh),
              inscribed_polygon_area(n, p.inlet_diameter / 2) * p.cone_height / 3, 1e-12);
  const double bore = polygon_area(p.pipe_sides, l.bore_radius);
  const double outer = polygon_area(p.pipe_sides, l.bore_radius + p.pipe_wall);
  EXPECT_NEAR(signed_volume(part_named(parts, "pipe3").mesh), (outer - bore) * (R - l.entry_radius), 1e-12);
  EXPECT_NEAR(signed_volume(part_named(parts, "hub_plate").mesh),
              polygon_area(p.pipe_count, l.entry_radius) * p.pipe_wall, 1e-12);
  EXPECT_NEAR(signed_volume(part_named(parts, "impact_plate").mesh),
              p.plate_size * p.plate_size * p.plate_thickness, 1e-12);
  const double Rc = p.chamber_diameter / 2;
  EXPECT_NEAR(signed_volume(part_named(parts, "lid").mesh),
              (inscribed_polygon_area(n, Rc) - inscribed_polygon_area(n, p.feed_inner_diameter / 2 + p.feed_wall)) *
                  p.slab_thickness,
              1e-12);
}

TEST(TesterGeometry, RotorHasTheDimensionsOfSpec61) {
  const TesterParameters p;
  const TesterLayout l = layout(p);
  const TriangleMesh body = merge(rotor_body(p)), pipes = merge(rotor_pipes(p));
  double z_min = 1e9, z_max = -1e9, r_max = 0;
  for (const TriangleMesh *mesh : {&body, &pipes})
    for (const Triangle &t : *mesh)
      for (const Eigen::Vector3d &v : {t.a, t.b, t.c}) {
        z_min = std::min(z_min, v.z()), z_max = std::max(z_max, v.z());
        if (mesh == &body) r_max = std::max(r_max, std::hypot(v.x(), v.y()));
      }
  EXPECT_NEAR(z_max - z_min, 0.080, 1e-12);  // height
  EXPECT_NEAR(r_max, 0.200, 1e-12);          // diameter 400 mm
  // Feed inlet: the hole of the top plate has a diameter of 50 mm.
  const std::vector<MeshPart> body_parts = rotor_body(p), pipe_parts = rotor_pipes(p);
  double inlet = 1e9;
  for (const Triangle &t : part_named(body_parts, "top_plate").mesh)
    for (const Eigen::Vector3d &v : {t.a, t.b, t.c}) inlet = std::min(inlet, std::hypot(v.x(), v.y()));
  EXPECT_NEAR(2 * inlet, 0.050, 1e-12);
  // Dividing cone: apex 10 mm above the floor of the central chamber, on the axis.
  double apex = 0;
  for (const Triangle &t : part_named(body_parts, "cone").mesh)
    for (const Eigen::Vector3d &v : {t.a, t.b, t.c}) apex = std::max(apex, v.z());
  EXPECT_NEAR(apex, 0.010, 1e-12);
  // Four pipes; pipe 1 runs along +x from the entry radius to the rim, and the largest ball that fits
  // in its bore has a diameter of 50 mm (the bore's inscribed circle).
  int pipes_found = 0;
  for (const MeshPart &part : pipe_parts) pipes_found += part.name.rfind("pipe", 0) == 0;
  EXPECT_EQ(pipes_found, 4);
  double x_min = 1e9, x_max = -1e9, bore = 1e9;
  for (const Triangle &t : part_named(pipe_parts, "pipe1").mesh) {
    for (const Eigen::Vector3d &v : {t.a, t.b, t.c}) x_min = std::min(x_min, v.x()), x_max = std::max(x_max, v.x());
    const Eigen::Vector3d n = t.normal(), centre = (t.a + t.b + t.c) / 3;
    const Eigen::Vector3d from_axis(0, centre.y(), centre.z() - l.pipe_axis_z);
    if (std::abs(n.x()) < 1e-9 && n.dot(from_axis) < 0)  // bore walls face the axis
      bore = std::min(bore, std::abs(n.dot(from_axis)));
  }
  EXPECT_NEAR(x_min, l.entry_radius, 1e-12);
  EXPECT_NEAR(x_max, 0.200, 1e-12);
  EXPECT_NEAR(2 * bore, 0.050, 1e-12);
  // The bore floor is the floor of the central chamber (z = 0), where the hub plate ends.
  EXPECT_NEAR(l.pipe_axis_z - l.bore_radius, 0.0, 1e-15);
}

TEST(TesterGeometry, TwelveAnvilTipsOnThe1200mmCircle) {
  const TesterParameters p;
  const std::vector<Eigen::Vector2d> outline = anvil_outline(p);
  int tips = 0;
  double r_min = 1e9;
  const size_t n = outline.size();
  for (size_t i = 0; i < n; ++i) {
    const double r = outline[i].norm(), before = outline[(i + n - 1) % n].norm(), after = outline[(i + 1) % n].norm();
    tips += r < before && r < after;
    r_min = std::min(r_min, r);
    // counter-clockwise with strictly growing polar angle (the ring's caps are strips)
    const Eigen::Vector2d next = outline[(i + 1) % n];
    EXPECT_GT(outline[i].x() * next.y() - outline[i].y() * next.x(), 0.0);
  }
  EXPECT_EQ(tips, 12);
  EXPECT_NEAR(2 * r_min, 1.200, 1e-9);
}

// A particle leaving the rim without friction flies along a straight line at angle atan(v_r/v_t)
// to the rim; the involute faces are built so that it meets them perpendicularly. Cast one such line
// from each of 720 exit angles and measure where and how it hits the anvil ring.
TEST(TesterGeometry, ExitTrajectoriesHitAnImpactFacePerpendicularly) {
  const TesterParameters p;
  const TesterLayout l = layout(p);
  const std::vector<Eigen::Vector2d> outline = anvil_outline(p);
  const size_t n = outline.size(), per_anvil = n / p.anvil_count;
  const double R = l.rim_radius, r0 = l.entry_radius;
  const double vr = std::sqrt(R * R - r0 * r0), vt = R;  // per unit omega
  int on_face = 0, rays = 720;
  double worst = 0;
  for (int k = 0; k < rays; ++k) {
    const double theta = 2 * pi * k / rays;
    const Eigen::Vector2d start = R * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    const Eigen::Vector2d d =
        (vr * Eigen::Vector2d(std::cos(theta), std::sin(theta)) + vt * Eigen::Vector2d(-std::sin(theta), std::cos(theta)))
            .normalized();
    double best = 1e9;
    size_t hit = 0;
    for (size_t i = 0; i < n; ++i) {  // ray against segment outline[i] -> outline[i+1]
      const Eigen::Vector2d a = outline[i], e = outline[(i + 1) % n] - a;
      const double denom = d.x() * e.y() - d.y() * e.x();
      if (std::abs(denom) < 1e-15) continue;
      const Eigen::Vector2d w = a - start;
      const double s = (w.x() * e.y() - w.y() * e.x()) / denom, u = (w.x() * d.y() - w.y() * d.x()) / denom;
      if (s > 0 && u >= 0 && u <= 1 && s < best) best = s, hit = i;
    }
    ASSERT_LT(best, 1e9) << "a line of flight leaves the chamber at exit angle " << theta;
    const bool face = hit % per_anvil < size_t(p.face_segments);
    if (!face) continue;
    ++on_face;
    const Eigen::Vector2d e = (outline[(hit + 1) % n] - outline[hit]).normalized();
    const Eigen::Vector2d inward(-e.y(), e.x());  // left of a counter-clockwise outline: the chamber
    worst = std::max(worst, std::acos(std::clamp(-d.dot(inward), -1.0, 1.0)));
    EXPECT_LT(inward.dot(d), 0.0);
  }
  // Each face is 6 chords of an involute whose normal turns by about 32 deg: a chord deviates
  // from the true normal by at most half its turn (about 2.7 deg).
  EXPECT_GE(on_face, int(0.9 * rays));
  EXPECT_LT(worst * 180 / pi, 3.0);
}

// The meshes committed under meshes/ are what crush-mesh makes from the defaults (meshes/README.md),
// closed and oriented outwards after the round trip through the STL text.
TEST(TesterGeometry, CommittedMeshesAreTheGeneratedOnes) {
  const std::string file = __FILE__;
  const std::string root = file.substr(0, file.rfind("/tests/model/"));
  const TesterParameters p;
  const std::vector<std::pair<std::string, std::vector<MeshPart>>> files = {
      {"rotor_pipes", rotor_pipes(p)}, {"rotor_body", rotor_body(p)}, {"chamber", chamber(p)},
      {"feed_tube", feed_tube(p)},     {"impact_plate", impact_plate(p)}};
  for (const auto &[name, parts] : files) {
    SCOPED_TRACE(name);
    const TriangleMesh generated = merge(parts), stored = read_stl(root + "/meshes/" + name + ".stl");
    ASSERT_EQ(stored.size(), generated.size()) << "regenerate: build/crush-mesh --out meshes";
    double deviation = 0;
    for (size_t i = 0; i < stored.size(); ++i)
      deviation = std::max({deviation, (stored[i].a - generated[i].a).norm(), (stored[i].b - generated[i].b).norm(),
                            (stored[i].c - generated[i].c).norm()});
    EXPECT_LT(deviation, 1e-10) << "regenerate: build/crush-mesh --out meshes";
    EXPECT_TRUE(is_closed(stored));
    EXPECT_NEAR(signed_volume(stored), signed_volume(generated), 1e-9 * signed_volume(generated));
  }
}

TEST(TesterGeometry, BadParameterNamesItTheValueAndWhatIsAllowed) {
  TesterParameters p;
  p.pipe_sides = 6;
  try {
    rotor_pipes(p);
    FAIL() << "no error for pipe_sides = 6";
  } catch (const std::runtime_error &e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pipe_sides = 6"), std::string::npos) << what;
    EXPECT_NE(what.find("multiple of 4"), std::string::npos) << what;
  }
  p = TesterParameters{};
  p.anvil_diameter = 0.3;
  EXPECT_THROW(chamber(p), std::runtime_error);
}

}  // namespace
}  // namespace crush
