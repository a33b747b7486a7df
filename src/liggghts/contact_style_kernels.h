// The kernels of our contact model combinations for one of LIGGGHTS's granular factories (pairs
// or walls). Each factory's kernels are instantiated in their own compile unit: they are large.
#ifndef CRUSH_LIGGGHTS_CONTACT_STYLE_KERNELS_H
#define CRUSH_LIGGGHTS_CONTACT_STYLE_KERNELS_H

#include <cstdint>
#include <utility>

#include "contact_models.h"
#include "rolling_model_epsd2.h"
#include "surface_model_default.h"

#include "liggghts/contact_styles.h"
#include "liggghts/normal_model_hysteretic_linear.h"
#include "liggghts/tangential_model_linear_coulomb.h"

namespace crush::glue {

template <int Rolling>
using HystereticStyle =
    LIGGGHTS::ContactModels::GranStyle<LIGGGHTS::ContactModels::HYSTERETIC_LINEAR,
                                       LIGGGHTS::ContactModels::LINEAR_COULOMB,
                                       LIGGGHTS::ContactModels::COHESION_OFF, Rolling,
                                       LIGGGHTS::ContactModels::SURFACE_DEFAULT>;

// Factory: PairStyles::Factory or Walls::Factory; Kernel: their Granular<ContactModel> template.
template <class Factory, template <class> class Kernel, class Interface, class Parent>
struct ContactKernels {
  template <int Rolling>
  static Interface *create(LAMMPS_NS::LAMMPS *lmp, Parent *parent, int64_t hash) {
    return new Kernel<LIGGGHTS::ContactModels::ContactModel<HystereticStyle<Rolling>>>(lmp, parent,
                                                                                       hash);
  }
  template <int... Rolling>
  static void add(std::integer_sequence<int, Rolling...>) {
    (Factory::instance().addStyle("gran", HystereticStyle<Rolling>::HASHCODE, &create<Rolling>),
     ...);
  }
};

}  // namespace crush::glue

#endif
