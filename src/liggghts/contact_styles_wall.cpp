// The wall kernels of our contact model combinations (fix wall/gran, primitive and mesh).
// contact_models.h first: the kernel templates need the model declarations.
#include "contact_models.h"
#include "fix_wall_gran_base.h"

#include "liggghts/contact_style_kernels.h"

namespace crush::glue {

void register_wall_contact_styles() {
  ContactKernels<LIGGGHTS::Walls::Factory, LIGGGHTS::Walls::Granular,
                 LIGGGHTS::Walls::IGranularWall,
                 LAMMPS_NS::FixWallGran>::add(RegisteredRollingModels{});
}

}  // namespace crush::glue
