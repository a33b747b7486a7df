#include "liggghts/hysteretic_contact.h"
#include "liggghts/contact_history.h"

#include <cmath>
#include <cstdlib>

#include "contact_models.h"
#include "error.h"
#include "fix_property_global.h"
#include "lammps.h"
#include "modify.h"

#include "model/text.h"

namespace crush::glue {

namespace {
const char *const kHandOverName = "crush_hand_over";
}  // namespace

int NormalHistory::add(LIGGGHTS::IContactHistorySetup *hsetup) {
  const int offset = hsetup->add_history_value("hystOverlapPrev", "0");
  hsetup->add_history_value("hystForcePrev", "0");
  hsetup->add_history_value("hystStep", "0");
  return offset;
}

int TangentialHistory::add(LIGGGHTS::IContactHistorySetup *hsetup) {
  const int offset = hsetup->add_history_value("coulombFx", "1");
  hsetup->add_history_value("coulombFy", "1");
  hsetup->add_history_value("coulombFz", "1");
  hsetup->add_history_value("coulombSliding", "0");
  return offset;
}

ContactHandOver ContactHandOver::add(LIGGGHTS::IContactHistorySetup *hsetup,
                                     LIGGGHTS::ContactModels::ContactModelBase *owner) {
  const int offset = hsetup->add_history_value("hystSpringI", "0");
  hsetup->add_history_value("hystUnloadingK", "0");
  hsetup->add_history_value("hystBirthOverlap", "0");
  owner->add_history_offset(kHandOverName, offset);
  return ContactHandOver(offset);
}

ContactHandOver ContactHandOver::find(LAMMPS_NS::LAMMPS *lmp,
                                      LIGGGHTS::ContactModels::ContactModelBase *owner,
                                      const char *caller) {
  const int offset = owner->get_history_offset(kHandOverName);
  if (offset < 0)
    contact_error(lmp, std::string(caller) + " needs the normal model hysteretic/linear");
  return ContactHandOver(offset);
}

namespace {
LAMMPS_NS::FixPropertyGlobal *find_global(LAMMPS_NS::LAMMPS *lmp, const char *name,
                                          const char *kind, int n, const char *caller) {
  return static_cast<LAMMPS_NS::FixPropertyGlobal *>(
      lmp->modify->find_fix_property(name, "property/global", kind, n, n, caller, false));
}
}  // namespace

double optional_scalar_property(LAMMPS_NS::LAMMPS *lmp, const char *name, double fallback,
                                const crush::args::Range &allowed, const char *caller) {
  LAMMPS_NS::FixPropertyGlobal *fix = find_global(lmp, name, "scalar", 0, caller);
  if (!fix) return fallback;
  const double value = fix->compute_scalar();
  if (!(std::isfinite(value) && allowed.contains(value)))
    contact_error(lmp, std::string(caller) + ": " + name + " = " + crush::number_text(value, 6) +
                           " is not allowed; allowed is " + allowed.text());
  return value;
}

bool optional_pair_property(LAMMPS_NS::LAMMPS *lmp, const char *name, int ntypes, int itype,
                            int jtype, double &value, const char *caller) {
  LAMMPS_NS::FixPropertyGlobal *fix = find_global(lmp, name, "peratomtypepair", ntypes, caller);
  if (!fix) return false;
  value = fix->compute_array(itype - 1, jtype - 1);
  return true;
}

void contact_error(LAMMPS_NS::LAMMPS *lmp, const std::string &message) {
  lmp->error->all(FLERR, message.c_str());
  std::abort();  // not reached: error->all ends the run
}

}  // namespace crush::glue
