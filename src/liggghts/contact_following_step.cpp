#include "liggghts/contact_following_step.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "atom.h"
#include "container.h"
#include "error.h"
#include "fix_mesh_surface.h"
#include "fix_neighlist_mesh.h"
#include "fix_property_global.h"
#include "fix_wall_gran.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "tri_mesh.h"
#include "update.h"

#include "liggghts/private_access.h"
#include "model/contact_law.h"

namespace crush::glue {

namespace {

using LAMMPS_NS::FixPropertyGlobal;
using NodeVelocity = LAMMPS_NS::MultiVectorContainer<double, 3, 3>;

double norm3(const double *a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

}  // namespace

CriticalTimeTable CriticalTimeTable::read(LAMMPS_NS::LAMMPS *lmp, const char *caller) {
  CriticalTimeTable table;
  const int ntypes = lmp->atom->ntypes;
  auto *youngs = static_cast<FixPropertyGlobal *>(lmp->modify->find_fix_property(
      "youngsModulus", "property/global", "peratomtype", ntypes, 0, caller, false));
  auto *restitution = static_cast<FixPropertyGlobal *>(lmp->modify->find_fix_property(
      "coefficientRestitution", "property/global", "peratomtypepair", ntypes, ntypes, caller,
      false));
  if (!youngs || !restitution) return table;
  auto *softening = static_cast<FixPropertyGlobal *>(lmp->modify->find_fix_property(
      "stiffnessSoftening", "property/global", "scalar", 0, 0, caller, false));
  table.softening = softening ? softening->compute_scalar() : 1.0;
  for (int i = 0; i < ntypes; ++i) {
    table.youngs.push_back(youngs->compute_vector(i));
    double e_min = 1.0;
    for (int j = 0; j < ntypes; ++j) e_min = std::min(e_min, restitution->compute_array(i, j));
    table.e_min.push_back(e_min);
  }
  table.found = true;
  return table;
}

double CriticalTimeTable::critical_time(double mass, double size, int type) const {
  const double loading = contact::body_stiffness(youngs[type - 1], size, softening);
  const double e = e_min[type - 1];
  return contact::critical_time(mass, loading / (e * e));
}

void ContactFollowingStep::init(const char *caller) {
  table_ = CriticalTimeTable::read(lmp_, caller);
  if (!table_.found)
    lmp_->error->all(FLERR, (std::string(caller) + ": dt_action follow needs the properties of "
                                                   "model hysteretic/linear (youngsModulus, "
                                                   "coefficientRestitution)")
                                .c_str());
  gather_meshes();
}

// The mesh walls of every fix wall/gran; primitive walls keep no neighbour list to read gaps from.
void ContactFollowingStep::gather_meshes() {
  meshes_.clear();
  LAMMPS_NS::Modify *modify = lmp_->modify;
  for (int f = 0; f < modify->nfix; ++f) {
    if (std::strncmp(modify->fix[f]->style, "wall/gran", 9) != 0) continue;
    auto *wall = static_cast<LAMMPS_NS::FixWallGran *>(modify->fix[f]);
    if (!wall->is_mesh_wall())
      lmp_->error->all(FLERR, (std::string("fix crush/contact: dt_action follow works with mesh "
                                           "walls only; fix ") +
                               wall->id + " is a primitive wall (use a mesh, or dt_action adapt)")
                                  .c_str());
    for (int m = 0; m < wall->n_meshes(); ++m) {
      LAMMPS_NS::FixMeshSurface *mesh = wall->mesh_list()[m];
      if (std::find(meshes_.begin(), meshes_.end(), mesh) == meshes_.end()) meshes_.push_back(mesh);
    }
  }
}

// The fastest node of any mesh on any rank (m/s): how fast a wall can close a gap.
double ContactFollowingStep::fastest_mesh_node() const {
  double fastest = 0.0;
  for (LAMMPS_NS::FixMeshSurface *fix : meshes_) {
    LAMMPS_NS::TriMesh *mesh = fix->triMesh();
    auto *v = mesh->prop().getElementProperty<NodeVelocity>("v");
    if (!v) continue;
    const int n = mesh->sizeLocal() + mesh->sizeGhost();
    for (int t = 0; t < n; ++t)
      for (int k = 0; k < 3; ++k) fastest = std::max(fastest, norm3((*v)(t)[k]));
  }
  double global = 0.0;
  MPI_Allreduce(&fastest, &global, 1, MPI_DOUBLE, MPI_MAX, lmp_->world);
  return global;
}

void ContactFollowingStep::neighbours_built() {
  LAMMPS_NS::Atom *atom = lmp_->atom;
  const int nlocal = atom->nlocal;
  x_built_.assign(nlocal > 0 ? atom->x[0] : nullptr, nlocal > 0 ? atom->x[0] + 3 * nlocal : nullptr);
  lists_read_ = false;
}

// The meshes' lists are rebuilt in their own pre_force, which may come after ours: read them at
// the end of the step (atoms and elements have not moved since the build).
void ContactFollowingStep::read_mesh_lists() {
  lists_read_ = true;
  near_.clear();
  static_elements_.clear();
  moving_.assign(meshes_.size(), 0);
  velocities_.assign(meshes_.size(), nullptr);
  gap_pad_.assign(meshes_.size(), 0.0);
  const int nlocal = lmp_->atom->nlocal;
  for (size_t m = 0; m < meshes_.size(); ++m) {
    LAMMPS_NS::FixNeighlistMesh *list = meshes_[m]->meshNeighlist();
    if (!list || list->getTotalNumContacts() == 0) continue;
    LAMMPS_NS::TriMesh *mesh = meshes_[m]->triMesh();
    moving_[m] = mesh->isMoving() || mesh->isDeforming();
    velocities_[m] = mesh->prop().getElementProperty<NodeVelocity>("v");
    // LIGGGHTS resolves a contact within the mesh's precision of the true distance (its
    // barycentric tolerance), so two exact gaps may differ by twice that beyond the motion.
    gap_pad_[m] = 1e-7 + 10.0 * mesh_precision(mesh);
    const int n = mesh->sizeLocal() + mesh->sizeGhost();
    for (int t = 0; t < n; ++t) {
      bool listed = false;
      for (const int i : list->get_contact_list(t))
        if (i < nlocal) {
          near_.push_back({static_cast<int>(m), t, i});
          listed = true;
        }
      if (listed && !moving_[m]) static_elements_.push_back({static_cast<int>(m), t, -1});
    }
  }
  std::stable_sort(near_.begin(), near_.end(),
                   [](const NearElement &a, const NearElement &b) { return a.atom < b.atom; });
  atom_elements_.assign(nlocal, AtomElements{});
  for (int k = 0; k < static_cast<int>(near_.size()); ++k) {
    AtomElements &a = atom_elements_[near_[k].atom];
    if (a.count == 0) a.first = k;
    ++a.count;
    a.near_moving = a.near_moving || moving_[near_[k].mesh];
  }
  fastest_mesh_ = fastest_mesh_node();
}

// Pair partners in the neighbour list: their gaps and closing speeds now.
void ContactFollowingStep::approach_of_pairs(Approach &approach) const {
  LAMMPS_NS::NeighList *list = lmp_->force->pair ? lmp_->force->pair->list : nullptr;
  if (!list) return;
  LAMMPS_NS::Atom *atom = lmp_->atom;
  double **x = atom->x, **v = atom->v, *radius = atom->radius;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const int *neighbours = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; ++jj) {
      const int j = neighbours[jj] & NEIGHMASK;
      const double d[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double r = norm3(d);
      const double gap = r - radius[i] - radius[j];
      if (gap <= 0.0) {
        approach.touch(i);
        approach.touch(j);
        continue;
      }
      const double closing = -((v[i][0] - v[j][0]) * d[0] + (v[i][1] - v[j][1]) * d[1] +
                               (v[i][2] - v[j][2]) * d[2]) / r;
      if (closing <= 0.0) continue;
      approach.closer(i, gap / closing);
      approach.closer(j, gap / closing);
    }
  }
}

// Mesh elements in the meshes' lists: gaps now, closing at most at the atom's speed plus the
// element's fastest node. The step is the same as with every gap taken exactly, but fewer are
// taken: an atom already touching something needs none, and the listed elements of an atom cannot
// change the step while their time to contact is surely beyond the atom's horizon (the bound on
// its step from everything but them): their gaps lie above the last exact ones less the atom's
// displacement since (static meshes), closing at most at the atom's speed plus the fastest listed
// node, and are taken again only when that bound comes within the horizon.
void ContactFollowingStep::approach_of_meshes(Approach &approach, const std::vector<double> &speed,
                                              const std::vector<double> &horizon) {
  LAMMPS_NS::Atom *atom = lmp_->atom;
  const double ahead = settings_.lookahead;
  const int n = std::min(static_cast<int>(approach.touching.size()), static_cast<int>(atom_elements_.size()));
  const auto wall_speed = [&](const NearElement &e) {
    double fastest = 0.0;
    if (NodeVelocity *nodes = velocities_[e.mesh])
      for (int k = 0; k < 3; ++k) fastest = std::max(fastest, norm3((*nodes)(e.element)[k]));
    return fastest;
  };
  double fastest_static = 0.0;
  for (const NearElement &e : static_elements_) fastest_static = std::max(fastest_static, wall_speed(e));
  for (int i = 0; i < n; ++i) {
    AtomElements &a = atom_elements_[i];
    if (a.count == 0 || approach.touching[i]) continue;
    const double *x = atom->x[i];
    if (!a.near_moving && a.floor > 0.0) {
      // A time beyond the horizon after the divisions by the closing speed and `ahead`, with a
      // margin far above their rounding.
      const double beyond = horizon[i] * ahead * (speed[i] + fastest_static) * (1.0 + 1e-9);
      const double d[3] = {x[0] - a.x_ref[0], x[1] - a.x_ref[1], x[2] - a.x_ref[2]};
      if (a.floor - norm3(d) > beyond) continue;
    }
    a.floor = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) a.x_ref[k] = x[k];
    for (int p = a.first; p < a.first + a.count; ++p) {
      const NearElement &near = near_[p];
      LAMMPS_NS::TriMesh *mesh = meshes_[near.mesh]->triMesh();
      double point[3], bary[3];
      int sign = 0;
      const double gap = mesh->resolveTriSphereContactBary(i, near.element, atom->radius[i],
                                                           atom->x[i], point, bary, sign, false);
      a.floor = std::min(a.floor, gap - gap_pad_[near.mesh] * (1.0 + std::abs(gap)));
      if (gap <= 0.0) {
        approach.touch(i);
        continue;
      }
      approach.closer(i, gap / (norm3(atom->v[i]) + wall_speed(near)));
    }
  }
}

// fraction·t_c of owned atom i, taken again only when its mass, density, radius or type changed.
double ContactFollowingStep::contact_step(int i) {
  LAMMPS_NS::Atom *atom = lmp_->atom;
  if (static_cast<int>(contact_steps_.size()) <= i) contact_steps_.resize(atom->nmax);
  StepOf &s = contact_steps_[i];
  const double mass = atom->rmass[i], density = atom->density[i], radius = atom->radius[i];
  const int type = atom->type[i];
  if (mass != s.mass || density != s.density || radius != s.radius || type != s.type) {
    // The size as the contact model takes it (no cube root for a plain sphere).
    const double size = contact::body_size(mass, density, radius);
    s = {settings_.fraction * table_.critical_time(mass, size, type), mass, density, radius, type};
  }
  return s.step;
}

double ContactFollowingStep::next_step(double ceiling, const std::vector<char> &in_contact,
                                       bool &rebuild) {
  if (!lists_read_) read_mesh_lists();
  LAMMPS_NS::Atom *atom = lmp_->atom;
  const int nlocal = atom->nlocal;
  double **x = atom->x, **v = atom->v;
  const double ahead = settings_.lookahead;

  Approach approach(nlocal);
  for (int i = 0; i < nlocal && i < static_cast<int>(in_contact.size()); ++i)
    if (in_contact[i]) approach.touch(i);
  approach_of_pairs(approach);

  double fastest_atom = 0.0, fastest = 0.0;
  for (int i = 0; i < nlocal; ++i) fastest_atom = std::max(fastest_atom, norm3(v[i]));
  MPI_Allreduce(&fastest_atom, &fastest, 1, MPI_DOUBLE, MPI_MAX, lmp_->world);
  fastest = std::max(fastest, fastest_mesh_);

  // Per free atom: its speed and the bound on its step from anything but the listed mesh
  // elements (the skin bound), capped by the ceiling; before the first build, every atom takes
  // its contact step and the gaps are not needed.
  const double half_skin = 0.5 * lmp_->neighbor->skin;
  const bool built = static_cast<int>(x_built_.size()) == 3 * nlocal;
  std::vector<double> speed(nlocal), unlisted(nlocal), horizon(nlocal, -1.0);
  for (int i = 0; i < nlocal; ++i) {
    speed[i] = norm3(v[i]);
    if (!built || approach.touching[i]) continue;
    const double *x0 = &x_built_[3 * i];
    const double d0[3] = {x[i][0] - x0[0], x[i][1] - x0[1], x[i][2] - x0[2]};
    unlisted[i] = std::max(0.0, half_skin - norm3(d0)) / (ahead * (speed[i] + fastest));
    horizon[i] = std::min(unlisted[i], ceiling);
  }
  if (built) approach_of_meshes(approach, speed, horizon);

  double step = ceiling;
  int skin_bound_sets_it = 0;
  for (int i = 0; i < nlocal; ++i) {
    const double contact_step = this->contact_step(i);
    if (approach.touching[i] || !built) {
      step = std::min(step, contact_step);
      continue;
    }
    const double listed = approach.time_to_contact[i] / ahead;
    if (unlisted[i] < std::min(listed, ceiling)) skin_bound_sets_it = 1;
    double limit = std::min(listed, unlisted[i]);
    if (speed[i] > 0.0) limit = std::min(limit, settings_.travel * atom->radius[i] / speed[i]);
    step = std::min(step, std::max(contact_step, limit));
  }
  int any = 0;
  MPI_Allreduce(&skin_bound_sets_it, &any, 1, MPI_INT, MPI_MAX, lmp_->world);
  rebuild = any != 0;
  double global = step;
  MPI_Allreduce(&step, &global, 1, MPI_DOUBLE, MPI_MIN, lmp_->world);
  return global;
}

}  // namespace crush::glue
