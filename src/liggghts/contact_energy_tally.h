// The energy accounting of a hysteretic/linear contact, done once its whole force (normal and
// tangential) is known: each body's share of the elastic contact energy ½(F_n² + |F_t|²)/K_i'
// and the normal force, per sphere (docs/model.md §2.4), and the work a moving wall does on the
// sphere, F·v_wall·dt (docs/model.md §2.6). Both go to fix crush/contact; without one in the deck
// the tally does nothing.
#ifndef CRUSH_LIGGGHTS_CONTACT_ENERGY_TALLY_H
#define CRUSH_LIGGGHTS_CONTACT_ENERGY_TALLY_H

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

  // After the tangential model: i_forces holds the contact's whole force on sphere i (wall
  // contacts scaled by their area ratio), tangential_force the unscaled tangential force F_t.
  // Pairs tally to their owned spheres only (nlocal), so a pair with a ghost counts once; the wall
  // work counts in time steps only (shearupdate is off in the setup force pass).
  void add(const LIGGGHTS::ContactModels::SurfacesIntersectData &sidata,
           const LIGGGHTS::ContactModels::ForceData &i_forces, const double tangential_force[3],
           int nlocal, double dt) const {
    if (!fix_ || !sidata.computeflag) return;
    if (sidata.is_wall && sidata.shearupdate && sidata.v_j) {
      const double *v = sidata.v_j, *force = i_forces.delta_F;
      fix_->add_wall_work(dt * (force[0] * v[0] + force[1] * v[1] + force[2] * v[2]));
    }
    const double *f = tangential_force;
    const double scale = sidata.is_wall ? sidata.area_ratio : 1.0;
    const double fn = scale * sidata.Fn, ft = scale * std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    const double *history = sidata.contact_history;
    // en points from the partner (j or the wall) to i.
    const double toward_j[3] = {-sidata.en[0], -sidata.en[1], -sidata.en[2]};
    fix_->tally(sidata.i, crush::contact::contact_energy_share(fn, ft, hand_over_.spring_i(history)),
                fn, toward_j, sidata.deltan);
    if (!sidata.is_wall && sidata.j < nlocal)
      fix_->tally(sidata.j, crush::contact::contact_energy_share(fn, ft, hand_over_.spring_j(history)),
                  fn, sidata.en, sidata.deltan);
  }

 private:
  ContactHandOver hand_over_;
  LAMMPS_NS::FixCrushContact *fix_ = nullptr;
};

}  // namespace crush::glue

#endif
