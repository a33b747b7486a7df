// Registration of the project's LIGGGHTS styles at run time, against the unmodified library.
#ifndef CRUSH_LIGGGHTS_STYLE_REGISTRY_H
#define CRUSH_LIGGGHTS_STYLE_REGISTRY_H

#include <string>
#include <vector>

#include "liggghts/private_access.h"

namespace crush::glue {

template <class T>
LAMMPS_NS::Fix *create_fix(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  return new T(lmp, narg, arg);
}

// One line of `liggghts-crush -h`: which kind of style, its name, what it does.
struct StyleInfo {
  std::string kind;  // "fix", "command", "pair/wall model", "combination"
  std::string name;
  std::string summary;
};

// Adds every fix and command of the project to this LAMMPS instance's style maps, and the
// contact models to LIGGGHTS's process-wide granular factories. Idempotent; runs again by itself
// after `clear` (see style_registry.cpp).
void register_styles(LAMMPS_NS::LAMMPS *lmp);

// The styles register_styles adds, for the help text.
std::vector<StyleInfo> registered_styles();

}  // namespace crush::glue

#endif
