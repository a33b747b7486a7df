// The pair kernels of our contact model combinations.
// contact_models.h first: the kernel templates need the model declarations.
#include "contact_models.h"
#include "pair_gran_base.h"

#include "liggghts/contact_style_kernels.h"

namespace crush::glue {

void register_pair_contact_styles() {
  ContactKernels<LIGGGHTS::PairStyles::Factory, LIGGGHTS::PairStyles::Granular,
                 LIGGGHTS::PairStyles::IGranularPairStyle,
                 LAMMPS_NS::PairGran>::add(RegisteredRollingModels{});
}

}  // namespace crush::glue
