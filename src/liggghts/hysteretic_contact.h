// Shared pieces of the hysteretic/linear normal and linear/coulomb tangential contact models:
// their model identifiers, the per-contact data the normal model hands to the tangential model,
// and the reading of the optional material properties they add to LIGGGHTS's set.
#ifndef CRUSH_LIGGGHTS_HYSTERETIC_CONTACT_H
#define CRUSH_LIGGGHTS_HYSTERETIC_CONTACT_H

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
}
namespace LIGGGHTS::ContactModels {
class ContactModelBase;

// Model identifiers are 6 bits; LIGGGHTS's own models use low numbers, ours start at 40.
static const int HYSTERETIC_LINEAR = 40;
static const int LINEAR_COULOMB = 40;
}  // namespace LIGGGHTS::ContactModels

namespace crush::glue {

// What the normal model computed for the contact being evaluated right now, read by the tangential
// model of the same contact model right after it (LIGGGHTS calls them in that order).
struct ContactSplit {
  double spring_i = 0.0;  // K_i' of body i (E_i·L_i·softening)
  double spring_j = 0.0;  // K_j' of body j; 0 for a wall (the wall takes no energy)
  bool fresh = true;      // first step of this contact: no history to continue
};

// The ContactSplit shared by the sub-models of one LIGGGHTS contact model.
ContactSplit &contact_split(const LIGGGHTS::ContactModels::ContactModelBase *owner);

// Value of the optional `fix property/global NAME scalar V`, or `fallback` when the deck has none.
// Stops with an error naming the property, the value and [lo, hi] when V is outside.
double optional_scalar_property(LAMMPS_NS::LAMMPS *lmp, const char *name, double fallback,
                                double lo, double hi, const char *caller);

// Entry (i, j) (types from 1) of the optional `fix property/global NAME peratomtypepair n ...`;
// false when the deck has none.
bool optional_pair_property(LAMMPS_NS::LAMMPS *lmp, const char *name, int ntypes, int itype,
                            int jtype, double &value, const char *caller);

// error->all with a message naming what is wrong, the value and what is allowed.
[[noreturn]] void contact_error(LAMMPS_NS::LAMMPS *lmp, const std::string &message);

}  // namespace crush::glue

#endif
