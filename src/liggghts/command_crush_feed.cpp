// Command crush/feed: hands a particle to fix breakage/tavares, which creates it as a multisphere
// body (its own clump of the particle's polyhedron) at the next exchange (the next run's setup).
//
//   crush/feed FIXID shape FILE.stl density RHO position X Y Z [velocity VX VY VZ]
//              [omega WX WY WZ] [orientation QW QX QY QZ] [scale S] [mass M] [spheres N]
//              [clump cover|surface] [type T]
//
// The shape is the convex hull of the STL's vertices (metres, after scale), its orientation the
// rotation of the STL frame into space; mass M rescales the shape to that mass at density RHO.
//
// Start checks: the placed polyhedron (its faces pushed out as far as its clump reaches beyond them)
// must lie inside the simulation box (non-periodic directions)
// and must not overlap a mesh wall (fix mesh/surface), a primitive plane wall (fix wall/gran ...
// primitive xplane|yplane|zplane), an atom, or a particle fed before and not yet created; the error
// names the particle (feed N of the fix, its position) and the partner. The log says how far the
// particle's clump is from its polyhedron (crush::clump_fidelity).
#include "liggghts/command_crush_feed.h"

#include <mpi.h>

#include <Eigen/Geometry>
#include <climits>
#include <cstdio>
#include <cmath>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_mesh_surface.h"
#include "fix_wall_gran.h"
#include "lammps.h"
#include "modify.h"
#include "primitive_wall.h"
#include "tri_mesh.h"
#include "update.h"

#include "liggghts/fix_breakage_tavares.h"
#include "model/arguments.h"
#include "model/clump_fidelity.h"
#include "model/overlap.h"
#include "model/stl.h"
#include "model/text.h"

namespace crush::glue {

namespace {

using crush::args::KeywordArgs;
using crush::args::Range;

// The three numbers after the keyword.
Eigen::Vector3d read_vector(const KeywordArgs &a, const std::string &unit, const Range &allowed = Range::any()) {
  a.need(3);
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v[k] = args::real(a.keyword(), a.value(k), allowed, unit);
  return v;
}

// What a feed can physically have: 1000 m/s is 4 times the fastest rotor tip of the decks' range
// (5000 rev/min at 0.2 m) and well below limestone's sound speed; 1e5 rad/s spins a 20 mm body's
// surface at 1000 m/s.
const Range kFeedSpeed = Range::between(-1000.0, 1000.0);
const Range kFeedSpin = Range::between(-1e5, 1e5);

// Particles fed since the last run (they become atoms at its first step), per fix and instance.
struct Queued {
  ConvexPolyhedron placed;
  int number;
};
struct FeedRecord {
  long long step = -1;  // ntimestep of the queued feeds
  int fed = 0;          // particles fed through this fix so far
  std::vector<Queued> queued;
};
std::map<std::pair<LAMMPS_NS::LAMMPS *, std::string>, FeedRecord> g_feeds;

std::string vector_text(const Eigen::Vector3d &v) {
  return number_text(v.x(), 6) + " " + number_text(v.y(), 6) + " " + number_text(v.z(), 6);
}

}  // namespace

std::string first_overlap(LAMMPS_NS::LAMMPS *lmp, const ConvexPolyhedron &placed) {
  std::string partner;
  // Box: every vertex inside along the non-periodic directions.
  const char *axis_name = "xyz";
  for (int k = 0; k < 3 && partner.empty(); ++k) {
    if (lmp->domain->periodicity[k]) continue;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto &v : placed.vertices()) lo = std::min(lo, v[k]), hi = std::max(hi, v[k]);
    if (lo < lmp->domain->boxlo[k] || hi > lmp->domain->boxhi[k])
      partner = std::string("reaches outside the simulation box: it spans ") + axis_name[k] + " " + number_text(lo, 6) + " to " +
                number_text(hi, 6) + " m, the box " + number_text(lmp->domain->boxlo[k], 6) + " to " +
                number_text(lmp->domain->boxhi[k], 6) + " m";
  }
  // Mesh walls (each rank holds its own triangles) and primitive planes.
  for (int i = 0; i < lmp->modify->nfix && partner.empty(); ++i) {
    LAMMPS_NS::Fix *fix = lmp->modify->fix[i];
    if (auto *mesh = dynamic_cast<LAMMPS_NS::FixMeshSurface *>(fix)) {
      LAMMPS_NS::TriMesh *triangles = mesh->triMesh();
      int hit = -1;
      for (int t = 0; t < triangles->sizeLocal() && hit < 0; ++t) {
        double node[3][3];
        for (int j = 0; j < 3; ++j) triangles->node(t, j, node[j]);
        if (triangle_overlaps(placed, Eigen::Vector3d(node[0]), Eigen::Vector3d(node[1]), Eigen::Vector3d(node[2]),
                              1e-9))
          hit = t;
      }
      int any = hit >= 0;
      MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_MAX, lmp->world);
      if (any) partner = std::string("overlaps the mesh of fix ") + fix->id + " (mesh/surface)";
    } else if (auto *wall = dynamic_cast<LAMMPS_NS::FixWallGran *>(fix); wall && !wall->is_mesh_wall()) {
      LAMMPS_NS::PrimitiveWall *plane = wall->primitiveWall();
      if (!plane || plane->axis() >= 0) continue;  // axis() is that of a cylinder; planes have none
      // Which side of the plane each vertex is on: resolveContact's delta points from the vertex to
      // the plane along the plane's axis (its other components are 0).
      bool below = false, above = false;
      for (const auto &v : placed.vertices()) {
        double x[3] = {v.x(), v.y(), v.z()}, delta[3] = {0, 0, 0};
        const double distance = plane->resolveContact(x, 0.0, delta);
        if (distance <= 1e-9) continue;
        (delta[0] + delta[1] + delta[2] > 0.0 ? below : above) = true;
      }
      if (below && above) partner = std::string("overlaps the primitive wall of fix ") + fix->id;
    }
  }
  if (!partner.empty()) return partner;
  // Atoms (spheres of bodies already there, plain spheres).
  long long atom_hit = 0;
  for (int i = 0; i < lmp->atom->nlocal && !atom_hit; ++i)
    if (sphere_overlaps(placed, Eigen::Vector3d(lmp->atom->x[i]), lmp->atom->radius ? lmp->atom->radius[i] : 0.0))
      atom_hit = lmp->atom->tag[i];
  MPI_Allreduce(MPI_IN_PLACE, &atom_hit, 1, MPI_LONG_LONG, MPI_MAX, lmp->world);
  if (atom_hit) return "overlaps atom " + std::to_string(atom_hit) + " (a sphere of a body or a plain sphere already there)";
  return "";
}

namespace {

// The log line of a fed particle: its clump and how far that is from its polyhedron.
void report_fidelity(LAMMPS_NS::LAMMPS *lmp, const std::string &name, const tavares::Population &population,
                     long long id, ClumpMethod method) {
  const std::vector<Sphere> &clump = population.bodies().at(id).clump;
  const ClumpFidelity f = clump_fidelity(population.bodies().at(id).shape, clump);
  char line[700];
  std::snprintf(line, sizeof line,
                "crush/feed: %s: clump of %zu spheres (%s): volume covered %.3f, largest surface distance "
                "%.3g mm (%.1f %% of its size %.3g mm; polyhedron to clump %.3g, clump to polyhedron %.3g: it reaches "
                "out %.3g, dips in %.3g), "
                "mean %.3g mm; a flat wall over %d directions: the distance where contact begins is off by %.3g mm "
                "on average (at most %.3g), the first-contact point by %.3g mm (at most %.3g)\n",
                name.c_str(), clump.size(), method == ClumpMethod::surface ? "surface" : "cover", f.volume_covered,
                1e3 * f.hausdorff, 100.0 * f.hausdorff / f.size, 1e3 * f.size, 1e3 * f.polyhedron_to_clump,
                1e3 * f.clump_to_polyhedron, 1e3 * f.clump_reach, 1e3 * f.clump_dip, 1e3 * f.mean_distance, f.orientations,
                1e3 * f.contact_distance_error_mean, 1e3 * f.contact_distance_error_max,
                1e3 * f.contact_point_error_mean, 1e3 * f.contact_point_error_max);
  if (lmp->screen) std::fputs(line, lmp->screen);
  if (lmp->logfile) std::fputs(line, lmp->logfile);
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
      particle.pose.velocity = read_vector(a, "m/s", kFeedSpeed);
      nvalues = 3;
    } else if (key == "omega") {
      particle.pose.omega = read_vector(a, "rad/s", kFeedSpin);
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
    } else if (key == "clump") {
      particle.clump = parse_clump_method(key, a.value());
    } else if (key == "type") {
      particle.atom_type = static_cast<int>(args::integer(key, a.value(), 1, INT_MAX));
    } else {
      throw std::invalid_argument(args::unknown_keyword(
          key, {"shape", "density", "position", "velocity", "omega", "orientation", "scale", "mass", "spheres",
                "clump", "type"}));
    }
    a.next(nvalues);
  }
  if (shape_file.empty()) throw std::invalid_argument("keyword shape is required");
  if (mass > 0.0 && scale != 1.0)
    throw std::invalid_argument("keywords mass and scale given together: mass sets the size, so scale would be "
                                "dropped; allowed is one of them");
  if (!have_density) throw std::invalid_argument("keyword density is required");
  if (!have_position) throw std::invalid_argument("keyword position is required");

  std::vector<Eigen::Vector3d> points;
  for (const Triangle &t : read_stl(shape_file))
    for (const Eigen::Vector3d *v : {&t.a, &t.b, &t.c}) points.push_back(scale * *v);
  ConvexPolyhedron shape = ConvexPolyhedron::from_points(points);
  if (mass > 0.0) shape = shape.scaled(std::cbrt(mass / (particle.density * shape.volume())));
  particle.shape = shape;

  FeedRecord &record = g_feeds[{lmp, arg[0]}];
  if (record.step != lmp->update->ntimestep) record.queued.clear();  // a run created them since
  record.step = lmp->update->ntimestep;
  const int number = ++record.fed;
  const ConvexPolyhedron placed = shape.transformed(particle.pose.rotation, particle.pose.centre);
  const std::string name = "particle " + std::to_string(number) + " fed to fix " + arg[0] + " (" + shape_file +
                           " at " + vector_text(particle.pose.centre) + " m)";
  // A surface clump may reach out of the polyhedron: the start must be clear of what holds it.
  const long long id = fix->add_feed(particle);
  const tavares::Body &body = fix->population().bodies().at(id);
  const double reach = reach_beyond_faces(body.shape, body.clump);
  const ConvexPolyhedron outline = reach > 0.0 ? grown(placed, reach) : placed;
  std::string partner = first_overlap(lmp, outline);
  for (const Queued &q : record.queued)
    if (partner.empty() && polyhedra_overlap(outline, q.placed))
      partner = "overlaps particle " + std::to_string(q.number) + " fed to fix " + arg[0] + " before it";
  if (!partner.empty()) throw std::invalid_argument(name + " " + partner + "; allowed is a start clear of walls, meshes, other bodies and inside the box");
  record.queued.push_back({outline, number});
  if (lmp->comm->me == 0) report_fidelity(lmp, name, fix->population(), id, particle.clump);
}

}  // namespace

void forget_feeds(LAMMPS_NS::LAMMPS *lmp) {
  for (auto it = g_feeds.begin(); it != g_feeds.end();) it = it->first.first == lmp ? g_feeds.erase(it) : std::next(it);
}

void crush_feed_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  try {
    feed(lmp, narg, arg);
  } catch (const std::exception &e) {
    lmp->error->all(FLERR, (std::string("crush/feed: ") + e.what()).c_str());
  }
}

}  // namespace crush::glue
