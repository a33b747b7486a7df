// Command crush/feed: hands a particle to fix breakage/tavares, which creates it as a multisphere
// body (its own clump of the particle's polyhedron) at the next exchange (the next run's setup).
//
//   crush/feed FIXID shape FILE.stl density RHO position X Y Z [velocity VX VY VZ]
//              [omega WX WY WZ] [orientation QW QX QY QZ] [scale S] [mass M] [spheres N] [type T]
//
// The shape is the convex hull of the STL's vertices (metres, after scale), its orientation the
// rotation of the STL frame into space; mass M rescales the shape to that mass at density RHO.
#include "liggghts/command_crush_feed.h"

#include <Eigen/Geometry>
#include <climits>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "error.h"
#include "lammps.h"
#include "modify.h"

#include "liggghts/fix_breakage_tavares.h"
#include "model/arguments.h"
#include "model/stl.h"

namespace crush::glue {

namespace {

using crush::args::KeywordArgs;
using crush::args::Range;

// The three numbers after the keyword.
Eigen::Vector3d read_vector(const KeywordArgs &a, const std::string &unit) {
  a.need(3);
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v[k] = args::real(a.keyword(), a.value(k), Range::any(), unit);
  return v;
}

void feed(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  if (narg < 1) throw std::invalid_argument("needs the ID of a fix breakage/tavares");
  const int ifix = lmp->modify->find_fix(arg[0]);
  auto *fix = ifix < 0 ? nullptr : dynamic_cast<LAMMPS_NS::FixBreakageTavares *>(lmp->modify->fix[ifix]);
  if (!fix) throw std::invalid_argument(std::string("no fix breakage/tavares with ID ") + arg[0]);

  LAMMPS_NS::FixBreakageTavares::Feed particle;
  std::string shape_file;
  double scale = 1.0, mass = 0.0;
  bool have_density = false, have_position = false;
  for (KeywordArgs a(std::vector<std::string>(arg + 1, arg + narg)); !a.done();) {
    const std::string key = a.keyword();
    int nvalues = 1;
    if (key == "shape") {
      shape_file = a.value();
    } else if (key == "density") {
      particle.density = args::real(key, a.value(), Range::above(0.0), "kg/m^3");
      have_density = true;
    } else if (key == "position") {
      particle.pose.centre = read_vector(a, "m");
      have_position = true;
      nvalues = 3;
    } else if (key == "velocity") {
      particle.pose.velocity = read_vector(a, "m/s");
      nvalues = 3;
    } else if (key == "omega") {
      particle.pose.omega = read_vector(a, "rad/s");
      nvalues = 3;
    } else if (key == "orientation") {
      nvalues = 4;
      a.need(nvalues);
      double q[4];
      for (int k = 0; k < 4; ++k) q[k] = args::real(key, a.value(k), Range::any());
      const Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
      if (!(rotation.norm() > 0.0)) throw std::invalid_argument("keyword orientation: zero quaternion");
      particle.pose.rotation = rotation.normalized().toRotationMatrix();
    } else if (key == "scale") {
      scale = args::real(key, a.value(), Range::above(0.0));
    } else if (key == "mass") {
      mass = args::real(key, a.value(), Range::above(0.0), "kg");
    } else if (key == "spheres") {
      particle.spheres = static_cast<int>(args::integer(key, a.value(), 1, INT_MAX));
    } else if (key == "type") {
      particle.atom_type = static_cast<int>(args::integer(key, a.value(), 1, INT_MAX));
    } else {
      throw std::invalid_argument(args::unknown_keyword(
          key, {"shape", "density", "position", "velocity", "omega", "orientation", "scale", "mass", "spheres",
                "type"}));
    }
    a.next(nvalues);
  }
  if (shape_file.empty()) throw std::invalid_argument("keyword shape is required");
  if (!have_density) throw std::invalid_argument("keyword density is required");
  if (!have_position) throw std::invalid_argument("keyword position is required");

  std::vector<Eigen::Vector3d> points;
  for (const Triangle &t : read_stl(shape_file))
    for (const Eigen::Vector3d *v : {&t.a, &t.b, &t.c}) points.push_back(scale * *v);
  ConvexPolyhedron shape = ConvexPolyhedron::from_points(points);
  if (mass > 0.0) shape = shape.scaled(std::cbrt(mass / (particle.density * shape.volume())));
  particle.shape = shape;
  fix->add_feed(particle);
}

}  // namespace

void crush_feed_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  try {
    feed(lmp, narg, arg);
  } catch (const std::exception &e) {
    lmp->error->all(FLERR, (std::string("crush/feed: ") + e.what()).c_str());
  }
}

}  // namespace crush::glue
