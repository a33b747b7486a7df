#include "liggghts/command_crush_run_scope.h"

#include <mpi.h>

#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "comm.h"
#include "error.h"
#include "input.h"
#include "lammps.h"

#include "liggghts/private_access.h"

namespace crush::glue {

namespace {
// Per process: one LAMMPS instance per process (and per partition) in liggghts-crush.
std::set<std::string> g_marked;
bool g_has_mark = false;
}  // namespace

void crush_run_scope_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  const std::string what = narg == 1 ? arg[0] : "";
  if (what == "mark") {
    const std::vector<std::string> names = variable_names(lmp);
    g_marked = std::set<std::string>(names.begin(), names.end());
    g_has_mark = true;
  } else if (what == "restore") {
    if (!g_has_mark) lmp->error->all(FLERR, "crush/run_scope restore: no crush/run_scope mark before it");
    for (const std::string &name : variable_names(lmp))
      if (!g_marked.count(name)) {
        const std::string command = "variable " + name + " delete";
        lmp->input->one(command.c_str());
      }
    reset_variable_random(lmp);
  } else {
    std::string given;
    for (int i = 0; i < narg; ++i) given += (i ? " " : "") + std::string(arg[i]);
    lmp->error->all(FLERR, ("crush/run_scope: '" + given + "' is not allowed; allowed is mark or restore").c_str());
  }
}

void crush_screen_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  if (narg != 1) lmp->error->all(FLERR, "crush/screen: needs one FILE; allowed is crush/screen FILE");
  // As in LIGGGHTS, only a world's first rank has a screen.
  FILE *file = lmp->comm->me == 0 ? std::fopen(arg[0], "w") : nullptr;
  int opened = file != nullptr;
  MPI_Bcast(&opened, 1, MPI_INT, 0, lmp->world);
  if (!opened)
    lmp->error->all(FLERR, (std::string("crush/screen: cannot write '") + arg[0] +
                            "'; allowed is a file in a folder that exists").c_str());
  if (lmp->comm->me != 0) return;
  std::setvbuf(file, nullptr, _IOLBF, BUFSIZ);
  if (lmp->screen && lmp->screen != stdout) std::fclose(lmp->screen);
  lmp->screen = file;
}

}  // namespace crush::glue
