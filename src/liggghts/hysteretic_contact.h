// Shared pieces of the hysteretic/linear normal and linear/coulomb tangential contact models:
// their model identifiers, the per-contact values the normal model hands on, and the reading of
// the optional material properties they add to LIGGGHTS's set.
#ifndef CRUSH_LIGGGHTS_HYSTERETIC_CONTACT_H
#define CRUSH_LIGGGHTS_HYSTERETIC_CONTACT_H

#include <cmath>
#include <string>

#include "model/arguments.h"

namespace LAMMPS_NS {
class LAMMPS;
}
namespace LIGGGHTS {
class IContactHistorySetup;
namespace ContactModels {
class ContactModelBase;

// Model identifiers are 6 bits; LIGGGHTS's own models use low numbers, ours start at 40.
static const int HYSTERETIC_LINEAR = 40;
static const int LINEAR_COULOMB = 40;
}  // namespace ContactModels
}  // namespace LIGGGHTS

namespace crush::glue {

// What the normal model hands on about the contact it has just evaluated, to the tangential model
// and the energy tally that LIGGGHTS calls right after it for the same contact: the stiffness
// K_i' = E_i·L_i·softening of body i, whether the contact has no history to continue (first
// touch), the unloading stiffness K_nu = K_nl/e² of the contact, and its birth overlap (the
// overlap a contact of a newborn fragment sphere had when it was first seen, which carries no
// force: docs/model.md §3.6; 0 for every other contact). K_j' of a partner body follows from
// K_nl = sidata.kn: 1/K_j' = 1/K_nl − 1/K_i'.
// The values live in the contact's own history, LIGGGHTS's per-contact data, at an offset the
// normal model registers by name with the contact model both sub-models belong to
// (ContactModelBase::add_history_offset, as LIGGGHTS's own normal models hand values to the other
// sub-models). The normal model rewrites the first two at every evaluation of the contact and the
// birth overlap at its first touch. Three values only (first touch is the sign of K_i'): a mesh
// wall's contact history must fit `neigh_modify one` × its number of values into `page` (the
// rotary deck's one 500 page 5000 holds 10 values per contact, all the two models have: 3 of the
// normal model, these 3, 4 of the tangential model).
class ContactHandOver {
 public:
  ContactHandOver() = default;  // none yet
  // Adds the values to the contact history and registers their offset (the normal model).
  static ContactHandOver add(LIGGGHTS::IContactHistorySetup *hsetup,
                             LIGGGHTS::ContactModels::ContactModelBase *owner);
  // The hand-over of the normal model of `owner`; stops with an error naming `caller` if it has none.
  static ContactHandOver find(LAMMPS_NS::LAMMPS *lmp, LIGGGHTS::ContactModels::ContactModelBase *owner,
                              const char *caller);

  void write(double *contact_history, double spring_i, bool first_touch,
             double unloading_stiffness) const {
    double *const values = contact_history + offset_;
    values[kSpringI] = first_touch ? -spring_i : spring_i;
    values[kUnloading] = unloading_stiffness;
  }
  void set_birth_overlap(double *contact_history, double overlap) const {
    contact_history[offset_ + kBirth] = overlap;
  }
  double spring_i(const double *contact_history) const {
    return std::fabs(contact_history[offset_ + kSpringI]);
  }
  // K_j' of a partner body from the contact's loading stiffness K_nl (pairs only).
  double spring_j(const double *contact_history, double loading_stiffness) const {
    const double ki = spring_i(contact_history);
    return ki * loading_stiffness / (ki - loading_stiffness);
  }
  bool first_touch(const double *contact_history) const { return contact_history[offset_ + kSpringI] < 0.0; }
  double unloading_stiffness(const double *contact_history) const {
    return contact_history[offset_ + kUnloading];
  }
  double birth_overlap(const double *contact_history) const { return contact_history[offset_ + kBirth]; }

 private:
  explicit ContactHandOver(int offset) : offset_(offset) {}
  static constexpr int kSpringI = 0, kUnloading = 1, kBirth = 2;
  int offset_ = -1;
};

// Value of the optional `fix property/global NAME scalar V`, or `fallback` when the deck has none.
// Stops with an error naming the property, the value and what `allowed` allows when V is outside.
double optional_scalar_property(LAMMPS_NS::LAMMPS *lmp, const char *name, double fallback,
                                const crush::args::Range &allowed, const char *caller);

// Entry (i, j) (types from 1) of the optional `fix property/global NAME peratomtypepair n ...`;
// false when the deck has none.
bool optional_pair_property(LAMMPS_NS::LAMMPS *lmp, const char *name, int ntypes, int itype,
                            int jtype, double &value, const char *caller);

// error->all with a message naming what is wrong, the value and what is allowed.
[[noreturn]] void contact_error(LAMMPS_NS::LAMMPS *lmp, const std::string &message);

}  // namespace crush::glue

#endif
