// The energy accounting of a hysteretic/linear contact, done once its whole force (normal and
// tangential) is known: each body's share of the elastic contact energy ½(F_n² + |F_t|²)/K_i'
// and the normal force, per sphere (docs/model.md §2.4), the work a moving wall does on the
// sphere, F·v_wall·dt (docs/model.md §2.6), and the contact's terms of the energy budget
// (docs/model.md §8): the recoverable elastic energy it stores now, F_n²/(2K_nu) + |F_t|²/(2K_t),
// the work its forces take out of the bodies' relative motion in this step (trapezoidal:
// ½(F_prev + F)·v·dt, normal and tangential apart), the stored energy of a contact that starts
// already overlapping (created, not worked for) and, per sphere, what its contacts would take
// with them if the sphere vanished now. Everything goes to fix crush/contact; without one in the
// deck the tally does nothing.
#ifndef CRUSH_LIGGGHTS_CONTACT_ENERGY_TALLY_H
#define CRUSH_LIGGGHTS_CONTACT_ENERGY_TALLY_H

#include <algorithm>
#include <cmath>

#include "contact_interface.h"
#include "modify.h"

#include "liggghts/fix_crush_contact.h"
#include "liggghts/hysteretic_contact.h"
#include "model/contact_law.h"

namespace crush::glue {

class ContactEnergyTally {
 public:
  ContactEnergyTally() = default;
  explicit ContactEnergyTally(ContactHandOver hand_over) : hand_over_(hand_over) {}

  // Finds the deck's fix crush/contact, if any (at every connection to the properties, i.e. init).
  void connect(LAMMPS_NS::Modify *modify) {
    fix_ = static_cast<LAMMPS_NS::FixCrushContact *>(modify->find_fix_style_strict("crush/contact", 0));
  }

  // The tangential side of the contact: its force F_t now (unscaled), before this step's update
  // (0 at first touch), the tangential relative velocity v_t and the stiffness K_t.
  struct Tangential {
    const double *force, *previous, *velocity;
    double stiffness;
  };

  // After the tangential model: i_forces holds the contact's whole force on sphere i (wall
  // contacts scaled by their area ratio). Pairs tally to their owned spheres only (nlocal), so a
  // pair with a ghost counts once (its global budget terms count half on each of the two ranks
  // that compute it); the wall work, the work of the contact forces and created energy count in
  // time steps only (shearupdate is off in the setup force pass). Wall contacts scale the budget
  // terms by their area ratio (the force applied is area_ratio·F).
  void add(const LIGGGHTS::ContactModels::SurfacesIntersectData &sidata,
           const LIGGGHTS::ContactModels::ForceData &i_forces,
           const LIGGGHTS::ContactModels::ForceData &j_forces, const Tangential &t, int nlocal,
           double dt) const {
    if (!fix_ || !sidata.computeflag) return;
    const bool step = sidata.shearupdate;
    if (sidata.is_wall && step && sidata.v_j) {
      const double *v = sidata.v_j, *force = i_forces.delta_F;
      const double power = force[0] * v[0] + force[1] * v[1] + force[2] * v[2];
      fix_->add_wall_work(dt * power);
      fix_->add_wall_half_step(0.5 * dt * power);
    }
    const double *f = t.force;
    const double scale = sidata.is_wall ? sidata.area_ratio : 1.0;
    const double ft_square = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
    const double fn = scale * sidata.Fn, ft = scale * std::sqrt(ft_square);
    const double *history = sidata.contact_history;
    // en points from the partner (j or the wall) to i.
    const double toward_j[3] = {-sidata.en[0], -sidata.en[1], -sidata.en[2]};
    const bool j_owned = !sidata.is_wall && sidata.j < nlocal;
    // The overlap at which a fresh contact (on the loading branch) carries this contact's force:
    // the overlap itself while loading, less while unloading.
    const double loaded = sidata.kn > 0.0 ? std::min(sidata.deltan, sidata.Fn / sidata.kn) : sidata.deltan;
    fix_->tally(sidata.i, crush::contact::contact_energy_share(fn, ft, hand_over_.spring_i(history)),
                fn, toward_j, sidata.deltan, loaded, sidata.is_wall);
    if (j_owned)
      fix_->tally(sidata.j,
                  crush::contact::contact_energy_share(fn, ft, hand_over_.spring_j(history, sidata.kn)),
                  fn, sidata.en, sidata.deltan, loaded, false);

    // Energy budget. Approach speed v_n > 0 while the surfaces close; the tangential force on i
    // works against the relative slip v_t (v_i − v_j at the contact). This step's force takes
    // −½·dt·F·v_rel out of the relative motion in the second half of this step's velocity update;
    // fix crush/contact books the first half of the next one from the forces held per atom.
    const double approach = -sidata.vn;
    const double *vt = t.velocity;
    const double elastic_n = scale * 0.5 * sidata.Fn * sidata.Fn / hand_over_.unloading_stiffness(history);
    const double elastic_t = t.stiffness > 0.0 ? scale * 0.5 * ft_square / t.stiffness : 0.0;
    const double half_n = scale * 0.5 * sidata.Fn * approach * dt;
    const double half_t = -scale * 0.5 * (f[0] * vt[0] + f[1] * vt[1] + f[2] * vt[2]) * dt;
    // A contact at first touch deeper than two steps of approach did not get there by closing: it
    // was created overlapping (a fragment placed in its parent's contact, docs/model.md §3.6).
    const bool created = step && hand_over_.first_touch(history) &&
                         sidata.deltan > 2.0 * std::max(approach, 0.0) * dt;
    const double weight = sidata.is_wall || j_owned ? 1.0 : 0.5;
    fix_->add_budget(weight, elastic_n, elastic_t, step ? half_n : 0.0, step ? half_t : 0.0, created);
    if (created && hand_over_.birth_overlap(history) > 0.0)
      fix_->add_birth(weight, hand_over_.birth_overlap(history) / sidata.radi);

    const double *en = sidata.en;
    const double normal_i[3] = {fn * en[0], fn * en[1], fn * en[2]};
    const double tangential_i[3] = {scale * f[0], scale * f[1], scale * f[2]};
    fix_->hold(sidata.i, elastic_n, elastic_t, normal_i, tangential_i, i_forces.delta_torque,
               sidata.is_wall ? sidata.v_j : nullptr);
    if (j_owned) {
      const double normal_j[3] = {-normal_i[0], -normal_i[1], -normal_i[2]};
      const double tangential_j[3] = {-f[0], -f[1], -f[2]};
      fix_->hold(sidata.j, elastic_n, elastic_t, normal_j, tangential_j, j_forces.delta_torque, nullptr);
    }
  }

 private:
  ContactHandOver hand_over_;
  LAMMPS_NS::FixCrushContact *fix_ = nullptr;
};

}  // namespace crush::glue

#endif
