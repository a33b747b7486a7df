#include "liggghts/command_crush_stl.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "error.h"
#include "input.h"
#include "lammps.h"
#include "universe.h"

#include "model/arguments.h"
#include "model/polyhedron.h"
#include "model/stl.h"
#include "model/text.h"

namespace crush::glue {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

void define(LAMMPS_NS::LAMMPS *lmp, const std::string &name, const std::string &style, const std::string &value) {
  const std::string command = "variable " + name + " " + style + " " + value;
  lmp->input->one(command.c_str());
}

void stl(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  namespace args = crush::args;
  if (narg < 1) throw std::invalid_argument("needs FILE; use crush/stl FILE density RHO prefix NAME [instead OWN|none]");
  std::string file = arg[0], prefix, own = "none";
  double density = 0.0;
  bool have_density = false, hull_allowed = false;
  for (args::KeywordArgs a(std::vector<std::string>(arg + 1, arg + narg)); !a.done();) {
    const std::string key = a.keyword();
    if (key == "density") {
      density = args::real(key, a.value(), args::Range::above(0.0), "kg/m^3");
      have_density = true;
    } else if (key == "prefix") {
      prefix = a.value();
    } else if (key == "instead") {
      own = a.value();
    } else if (key == "hull") {
      hull_allowed = args::yes_no(key, a.value());
    } else {
      throw std::invalid_argument(args::unknown_keyword(key, {"density", "prefix", "instead", "hull"}));
    }
    a.next(1);
  }
  if (!have_density) throw std::invalid_argument("keyword density is required");
  if (prefix.empty()) throw std::invalid_argument("keyword prefix is required");
  const bool is_own = own != "none";
  if (is_own) file = own;

  std::vector<Eigen::Vector3d> points;
  const TriangleMesh mesh = read_stl(file);
  double bound = 0.0;
  for (const Triangle &t : mesh)
    for (const Eigen::Vector3d *v : {&t.a, &t.b, &t.c}) {
      points.push_back(*v);
      bound = std::max(bound, v->norm());
    }
  ConvexPolyhedron hull;
  try {
    hull = ConvexPolyhedron::from_points(points);
  } catch (const std::exception &e) {
    throw std::invalid_argument("STL file " + file + ": no solid (" + e.what() + ")");
  }
  // The particle is the hull of the file's vertices: the file must be a solid's surface, and the
  // hull must be that solid (docs/runs.md "Your own particle").
  const MeshSolid solid = inspect_mesh(mesh);
  if (solid.open_edges > 0)
    throw std::invalid_argument("STL file " + file + " is not closed: " + std::to_string(solid.open_edges) +
                                " edges do not belong to exactly two triangles; allowed is the closed surface of a solid");
  if (solid.misoriented_edges > 0)
    throw std::invalid_argument("STL file " + file + " is not consistently oriented: " +
                                std::to_string(solid.misoriented_edges) +
                                " edges are run along the same way by both their triangles; allowed is a surface whose "
                                "triangles all face outwards");
  const double mesh_volume = std::abs(solid.volume), volume = hull.volume();
  const bool convex = mesh_volume >= volume * (1.0 - 1e-3);
  if (!convex) {
    const std::string what = "STL file " + file + " is not convex: the mesh holds " + number_text(mesh_volume, 4) +
                             " m^3, its convex hull " + number_text(volume, 4) + " m^3 (the particle, the hull, is " +
                             number_text(100.0 * (volume / mesh_volume - 1.0), 3) + " % heavier)";
    if (!hull_allowed) throw std::invalid_argument(what + "; allowed is a convex shape, or -var hull yes to run its convex hull");
    lmp->error->warning(FLERR, ("crush/stl: " + what + "; its convex hull is run (hull yes)").c_str());
  }
  const double mass = density * volume;
  const int faces = convex ? solid.faces : static_cast<int>(hull.faces().size());
  define(lmp, prefix + "_file", "string", "\"" + file + "\"");
  define(lmp, prefix + "_own", "equal", is_own ? "1" : "0");
  define(lmp, prefix + "_volume", "equal", number(volume));
  define(lmp, prefix + "_mass", "equal", number(mass));
  define(lmp, prefix + "_size", "equal", number(hull.equivalent_diameter()));
  define(lmp, prefix + "_bound", "equal", number(bound));
  define(lmp, prefix + "_faces", "equal", std::to_string(faces));
  if (lmp->universe->me == 0) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "crush/stl: %s%s: %zu triangles, %d faces, volume %.6g m^3, mass %.6g kg at %g "
                  "kg/m^3, d_eq %.6g m, farthest vertex %.6g m\n",
                  file.c_str(), is_own ? " (own particle)" : "", mesh.size(), faces, volume, mass,
                  density, hull.equivalent_diameter(), bound);
    if (lmp->screen) std::fputs(line, lmp->screen);
    if (lmp->logfile) std::fputs(line, lmp->logfile);
  }
}

}  // namespace

void crush_stl_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  try {
    stl(lmp, narg, arg);
  } catch (const std::exception &e) {
    lmp->error->all(FLERR, (std::string("crush/stl: ") + e.what()).c_str());
  }
}

}  // namespace crush::glue
