// The folder the decks find their includes, meshes and shapes in (the decks' ${crush_root}), for
// liggghts-crush and for the tools that run decks (crush-calibrate dem), in the source tree as in an
// installed tree.
#ifndef CRUSH_MODEL_DECK_ROOT_H
#define CRUSH_MODEL_DECK_ROOT_H

#include <string>

namespace crush {

// The first of: $CRUSH_ROOT; <folder of the running executable>/../share/liggghts-crush (an
// installed tree); the source tree this executable was built from; ".". Each candidate but the
// first must hold input/common/output.in.
std::string deck_root();

}  // namespace crush

#endif
