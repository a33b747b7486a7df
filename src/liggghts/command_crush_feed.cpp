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
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "error.h"
#include "lammps.h"
#include "modify.h"

#include "liggghts/fix_breakage_tavares.h"
#include "model/stl.h"

namespace crush::glue {

namespace {

double read_number(int &iarg, int narg, char **arg, const std::string &keyword) {
  if (iarg >= narg) throw std::invalid_argument("keyword " + keyword + " needs more values");
  char *end = nullptr;
  const double value = std::strtod(arg[iarg], &end);
  if (end == arg[iarg] || *end != '\0' || !std::isfinite(value))
    throw std::invalid_argument("keyword " + keyword + ": '" + arg[iarg] + "' is not a number");
  ++iarg;
  return value;
}

Eigen::Vector3d read_vector(int &iarg, int narg, char **arg, const std::string &keyword) {
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v[k] = read_number(iarg, narg, arg, keyword);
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
  bool have_position = false;
  for (int iarg = 1; iarg < narg;) {
    const std::string key = arg[iarg++];
    if (key == "shape") {
      if (iarg >= narg) throw std::invalid_argument("keyword shape needs a file name");
      shape_file = arg[iarg++];
    } else if (key == "density") {
      particle.density = read_number(iarg, narg, arg, key);
    } else if (key == "position") {
      particle.pose.centre = read_vector(iarg, narg, arg, key);
      have_position = true;
    } else if (key == "velocity") {
      particle.pose.velocity = read_vector(iarg, narg, arg, key);
    } else if (key == "omega") {
      particle.pose.omega = read_vector(iarg, narg, arg, key);
    } else if (key == "orientation") {
      const double w = read_number(iarg, narg, arg, key);
      const Eigen::Vector3d xyz = read_vector(iarg, narg, arg, key);
      const Eigen::Quaterniond q(w, xyz.x(), xyz.y(), xyz.z());
      if (!(q.norm() > 0.0)) throw std::invalid_argument("keyword orientation: zero quaternion");
      particle.pose.rotation = q.normalized().toRotationMatrix();
    } else if (key == "scale") {
      scale = read_number(iarg, narg, arg, key);
    } else if (key == "mass") {
      mass = read_number(iarg, narg, arg, key);
    } else if (key == "spheres") {
      const double n = read_number(iarg, narg, arg, key);
      if (n < 1 || n != std::floor(n))
        throw std::invalid_argument("keyword spheres: use an integer >= 1");
      particle.spheres = static_cast<int>(n);
    } else if (key == "type") {
      const double t = read_number(iarg, narg, arg, key);
      if (t < 1 || t != std::floor(t)) throw std::invalid_argument("keyword type: use an atom type >= 1");
      particle.atom_type = static_cast<int>(t);
    } else {
      throw std::invalid_argument("unknown keyword " + key +
                                  "; allowed are shape density position velocity omega "
                                  "orientation scale mass spheres type");
    }
  }
  if (shape_file.empty()) throw std::invalid_argument("keyword shape is required");
  if (!(particle.density > 0.0)) throw std::invalid_argument("keyword density (> 0) is required");
  if (!have_position) throw std::invalid_argument("keyword position is required");
  if (!(scale > 0.0)) throw std::invalid_argument("keyword scale must be > 0");
  if (mass < 0.0) throw std::invalid_argument("keyword mass must be > 0");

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
