// fix crush/contact: what the hysteretic/linear contacts deliver to each sphere in this step, and
// the timestep check of the contact model.
//
//   fix ID group crush/contact [dt_fraction F] [dt_action warn|error|none|adapt|follow] [travel T]
//
// Per atom (f_ID[1], f_ID[2]): the elastic contact energy ½(F_n² + |F_t|²)/K_i' summed over the
// sphere's contacts (J, docs/model.md §2.4) and its largest normal contact force (N). Zeroed before
// the forces of every step; pairs add to their owned atoms only, so a pair with a ghost partner counts
// once. Global vector (f_ID[1..5]): largest normal contact force, total contact energy, critical
// time t_c = 2·√(m/K_nu) of the lightest body against a rigid partner, dt/t_c, and the work the
// walls have done on the atoms since the fix was defined, Σ dt·F·v_wall over the wall contacts of
// every step (J; F the contact force on the sphere, v_wall the wall's velocity at the contact: a
// moving mesh's node velocity or its surface velocity; static walls do none; kept in restart files:
// a fix of the same ID read after read_restart goes on from the sum).
// Energy budget of the contacts (docs/model.md §8), global vector f_ID[6..12] (J; every contact
// counted once, wall contacts times their area ratio):
//   6  elastic energy stored in the contacts now, Σ F_n²/(2K_nu) + |F_t|²/(2K_t) (recoverable)
//   7  dissipated by the normal hysteresis since the fix was defined, W_n + C_n − L_n − E_n
//   8  dissipated by friction, W_t + C_t − L_t − E_t
//   9  created: stored energy of contacts that began already overlapping (C = C_n + C_t; a fragment
//      placed in its parent's contact by fix breakage/tavares)
//  10  lost: stored energy of the contacts of removed atoms, with the work their forces did in the
//      half update before the removal (L = L_n + L_t; broken bodies)
//  11  work the contact forces took out of the bodies' motion, W = W_n + W_t, as the velocity-Verlet
//      update applies them: each step's force acts in the second half of its step's update and the
//      first half of the next one, so W = Σ_steps −½·dt·F·(v_rel now + v_rel half a step later)
//      (F the contact force on a body, v_rel its velocity at the contact relative to the partner)
//  12  the walls' work the same way, Σ ½·dt·F·v_wall in the step of the force and again in the next
//      step's first half update (with the wall velocity of the force's step); f_ID[5] is the plain
//      sum Σ dt·F·v_wall, ahead of it by the half step still to come
// so that W + C − L = E + D_n + D_t at every step; the net energy breakage took out of the contacts
// is L − C.
// Birth overlaps (docs/model.md §3.6), f_ID[13..14]: contacts that a fragment sphere had at its
// birth without carrying on a contact of its parent, counted in this run so far (they carry no
// force at their birth overlap, so they create no energy), and the largest birth overlap relative
// to the sphere's radius. f_ID[15]: velocity Verlet's offset of the bodies' kinetic energy at this
// full step, Σ dt²/8·(|F|²/m + T·I⁻¹·T) (J, docs/model.md §8.1): not energy, taken off the kinetic
// energy in the budget. Cumulative terms are kept in restart files with the wall work, and so are the deck's
// timestep and the last one the fix set (a resumed run adapts below the same ceiling).
// t_c is computed at setup and whenever the lightest body changes; dt above dt_fraction·t_c warns
// (or stops).
// dt_action adapt sets the timestep to min(dt of the deck, dt_fraction·t_c) instead, at once when
// fix breakage/tavares announces a lighter fragment (before it exists) and at the end of the step
// otherwise (pair, fixes and fix multisphere take the new timestep).
// dt_action follow sets it at the end of every step from the bodies in contact or about to be
// (crush::glue::ContactFollowingStep): dt_fraction of their own critical time, and for bodies in
// free flight only what keeps them clear of contact for two steps and their displacement per step
// below `travel` (default 0.1) of their radius; never above the deck's dt. A lighter fragment
// announced by fix breakage/tavares lowers the step at once, as with adapt. Mesh walls only.
// dt_fraction above 0.2 warns: the stiffest unloading then spans fewer than four steps.
// Defined before the mesh walls (as the shared decks do), the fix also takes the meshes no atom
// is listed near out of their force pass for the step (crush::glue::WallMeshTrim: the same forces
// to the bit, without a visit to each of their triangles).
#ifndef CRUSH_LIGGGHTS_FIX_CRUSH_CONTACT_H
#define CRUSH_LIGGGHTS_FIX_CRUSH_CONTACT_H

#include <algorithm>
#include <string>
#include <vector>

#include "fix.h"

#include "liggghts/contact_following_step.h"
#include "liggghts/wall_mesh_trim.h"

namespace LAMMPS_NS {

class FixCrushContact : public Fix {
 public:
  FixCrushContact(LAMMPS *lmp, int narg, char **arg);
  ~FixCrushContact() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int vflag) override;
  void post_integrate() override;
  void post_force(int vflag) override;
  void final_integrate() override;
  void end_of_step() override;
  void pre_force(int vflag) override;
  double compute_vector(int n) override;
  void grow_arrays(int nmax) override;
  void copy_arrays(int i, int j, int delflag) override;
  double memory_usage() override;
  void write_restart(FILE *fp) override;
  void restart(char *buf) override;

  // Called by crush::glue::ContactEnergyTally for an owned atom i in contact: its share of the
  // contact energy, the normal force, the unit normal from the sphere toward its partner, the
  // overlap and the loaded overlap (at which a fresh contact carries this force; m). The geometry
  // of its kContactSlots contacts with the largest forces is kept.
  void tally(int i, double energy, double normal_force, const double toward_partner[3],
             double overlap, double loaded_overlap, bool wall) {
    contact_[i][0] += energy;
    contact_[i][1] = std::max(contact_[i][1], normal_force);
    double *slots = contacts_[i];
    int n = static_cast<int>(slots[0]), at = n;
    if (n == kContactSlots) {  // full: replace the weakest if this one is stronger
      at = 0;
      for (int k = 1; k < n; ++k)
        if (slot(slots, k)[kForce] < slot(slots, at)[kForce]) at = k;
      if (slot(slots, at)[kForce] >= normal_force) return;
    } else {
      slots[0] = n + 1;
    }
    double *s = slot(slots, at);
    for (int k = 0; k < 3; ++k) s[k] = toward_partner[k];
    s[kOverlap] = overlap;
    s[kLoaded] = loaded_overlap;
    s[kForce] = normal_force;
    s[kWall] = wall ? 1.0 : 0.0;
  }
  // Called by crush::glue::ContactEnergyTally for a wall contact of a time step (not at setup):
  // F·v_wall·dt.
  void add_wall_work(double work) { wall_work_ += work; }
  // Called by crush::glue::ContactEnergyTally for a wall contact of a time step: ½·dt·F·v_wall, the
  // second half of the step's trapezoidal wall work (the first half comes in post_integrate).
  void add_wall_half_step(double work) { wall_trapezoid_ += work; }
  // Called by crush::glue::ContactEnergyTally for every contact (weight ½ for a pair with a ghost,
  // which two ranks compute): the elastic energy stored now (normal, tangential), the work the
  // contact's force of this step takes out of the relative motion in the second half of the velocity
  // update, −½·dt·F·v_rel (0 in setup passes), and whether the contact was created overlapping.
  void add_budget(double weight, double elastic_n, double elastic_t, double work_n, double work_t,
                  bool created) {
    elastic_[0] += weight * elastic_n;
    elastic_[1] += weight * elastic_t;
    budget_[0] += weight * work_n;
    budget_[1] += weight * work_t;
    if (created) {
      budget_[2] += weight * elastic_n;
      budget_[3] += weight * elastic_t;
    }
  }
  // Called by crush::glue::ContactEnergyTally for a contact created overlapping by a fragment's
  // birth (docs/model.md §3.6; its force starts from zero there): its birth overlap / the radius
  // of sphere i. Counted (weight as in add_budget) and the largest kept.
  void add_birth(double weight, double relative_overlap) {
    birth_contacts_ += weight;
    largest_birth_overlap_ = std::max(largest_birth_overlap_, relative_overlap);
  }
  // Called by crush::glue::ContactEnergyTally for an owned atom in contact: the whole stored
  // energy of the contact (normal, tangential), the contact's normal and tangential force and its
  // torque on the atom, and the wall's velocity at the contact (null for a pair). The first half
  // of the next velocity update applies these forces (post_integrate books their work).
  void hold(int i, double elastic_n, double elastic_t, const double normal_force[3],
            const double tangential_force[3], const double torque[3], const double *wall_velocity) {
    double *h = held_[i];
    h[0] += elastic_n;
    h[1] += elastic_t;
    for (int k = 0; k < 3; ++k) {
      h[2 + k] += normal_force[k];
      h[5 + k] += tangential_force[k];
      h[8 + k] += torque[k];
    }
    if (wall_velocity) {
      const double *v = wall_velocity;
      h[11] += normal_force[0] * v[0] + normal_force[1] * v[1] + normal_force[2] * v[2];
      h[12] += tangential_force[0] * v[0] + tangential_force[1] * v[1] + tangential_force[2] * v[2];
    }
  }
  // fix breakage/tavares removes owned atom i (a broken body), after the first half of the
  // velocity update of the step: its contacts vanish with their stored energy and the work they
  // did in that half update. Books both as lost (each contact once per removed atom: a contact
  // between two atoms removed in the same step counts twice).
  void drop_contacts_of(int i) {
    double *h = held_[i];
    budget_[4] += h[0] + h[13];
    budget_[5] += h[1] + h[14];
    for (int k = 0; k < kHeld; ++k) h[k] = 0.0;
  }
  double energy(int i) const { return contact_[i][0]; }
  double largest_normal_force(int i) const { return contact_[i][1]; }
  // The contacts of atom i in this step (at most kContactSlots, those with the largest forces):
  // each the unit normal toward the partner (0..2), overlap, loaded overlap, normal force and
  // whether the partner is a wall (1) or a sphere (0).
  static constexpr int kContactSlots = 4, kOverlap = 3, kLoaded = 4, kForce = 5, kWall = 6,
                       kSlotSize = 7;
  int contact_count(int i) const { return static_cast<int>(contacts_[i][0]); }
  const double *contact_slot(int i, int k) const { return contacts_[i] + 1 + kSlotSize * k; }

  enum class DtAction { warn, error, none, adapt, follow };

  // A body of this mass, density and atom type is about to appear (fix breakage/tavares).
  void expect_body(double mass, double density, int type);

 private:
  void read_arguments(const std::vector<std::string> &words);
  void check_timestep(bool force_report);
  void judge_timestep(double mass, double density, int type, bool at_once);
  void apply_timestep(double dt);
  double lightest_body(double &density, int &type) const;
  double verlet_offset() const;
  bigint verlet_step_ = -1;    // the step verlet_total_ was summed at
  double verlet_total_ = 0.0;  // f_ID[15], all ranks
  class FixMultisphere *multisphere_ = nullptr;  // the deck's bodies, if it has any
  double step_dt_ = -1.0;                          // the timestep of this step's velocity update

  double **contact_ = nullptr;
  static double *slot(double *slots, int k) { return slots + 1 + kSlotSize * k; }
  double **contacts_ = nullptr;  // per atom: count, then kContactSlots slots of kSlotSize
  // Per atom, of its contacts at the last force pass: stored energy n, t; normal force, tangential
  // force, torque (3 each); their power on the walls F_n·v_wall, F_t·v_wall; and the work they took
  // in the first half of this step's velocity update, n, t (post_integrate).
  static constexpr int kHeld = 15;
  double **held_ = nullptr;
  double wall_work_ = 0.0;  // this rank's share
  double elastic_[2] = {0.0, 0.0};  // this rank's share of the stored energy now: n, t
  double wall_trapezoid_ = 0.0;     // this rank's share of the trapezoidal wall work
  double birth_contacts_ = 0.0;        // this rank's share of the contacts born overlapping
  double largest_birth_overlap_ = 0.0;  // this rank's largest birth overlap / sphere radius
  // This rank's share, cumulative: work n, t; created n, t; lost n, t.
  double budget_[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  void clear_step();
  double dt_fraction_ = 0.1;
  DtAction dt_action_ = DtAction::warn;
  double lightest_mass_ = -1.0;
  double critical_time_ = 0.0;
  double deck_dt_ = 0.0;      // the deck's timestep: adapt never goes above it
  double adapted_dt_ = -1.0;  // the last timestep this fix set
  double pending_dt_ = -1.0;  // to set at the end of this step
  double judged_dt_ = -1.0;   // the timestep of the last report
  static constexpr int kRestartValues = 10;  // wall work, 6 budget terms, trapezoid, deck_dt_, adapted_dt_
  double travel_ = 0.1;       // follow: largest displacement per step / sphere radius
  double dt_ceiling_ = 1.0;   // follow: largest step / the deck's timestep
  crush::glue::ContactFollowingStep follower_;
  crush::glue::WallMeshTrim wall_trim_;
  void follow_contacts();
};

}  // namespace LAMMPS_NS

#endif
