// Registration of the project's LIGGGHTS styles at run time, against the unmodified library.
#ifndef CRUSH_LIGGGHTS_STYLE_REGISTRY_H
#define CRUSH_LIGGGHTS_STYLE_REGISTRY_H

#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
class Fix;
}  // namespace LAMMPS_NS

namespace crush::glue {

using FixCreator = LAMMPS_NS::Fix *(*)(LAMMPS_NS::LAMMPS *, int, char **);
using CommandCreator = void (*)(LAMMPS_NS::LAMMPS *, int, char **);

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

// The names of the variables defined now, in definition order (Variable keeps them private).
std::vector<std::string> variable_names(LAMMPS_NS::LAMMPS *lmp);

// Drops the generators of random()/normal() in equal- and atom-style variables: the next use seeds
// them again with its own seed, as in a fresh process (LIGGGHTS seeds them once per process).
void reset_variable_random(LAMMPS_NS::LAMMPS *lmp);

// The styles register_styles adds, for the help text.
std::vector<StyleInfo> registered_styles();

}  // namespace crush::glue

#endif
