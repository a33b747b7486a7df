#include "liggghts/deck_root.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "input.h"
#include "lammps.h"
#include "variable.h"

#include "model/deck_root.h"
#include "model/spaced_paths.h"

namespace crush::glue {

namespace {
// Static, so that its links also go at the exit() of LIGGGHTS's Error::all.
crush::SpacedPaths &spaced_paths() {
  static crush::SpacedPaths paths(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp");
  return paths;
}
}  // namespace

std::vector<std::string> without_spaced_paths(int argc, char **argv, int rank) {
  std::vector<std::string> args(argv, argv + argc);
  try {
    for (const std::string &note : spaced_paths().alias_command_line(args, {"out"}))
      if (rank == 0) std::printf("liggghts-crush: %s\n", note.c_str());
  } catch (const std::exception &e) {  // the value stays as given; the deck's own check names it
    if (rank == 0) std::fprintf(stderr, "liggghts-crush: warning: %s\n", e.what());
  }
  return args;
}

void define_deck_root(LAMMPS_NS::LAMMPS *lmp) {
  if (lmp->input->variable->find(const_cast<char *>("crush_root")) >= 0) return;
  std::string root = crush::deck_root();
  try {
    root = spaced_paths().alias("crush_root", root);
  } catch (const std::exception &) {  // kept as it is: the first include names the path
  }
  const std::string command = "variable crush_root index \"" + root + "\"";
  lmp->input->one(command.c_str());
}

}  // namespace crush::glue
