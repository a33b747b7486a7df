#include "liggghts/fix_breakage_tavares.h"

#include <mpi.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_multisphere.h"
#include "fix_property_atom.h"
#include "input.h"
#include "variable.h"
#include "memory.h"
#include "modify.h"
#include "multisphere.h"
#include "neighbor.h"
#include "update.h"

#include "liggghts/fix_crush_contact.h"
#include "model/body_random.h"
#include "model/damage.h"
#include "model/strength.h"
#include "model/text.h"

namespace LAMMPS_NS {

namespace {

double number(const std::string &keyword, const char *text) {
  char *end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value))
    throw std::invalid_argument("keyword " + keyword + ": '" + text + "' is not a number");
  return value;
}

long long integer(const std::string &keyword, const char *text, long long lo) {
  const double value = number(keyword, text);
  if (value != std::floor(value) || value < lo)
    throw std::invalid_argument("keyword " + keyword + ": '" + text + "' is not allowed; use an integer >= " +
                                std::to_string(lo));
  return static_cast<long long>(value);
}

bool yes_no(const std::string &keyword, const std::string &text) {
  if (text == "yes") return true;
  if (text == "no") return false;
  throw std::invalid_argument("keyword " + keyword + ": '" + text + "' is not allowed; use yes or no");
}

std::string read_file(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read file " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Every rank's `local` values, concatenated in rank order; offsets[r] is where rank r's start.
template <typename T>
std::vector<T> gather_everywhere(const std::vector<T> &local, MPI_Datatype type, MPI_Comm world,
                                 std::vector<int> *offsets_out = nullptr) {
  int nprocs = 1;
  MPI_Comm_size(world, &nprocs);
  int count = static_cast<int>(local.size());
  std::vector<int> counts(nprocs), offsets(nprocs, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int r = 1; r < nprocs; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<T> all(offsets.back() + counts.back());
  MPI_Allgatherv(local.data(), count, type, all.data(), counts.data(), offsets.data(), type, world);
  if (offsets_out) *offsets_out = offsets;
  return all;
}

Eigen::Matrix3d right_handed(Eigen::Matrix3d axes) {
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  return axes;
}

}  // namespace

FixBreakageTavares::FixBreakageTavares(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
  try {
    parse(narg, arg);
    parameters_.validate();
  } catch (const std::exception &e) {
    fail(e.what());
  }
  vector_flag = 1;
  size_vector = 7;
  global_freq = 1;
  extvector = 0;
  force_reneighbor = 1;
  next_reneighbor = -1;
  restart_global = 1;
  peratom_flag = 1;
  size_peratom_cols = 3;
  peratom_freq = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
}

FixBreakageTavares::~FixBreakageTavares() {
  atom->delete_callback(id, 0);
  memory->destroy(per_atom_);
}

void FixBreakageTavares::grow_arrays(int nmax) {
  memory->grow(per_atom_, nmax, 3, "breakage/tavares:per_atom");
  array_atom = per_atom_;
}

double FixBreakageTavares::memory_usage() { return 3.0 * atom->nmax * sizeof(double); }

void FixBreakageTavares::fill_per_atom() {
  const double *ids = body_id_ ? body_id_->vector_atom : nullptr;
  for (int i = 0; i < atom->nlocal; ++i) {
    per_atom_[i][0] = per_atom_[i][1] = per_atom_[i][2] = 0.0;
    if (!ids || ids[i] <= 0.0) continue;
    const auto it = bodies_.find(std::llround(ids[i]));
    if (it == bodies_.end()) continue;
    per_atom_[i][0] = ids[i];
    per_atom_[i][1] = it->second.generation;
    per_atom_[i][2] = it->second.size;
  }
}

void FixBreakageTavares::fail(const std::string &message) {
  error->all(FLERR, ("fix breakage/tavares: " + message).c_str());
  std::abort();
}

void FixBreakageTavares::parse(int narg, char **arg) {
  using crush::tavares::parse_progeny_family;
  using crush::tavares::parse_t10_normalisation;
  crush::tavares::Parameters &p = parameters_;
  const std::map<std::string, double *> reals = {
      {"e_inf", &p.e_inf},     {"d0", &p.d0},         {"phi", &p.phi},
      {"sigma2", &p.sigma2},   {"emax_ratio", &p.emax_ratio}, {"gamma", &p.gamma},
      {"A", &p.A},             {"b_prime", &p.b_prime}, {"e_min", &p.e_min},
      {"min_size", &p.min_size}, {"single_sphere_size", &fragment_options_.single_sphere_size},
      {"impact_concentration", &fragment_options_.impact_concentration}};
  for (int iarg = 3; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    const int values = key == "label" ? 2 : 1;
    if (iarg + values >= narg) throw std::invalid_argument("keyword " + key + " needs a value");
    const char *value = arg[iarg + 1];
    if (reals.count(key)) {
      *reals.at(key) = number(key, value);
    } else if (key == "t10_norm") {
      p.t10_norm = parse_t10_normalisation(value);
    } else if (key == "progeny") {
      p.progeny = parse_progeny_family(value);
    } else if (key == "beta_table") {
      p.beta_table = crush::tavares::parse_beta_table(read_file(value), value);
    } else if (key == "spheres") {
      fragment_options_.spheres = static_cast<int>(integer(key, value, 1));
    } else if (key == "fines_cells") {
      fragment_options_.fines_cells = static_cast<int>(integer(key, value, 1));
    } else if (key == "seed") {
      seed_ = integer(key, value, 1);
    } else if (key == "out") {
      out_dir_ = value;
    } else if (key == "ledger_every") {
      ledger_every_ = integer(key, value, 0);
    } else if (key == "breakage") {
      breakage_ = yes_no(key, value);
    } else if (key == "label") {
      labels_.emplace_back(value, arg[iarg + 2]);
      ++iarg;
    } else {
      throw std::invalid_argument(
          "unknown keyword " + key +
          "; allowed are e_inf d0 phi sigma2 emax_ratio gamma A b_prime e_min t10_norm progeny "
          "beta_table min_size spheres single_sphere_size impact_concentration fines_cells seed "
          "out ledger_every breakage label");
    }
  }
  if (fragment_options_.single_sphere_size < 0.0)
    throw std::invalid_argument("keyword single_sphere_size must be >= 0");
  if (fragment_options_.impact_concentration < 0.0)
    throw std::invalid_argument("keyword impact_concentration must be >= 0");
}

void FixBreakageTavares::post_create() {
  if (!modify->find_fix_property("crushBodyId", "property/atom", "scalar", 0, 0, style, false)) {
    const char *args[9] = {"crushBodyId", "all", "property/atom", "crushBodyId", "scalar",
                           "yes", "no", "no", "0."};
    modify->add_fix_property_atom(9, const_cast<char **>(args), style);
  }
  if (!modify->find_fix_style_strict("crush/contact", 0)) {
    const char *args[3] = {"crush_contact", "all", "crush/contact"};
    modify->add_fix(3, const_cast<char **>(args));
  }
}

int FixBreakageTavares::setmask() { return FixConst::PRE_EXCHANGE | FixConst::END_OF_STEP; }

void FixBreakageTavares::init() {
  body_id_ = static_cast<FixPropertyAtom *>(
      modify->find_fix_property("crushBodyId", "property/atom", "scalar", 0, 0, style));
  contact_ = static_cast<FixCrushContact *>(modify->find_fix_style_strict("crush/contact", 0));
  if (modify->n_fixes_style_strict("multisphere") != 1)
    fail("needs exactly one fix multisphere (fragments are multisphere bodies)");
  multisphere_ = static_cast<FixMultisphere *>(modify->find_fix_style_strict("multisphere", 0));
  if (comm->me == 0) {
    std::error_code ignored;
    std::filesystem::create_directories(out_dir_, ignored);
  }
  refresh_tag_map();
}

void FixBreakageTavares::add_feed(const Feed &feed) {
  const crush::MassProperties mp = feed.shape.mass_properties(feed.density);
  const Eigen::Matrix3d axes = right_handed(mp.principal_axes);
  crush::ConvexPolyhedron shape = feed.shape.transformed(axes.transpose(), -axes.transpose() * mp.centroid);
  Pending pending;
  const std::vector<crush::Sphere> clump = crush::fill_within(shape, feed.spheres, nullptr);
  pending.id = register_body(0, 0, shape, mp.mass, clump);
  feed_mass_ += mp.mass;
  feed_size_ = std::max(feed_size_, bodies_.at(pending.id).size);
  crush::glue::BodySpec &spec = pending.spec;
  spec.spheres = clump;
  spec.mass = mp.mass;
  spec.density = feed.density;
  spec.moments = mp.principal_moments;
  spec.atom_type = feed.atom_type;
  spec.groupbit = groupbit;
  spec.pose.centre = feed.pose.centre + feed.pose.rotation * mp.centroid;
  spec.pose.rotation = feed.pose.rotation * axes;
  spec.pose.velocity = feed.pose.velocity;
  spec.pose.omega = feed.pose.omega;
  pending.in_space = spec.pose;
  min_type_ = min_type_ ? std::min(min_type_, feed.atom_type) : feed.atom_type;
  max_type_ = std::max(max_type_, feed.atom_type);
  pending_.push_back(pending);
  next_reneighbor = update->ntimestep + 1;
}

long long FixBreakageTavares::register_body(long long parent, int generation,
                                            const crush::ConvexPolyhedron &shape, double mass,
                                            const std::vector<crush::Sphere> &clump, double size) {
  const long long id = next_id_++;
  BodyState body;
  body.parent = parent;
  body.generation = generation;
  body.mass = mass;
  body.shape = shape;
  body.clump = clump;
  for (const Eigen::Vector3d &v : shape.vertices()) max_bound_ = std::max(max_bound_, v.norm());
  for (const crush::Sphere &sphere : clump)
    max_sphere_radius_ = std::max(max_sphere_radius_, sphere.radius);
  if (generation == 0 && parent == 0) body.newborn = false;  // fed bodies inherit nothing
  body.size = size > 0.0 ? size : crush::tavares::volume_equivalent_size(shape.volume());
  const crush::tavares::StrengthDistribution strength(parameters_, body.size);
  body.fracture_energy = strength.sample(crush::body_quantile(seed_, id, generation));
  bodies_.emplace(id, body);
  return id;
}

// Multisphere body tag -> body id, from the atoms (a body's owner may hold none of its atoms).
void FixBreakageTavares::refresh_tag_map() {
  std::vector<long long> local;
  const double *ids = body_id_->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i) {
    const int tag = multisphere_->belongs_to(i);
    if (ids[i] > 0.0 && tag >= 0) {
      local.push_back(tag);
      local.push_back(std::llround(ids[i]));
    }
  }
  const std::vector<long long> all = gather_everywhere(local, MPI_LONG_LONG, world);
  id_of_tag_.clear();
  for (size_t k = 0; k + 1 < all.size(); k += 2) id_of_tag_[static_cast<int>(all[k])] = all[k + 1];
}

std::map<long long, FixBreakageTavares::ContactRecord> FixBreakageTavares::gather_contacts() {
  std::map<long long, ContactRecord> local;
  const double *ids = body_id_->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (ids[i] <= 0.0 || contact_->energy(i) <= 0.0) continue;
    ContactRecord &r = local[std::llround(ids[i])];
    r.energy += contact_->energy(i);
    if (contact_->largest_normal_force(i) > r.force) {
      r.force = contact_->largest_normal_force(i);
      for (int k = 0; k < 3; ++k) r.x[k] = atom->x[i][k];
    }
  }
  std::vector<double> packed;
  for (const auto &[id, r] : local)
    packed.insert(packed.end(), {static_cast<double>(id), r.energy, r.force, r.x[0], r.x[1], r.x[2]});
  const std::vector<double> all = gather_everywhere(packed, MPI_DOUBLE, world);
  std::map<long long, ContactRecord> merged;
  for (size_t k = 0; k + 5 < all.size(); k += 6) {
    ContactRecord &r = merged[std::llround(all[k])];
    r.energy += all[k + 1];
    if (all[k + 2] > r.force) {
      r.force = all[k + 2];
      for (int d = 0; d < 3; ++d) r.x[d] = all[k + 3 + d];
    }
  }
  return merged;
}

// Poses of the requested bodies (all tracked bodies when ids is empty), from their owner ranks.
std::map<long long, FixBreakageTavares::OwnedPose> FixBreakageTavares::gather_poses(
    const std::vector<long long> &ids) {
  const std::set<long long> wanted(ids.begin(), ids.end());
  const auto is_wanted = [&](long long id) { return wanted.empty() || wanted.count(id) > 0; };
  std::vector<double> packed;
  const auto pack = [&](long long id, int type, const crush::glue::BodyPose &pose) {
    packed.push_back(static_cast<double>(id));
    packed.push_back(type);
    for (int k = 0; k < 3; ++k) packed.push_back(pose.centre[k]);
    for (int k = 0; k < 9; ++k) packed.push_back(pose.rotation.data()[k]);
    for (int k = 0; k < 3; ++k) packed.push_back(pose.velocity[k]);
    for (int k = 0; k < 3; ++k) packed.push_back(pose.omega[k]);
  };
  Multisphere &data = multisphere_->data();
  for (int ibody = 0; ibody < data.n_body(); ++ibody) {
    const auto it = id_of_tag_.find(data.tag(ibody));
    if (it != id_of_tag_.end() && is_wanted(it->second))
      pack(it->second, data.atomtype(ibody), crush::glue::body_pose(multisphere_, ibody));
  }
  const double *body_ids = body_id_->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (body_ids[i] <= 0.0 || multisphere_->belongs_to(i) >= 0) continue;
    const long long id = std::llround(body_ids[i]);
    if (!is_wanted(id)) continue;
    crush::glue::BodyPose pose;
    pose.centre = Eigen::Vector3d(atom->x[i][0], atom->x[i][1], atom->x[i][2]);
    pose.velocity = Eigen::Vector3d(atom->v[i][0], atom->v[i][1], atom->v[i][2]);
    pose.omega = Eigen::Vector3d(atom->omega[i][0], atom->omega[i][1], atom->omega[i][2]);
    pack(id, atom->type[i], pose);
  }
  constexpr int kRecord = 20;
  std::vector<int> offsets;
  const std::vector<double> all = gather_everywhere(packed, MPI_DOUBLE, world, &offsets);
  std::map<long long, OwnedPose> poses;
  int rank = 0;
  for (size_t k = 0; k + kRecord - 1 < all.size(); k += kRecord) {
    while (rank + 1 < comm->nprocs && static_cast<int>(k) >= offsets[rank + 1]) ++rank;
    OwnedPose &owned = poses[std::llround(all[k])];
    owned.rank = rank;
    owned.type = static_cast<int>(all[k + 1]);
    crush::glue::BodyPose &pose = owned.pose;
    const double *r = &all[k + 2];
    pose.centre = Eigen::Vector3d(r[0], r[1], r[2]);
    pose.rotation = Eigen::Map<const Eigen::Matrix3d>(r + 3);
    pose.velocity = Eigen::Vector3d(r[12], r[13], r[14]);
    pose.omega = Eigen::Vector3d(r[15], r[16], r[17]);
  }
  return poses;
}

// Sphere atoms of the fix group that are not yet tracked (fed by the deck's own insertion) become
// bodies: the polyhedron inscribed in the sphere, with the sphere's mass, size its diameter. Ids
// follow the spheres' positions, so they do not depend on how many ranks run.
void FixBreakageTavares::register_plain_spheres() {
  std::vector<double> local;
  double *ids = body_id_->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i)
    if (ids[i] == 0.0 && (atom->mask[i] & groupbit) && multisphere_->belongs_to(i) < 0)
      local.insert(local.end(), {atom->x[i][0], atom->x[i][1], atom->x[i][2], atom->radius[i],
                                 atom->rmass[i], static_cast<double>(atom->tag[i])});
  const std::vector<double> all = gather_everywhere(local, MPI_DOUBLE, world);
  if (all.empty()) return;
  std::vector<const double *> spheres;
  for (size_t k = 0; k < all.size(); k += 6) spheres.push_back(&all[k]);
  std::sort(spheres.begin(), spheres.end(), [](const double *a, const double *b) {
    return std::lexicographical_compare(a, a + 3, b, b + 3);
  });
  for (const double *s : spheres) {
    const double radius = s[3], mass = s[4];
    const crush::ConvexPolyhedron shape = crush::tavares::inscribed_polyhedron(radius);
    const long long id =
        register_body(0, 0, shape, mass, {{Eigen::Vector3d::Zero(), radius}}, 2.0 * radius);
    BodyState &body = bodies_.at(id);
    body.plain_sphere = true;
    feed_mass_ += mass;
    feed_size_ = std::max(feed_size_, body.size);
    const int local_index = atom->map(static_cast<int>(std::llround(s[5])));
    if (local_index >= 0 && local_index < atom->nlocal) ids[local_index] = static_cast<double>(id);
  }
}

void FixBreakageTavares::setup(int) {
  register_plain_spheres();
  fill_per_atom();
}

// Bodies are created at the first step of a run, never during its setup: LIGGGHTS's setup of a
// newly defined fix multisphere resets the body of every atom present then.
void FixBreakageTavares::setup_pre_exchange() {
  if (!pending_.empty() || !doomed_.empty()) next_reneighbor = update->ntimestep + 1;
}

void FixBreakageTavares::pre_exchange() {
  if (next_reneighbor != update->ntimestep) return;
  next_reneighbor = -1;
  if (!pending_.empty() || !doomed_.empty()) replace_bodies();
}

// Removes all broken parents of the step first, then creates every pending body (DESIGN.md:
// interleaving body removal and creation corrupts the multisphere body map).
void FixBreakageTavares::replace_bodies() {
  std::vector<long long> parents = doomed_;
  for (const Pending &p : pending_)
    if (p.parent) parents.push_back(p.parent);
  std::map<long long, OwnedPose> poses;
  if (!parents.empty()) poses = gather_poses(parents);

  // Fines leave with the parent's rigid-body velocity at their cells' centroid; momentum and
  // kinetic energy of each replaced set are checked at this instant.
  std::map<long long, Eigen::Vector3d> momentum_after;  // entries made zero by add_momentum
  const auto add_momentum = [&](long long parent, const Eigen::Vector3d &p) {
    momentum_after.try_emplace(parent, Eigen::Vector3d::Zero()).first->second += p;
  };
  std::map<long long, double> energy_after;
  for (const PendingFines &f : pending_fines_) {
    const crush::glue::BodyPose &parent = poses.at(f.parent).pose;
    const Eigen::Vector3d r = parent.rotation * f.offset;
    crush::LedgerRow &row = fines_[f.row];
    row.position = parent.centre + r;
    row.velocity = parent.velocity + parent.omega.cross(r);
    add_momentum(f.parent, row.mass * row.velocity);
    energy_after[f.parent] += 0.5 * row.mass * row.velocity.squaredNorm();
  }
  pending_fines_.clear();

  const std::set<long long> doomed(doomed_.begin(), doomed_.end());
  Multisphere &data = multisphere_->data();
  // Atoms first (every rank), then the rigid bodies (their owners).
  double *ids = body_id_->vector_atom;
  int i = 0;
  while (i < atom->nlocal) {
    if (ids[i] > 0.0 && doomed.count(std::llround(ids[i]))) {
      atom->avec->copy(atom->nlocal - 1, i, 1);
      atom->nlocal--;
    } else {
      ++i;
    }
  }
  for (const long long id : doomed_)
    for (const auto &[tag, body] : id_of_tag_)
      if (body == id && data.map(tag) >= 0) data.remove_body(data.map(tag));

  int created = 0;
  for (Pending &p : pending_) {
    crush::glue::BodySpec spec = p.spec;
    bool mine;
    if (p.parent) {
      mine = poses.at(p.parent).rank == comm->me;
      spec.atom_type = poses.at(p.parent).type;
      const crush::glue::BodyPose &parent = poses.at(p.parent).pose;
      const Eigen::Vector3d r = parent.rotation * p.spec.pose.centre;
      spec.pose.centre = parent.centre + r;
      spec.pose.rotation = parent.rotation * p.spec.pose.rotation;
      spec.pose.velocity = parent.velocity + parent.omega.cross(r);
      spec.pose.omega = parent.omega;
      const Eigen::Vector3d w = spec.pose.rotation.transpose() * spec.pose.omega;
      add_momentum(p.parent, spec.mass * spec.pose.velocity);
      energy_after[p.parent] += 0.5 * spec.mass * spec.pose.velocity.squaredNorm() +
                                0.5 * w.dot(spec.moments.cwiseProduct(w));
    } else {
      const double *c = spec.pose.centre.data();
      mine = domain->is_in_subdomain(const_cast<double *>(c));
    }
    if (!mine) continue;
    const int first = crush::glue::create_body(lmp, spec);
    const int n = static_cast<int>(spec.spheres.size());
    ids = body_id_->vector_atom;
    for (int k = first; k < first + n; ++k) ids[k] = static_cast<double>(p.id);
    created += n;
  }
  for (const auto &[id, after] : momentum_after) {
    const crush::glue::BodyPose &parent = poses.at(id).pose;
    const double mass = parent_mass_.at(id);
    const Eigen::Vector3d w = parent.rotation.transpose() * parent.omega;
    const double energy = 0.5 * mass * parent.velocity.squaredNorm() +
                          0.5 * w.dot(parent_inertia_.at(id) * w);
    // Momentum scale of the body's motion: its mass times the speed of its fastest point.
    const double scale =
        std::max(mass * (parent.velocity.norm() + parent.omega.norm() * max_bound_), 1e-300);
    momentum_error_ = std::max(momentum_error_, (after - mass * parent.velocity).norm() / scale);
    energy_gain_ = std::max(energy_gain_, (energy_after[id] - energy) / std::max(energy, 1e-300));
  }
  parent_mass_.clear();
  parent_inertia_.clear();
  crush::glue::finalize_new_bodies(lmp, multisphere_, created);
  bigint nlocal = atom->nlocal;
  MPI_Allreduce(&nlocal, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  for (const Pending &p : pending_)
    if (auto it = bodies_.find(p.id); it != bodies_.end())
      it->second.birth_step = static_cast<double>(update->ntimestep);
  pending_.clear();
  doomed_.clear();
  refresh_tag_map();
}

void FixBreakageTavares::end_of_step() {
  clock_ += update->dt;
  if (neighbor->ago == 0) {  // atoms appear, vanish and move between ranks only then
    register_plain_spheres();
    fill_per_atom();
  }
  if (!contact_ || bodies_.empty()) return;
  const std::map<long long, ContactRecord> records = gather_contacts();
  std::vector<std::pair<long long, ContactRecord>> breaking;
  using Verdict = crush::tavares::LoadingCycle::Verdict;
  for (auto &[id, body] : bodies_) {
    const auto r = records.find(id);
    if (r == records.end() && !body.cycle.loading()) continue;
    const double e_c = r == records.end() ? 0.0 : r->second.energy / body.mass;
    if (body.newborn) {  // fragments: see LoadingCycle::inherit
      if (r != records.end() && body.birth_step == static_cast<double>(update->ntimestep))
        body.cycle.inherit(e_c);
      body.newborn = false;
    }
    switch (body.cycle.update(e_c, body.fracture_energy, parameters_.e_min, breakage_)) {
      case Verdict::breaks: breaking.emplace_back(id, r->second); break;
      case Verdict::ended: damage_body(id, body); break;
      case Verdict::none: break;
    }
  }
  if (!breaking.empty()) {
    std::vector<long long> ids;
    for (const auto &b : breaking) ids.push_back(b.first);
    const auto poses = gather_poses(ids);
    for (const auto &[id, record] : breaking)
      break_body(id, bodies_.at(id).cycle.energy(), record.x, poses.at(id).pose,
                 poses.at(id).type);
    next_reneighbor = update->ntimestep + 1;
  }
  if (ledger_every_ > 0 && update->ntimestep % ledger_every_ == 0) write_outputs();
}

// An event of this body now, at specific contact energy e_c, before the body changes.
crush::BreakageEvent FixBreakageTavares::new_event(crush::EventKind kind, long long id,
                                                   const BodyState &body, double e_c) const {
  crush::BreakageEvent event;
  event.time = current_time();
  event.step = update->ntimestep;
  event.kind = kind;
  event.id = id;
  event.generation = body.generation;
  event.size = body.size;
  event.e_c = e_c;
  event.energy_before = body.fracture_energy;
  return event;
}

// End of a sub-critical loading cycle: E_n = E_{n-1}(1 − D*) (SPEC §3.2).
void FixBreakageTavares::damage_body(long long id, BodyState &body) {
  const double peak = body.cycle.peak();
  body.cycle.reset();
  if (peak < parameters_.e_min || peak >= body.fracture_energy) return;
  crush::BreakageEvent event = new_event(crush::EventKind::damage, id, body, peak);
  event.damage = crush::tavares::solve_damage(peak / body.fracture_energy, parameters_.gamma);
  body.fracture_energy = crush::tavares::next_fracture_energy(body.fracture_energy, peak,
                                                              parameters_.gamma, parameters_.e_min);
  event.energy_after = body.fracture_energy;
  events_.push_back(event);
  ++damage_events_;
}

void FixBreakageTavares::break_body(long long id, double energy, const double *impact_space,
                                    const crush::glue::BodyPose &pose, int atom_type_of_parent) {
  BodyState &body = bodies_.at(id);
  crush::tavares::BreakingBody breaking;
  breaking.id = id;
  breaking.generation = body.generation;
  breaking.shape = body.shape;
  breaking.mass = body.mass;
  breaking.fracture_energy = body.fracture_energy;
  breaking.breakage_energy = energy;
  breaking.clump = body.clump;
  breaking.impact = pose.rotation.transpose() *
                    (Eigen::Vector3d(impact_space[0], impact_space[1], impact_space[2]) - pose.centre);
  crush::tavares::BreakageOutcome outcome;
  try {
    outcome = crush::tavares::break_body(parameters_, fragment_options_, breaking, seed_);
  } catch (const std::exception &e) {
    fail("body " + std::to_string(id) + " cannot break: " + e.what());
  }

  for (const crush::tavares::FragmentBody &f : outcome.fragments) {
    Pending p;
    p.parent = id;
    p.id = register_body(id, body.generation + 1, f.shape, f.mass, f.spheres);
    p.spec.spheres = f.spheres;
    p.spec.mass = f.mass;
    p.spec.density = f.density;
    p.spec.moments = f.moments;
    p.spec.groupbit = groupbit;
    p.spec.pose.centre = f.offset;   // relative to the parent, composed at creation
    p.spec.pose.rotation = f.axes;
    const Eigen::Vector3d r = pose.rotation * f.offset;
    p.in_space = {pose.centre + r, pose.rotation * f.axes, pose.velocity + pose.omega.cross(r),
                  pose.omega};
    pending_.push_back(p);
    if (contact_) contact_->expect_body(f.mass, f.density, atom_type_of_parent);
  }
  const auto add_fines = [&](double mass, double size, const Eigen::Vector3d &offset) {
    crush::LedgerRow row;
    row.kind = crush::LedgerKind::fines;
    row.id = id;
    row.parent = body.parent;
    row.generation = body.generation;
    row.mass = mass;
    row.volume = mass * body.shape.volume() / body.mass;
    row.d_eq = row.d_sieve = row.a = row.b = row.c = size;
    pending_fines_.push_back({id, offset, fines_.size()});
    fines_.push_back(row);
  };
  const std::vector<double> bins = outcome.fines.bin_masses();
  for (size_t k = 0; k < bins.size(); ++k)
    if (bins[k] > 0.0) add_fines(bins[k], outcome.fines.sizes[k], outcome.fines_offset);
  for (const crush::tavares::FragmentBody &f : outcome.unsimulated) add_fines(f.mass, f.size, f.offset);

  crush::BreakageEvent event = new_event(crush::EventKind::breakage, id, body, energy);
  event.t10 = outcome.t10;
  event.fragments = static_cast<int>(outcome.fragments.size());
  event.fines_mass = outcome.fines.mass;
  for (const crush::tavares::FragmentBody &f : outcome.unsimulated) event.fines_mass += f.mass;
  events_.push_back(event);
  ++breakage_events_;
  if (comm->me == 0) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "breakage/tavares: step %lld body %lld (generation %d, %.3g mm) broke at %.4g J/kg "
                  "(strength %.4g): t10 %.3g %%, %d fragments, %.3g g unresolved (%d pieces above min_size)\n",
                  static_cast<long long>(update->ntimestep), id, body.generation, body.size * 1e3,
                  energy, body.fracture_energy, outcome.t10, event.fragments,
                  event.fines_mass * 1e3, static_cast<int>(outcome.unsimulated.size()));
    if (screen) fputs(line, screen);
    if (logfile) fputs(line, logfile);
  }
  parent_mass_[id] = body.mass;
  parent_inertia_[id] = body.shape.inertia(body.mass / body.shape.volume());
  bodies_.erase(id);
  doomed_.push_back(id);
}

double FixBreakageTavares::current_time() const { return clock_; }

void FixBreakageTavares::post_run() { write_outputs(); }

void FixBreakageTavares::write_outputs() {
  // Labels whose value is v_NAME carry that equal-style variable's value now (evaluated on every
  // rank: variables may reduce over atoms).
  std::vector<std::pair<std::string, std::string>> labels = labels_;
  for (auto &[key, value] : labels) {
    if (value.rfind("v_", 0) != 0) continue;
    const int ivar = input->variable->find(const_cast<char *>(value.c_str() + 2));
    if (ivar < 0) fail("label " + key + ": no variable " + value.substr(2));
    value = crush::number_text(input->variable->compute_equal(ivar));
  }
  const auto owned_poses = gather_poses({});
  if (comm->me != 0) return;
  std::map<long long, crush::glue::BodyPose> poses;
  for (const auto &[id, owned] : owned_poses) poses[id] = owned.pose;
  crush::Ledger ledger;
  ledger.header.feed_mass = feed_mass_;
  ledger.header.feed_size = feed_size_;
  ledger.header.seed = seed_;
  ledger.header.time = current_time();
  for (const auto &[key, value] : labels) ledger.header.set(key, value);
  crush::BodyShapes shapes;
  std::map<long long, crush::glue::BodyPose> pending_poses;
  for (const Pending &p : pending_) pending_poses[p.id] = p.in_space;
  for (auto &[id, body] : bodies_) {
    if (body.sieve < 0.0) {
      body.sieve = body.shape.sieve_size();
      body.dimensions = body.shape.principal_dimensions();
    }
    crush::LedgerRow row;
    row.id = id;
    row.parent = body.parent;
    row.generation = body.generation;
    row.mass = body.mass;
    row.volume = body.shape.volume();
    row.d_eq = body.size;
    row.d_sieve = body.sieve;
    row.a = body.dimensions[0];
    row.b = body.dimensions[1];
    row.c = body.dimensions[2];
    const crush::glue::BodyPose *pose = nullptr;
    if (const auto now = poses.find(id); now != poses.end()) pose = &now->second;
    else if (const auto soon = pending_poses.find(id); soon != pending_poses.end())
      pose = &soon->second;  // created at the next exchange
    if (pose) {
      row.position = pose->centre;
      row.velocity = pose->velocity;
      row.orientation = Eigen::Quaterniond(pose->rotation).normalized();
    }
    ledger.rows.push_back(row);
    shapes[id] = body.shape.vertices();
  }
  ledger.rows.insert(ledger.rows.end(), fines_.begin(), fines_.end());
  try {
    crush::write_ledger(out_dir_ + "/ledger.csv", ledger);
    crush::write_shapes(out_dir_ + "/shapes.csv", shapes);
    crush::write_events(out_dir_ + "/events.csv", events_);
  } catch (const std::exception &e) {
    error->one(FLERR, (std::string("fix breakage/tavares: ") + e.what()).c_str());
  }
}

double FixBreakageTavares::compute_vector(int n) {
  double fines = 0.0, mass = 0.0;
  for (const crush::LedgerRow &row : fines_) fines += row.mass;
  for (const auto &[id, body] : bodies_) mass += body.mass;
  switch (n) {
    case 0: return static_cast<double>(bodies_.size());
    case 1: return breakage_events_;
    case 2: return damage_events_;
    case 3: return fines;
    case 4: return mass + fines;
    case 5: return momentum_error_;
    default: return energy_gain_;
  }
}

}  // namespace LAMMPS_NS
