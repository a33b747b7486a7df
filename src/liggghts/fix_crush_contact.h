// fix crush/contact: what the hysteretic/linear contacts deliver to each sphere in this step, and
// the timestep check of the contact model.
//
//   fix ID group crush/contact [dt_fraction F] [dt_action warn|error|none|adapt]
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
// t_c is computed at setup and whenever the lightest body changes; dt above dt_fraction·t_c warns
// (or stops).
// dt_action adapt sets the timestep to min(dt of the deck, dt_fraction·t_c) instead, at once when
// fix breakage/tavares announces a lighter fragment (before it exists) and at the end of the step
// otherwise (pair, fixes and fix multisphere take the new timestep).
#ifndef CRUSH_LIGGGHTS_FIX_CRUSH_CONTACT_H
#define CRUSH_LIGGGHTS_FIX_CRUSH_CONTACT_H

#include <algorithm>
#include <string>
#include <vector>

#include "fix.h"

namespace LAMMPS_NS {

class FixCrushContact : public Fix {
 public:
  FixCrushContact(LAMMPS *lmp, int narg, char **arg);
  ~FixCrushContact() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int vflag) override;
  void end_of_step() override;
  void pre_force(int vflag) override;
  double compute_vector(int n) override;
  void grow_arrays(int nmax) override;
  void copy_arrays(int i, int j, int delflag) override;
  double memory_usage() override;
  void write_restart(FILE *fp) override;
  void restart(char *buf) override;

  // Called by crush::glue::ContactEnergyTally for an owned atom i in contact: its share of the
  // contact energy, the normal force, the unit normal from the sphere toward its partner and the
  // overlap (m).
  void tally(int i, double energy, double normal_force, const double toward_partner[3],
             double overlap) {
    contact_[i][0] += energy;
    if (normal_force > contact_[i][1]) {
      contact_[i][1] = normal_force;
      for (int k = 0; k < 3; ++k) largest_[i][k] = toward_partner[k];
      largest_[i][3] = overlap;
    }
  }
  // Called by crush::glue::ContactEnergyTally for a wall contact of a time step (not at setup):
  // F·v_wall·dt.
  void add_wall_work(double work) { wall_work_ += work; }
  double energy(int i) const { return contact_[i][0]; }
  double largest_normal_force(int i) const { return contact_[i][1]; }
  // Of the contact with the largest normal force (valid while that force is > 0): the unit normal
  // from the sphere toward its partner and the overlap (m).
  const double *largest_contact_normal(int i) const { return largest_[i]; }
  double largest_contact_overlap(int i) const { return largest_[i][3]; }

  enum class DtAction { warn, error, none, adapt };

  // A body of this mass, density and atom type is about to appear (fix breakage/tavares).
  void expect_body(double mass, double density, int type);

 private:
  void read_arguments(const std::vector<std::string> &words);
  void check_timestep(bool force_report);
  void judge_timestep(double mass, double density, int type, bool at_once);
  void apply_timestep(double dt);
  double lightest_body(double &density, int &type) const;

  double **contact_ = nullptr;
  double **largest_ = nullptr;  // per atom: normal toward the partner and overlap, largest contact
  double wall_work_ = 0.0;  // this rank's share
  double dt_fraction_ = 0.1;
  DtAction dt_action_ = DtAction::warn;
  double lightest_mass_ = -1.0;
  double critical_time_ = 0.0;
  double deck_dt_ = 0.0;      // the deck's timestep: adapt never goes above it
  double adapted_dt_ = -1.0;  // the last timestep this fix set
  double pending_dt_ = -1.0;  // to set at the end of this step
  double judged_dt_ = -1.0;   // the timestep of the last report
};

}  // namespace LAMMPS_NS

#endif
