// The pair kernels of our contact model combinations (one compile unit: the kernels are large).
#include "liggghts/contact_styles.h"

#include "contact_models.h"
#include "pair_gran_base.h"
#include "surface_model_default.h"
#include "rolling_model_epsd2.h"

#include "liggghts/normal_model_hysteretic_linear.h"
#include "liggghts/tangential_model_linear_coulomb.h"

namespace crush::glue {
namespace {

using namespace LIGGGHTS::ContactModels;

template <int Rolling>
using Style = GranStyle<HYSTERETIC_LINEAR, LINEAR_COULOMB, COHESION_OFF, Rolling, SURFACE_DEFAULT>;

template <int Rolling>
LIGGGHTS::PairStyles::IGranularPairStyle *create(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::PairGran *parent, int64_t hash) {
  return new LIGGGHTS::PairStyles::Granular<ContactModel<Style<Rolling>>>(lmp, parent, hash);
}

template <int... Rolling>
void add_styles(std::integer_sequence<int, Rolling...>) {
  (LIGGGHTS::PairStyles::Factory::instance().addStyle("gran", Style<Rolling>::HASHCODE, &create<Rolling>), ...);
}

}  // namespace

void register_pair_contact_styles() { add_styles(RegisteredRollingModels{}); }

}  // namespace crush::glue
