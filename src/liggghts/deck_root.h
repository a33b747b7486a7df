// The folder the decks find their includes, meshes and shapes in: the index variable crush_root,
// defined before the input is read (unless -var crush_root DIR gave it), so that a deck runs from any
// working directory, in the source tree as in an installed tree. Paths with spaces, there and on
// the command line, reach the deck as links without (src/model/spaced_paths.h).
#ifndef CRUSH_LIGGGHTS_DECK_ROOT_H
#define CRUSH_LIGGGHTS_DECK_ROOT_H

#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace crush::glue {

// main(), before the LAMMPS instance: the command line (argv) with each -var value that has a
// space and names a path (a file or folder, or `out`, created now) replaced by a link without
// spaces; rank 0 says so for each. The links go when the process exits (also after an error).
std::vector<std::string> without_spaced_paths(int argc, char **argv, int rank);

// Defines `variable crush_root index <crush::deck_root()>` (src/model/deck_root.h; a link to it
// if it has a space) unless the command line gave crush_root.
void define_deck_root(LAMMPS_NS::LAMMPS *lmp);

}  // namespace crush::glue

#endif
