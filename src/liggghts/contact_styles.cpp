#include "liggghts/contact_styles.h"

#include "contact_models.h"

namespace crush::glue {

void register_contact_styles() {
  static bool done = false;
  if (done) return;
  done = true;
  auto &models = LIGGGHTS::ContactModels::Factory::instance();
  models.addNormalModel("hysteretic/linear", LIGGGHTS::ContactModels::HYSTERETIC_LINEAR);
  models.addTangentialModel("linear/coulomb", LIGGGHTS::ContactModels::LINEAR_COULOMB);
  register_pair_contact_styles();
  register_wall_contact_styles();
}

}  // namespace crush::glue
