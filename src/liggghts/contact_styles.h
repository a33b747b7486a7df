// Registration of the hysteretic/linear + linear/coulomb contact model with LIGGGHTS's granular
// pair and wall factories (process-wide, done once).
//
// Registered combinations, for `pair_style gran` and `fix wall/gran` (primitive and mesh):
//   model hysteretic/linear tangential linear/coulomb                            (rolling off)
//   model hysteretic/linear tangential linear/coulomb rolling_friction epsd2     (LIGGGHTS's EPSD2)
// always with cohesion off and surface default.
#ifndef CRUSH_LIGGGHTS_CONTACT_STYLES_H
#define CRUSH_LIGGGHTS_CONTACT_STYLES_H

#include <utility>

#include "contact_model_constants.h"

#include "liggghts/hysteretic_contact.h"

namespace crush::glue {

using RegisteredRollingModels =
    std::integer_sequence<int, LIGGGHTS::ContactModels::ROLLING_OFF,
                          LIGGGHTS::ContactModels::ROLLING_EPSD2>;

void register_contact_styles();  // idempotent
void register_pair_contact_styles();
void register_wall_contact_styles();

}  // namespace crush::glue

#endif
