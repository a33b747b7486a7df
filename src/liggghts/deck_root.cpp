#include "liggghts/deck_root.h"

#include <string>

#include "input.h"
#include "lammps.h"
#include "variable.h"

#include "model/deck_root.h"

namespace crush::glue {

void define_deck_root(LAMMPS_NS::LAMMPS *lmp) {
  if (lmp->input->variable->find(const_cast<char *>("crush_root")) >= 0) return;
  const std::string command = "variable crush_root index \"" + crush::deck_root() + "\"";
  lmp->input->one(command.c_str());
}

}  // namespace crush::glue
