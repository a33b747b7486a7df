#include "liggghts/fix_crush_contact.h"

#include <mpi.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "pair.h"
#include "memory.h"
#include "modify.h"
#include "fix_multisphere.h"
#include "multisphere.h"
#include "neighbor.h"
#include "update.h"

#include "model/arguments.h"
#include "model/contact_law.h"
#include "model/verlet_offset.h"
#include "model/text.h"

namespace LAMMPS_NS {

namespace {

FixCrushContact::DtAction dt_action_of(const std::string &word) {
  if (word == "warn") return FixCrushContact::DtAction::warn;
  if (word == "error") return FixCrushContact::DtAction::error;
  if (word == "none") return FixCrushContact::DtAction::none;
  if (word == "adapt") return FixCrushContact::DtAction::adapt;
  return FixCrushContact::DtAction::follow;
}

}  // namespace

FixCrushContact::FixCrushContact(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), follower_(lmp, {}), wall_trim_(lmp) {
  try {
    read_arguments(std::vector<std::string>(arg + 3, arg + narg));
  } catch (const std::invalid_argument &e) {
    error->all(FLERR, (std::string("fix crush/contact: ") + e.what()).c_str());
  }
  if (dt_fraction_ > 0.2) {
    char message[256];
    std::snprintf(message, sizeof message,
                  "fix crush/contact: dt_fraction %g is above 0.2: the stiffest unloading "
                  "(restitution 0.1) spans fewer than 4 steps, and rebounds depend on the step",
                  dt_fraction_);
    error->warning(FLERR, message);
  }
  follower_ = crush::glue::ContactFollowingStep(lmp, {dt_fraction_, travel_, 2.0});
  if (dt_action_ == DtAction::follow) force_reneighbor = 1;  // asks for builds (follow_contacts)
  peratom_flag = 1;
  size_peratom_cols = 2;
  peratom_freq = 1;
  vector_flag = 1;
  size_vector = 15;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  for (int i = 0; i < atom->nmax; ++i) {
    contact_[i][0] = contact_[i][1] = 0.0;
    contacts_[i][0] = 0.0;
    for (int k = 0; k < kHeld; ++k) held_[i][k] = 0.0;
  }
}

void FixCrushContact::read_arguments(const std::vector<std::string> &words) {
  using namespace crush::args;
  for (KeywordArgs a(words); !a.done();) {
    if (a.keyword() == "dt_fraction") {
      dt_fraction_ = real(a.keyword(), a.value(), Range{0.0, 1.0, true, false});
    } else if (a.keyword() == "dt_action") {
      dt_action_ = dt_action_of(
          choice(a.keyword(), a.value(), {"warn", "error", "none", "adapt", "follow"}));
    } else if (a.keyword() == "travel") {
      travel_ = real(a.keyword(), a.value(), Range{0.0, 1.0, true, false});
    } else if (a.keyword() == "dt_ceiling") {
      dt_ceiling_ = real(a.keyword(), a.value(), Range::between(1.0, 64.0));
    } else {
      throw std::invalid_argument(
          unknown_keyword(a.keyword(), {"dt_fraction", "dt_action", "travel", "dt_ceiling"}));
    }
    a.next(1);
  }
  if (dt_ceiling_ > 1.0 && dt_action_ != DtAction::follow)
    throw std::invalid_argument("dt_ceiling " + crush::number_text(dt_ceiling_, 6) +
                                " needs dt_action follow (the other actions never go above the deck's timestep)");
}

FixCrushContact::~FixCrushContact() {
  atom->delete_callback(id, 0);
  memory->destroy(contact_);
  memory->destroy(contacts_);
  memory->destroy(held_);
}

int FixCrushContact::setmask() {
  return FixConst::PRE_FORCE | FixConst::POST_FORCE | FixConst::FINAL_INTEGRATE | FixConst::END_OF_STEP |
         FixConst::POST_INTEGRATE;
}

// Around the mesh walls' force pass (they come after this fix in the post_force order).
void FixCrushContact::post_force(int) {
  wall_trim_.trim();
  verlet_step_ = -1;  // new forces: the offset is summed again when next asked for
}
void FixCrushContact::final_integrate() { wall_trim_.restore(); }

// The first half of the velocity update has applied the contact forces of the last force pass:
// their work on the bodies at the velocities now (docs/model.md §8).
void FixCrushContact::post_integrate() {
  step_dt_ = update->dt;  // the step whose velocity update the offset of f_ID[15] belongs to
  const double half_dt = 0.5 * update->dt;
  double **v = atom->v, **omega = atom->omega;
  for (int i = 0; i < atom->nlocal; ++i) {
    double *h = held_[i];
    double normal = 0.0, tangential = 0.0;
    for (int k = 0; k < 3; ++k) {
      normal += h[2 + k] * v[i][k];
      tangential += h[5 + k] * v[i][k] + h[8 + k] * omega[i][k];
    }
    h[13] = -half_dt * (normal - h[11]);
    h[14] = -half_dt * (tangential - h[12]);
    budget_[0] += h[13];
    budget_[1] += h[14];
    wall_trapezoid_ += half_dt * (h[11] + h[12]);
  }
}

void FixCrushContact::init() {
  // One contact tally and timestep control per run: a second one would count every contact twice.
  for (int i = 0; i < modify->nfix; ++i)
    if (modify->fix[i] != this && !std::strcmp(modify->fix[i]->style, "crush/contact"))
      error->all(FLERR, (std::string("fix crush/contact: fixes ") + id + " and " + modify->fix[i]->id +
                         " are both crush/contact; allowed is one per run (fix breakage/tavares defined before "
                         "any crush/contact creates crush_contact: define yours before it, or with ID crush_contact)")
                            .c_str());
  if (!atom->rmass_flag || !atom->density_flag)
    error->all(FLERR, "fix crush/contact needs per-atom mass and density (atom_style sphere or granular)");
  if (update->dt != adapted_dt_) deck_dt_ = update->dt;  // a timestep command since we last set it
  if (update->dt != judged_dt_) lightest_mass_ = -1.0;    // judge the new timestep at setup
  wall_trim_.init();
  if (dt_action_ == DtAction::follow) follower_.init("fix crush/contact");
  multisphere_ = static_cast<FixMultisphere *>(modify->find_fix_style("multisphere", 0));
}

// Per-step values (per atom and the stored energy now) start from zero in every force pass.
void FixCrushContact::clear_step() {
  for (int i = 0; i < atom->nlocal; ++i) {
    contact_[i][0] = contact_[i][1] = 0.0;
    contacts_[i][0] = 0.0;
    for (int k = 0; k < kHeld; ++k) held_[i][k] = 0.0;
  }
  elastic_[0] = elastic_[1] = 0.0;
}

void FixCrushContact::setup_pre_force(int) {
  verlet_step_ = -1;
  clear_step();
  check_timestep(false);  // reports at the first run, after a timestep command, or a new lightest body
  if (dt_action_ == DtAction::follow) follower_.neighbours_built();
}

void FixCrushContact::pre_force(int) {
  clear_step();
  // Bodies appear and disappear only when neighbour lists are rebuilt.
  if (neighbor->ago != 0) return;
  check_timestep(false);
  if (dt_action_ == DtAction::follow) follower_.neighbours_built();
}

// dt_action follow: the step of the next step from this step's contacts and the free atoms' gaps,
// at most dt_ceiling times the deck's dt, rounded down to that ceiling times a power of 2^(1/4), so
// that it changes only when a contact begins or ends (every change resets the integrators' step
// factors).
void FixCrushContact::follow_contacts() {
  std::vector<char> in_contact(atom->nlocal);
  for (int i = 0; i < atom->nlocal; ++i) in_contact[i] = contacts_[i][0] > 0.0;
  bool rebuild = false;
  const double ceiling = dt_ceiling_ * (deck_dt_ > 0.0 ? deck_dt_ : update->dt);
  const double step = follower_.next_step(ceiling, in_contact, rebuild);
  const double level = std::ceil(4.0 * std::log2(ceiling / step) - 1e-9);
  apply_timestep(level > 0.0 ? ceiling * std::exp2(-0.25 * level) : ceiling);
  if (rebuild) next_reneighbor = update->ntimestep + 1;
}

double FixCrushContact::lightest_body(double &density, int &type) const {
  double lightest[2] = {INFINITY, 0.0};
  int lightest_type = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->rmass[i] < lightest[0]) {
      lightest[0] = atom->rmass[i];
      lightest[1] = atom->density[i];
      lightest_type = atom->type[i];
    }
  struct {
    double mass;
    int rank;
  } mine{lightest[0], comm->me}, global{};
  MPI_Allreduce(&mine, &global, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  double payload[2] = {lightest[1], static_cast<double>(lightest_type)};
  MPI_Bcast(payload, 2, MPI_DOUBLE, global.rank, world);
  density = payload[0];
  type = static_cast<int>(payload[1]);
  return global.mass;
}

// t_c = 2·√(m/K_nu) for the lightest body (mass m, size L from m and its density) against a rigid
// partner: K_nl = E·L·softening, K_nu = K_nl/e², e the smallest restitution of its type.
void FixCrushContact::check_timestep(bool force_report) {
  double density = 0.0;
  int type = 0;
  const double mass = lightest_body(density, type);
  if (!std::isfinite(mass) || mass <= 0.0) return;
  if (!force_report && mass == lightest_mass_) return;
  lightest_mass_ = mass;
  judge_timestep(mass, density, type, false);
}

void FixCrushContact::expect_body(double mass, double density, int type) {
  if (lightest_mass_ > 0.0 && mass >= lightest_mass_) return;
  lightest_mass_ = mass;
  judge_timestep(mass, density, type, true);
}

void FixCrushContact::judge_timestep(double mass, double density, int type, bool at_once) {
  const auto table = crush::glue::CriticalTimeTable::read(lmp, style);
  if (!table.found) return;  // not a hysteretic/linear deck: nothing to check
  const double size = crush::contact::body_size(mass, density);
  critical_time_ = table.critical_time(mass, size, type);
  double dt = update->dt;
  if (dt_action_ == DtAction::adapt) {
    dt = std::min(deck_dt_ > 0.0 ? deck_dt_ : update->dt, dt_fraction_ * critical_time_);
    if (at_once) apply_timestep(dt);
    else if (dt != update->dt) pending_dt_ = dt;
  } else if (dt_action_ == DtAction::follow && at_once) {  // a fragment born in its contact
    dt = std::min(update->dt, dt_fraction_ * critical_time_);
    apply_timestep(dt);
  }
  const double ratio = dt / critical_time_;
  judged_dt_ = dt;

  if (comm->me == 0) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "crush/contact: lightest body m = %g kg, L = %g m: critical time 2*sqrt(m/K_nu) = "
                  "%g s, dt/t_c = %g (allowed %g)%s\n",
                  mass, size, critical_time_, ratio, dt_fraction_,
                  dt_action_ == DtAction::adapt    ? ", timestep adapted"
                  : dt_action_ == DtAction::follow ? ", timestep follows the contacts"
                                                   : "");
    if (screen) fputs(line, screen);
    if (logfile) fputs(line, logfile);
  }
  if (ratio > dt_fraction_ * (1.0 + 1e-12) &&
      (dt_action_ == DtAction::warn || dt_action_ == DtAction::error)) {
    char message[256];
    std::snprintf(message, sizeof message,
                  "fix crush/contact: timestep %g s is %g of the critical time %g s, above dt_fraction %g",
                  update->dt, ratio, critical_time_, dt_fraction_);
    if (dt_action_ == DtAction::error) error->all(FLERR, message);
    error->warning(FLERR, message);
  }
}

void FixCrushContact::end_of_step() {
  if (dt_action_ == DtAction::follow) follow_contacts();
  if (pending_dt_ > 0.0) apply_timestep(pending_dt_);
  pending_dt_ = -1.0;
}

// Like fix dt/reset: the clock, the pair style and every fix take the new timestep; fix
// multisphere keeps its timestep factors from init(), which only checks and recomputes them.
void FixCrushContact::apply_timestep(double dt) {
  if (dt == update->dt) return;
  update->update_time();
  update->dt = dt;
  adapted_dt_ = dt;
  if (force->pair) force->pair->reset_dt();
  for (int i = 0; i < modify->nfix; ++i) {
    modify->fix[i]->reset_dt();
    if (std::strcmp(modify->fix[i]->style, "multisphere") == 0) modify->fix[i]->init();
  }
}

double FixCrushContact::compute_vector(int n) {
  if (n == 14) {  // asked for by several outputs of a step: summed once a step
    if (verlet_step_ != update->ntimestep) {
      const double local = verlet_offset();
      MPI_Allreduce(&local, &verlet_total_, 1, MPI_DOUBLE, MPI_SUM, world);
      verlet_step_ = update->ntimestep;
    }
    return verlet_total_;
  }
  if (n == 2) return critical_time_;
  if (n == 3) return critical_time_ > 0.0 ? update->dt / critical_time_ : 0.0;
  if (n == 12 || n == 13) {
    const double local = n == 12 ? birth_contacts_ : largest_birth_overlap_;
    double total = 0.0;
    MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, n == 12 ? MPI_SUM : MPI_MAX, world);
    return total;
  }
  if (n == 11) {
    double total = 0.0;
    MPI_Allreduce(&wall_trapezoid_, &total, 1, MPI_DOUBLE, MPI_SUM, world);
    return total;
  }
  if (n >= 5) {
    const double *b = budget_;
    const double local[8] = {elastic_[0], elastic_[1], b[0], b[1], b[2], b[3], b[4], b[5]};
    double g[8];
    MPI_Allreduce(local, g, 8, MPI_DOUBLE, MPI_SUM, world);
    const double elastic_n = g[0], elastic_t = g[1], work_n = g[2], work_t = g[3];
    const double created_n = g[4], created_t = g[5], lost_n = g[6], lost_t = g[7];
    switch (n) {
      case 5: return elastic_n + elastic_t;
      case 6: return work_n + created_n - lost_n - elastic_n;
      case 7: return work_t + created_t - lost_t - elastic_t;
      case 8: return created_n + created_t;
      case 9: return lost_n + lost_t;
      default: return work_n + work_t;
    }
  }
  double local = n == 4 ? wall_work_ : 0.0;
  if (n < 2)
    for (int i = 0; i < atom->nlocal; ++i)
      local = n == 0 ? std::max(local, contact_[i][1]) : local + contact_[i][0];
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, n == 0 ? MPI_MAX : MPI_SUM, world);
  return global;
}

// This rank's share of velocity Verlet's offset of the kinetic energy at this full step (docs/model.md
// §8.1): dt²/8·(|F|²/m + T·I⁻¹·T) of every body under the force and torque its last half update
// applied, multisphere bodies from their total force and torque (summed in fix multisphere's final
// integrate, kept until the next force pass), other spheres from their own (nve/sphere: I = 0.4·m·r²).
double FixCrushContact::verlet_offset() const {
  const double dt = step_dt_ > 0.0 ? step_dt_ : update->dt;
  double local = 0.0;
  if (multisphere_) {
    Multisphere &data = multisphere_->data();
    CustomValueTracker &prop = data.prop();
    double **force = prop.getElementProperty<VectorContainer<double, 3>>("fcm")->begin();
    double **torque = prop.getElementProperty<VectorContainer<double, 3>>("torque")->begin();
    double **inertia = prop.getElementProperty<VectorContainer<double, 3>>("inertia")->begin();
    double **axes[3] = {prop.getElementProperty<VectorContainer<double, 3>>("ex_space")->begin(),
                        prop.getElementProperty<VectorContainer<double, 3>>("ey_space")->begin(),
                        prop.getElementProperty<VectorContainer<double, 3>>("ez_space")->begin()};
    for (int ibody = 0; ibody < data.n_body(); ++ibody) {
      double principal[3];
      for (int k = 0; k < 3; ++k) {
        const double *e = axes[k][ibody];
        principal[k] = torque[ibody][0] * e[0] + torque[ibody][1] * e[1] + torque[ibody][2] * e[2];
      }
      local += crush::contact::verlet_offset_translation(dt, force[ibody], data.mass(ibody)) +
               crush::contact::verlet_offset_rotation(dt, principal, inertia[ibody]);
    }
  }
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (multisphere_ && multisphere_->belongs_to(i) >= 0) continue;
    const double m = atom->rmass[i], r = atom->radius ? atom->radius[i] : 0.0;
    const double moment = 0.4 * m * r * r, inertia[3] = {moment, moment, moment};
    local += crush::contact::verlet_offset_translation(dt, f[i], m);
    if (torque) local += crush::contact::verlet_offset_rotation(dt, torque[i], inertia);
  }
  return local;
}

void FixCrushContact::grow_arrays(int nmax) {
  memory->grow(contact_, nmax, 2, "crush/contact:contact");
  memory->grow(contacts_, nmax, 1 + kContactSlots * kSlotSize, "crush/contact:contacts");
  memory->grow(held_, nmax, kHeld, "crush/contact:held");
  array_atom = contact_;
}

void FixCrushContact::copy_arrays(int i, int j, int) {
  contact_[j][0] = contact_[i][0];
  contact_[j][1] = contact_[i][1];
  for (int k = 0; k < 1 + kContactSlots * kSlotSize; ++k) contacts_[j][k] = contacts_[i][k];
  for (int k = 0; k < kHeld; ++k) held_[j][k] = held_[i][k];
}

// Restart record: the wall work and the cumulative budget terms (work, created, lost: normal and
// tangential) summed over the ranks, written by rank 0; read back by rank 0 alone, so that the sum
// over the ranks of any run that reads it is the same. Then the deck's timestep and the last one
// this fix set, so that a resumed run adapts below the same ceiling.
void FixCrushContact::write_restart(FILE *fp) {
  const double local[8] = {wall_work_, budget_[0], budget_[1], budget_[2],
                           budget_[3], budget_[4], budget_[5], wall_trapezoid_};
  double total[kRestartValues];
  MPI_Allreduce(local, total, 8, MPI_DOUBLE, MPI_SUM, world);
  total[8] = deck_dt_;
  total[9] = adapted_dt_;
  if (comm->me != 0) return;
  const int bytes = sizeof total;
  fwrite(&bytes, sizeof(int), 1, fp);
  fwrite(total, sizeof(double), kRestartValues, fp);
}

void FixCrushContact::restart(char *buf) {
  double total[kRestartValues];
  std::memcpy(total, buf, sizeof total);
  const bool mine = comm->me == 0;
  wall_work_ = mine ? total[0] : 0.0;
  for (int k = 0; k < 6; ++k) budget_[k] = mine ? total[k + 1] : 0.0;
  wall_trapezoid_ = mine ? total[7] : 0.0;
  deck_dt_ = total[8];
  adapted_dt_ = total[9];
}

double FixCrushContact::memory_usage() {
  return (3.0 + kContactSlots * kSlotSize + kHeld) * atom->nmax * sizeof(double);
}

}  // namespace LAMMPS_NS
