// The folder the decks find their includes, meshes and shapes in: the index variable crush_root,
// defined before the input is read (unless -var crush_root DIR gave it), so that a deck runs from any
// working directory, in the source tree as in an installed tree.
#ifndef CRUSH_LIGGGHTS_DECK_ROOT_H
#define CRUSH_LIGGGHTS_DECK_ROOT_H

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace crush::glue {

// Defines `variable crush_root index <crush::deck_root()>` (src/model/deck_root.h) unless the
// command line gave crush_root.
void define_deck_root(LAMMPS_NS::LAMMPS *lmp);

}  // namespace crush::glue

#endif
