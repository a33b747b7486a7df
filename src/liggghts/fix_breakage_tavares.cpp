#include "liggghts/fix_breakage_tavares.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_mesh_surface.h"
#include "fix_multisphere.h"
#include "fix_property_atom.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "multisphere.h"
#include "neighbor.h"
#include "tri_mesh.h"
#include "update.h"
#include "variable.h"

#include "liggghts/body_builder.h"
#include "liggghts/fix_crush_contact.h"
#include "liggghts/interruption.h"
#include "liggghts/restart_record.h"
#include "model/arguments.h"
#include "model/overlap.h"
#include "model/text.h"

namespace LAMMPS_NS {

namespace {

std::string read_file(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read file " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Every rank's records, concatenated in rank order; first_of_rank[r] is the index of rank r's first.
template <typename Record>
std::vector<Record> gather_everywhere(const std::vector<Record> &local, MPI_Comm world,
                                      std::vector<int> *first_of_rank = nullptr) {
  static_assert(std::is_trivially_copyable_v<Record>, "records travel as bytes");
  int nprocs = 1;
  MPI_Comm_size(world, &nprocs);
  const int size = static_cast<int>(sizeof(Record));
  int bytes = static_cast<int>(local.size()) * size;
  std::vector<int> counts(nprocs), offsets(nprocs, 0);
  MPI_Allgather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int r = 1; r < nprocs; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<Record> all((offsets.back() + counts.back()) / size);
  MPI_Allgatherv(local.data(), bytes, MPI_BYTE, all.data(), counts.data(), offsets.data(),
                 MPI_BYTE, world);
  if (first_of_rank) {
    first_of_rank->resize(nprocs);
    for (int r = 0; r < nprocs; ++r) (*first_of_rank)[r] = offsets[r] / size;
  }
  return all;
}

// What one rank knows of a body's contacts in this step.
struct ContactMessage {
  long long id;
  double energy, force, point[3];
};

// A sphere's largest contact, as its rank has it.
struct HeldMessage {
  long long id;
  double point[3], normal[3], overlap, loaded_overlap, radius, force;
  int wall;
};

// A wall plane near a breaking body, from a mesh triangle one rank holds.
struct WallMessage {
  long long id;
  double normal[3], offset;
};

// A sphere of another body within reach of a breaking body, grown by the distance it may close
// on it before the fragments exist.
struct NeighbourMessage {
  long long id;  // of the breaking body
  double centre[3], radius;
};

// A body as its owner rank has it.
struct BodyMessage {
  long long id;
  int type;
  double centre[3], rotation[9], velocity[3], omega[3];
  double mass, momentum[3], kinetic_energy;
};

// The motion of one parent's new bodies on one rank.
struct MotionMessage {
  long long parent;
  double mass, momentum[3], kinetic_energy;
};

// A sphere atom of the deck that becomes a body.
struct SphereMessage {
  double x[3], radius, mass;
  long long tag;
};

// Adds the wall time of a scope to a sum (the fix's own cost, f_ID[14]).
struct Stopwatch {
  double &sum;
  double start = MPI_Wtime();
  ~Stopwatch() { sum += MPI_Wtime() - start; }
};

void copy3(const Eigen::Vector3d &v, double *out) {
  for (int k = 0; k < 3; ++k) out[k] = v[k];
}

}  // namespace

FixBreakageTavares::FixBreakageTavares(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
  try {
    parse(narg, arg);
  } catch (const std::exception &e) {
    fail(e.what());
  }
  vector_flag = 1;
  size_vector = 14;
  global_freq = 1;
  extvector = 0;
  force_reneighbor = 1;
  next_reneighbor = -1;
  restart_global = 1;
  peratom_flag = 1;
  size_peratom_cols = kPerAtom;
  peratom_freq = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
}

FixBreakageTavares::~FixBreakageTavares() {
  atom->delete_callback(id, 0);
  memory->destroy(per_atom_);
}

void FixBreakageTavares::grow_arrays(int nmax) {
  memory->grow(per_atom_, nmax, kPerAtom, "breakage/tavares:per_atom");
  array_atom = per_atom_;
}

double FixBreakageTavares::memory_usage() { return kPerAtom * atom->nmax * sizeof(double); }

void FixBreakageTavares::fail(const std::string &message) {
  error->all(FLERR, ("fix breakage/tavares: " + message).c_str());
  std::abort();
}

void FixBreakageTavares::parse(int narg, char **arg) {
  namespace args = crush::args;
  using args::Range;
  crush::tavares::Parameters p;
  crush::tavares::FragmentOptions fragments;
  long long seed = 1;
  // Material values are checked together by Parameters::validate, with their allowed ranges.
  const std::map<std::string, std::pair<double *, Range>> reals = {
      {"e_inf", {&p.e_inf, Range::any()}},
      {"d0", {&p.d0, Range::any()}},
      {"phi", {&p.phi, Range::any()}},
      {"sigma2", {&p.sigma2, Range::any()}},
      {"emax_ratio", {&p.emax_ratio, Range::any()}},
      {"gamma", {&p.gamma, Range::any()}},
      {"A", {&p.A, Range::any()}},
      {"b_prime", {&p.b_prime, Range::any()}},
      {"e_min", {&p.e_min, Range::any()}},
      {"min_size", {&p.min_size, Range::any()}},
      {"single_sphere_size", {&fragments.single_sphere_size, Range::at_least(0.0)}},
      {"impact_concentration", {&fragments.impact_concentration, Range::at_least(0.0)}},
      {"min_sphere_ratio", {&fragments.min_sphere_ratio, Range::between(0.0, 0.5)}},
      {"retire_rest", {&retirement_.rest_speed, Range::at_least(0.0)}},
      {"retire_every", {&retire_every_, Range{0.0, INFINITY, true, false}}}};
  const std::vector<std::string> keywords = {
      "e_inf", "d0", "phi", "sigma2", "emax_ratio", "gamma", "A", "b_prime", "e_min", "t10_norm",
      "progeny", "beta_table", "min_size", "spheres", "single_sphere_size",
      "impact_concentration", "min_sphere_ratio", "fines_cells", "fragment_fill", "fragment_clump", "inherited", "seed", "out",
      "ledger_every", "breakage", "label", "retire_below", "retire_rest", "retire_every",
      "clock_offset"};
  args::KeywordArgs list(std::vector<std::string>(arg + 3, arg + narg), {"label"});
  while (!list.done()) {
    const std::string key = list.keyword();
    if (const auto real = reals.find(key); real != reals.end()) {
      *real->second.first = args::real(key, list.value(), real->second.second);
    } else if (key == "clock_offset") {
      clock_ = args::real(key, list.value(), Range::at_least(0.0));
    } else if (key == "retire_below") {
      retirement_.below_z = args::real(key, list.value(), Range::any());
    } else if (key == "t10_norm") {
      p.t10_norm = crush::tavares::parse_t10_normalisation(list.value());
    } else if (key == "inherited") {
      p.inherited = crush::tavares::parse_inherited_energy(list.value());
    } else if (key == "fragment_fill") {
      fragments.fill = crush::tavares::parse_fragment_fill(list.value());
    } else if (key == "fragment_clump") {
      fragments.clump = crush::parse_clump_method(key, list.value());
    } else if (key == "progeny") {
      p.progeny = crush::tavares::parse_progeny_family(list.value());
    } else if (key == "beta_table") {
      p.beta_table = crush::tavares::parse_beta_table(read_file(list.value()), list.value());
    } else if (key == "spheres") {
      fragments.spheres = static_cast<int>(args::integer(key, list.value(), 1, 1000));
    } else if (key == "fines_cells") {
      fragments.fines_cells = static_cast<int>(args::integer(key, list.value(), 1, 1000));
    } else if (key == "seed") {
      seed = args::integer(key, list.value(), 1);
    } else if (key == "out") {
      out_dir_ = list.value();
    } else if (key == "ledger_every") {
      ledger_every_ = args::integer(key, list.value(), 0);
    } else if (key == "breakage") {
      breakage_ = args::yes_no(key, list.value());
    } else if (key == "label") {
      labels_.emplace_back(list.value(0), list.value(1));
      list.next(2);
      continue;
    } else {
      throw std::invalid_argument(args::unknown_keyword(key, keywords));
    }
    list.next(1);
  }
  population_ = crush::tavares::Population(p, fragments, seed);
}

void FixBreakageTavares::post_create() {
  if (!modify->find_fix_property("crushBodyId", "property/atom", "scalar", 0, 0, style, false)) {
    const char *args[9] = {"crushBodyId", "all", "property/atom", "crushBodyId", "scalar",
                           "yes", "no", "no", "0."};
    modify->add_fix_property_atom(9, const_cast<char **>(args), style);
  }
  // The step a fragment sphere was born, for the contact model's birth overlaps (docs/model.md
  // §3.6); -1 for every other sphere. Ghosts get it by forward communication (pre_force).
  if (!modify->find_fix_property("crushBirthStep", "property/atom", "scalar", 0, 0, style, false)) {
    const char *args[9] = {"crushBirthStep", "all", "property/atom", "crushBirthStep", "scalar",
                           "yes", "yes", "no", "-1."};
    modify->add_fix_property_atom(9, const_cast<char **>(args), style);
  }
  if (!modify->find_fix_style_strict("crush/contact", 0)) {
    const char *args[3] = {"crush_contact", "all", "crush/contact"};
    modify->add_fix(3, const_cast<char **>(args));
  }
}

int FixBreakageTavares::setmask() {
  return FixConst::PRE_EXCHANGE | FixConst::PRE_FORCE | FixConst::END_OF_STEP;
}

// The fragments born in this step exist on their ranks now, ghosts included: their birth step
// reaches the ghosts before the forces (the contact model reads it for both spheres of a pair).
void FixBreakageTavares::pre_force(int) {
  if (born_at_ == update->ntimestep) birth_step_->do_forward_comm();
}

void FixBreakageTavares::init() {
  body_id_ = static_cast<FixPropertyAtom *>(
      modify->find_fix_property("crushBodyId", "property/atom", "scalar", 0, 0, style));
  birth_step_ = static_cast<FixPropertyAtom *>(
      modify->find_fix_property("crushBirthStep", "property/atom", "scalar", 0, 0, style));
  contact_ = static_cast<FixCrushContact *>(modify->find_fix_style_strict("crush/contact", 0));
  if (modify->n_fixes_style_strict("multisphere") != 1)
    fail("needs exactly one fix multisphere (fragments are multisphere bodies)");
  multisphere_ = static_cast<FixMultisphere *>(modify->find_fix_style_strict("multisphere", 0));
  if (comm->me == 0) {
    std::error_code ignored;
    std::filesystem::create_directories(out_dir_, ignored);
    crush::glue::add_run_ledger(out_dir_ + "/ledger.csv");  // status=complete once the input ended
  }
  refresh_tag_map();
}

long long FixBreakageTavares::add_feed(const Feed &feed) {
  const long long id =
      population_.feed(feed.shape, feed.density, feed.spheres, feed.atom_type, feed.pose, feed.clump);
  min_type_ = min_type_ ? std::min(min_type_, feed.atom_type) : feed.atom_type;
  max_type_ = std::max(max_type_, feed.atom_type);
  next_reneighbor = update->ntimestep + 1;
  return id;
}

// Multisphere body tag -> body id, from the atoms (a body's owner may hold none of its atoms).
void FixBreakageTavares::refresh_tag_map() {
  struct TagMessage {
    long long tag, id;
  };
  std::vector<TagMessage> local;
  const double *ids = body_id_->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i) {
    const int tag = multisphere_->belongs_to(i);
    if (ids[i] > 0.0 && tag >= 0) local.push_back({tag, std::llround(ids[i])});
  }
  id_of_tag_.clear();
  for (const TagMessage &m : gather_everywhere(local, world))
    id_of_tag_[static_cast<int>(m.tag)] = m.id;
}

void FixBreakageTavares::fill_per_atom() {
  const double *ids = body_id_ ? body_id_->vector_atom : nullptr;
  for (int i = 0; i < atom->nlocal; ++i) {
    for (int k = 0; k < kPerAtom; ++k) per_atom_[i][k] = 0.0;
    if (!ids || ids[i] <= 0.0) continue;
    const crush::tavares::Body *body = population_.find(std::llround(ids[i]));
    if (!body) continue;
    per_atom_[i][0] = ids[i];
    per_atom_[i][1] = body->generation;
    per_atom_[i][2] = body->size;
    per_atom_[i][3] = body->fracture_energy;
    per_atom_[i][4] = 1.0 - body->fracture_energy / body->initial_fracture_energy;
  }
}

// Per body: its spheres' contact energies summed, and the point of its largest normal force.
std::map<long long, crush::tavares::BodyContact> FixBreakageTavares::gather_contacts() {
  std::map<long long, crush::tavares::BodyContact> local;
  const double *ids = body_id_->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (ids[i] <= 0.0 || contact_->energy(i) <= 0.0) continue;
    crush::tavares::BodyContact &c = local[std::llround(ids[i])];
    c.energy += contact_->energy(i);
    if (contact_->largest_normal_force(i) > c.largest_force) {
      c.largest_force = contact_->largest_normal_force(i);
      c.point = Eigen::Vector3d(atom->x[i][0], atom->x[i][1], atom->x[i][2]);
    }
  }
  std::vector<ContactMessage> messages;
  for (const auto &[id, c] : local) {
    ContactMessage m{id, c.energy, c.largest_force, {}};
    copy3(c.point, m.point);
    messages.push_back(m);
  }
  std::map<long long, crush::tavares::BodyContact> merged;
  for (const ContactMessage &m : gather_everywhere(messages, world)) {
    crush::tavares::BodyContact &c = merged[m.id];
    c.energy += m.energy;
    if (m.force > c.largest_force) {
      c.largest_force = m.force;
      c.point = Eigen::Vector3d(m.point[0], m.point[1], m.point[2]);
    }
  }
  return merged;
}

// The geometry of the contacts of every sphere of these bodies (deepest point, normal toward the
// partner, overlap, loaded overlap, force), added to their contacts.
void FixBreakageTavares::gather_held_contacts(
    const std::vector<long long> &ids, std::map<long long, crush::tavares::BodyContact> &contacts) {
  const std::set<long long> wanted(ids.begin(), ids.end());
  std::vector<HeldMessage> held;
  const double *body_ids = body_id_->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (body_ids[i] <= 0.0 || !wanted.count(std::llround(body_ids[i]))) continue;
    for (int k = 0; k < contact_->contact_count(i); ++k) {
      const double *c = contact_->contact_slot(i, k);
      if (c[FixCrushContact::kForce] <= 0.0) continue;
      HeldMessage h{std::llround(body_ids[i]), {}, {}, c[FixCrushContact::kOverlap],
                    c[FixCrushContact::kLoaded], atom->radius[i], c[FixCrushContact::kForce],
                    c[FixCrushContact::kWall] != 0.0};
      for (int d = 0; d < 3; ++d) {
        h.normal[d] = c[d];
        h.point[d] = atom->x[i][d] + atom->radius[i] * c[d];
      }
      held.push_back(h);
    }
  }
  for (const HeldMessage &h : gather_everywhere(held, world)) {
    crush::tavares::HeldContact c;
    c.point = Eigen::Vector3d(h.point);
    c.normal = Eigen::Vector3d(h.normal);
    c.overlap = h.overlap;
    c.loaded_overlap = h.loaded_overlap;
    c.radius = h.radius;
    c.force = h.force;
    c.wall = h.wall != 0;
    contacts[h.id].held.push_back(c);
  }
}

// The requested bodies (all tracked bodies when ids is empty), as their owner ranks have them.
std::map<long long, FixBreakageTavares::OwnedBody> FixBreakageTavares::gather_bodies(
    const std::vector<long long> &ids) {
  const std::set<long long> wanted(ids.begin(), ids.end());
  const auto is_wanted = [&](long long id) { return wanted.empty() || wanted.count(id) > 0; };
  std::vector<BodyMessage> messages;
  const auto add = [&](long long id, int type, const crush::Pose &pose,
                       const crush::tavares::Motion &motion) {
    BodyMessage m{};
    m.id = id;
    m.type = type;
    copy3(pose.centre, m.centre);
    std::copy(pose.rotation.data(), pose.rotation.data() + 9, m.rotation);
    copy3(pose.velocity, m.velocity);
    copy3(pose.omega, m.omega);
    m.mass = motion.mass;
    copy3(motion.momentum, m.momentum);
    m.kinetic_energy = motion.kinetic_energy;
    messages.push_back(m);
  };
  Multisphere &data = multisphere_->data();
  for (int ibody = 0; ibody < data.n_body(); ++ibody) {
    const auto it = id_of_tag_.find(data.tag(ibody));
    if (it == id_of_tag_.end() || !is_wanted(it->second)) continue;
    const crush::Pose pose = crush::glue::body_pose(multisphere_, ibody);
    double angmom[3];
    data.angmom(angmom, ibody);
    crush::tavares::Motion motion;
    motion.mass = data.mass(ibody);
    motion.momentum = motion.mass * pose.velocity;
    motion.kinetic_energy = 0.5 * motion.mass * pose.velocity.squaredNorm() +
                            0.5 * pose.omega.dot(Eigen::Vector3d(angmom[0], angmom[1], angmom[2]));
    add(it->second, data.atomtype(ibody), pose, motion);
  }
  const double *body_ids = body_id_->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (body_ids[i] <= 0.0 || multisphere_->belongs_to(i) >= 0) continue;
    const long long id = std::llround(body_ids[i]);
    if (!is_wanted(id)) continue;
    crush::Pose pose;
    pose.centre = Eigen::Vector3d(atom->x[i][0], atom->x[i][1], atom->x[i][2]);
    pose.velocity = Eigen::Vector3d(atom->v[i][0], atom->v[i][1], atom->v[i][2]);
    pose.omega = Eigen::Vector3d(atom->omega[i][0], atom->omega[i][1], atom->omega[i][2]);
    crush::tavares::Motion motion;
    motion.mass = atom->rmass[i];
    motion.momentum = motion.mass * pose.velocity;
    const double inertia = 0.4 * motion.mass * atom->radius[i] * atom->radius[i];
    motion.kinetic_energy = 0.5 * motion.mass * pose.velocity.squaredNorm() +
                            0.5 * inertia * pose.omega.squaredNorm();
    add(id, atom->type[i], pose, motion);
  }
  std::vector<int> first_of_rank;
  const std::vector<BodyMessage> all = gather_everywhere(messages, world, &first_of_rank);
  std::map<long long, OwnedBody> bodies;
  int rank = 0;
  for (size_t k = 0; k < all.size(); ++k) {
    while (rank + 1 < comm->nprocs && static_cast<int>(k) >= first_of_rank[rank + 1]) ++rank;
    const BodyMessage &m = all[k];
    OwnedBody &owned = bodies[m.id];
    owned.rank = rank;
    owned.type = m.type;
    owned.pose.centre = Eigen::Vector3d(m.centre);
    owned.pose.rotation = Eigen::Map<const Eigen::Matrix3d>(m.rotation);
    owned.pose.velocity = Eigen::Vector3d(m.velocity);
    owned.pose.omega = Eigen::Vector3d(m.omega);
    owned.motion.mass = m.mass;
    owned.motion.momentum = Eigen::Vector3d(m.momentum);
    owned.motion.kinetic_energy = m.kinetic_energy;
  }
  return bodies;
}

// Sphere atoms of the fix group that are not yet tracked (fed by the deck's own insertion) become
// bodies. Ids follow the spheres' positions, so they do not depend on how many ranks run.
void FixBreakageTavares::adopt_plain_spheres() {
  std::vector<SphereMessage> local;
  double *ids = body_id_->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i)
    if (ids[i] == 0.0 && (atom->mask[i] & groupbit) && multisphere_->belongs_to(i) < 0)
      local.push_back({{atom->x[i][0], atom->x[i][1], atom->x[i][2]}, atom->radius[i],
                       atom->rmass[i], static_cast<long long>(atom->tag[i])});
  std::vector<SphereMessage> all = gather_everywhere(local, world);
  std::sort(all.begin(), all.end(), [](const SphereMessage &a, const SphereMessage &b) {
    return std::lexicographical_compare(a.x, a.x + 3, b.x, b.x + 3);
  });
  for (const SphereMessage &s : all) {
    const long long id = population_.adopt_sphere(s.radius, s.mass);
    const int local_index = atom->map(static_cast<int>(s.tag));
    if (local_index >= 0 && local_index < atom->nlocal) ids[local_index] = static_cast<double>(id);
  }
}

void FixBreakageTavares::setup(int) {
  adopt_plain_spheres();
  fill_per_atom();
}

// Bodies are created at the first step of a run, never during its setup: LIGGGHTS's setup of a
// newly defined fix multisphere resets the body of every atom present then.
void FixBreakageTavares::setup_pre_exchange() {
  if (population_.replacement_pending()) next_reneighbor = update->ntimestep + 1;
}

// Every neighbour build: bodies with an atom outside the box are taken out as lost, before
// LIGGGHTS drops their atoms; at the builds this fix asks for, broken bodies are replaced and the
// bodies chosen for retirement taken out.
void FixBreakageTavares::pre_exchange() {
  const Stopwatch watch{busy_seconds_};
  if (next_reneighbor == update->ntimestep) {
    next_reneighbor = -1;
    if (population_.replacement_pending()) replace_bodies();
    if (!retiring_.empty()) take_out(std::exchange(retiring_, {}), crush::tavares::Fate::retired);
  }
  take_out(bodies_outside_box(), crush::tavares::Fate::lost);
}

// Tracked bodies with an atom outside a non-periodic side of the box (the same list on every rank).
std::vector<long long> FixBreakageTavares::bodies_outside_box() {
  std::vector<long long> local;
  const double *body_ids = body_id_->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (body_ids[i] <= 0.0) continue;
    for (int k = 0; k < 3; ++k)
      if (!domain->periodicity[k] &&
          (atom->x[i][k] < domain->boxlo[k] || atom->x[i][k] >= domain->boxhi[k])) {
        local.push_back(std::llround(body_ids[i]));
        break;
      }
  }
  std::vector<long long> all = gather_everywhere(local, world);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

// Takes bodies out of the simulation into the ledger, with their pose and motion now (their
// energy leaves with them: compute_vector 8, 9).
void FixBreakageTavares::take_out(const std::vector<long long> &ids, crush::tavares::Fate fate) {
  if (ids.empty()) return;
  const auto owners = gather_bodies(ids);
  double mass = 0.0;
  for (const long long id : ids) {
    const auto owner = owners.find(id);
    if (owner == owners.end()) fail("body " + std::to_string(id) + " has no atoms to take out");
    try {
      population_.retire(id, fate, owner->second.pose, owner->second.motion);
    } catch (const std::exception &e) {
      fail(e.what());
    }
    mass += owner->second.motion.mass;
  }
  remove_atoms_of(ids);
  refresh_tag_map();
  if (comm->me != 0) return;
  char line[256];
  const bool lost = fate == crush::tavares::Fate::lost;
  std::snprintf(line, sizeof line,
                "breakage/tavares: step %lld: %zu bodies (%.4g g) %s, into the ledger as %s%s\n",
                static_cast<long long>(update->ntimestep), ids.size(), mass * 1e3,
                lost ? "left the box" : "retired (retire_below / retire_rest)",
                lost ? "lost" : "retired", lost ? " (their product stays counted)" : "");
  if (screen) fputs(line, screen);
  if (logfile) fputs(line, logfile);
}

// Chooses the bodies to retire (at most every retire_every seconds); they go at the next step.
void FixBreakageTavares::choose_retirements() {
  if (!retirement_.any() || clock_ < next_retire_check_) return;
  next_retire_check_ = clock_ + retire_every_;
  std::map<long long, crush::Pose> poses;
  for (const auto &[id, owned] : gather_bodies({})) poses[id] = owned.pose;
  retiring_ = population_.choose_retirements(poses, retirement_);
  if (!retiring_.empty()) next_reneighbor = update->ntimestep + 1;
}

void FixBreakageTavares::remove_atoms_of(const std::vector<long long> &ids) {
  const std::set<long long> doomed(ids.begin(), ids.end());
  const double *body_ids = body_id_->vector_atom;
  int i = 0;
  while (i < atom->nlocal) {
    if (body_ids[i] > 0.0 && doomed.count(std::llround(body_ids[i]))) {
      if (contact_) contact_->drop_contacts_of(i);  // its contacts' stored energy is lost
      atom->avec->copy(atom->nlocal - 1, i, 1);
      atom->nlocal--;
    } else {
      ++i;
    }
  }
  Multisphere &data = multisphere_->data();
  for (const long long id : ids)
    for (const auto &[tag, body] : id_of_tag_)
      if (body == id && data.map(tag) >= 0) data.remove_body(data.map(tag));
}

// Mass, momentum and kinetic energy of the new bodies of each parent, read back from LIGGGHTS.
std::map<long long, crush::tavares::Motion> FixBreakageTavares::motion_by_parent(
    const std::map<long long, long long> &parent_of_new) {
  std::vector<long long> ids;
  for (const auto &[id, parent] : parent_of_new) ids.push_back(id);
  std::map<long long, crush::tavares::Motion> motion;
  if (ids.empty()) return motion;
  for (const auto &[id, owned] : gather_bodies(ids)) motion[parent_of_new.at(id)] += owned.motion;
  return motion;
}

// Removes all broken parents of the step first, then creates every pending body (interleaving
// body removal and creation corrupts the multisphere body map).
void FixBreakageTavares::replace_bodies() {
  const std::vector<long long> parents = population_.parents_to_replace();
  std::map<long long, OwnedBody> owners;
  if (!parents.empty()) owners = gather_bodies(parents);
  std::map<long long, crush::Pose> parent_poses;
  for (const auto &[id, owned] : owners) parent_poses[id] = owned.pose;
  crush::tavares::ReplacementPlan plan;
  try {
    plan = population_.plan_replacement(parent_poses);
  } catch (const std::exception &e) {
    fail(e.what());
  }

  remove_atoms_of(plan.remove);
  std::map<long long, long long> parent_of_new;
  int handed_over = 0;  // fragments made by their parent's rank with their centre in another sub-domain
  for (const crush::tavares::NewBody &b : plan.create) {
    crush::glue::BodySpec spec;
    spec.spheres = b.spheres;
    spec.mass = b.mass;
    spec.density = b.density;
    spec.moments = b.moments;
    spec.pose = b.pose;
    spec.groupbit = groupbit;
    bool mine;
    if (b.parent) {
      const OwnedBody &parent = owners.at(b.parent);
      mine = parent.rank == comm->me;
      spec.atom_type = parent.type;
      parent_of_new[b.id] = b.parent;
    } else {
      spec.atom_type = b.atom_type;
      mine = domain->is_in_subdomain(const_cast<double *>(b.pose.centre.data()));
    }
    if (!mine) continue;
    if (b.parent && !domain->is_in_subdomain(const_cast<double *>(b.pose.centre.data()))) ++handed_over;
    const int first = crush::glue::create_body(lmp, spec);
    double *ids = body_id_->vector_atom, *born = birth_step_->vector_atom;
    // A fragment's last held_spheres spheres carry on its parent's contacts: they are loaded.
    const size_t fresh = b.spheres.size() - static_cast<size_t>(b.held_spheres);
    for (size_t k = 0; k < b.spheres.size(); ++k) {
      ids[first + k] = static_cast<double>(b.id);
      born[first + k] = b.parent && k < fresh ? static_cast<double>(update->ntimestep) : -1.0;
    }
  }
  // On every rank, for the collective forward communication in pre_force.
  if (std::any_of(plan.create.begin(), plan.create.end(), [](const crush::tavares::NewBody &b) { return b.parent; }))
    born_at_ = update->ntimestep;
  crush::glue::finalize_new_bodies(lmp, multisphere_);
  refresh_tag_map();
  report_handed_over(handed_over);

  std::map<long long, crush::tavares::Motion> before;
  for (const long long id : plan.remove)
    if (const auto it = owners.find(id); it != owners.end()) before[id] = it->second.motion;
  population_.replacement_done(update->ntimestep, before, motion_by_parent(parent_of_new));
}

// Says how many fragments of this step were created on their parent's rank with their centre in
// another rank's sub-domain: LIGGGHTS's exchange that follows hands them over in the same step.
void FixBreakageTavares::report_handed_over(int local) {
  int total = 0;
  MPI_Allreduce(&local, &total, 1, MPI_INT, MPI_SUM, world);
  if (total == 0 || comm->me != 0) return;
  char line[200];
  std::snprintf(line, sizeof line,
                "breakage/tavares: step %lld: %d fragments created across a rank boundary, handed to "
                "the rank of their centre\n",
                static_cast<long long>(update->ntimestep), total);
  if (screen) fputs(line, screen);
  if (logfile) fputs(line, logfile);
}

// The planes of the mesh triangles within reach of each breaking body (its farthest vertex from its
// centre of mass, plus the skin), facing the body's sphere nearest to each (its centre of mass may
// lie behind the wall: the polyhedron reaches where the spheres do not); every rank gets all.
std::map<long long, std::vector<crush::Plane>> FixBreakageTavares::walls_near(
    const std::map<long long, OwnedBody> &owners) {
  std::vector<WallMessage> local;
  for (const auto &[id, owner] : owners) {
    const crush::tavares::Body &body = population_.bodies().at(id);
    const double reach = body.shape.reach() + neighbor->skin;
    const Eigen::Vector3d &centre = owner.pose.centre;
    std::vector<Eigen::Vector3d> spheres;
    for (const crush::Sphere &s : body.clump) spheres.push_back(centre + owner.pose.rotation * s.centre);
    if (spheres.empty()) spheres.push_back(centre);
    for (int f = 0; f < modify->nfix; ++f) {
      auto *mesh = dynamic_cast<FixMeshSurface *>(modify->fix[f]);
      if (!mesh) continue;
      TriMesh *triangles = mesh->triMesh();
      for (int t = 0; t < triangles->sizeLocal(); ++t) {
        double node[3][3];
        for (int j = 0; j < 3; ++j) triangles->node(t, j, node[j]);
        const Eigen::Vector3d a(node[0]), b(node[1]), c(node[2]);
        if (crush::distance_to_triangle(centre, a, b, c) > reach) continue;
        Eigen::Vector3d n = (b - a).cross(c - a);
        if (!(n.norm() > 0.0)) continue;
        n.normalize();
        const Eigen::Vector3d *nearest = &spheres.front();
        for (const Eigen::Vector3d &x : spheres)
          if (crush::distance_to_triangle(x, a, b, c) < crush::distance_to_triangle(*nearest, a, b, c)) nearest = &x;
        if (n.dot(*nearest - a) < 0.0) n = -n;
        WallMessage w{id, {n.x(), n.y(), n.z()}, n.dot(a)};
        local.push_back(w);
      }
    }
  }
  std::map<long long, std::vector<crush::Plane>> walls;
  for (const WallMessage &w : gather_everywhere(local, world))
    walls[w.id].push_back({Eigen::Vector3d(w.normal), w.offset});
  return walls;
}

// The spheres of other bodies (tracked or not) within reach of each breaking body: its farthest
// vertex from its centre of mass plus the sphere's radius and a clearance. The fragments appear
// at the next step, so each neighbour sphere is grown by how far it may close on the body in two
// steps, 2·dt·(|v − v_body| + |ω_body|·reach). Spheres of the bodies that break in this step are
// left out (their fragments take their place, break_bodies). Every rank gets all.
std::map<long long, std::vector<crush::Sphere>> FixBreakageTavares::neighbours_near(
    const std::map<long long, OwnedBody> &owners) {
  std::vector<NeighbourMessage> local;
  const double *body_ids = body_id_->vector_atom;
  for (const auto &[id, owner] : owners) {
    const crush::tavares::Body &body = population_.bodies().at(id);
    const double reach = body.shape.reach();
    const Eigen::Vector3d &centre = owner.pose.centre;
    for (int i = 0; i < atom->nlocal; ++i) {
      if (body_ids[i] > 0.0 && owners.count(std::llround(body_ids[i]))) continue;
      const Eigen::Vector3d x(atom->x[i]), v(atom->v[i]);
      const double closing =
          2.0 * update->dt * ((v - owner.pose.velocity).norm() + owner.pose.omega.norm() * reach);
      const double radius = atom->radius[i] + closing;
      if ((x - centre).norm() > reach + radius) continue;
      NeighbourMessage m{id, {}, radius};
      copy3(x, m.centre);
      local.push_back(m);
    }
  }
  std::map<long long, std::vector<crush::Sphere>> neighbours;
  for (const NeighbourMessage &m : gather_everywhere(local, world))
    neighbours[m.id].push_back({Eigen::Vector3d(m.centre), m.radius});
  return neighbours;
}

void FixBreakageTavares::break_bodies(
    const std::vector<long long> &ids,
    const std::map<long long, crush::tavares::BodyContact> &contacts) {
  const auto owners = gather_bodies(ids);
  auto walls = walls_near(owners);
  auto neighbours = neighbours_near(owners);
  std::vector<crush::Sphere> born;  // spheres of the fragments of the bodies broken so far, space
  for (const long long id : ids) {
    const OwnedBody &owner = owners.at(id);
    crush::tavares::BodyContact contact = contacts.at(id);
    contact.walls = std::move(walls[id]);
    contact.neighbours = std::move(neighbours[id]);
    contact.neighbours.insert(contact.neighbours.end(), born.begin(), born.end());
    crush::tavares::BreakageReport report;
    try {
      report = population_.break_body(id, owner.pose, contact, update->ntimestep, clock_);
    } catch (const std::exception &e) {
      fail("body " + std::to_string(id) + " cannot break: " + e.what());
    }
    for (const crush::tavares::NewBody &b : population_.pending()) {
      if (b.parent != id) continue;
      if (contact_) contact_->expect_body(b.mass, b.density, owner.type);
      for (const crush::Sphere &s : b.spheres)
        born.push_back({b.in_space.centre + b.in_space.rotation * s.centre, s.radius});
    }
    if (comm->me != 0) continue;
    char line[256];
    std::snprintf(line, sizeof line,
                  "breakage/tavares: step %lld body %lld (generation %d, %.3g mm) broke at %.4g J/kg "
                  "(strength %.4g): t10 %.3g %%, %d fragments, %.3g g unresolved (%d cells without a body), "
                  "%d of %d contacts carried on\n",
                  static_cast<long long>(update->ntimestep), id, report.generation,
                  report.size * 1e3, report.energy, report.strength, report.t10,
                  report.fragments, report.fines_mass * 1e3, report.unsimulated,
                  report.carried_contacts, report.carried_contacts + report.dropped_contacts);
    if (screen) fputs(line, screen);
    if (logfile) fputs(line, logfile);
  }
  next_reneighbor = update->ntimestep + 1;
}

// The onsets of the loading cycles that began this step: each body's velocity and contacts now.
void FixBreakageTavares::note_onsets(const std::vector<long long> &ids,
                                     const std::map<long long, crush::tavares::BodyContact> &contacts) {
  for (const auto &[id, owned] : gather_bodies(ids))
    population_.note_onset(id, owned.pose.velocity, contacts.at(id), clock_);
}

void FixBreakageTavares::end_of_step() {
  const Stopwatch watch{busy_seconds_};
  clock_ += update->dt;
  if (neighbor->ago == 0) {  // atoms appear, vanish and move between ranks only then
    adopt_plain_spheres();
    fill_per_atom();
  }
  if (!contact_ || population_.bodies().empty()) return;
  auto contacts = gather_contacts();
  const int damaged_before = population_.damage_events();
  const auto cycles = population_.follow_cycles(contacts, update->ntimestep, clock_, breakage_);
  if (population_.damage_events() != damaged_before) fill_per_atom();  // damage in the dumps
  std::vector<long long> touched = cycles.started;
  touched.insert(touched.end(), cycles.breaking.begin(), cycles.breaking.end());
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  if (!touched.empty()) gather_held_contacts(touched, contacts);
  if (!cycles.started.empty()) note_onsets(cycles.started, contacts);
  if (!cycles.breaking.empty()) break_bodies(cycles.breaking, contacts);
  choose_retirements();
  if (ledger_every_ > 0 && update->ntimestep % ledger_every_ == 0) write_outputs();
}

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
  const auto owned = gather_bodies({});
  if (comm->me != 0) return;
  std::map<long long, crush::Pose> poses;
  for (const auto &[id, body] : owned) poses[id] = body.pose;
  try {
    crush::write_ledger(out_dir_ + "/ledger.csv", population_.ledger(poses, clock_, labels));
    crush::write_shapes(out_dir_ + "/shapes.csv", population_.shapes());
    crush::write_events(out_dir_ + "/events.csv", population_.events());
  } catch (const std::exception &e) {
    error->one(FLERR, (std::string("fix breakage/tavares: ") + e.what()).c_str());
  }
}

double FixBreakageTavares::compute_vector(int n) {
  switch (n) {
    case 0: return static_cast<double>(population_.bodies().size());
    case 1: return population_.breakage_events();
    case 2: return population_.damage_events();
    case 3: return population_.fines_mass();
    case 4: return population_.total_mass();
    case 5: return population_.largest_momentum_error();
    case 6: return population_.largest_energy_gain();
    case 7: return population_.fines_kinetic_energy() + population_.departed_kinetic_energy();
    case 8: return population_.fines_moment().z() + population_.departed_moment().z();
    case 9: return mass_moment_z();
    case 10: return population_.count(crush::tavares::Fate::simulated);
    case 11: return population_.count(crush::tavares::Fate::retired);
    case 12: return population_.count(crush::tavares::Fate::lost);
    default: {
      double slowest = 0.0;
      MPI_Allreduce(&busy_seconds_, &slowest, 1, MPI_DOUBLE, MPI_MAX, world);
      return slowest;
    }
  }
}

// Σ m·z of the simulated mass: multisphere bodies at their centre of mass with their own mass (a
// sphere of a body carries the body's mass in rmass), other atoms with theirs.
double FixBreakageTavares::mass_moment_z() {
  double local = 0.0;
  Multisphere &data = multisphere_->data();
  for (int ibody = 0; ibody < data.n_body(); ++ibody) {
    double centre[3];
    data.xcm(centre, ibody);
    local += data.mass(ibody) * centre[2];
  }
  for (int i = 0; i < atom->nlocal; ++i)
    if (multisphere_->belongs_to(i) < 0) local += atom->rmass[i] * atom->x[i][2];
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, world);
  return global;
}

// Restart record: count, then the fix's own values, then the population's state.
namespace {
constexpr double kRestartVersion = 2.0;
constexpr size_t kFixValues = 4;  // version, min_type, max_type, clock
}  // namespace

void FixBreakageTavares::write_restart(FILE *fp) {
  if (comm->me != 0) return;
  std::vector<double> state = {kRestartVersion, static_cast<double>(min_type_),
                               static_cast<double>(max_type_), clock_};
  const std::vector<double> population = population_.serialise();
  state.insert(state.end(), population.begin(), population.end());
  crush::glue::write_counted_record(fp, state);
}

void FixBreakageTavares::restart(char *buf) {
  const auto [s, count] = crush::glue::read_counted_record(buf);
  if (count < kFixValues || s[0] != kRestartVersion)
    fail("the restart file holds a breakage state of another version; rerun from the start");
  min_type_ = static_cast<int>(std::llround(s[1]));
  max_type_ = static_cast<int>(std::llround(s[2]));
  clock_ = s[3];
  try {
    population_.restore(std::vector<double>(s + kFixValues, s + count));
  } catch (const std::exception &e) {
    fail(e.what());
  }
  if (population_.replacement_pending()) next_reneighbor = update->ntimestep + 1;
}

}  // namespace LAMMPS_NS
